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
  const char* other = std::getenv("DEPTHCUE_TEST_BINARY");
  std::string binary = other != nullptr && *other != '\0' ? other : DEPTHCUE_BINARY;
  argv.push_back(binary.data());
  std::vector<std::string> copies = args;
  for (std::string& a : copies) {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  execv(binary.c_str(), argv.data());
  _exit(127);
}

namespace {

// A `depthcue` child whose stdout and stderr go to temporary files (not pipes, so large outputs
// cannot deadlock) and whose stdin is /dev/null; collect() waits for it and reads them.
class CapturedChild {
public:
  CapturedChild(const std::vector<std::string>& args, const std::string& workingDir,
                std::size_t addressSpaceGrowthBytes) {
    outFd_ = mkstemp(outTemplate_);
    errFd_ = mkstemp(errTemplate_);
    if (outFd_ < 0 || errFd_ < 0) {
      throw std::runtime_error("runDepthcue: cannot create temporary files");
    }
    pid_ = fork();
    if (pid_ < 0) {
      throw std::runtime_error("runDepthcue: fork failed");
    }
    if (pid_ == 0) {
      if (!workingDir.empty() && chdir(workingDir.c_str()) != 0) {
        _exit(127);
      }
      dup2(outFd_, STDOUT_FILENO);
      dup2(errFd_, STDERR_FILENO);
      const int devNull = open("/dev/null", O_RDONLY);
      dup2(devNull, STDIN_FILENO);
      limitAddressSpaceGrowth(addressSpaceGrowthBytes);
      execDepthcue(args);
    }
  }
  CapturedChild(const CapturedChild&) = delete;
  CapturedChild& operator=(const CapturedChild&) = delete;

  pid_t pid() const { return pid_; }

  // The result of the child that `status` (as waitpid gives it) describes.
  CommandResult collect(int status) {
    close(outFd_);
    close(errFd_);
    CommandResult result;
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    result.out = readBytes(outTemplate_);
    result.err = readBytes(errTemplate_);
    std::remove(outTemplate_);
    std::remove(errTemplate_);
    return result;
  }

private:
  char outTemplate_[32] = "/tmp/depthcue-test-out-XXXXXX";
  char errTemplate_[32] = "/tmp/depthcue-test-err-XXXXXX";
  int outFd_ = -1;
  int errFd_ = -1;
  pid_t pid_ = -1;
};

} // namespace

CommandResult runDepthcue(const std::vector<std::string>& args, const std::string& workingDir) {
  CapturedChild child(args, workingDir, 0);
  int status = 0;
  while (waitpid(child.pid(), &status, 0) < 0 && errno == EINTR) {
  }
  return child.collect(status);
}

BoundedCommandResult runDepthcueBounded(const std::vector<std::string>& args, ChildLimits limits) {
  const auto deadline = std::chrono::steady_clock::now() + limits.wallTime;
  CapturedChild child(args, {}, limits.addressSpaceGrowthBytes);
  const ChildOutcome outcome = waitForChild(child.pid(), deadline);
  BoundedCommandResult result;
  static_cast<CommandResult&>(result) = child.collect(outcome.status);
  result.timedOut = outcome.timedOut;
  result.peakResidentKiB = outcome.peakResidentKiB;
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
