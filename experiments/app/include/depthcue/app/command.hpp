#pragma once

#include "depthcue/app/args.hpp"

#include <iosfwd>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace depthcue::app {

// Where a command writes; tests pass string streams.
struct Streams {
  std::ostream& out;
  std::ostream& err;
};

// One subcommand of the depthcue command line.
struct Command {
  std::string_view name;
  std::string_view summary; // one line for `depthcue --help`
  std::string_view usage;   // full usage text for `depthcue <name> --help`
  int (*run)(Args& args, Streams& io);
};

// Every subcommand, in the order --help lists them (src/command_list.cpp).
std::span<const Command> commands();

// Runs the command line as main() would: returns the process exit code (0 ok, 1 failed
// check, 2 bad input or usage) and writes one line to io.err for any depthcue::Error.
int runMain(const std::vector<std::string>& argv, Streams& io);

} // namespace depthcue::app
