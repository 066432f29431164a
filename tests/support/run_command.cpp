#include "run_command.hpp"

#include "file_bytes.hpp"

#include <catch2/catch.hpp>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace depthcue::test {

void execDepthcue(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  std::string binary = DEPTHCUE_BINARY;
  argv.push_back(binary.data());
  std::vector<std::string> copies = args;
  for (std::string& a : copies) {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  execv(binary.c_str(), argv.data());
  _exit(127);
}

CommandResult runDepthcue(const std::vector<std::string>& args, const std::string& workingDir) {
  // Output goes to temporary files rather than pipes so large outputs cannot deadlock.
  char outTemplate[] = "/tmp/depthcue-test-out-XXXXXX";
  char errTemplate[] = "/tmp/depthcue-test-err-XXXXXX";
  const int outFd = mkstemp(outTemplate);
  const int errFd = mkstemp(errTemplate);
  if (outFd < 0 || errFd < 0) {
    throw std::runtime_error("runDepthcue: cannot create temporary files");
  }
  const pid_t pid = fork();
  if (pid < 0) {
    throw std::runtime_error("runDepthcue: fork failed");
  }
  if (pid == 0) {
    if (!workingDir.empty() && chdir(workingDir.c_str()) != 0) {
      _exit(127);
    }
    dup2(outFd, STDOUT_FILENO);
    dup2(errFd, STDERR_FILENO);
    const int devNull = open("/dev/null", O_RDONLY);
    dup2(devNull, STDIN_FILENO);
    execDepthcue(args);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  close(outFd);
  close(errFd);
  CommandResult result;
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = readBytes(outTemplate);
  result.err = readBytes(errTemplate);
  std::remove(outTemplate);
  std::remove(errTemplate);
  return result;
}

CommandResult runDepthcueOk(const std::vector<std::string>& args, const std::string& workingDir) {
  CommandResult r = runDepthcue(args, workingDir);
  INFO("stderr: " << r.err);
  REQUIRE(r.exitCode == 0);
  return r;
}

CommandResult checkOneLineError(const std::vector<std::string>& args, const std::string& message) {
  CommandResult r = runDepthcue(args);
  INFO("stderr: " << r.err);
  CHECK(r.exitCode == 2);
  CHECK(r.err == message + "\n");
  return r;
}

int lineCount(const std::string& text) {
  int lines = 0;
  for (char c : text) {
    lines += c == '\n' ? 1 : 0;
  }
  if (!text.empty() && text.back() != '\n') {
    ++lines;
  }
  return lines;
}

} // namespace depthcue::test
