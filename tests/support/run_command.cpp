#include "run_command.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace depthcue::test {

namespace {

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

} // namespace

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
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  close(outFd);
  close(errFd);
  CommandResult result;
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = slurp(outTemplate);
  result.err = slurp(errTemplate);
  std::remove(outTemplate);
  std::remove(errTemplate);
  return result;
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
