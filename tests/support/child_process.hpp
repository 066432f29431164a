#pragma once

// Runs a call in a forked child with a time limit, for inputs that could hang or flood the
// test process (a FIFO that blocks a reader forever, /dev/zero that never ends): the child is
// killed when the limit passes, so a regression fails the test instead of hanging the suite.

#include <chrono>
#include <csignal>
#include <exception>
#include <functional>
#include <poll.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace depthcue::test {

// What `call` threw (its what()), "returned" where it returned, or "timed out" where the child
// still ran after `limit`.
inline std::string errorInChild(const std::function<void()>& call,
                                std::chrono::milliseconds limit = std::chrono::seconds(2)) {
  int fds[2];
  if (::pipe(fds) != 0) {
    return "pipe failed";
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    std::string result = "returned";
    try {
      call();
    } catch (const std::exception& e) {
      result = e.what();
    }
    const ssize_t written = ::write(fds[1], result.data(), result.size());
    ::_exit(written == static_cast<ssize_t>(result.size()) ? 0 : 1);
  }
  ::close(fds[1]);
  std::string text;
  const auto deadline = std::chrono::steady_clock::now() + limit;
  bool timedOut = false;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    pollfd wait{fds[0], POLLIN, 0};
    if (left.count() <= 0 || ::poll(&wait, 1, static_cast<int>(left.count())) == 0) {
      timedOut = true;
      break;
    }
    char chunk[4096];
    const ssize_t got = ::read(fds[0], chunk, sizeof chunk);
    if (got <= 0) {
      break; // the child finished and closed its end
    }
    text.append(chunk, static_cast<std::size_t>(got));
  }
  ::close(fds[0]);
  if (timedOut) {
    ::kill(pid, SIGKILL);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return timedOut ? "timed out" : text;
}

} // namespace depthcue::test
