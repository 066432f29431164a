#pragma once

// Runs a call, or the `depthcue` binary, in a forked child with bounds on its time and memory,
// for inputs that could hang or flood the test process (a FIFO that blocks a reader forever,
// /dev/zero that never ends, a count that allocates gigabytes): the child is killed when its
// time passes and cannot grow its address space past the limit, so a regression fails the test
// instead of hanging the suite or taking the machine's memory. The child's peak resident size
// comes back too, for tests that hold a reader to a memory bound.

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstddef>
#include <exception>
#include <fstream>
#include <functional>
#include <poll.h>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace depthcue::test {

struct ChildLimits {
  std::chrono::milliseconds wallTime{std::chrono::seconds(2)};
  // How far the child may grow its address space past what it had at the fork (RLIMIT_AS);
  // 0 leaves it unlimited. Not applied under AddressSanitizer, which reserves terabytes of
  // shadow memory at start: there the peak resident size is the only memory bound.
  std::size_t addressSpaceGrowthBytes = 0;
};

struct ChildOutcome {
  int status = 0;           // as waitpid() gives it
  bool timedOut = false;    // killed when the wall time passed
  long peakResidentKiB = 0; // the child's largest resident set (getrusage's ru_maxrss)
};

// Whether this build runs under AddressSanitizer (and so may not limit its address space).
constexpr bool underAddressSanitizer() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return true;
#else
  return false;
#endif
#else
  return false;
#endif
}

// In the child: caps its address space `growthBytes` past its current size (read from
// /proc/self/statm: pages of virtual memory). Does nothing for 0 or under AddressSanitizer.
inline void limitAddressSpaceGrowth(std::size_t growthBytes) {
  if (growthBytes == 0 || underAddressSanitizer()) {
    return;
  }
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  statm >> pages;
  const auto now = static_cast<rlim_t>(pages) * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE));
  const rlimit limit{now + growthBytes, now + growthBytes};
  ::setrlimit(RLIMIT_AS, &limit);
}

// Waits for child `pid` until `deadline`, killing it with SIGKILL if it still runs then.
inline ChildOutcome waitForChild(pid_t pid, std::chrono::steady_clock::time_point deadline) {
  ChildOutcome outcome;
  rusage usage{};
  for (;;) {
    const pid_t done = ::wait4(pid, &outcome.status, WNOHANG, &usage);
    if (done == pid || (done < 0 && errno != EINTR)) {
      break;
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      ::kill(pid, SIGKILL);
      outcome.timedOut = true;
      while (::wait4(pid, &outcome.status, 0, &usage) < 0 && errno == EINTR) {
      }
      break;
    }
    ::usleep(2000);
  }
  outcome.peakResidentKiB = usage.ru_maxrss;
  return outcome;
}

struct CallOutcome : ChildOutcome {
  std::string error; // what `call` threw (its what()), or "returned"
};

// Runs `call` in a forked child under `limits`; what it threw comes back through a pipe.
inline CallOutcome runCallInChild(const std::function<void()>& call, ChildLimits limits) {
  CallOutcome outcome;
  int fds[2];
  if (::pipe(fds) != 0) {
    outcome.error = "pipe failed";
    return outcome;
  }
  const auto deadline = std::chrono::steady_clock::now() + limits.wallTime;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    limitAddressSpaceGrowth(limits.addressSpaceGrowthBytes);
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
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    pollfd wait{fds[0], POLLIN, 0};
    if (left.count() <= 0 || ::poll(&wait, 1, static_cast<int>(left.count())) == 0) {
      break; // out of time: waitForChild kills it
    }
    char chunk[4096];
    const ssize_t got = ::read(fds[0], chunk, sizeof chunk);
    if (got <= 0) {
      break; // the child finished and closed its end
    }
    outcome.error.append(chunk, static_cast<std::size_t>(got));
  }
  ::close(fds[0]);
  static_cast<ChildOutcome&>(outcome) = waitForChild(pid, deadline);
  return outcome;
}

// What `call` threw (its what()), "returned" where it returned, or "timed out" where the child
// still ran after `limit`.
inline std::string errorInChild(const std::function<void()>& call,
                                std::chrono::milliseconds limit = std::chrono::seconds(2)) {
  const CallOutcome outcome = runCallInChild(call, ChildLimits{limit});
  return outcome.timedOut ? "timed out" : outcome.error;
}

} // namespace depthcue::test
