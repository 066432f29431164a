// The session lock between real processes: a second holder is refused with the first's PID,
// and a holder killed with SIGKILL leaves the lock free.

#include "depthcue/core/error.hpp"
#include "depthcue/results/session_lock.hpp"
#include "depthcue/results/session_writer.hpp"
#include "file_bytes.hpp"
#include "message_of.hpp"
#include "temp_files.hpp"

#include <catch2/catch.hpp>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

using namespace depthcue;
using namespace depthcue::results;
using depthcue::test::readBytes;
using depthcue::test::TempDir;
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kHeader = {"trial", "response", "rt"};

std::string inUse(const fs::path& file, pid_t holder) {
  return file.string() + ": in use by another depthcue session (pid " + std::to_string(holder) +
         "); wait for it to end, or stop that process, before running this session again";
}

// A child process that takes the lock of `file`, says so on a pipe and waits to be killed.
pid_t childHolding(const fs::path& file) {
  int ready[2];
  REQUIRE(::pipe(ready) == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::close(ready[0]);
    try {
      const SessionLock lock = SessionLock::acquire(file);
      (void)!::write(ready[1], "y", 1);
      for (;;) {
        ::pause();
      }
    } catch (...) {
      ::_exit(3);
    }
  }
  ::close(ready[1]);
  char c = 0;
  REQUIRE(::read(ready[0], &c, 1) == 1);
  ::close(ready[0]);
  return pid;
}

// Kills and reaps the child when the test ends, however it ends (a failed REQUIRE included),
// so that no paused child outlives the test.
struct Reaper {
  pid_t pid;
  ~Reaper() {
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
  }
};

void killAndReap(Reaper& child) {
  ::kill(child.pid, SIGKILL);
  int status = 0;
  ::waitpid(child.pid, &status, 0);
  child.pid = -1;
  REQUIRE(WIFSIGNALED(status));
}

} // namespace

TEST_CASE("a session lock refuses a second holder, naming the holder's pid, until it is let go") {
  TempDir dir;
  const fs::path file = dir.path() / "s.csv";
  {
    const SessionLock first = SessionLock::acquire(file);
    CHECK(readBytes(SessionLock::lockFileFor(file)) == std::to_string(::getpid()) + "\n");
    // flock() belongs to an open file description: a second open, in this process too, is
    // refused as another process would be.
    CHECK(test::messageOf<IoError>([&] { SessionLock::acquire(file); }) == inUse(file, ::getpid()));
    CHECK_FALSE(SessionLock::tryAcquire(file).has_value());
  }
  CHECK_FALSE(fs::exists(SessionLock::lockFileFor(file))); // removed when let go
  CHECK(SessionLock::tryAcquire(file).has_value());
}

TEST_CASE("a session lock held by another process is refused with its pid, and is free once "
          "that process is killed with SIGKILL") {
  TempDir dir;
  const fs::path file = dir.path() / "s.csv";
  { SessionWriter::create(file, kHeader).appendRow(std::vector<std::string>{"0", "left", ""}); }
  const pid_t holder = childHolding(file);
  Reaper reaper{holder};
  SessionFileContents contents;
  const std::string before = readBytes(file);
  CHECK(test::messageOf<IoError>([&] { SessionWriter::resume(file, kHeader, contents); }) ==
        inUse(file, holder));
  CHECK(readBytes(file) == before);
  killAndReap(reaper);
  // The killed holder's lock file is still there, locked by nobody: the next session takes it.
  CHECK(fs::exists(SessionLock::lockFileFor(file)));
  SessionWriter writer = SessionWriter::resume(file, kHeader, contents);
  CHECK(writer.rowsWritten() == 1);
  CHECK(readBytes(SessionLock::lockFileFor(file)) == std::to_string(::getpid()) + "\n");
}

TEST_CASE("a new session file is locked from its creation for the writer's whole life") {
  TempDir dir;
  {
    SessionWriter writer = SessionWriter::createUnique(dir.path(), "s", kHeader);
    CHECK(test::messageOf<IoError>([&] { SessionLock::acquire(writer.path()); }) ==
          inUse(writer.path(), ::getpid()));
    SessionWriter moved = std::move(writer); // the lock goes with the writer
    CHECK_FALSE(SessionLock::tryAcquire(moved.path()).has_value());
    SessionWriter created = SessionWriter::create(dir.path() / "t.csv", kHeader);
    CHECK_FALSE(SessionLock::tryAcquire(created.path()).has_value());
  }
  CHECK(SessionLock::tryAcquire(dir.path() / "s.csv").has_value());
  CHECK(SessionLock::tryAcquire(dir.path() / "t.csv").has_value());
}

TEST_CASE("createUnique passes over a name another process holds") {
  TempDir dir;
  const SessionLock held = SessionLock::acquire(dir.path() / "s.csv");
  const SessionWriter writer = SessionWriter::createUnique(dir.path(), "s", kHeader);
  CHECK(writer.path() == dir.path() / "s-2.csv");
  CHECK_FALSE(fs::exists(dir.path() / "s.csv"));
}
