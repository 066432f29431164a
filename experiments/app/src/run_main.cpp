#include "depthcue/app/build_info.hpp"
#include "depthcue/app/command.hpp"
#include "depthcue/core/error.hpp"

#include <algorithm>
#include <exception>
#include <fmt/format.h>
#include <ostream>

namespace depthcue::app {

namespace {

void printHelp(std::ostream& out) {
  out << "depthcue — depth-perception experiments on 3D displays, and their analysis\n\n"
         "usage: depthcue <command> [options]\n"
         "       depthcue --version | --help\n\n"
         "commands:\n";
  std::size_t width = 0;
  for (const Command& c : commands()) {
    width = std::max(width, c.name.size());
  }
  for (const Command& c : commands()) {
    out << fmt::format("  {:<{}}  {}\n", c.name, width, c.summary);
  }
  out << "\n'depthcue <command> --help' shows a command's options.\n";
}

const Command* findCommand(std::string_view name) {
  for (const Command& c : commands()) {
    if (c.name == name) {
      return &c;
    }
  }
  return nullptr;
}

} // namespace

int runMain(const std::vector<std::string>& argv, Streams& io) {
  try {
    if (argv.size() < 2) {
      printHelp(io.err);
      return 2;
    }
    const std::string& first = argv[1];
    if (first == "--version" || first == "-V") {
      io.out << fmt::format("depthcue {} ({})\n", versionString(), gitSha());
      return 0;
    }
    if (first == "--help" || first == "-h" || first == "help") {
      printHelp(io.out);
      return 0;
    }
    if (first.starts_with("-")) {
      throw UsageError(fmt::format("depthcue: unknown option '{}' (see 'depthcue --help')", first));
    }
    const Command* command = findCommand(first);
    if (command == nullptr) {
      throw UsageError(
          fmt::format("depthcue: unknown command '{}' (see 'depthcue --help')", first));
    }
    std::vector<std::string> rest(argv.begin() + 2, argv.end());
    if (std::find(rest.begin(), rest.end(), "--help") != rest.end()) {
      io.out << command->usage;
      return 0;
    }
    Args args(std::string(command->name), std::move(rest));
    return command->run(args, io);
  } catch (const Error& e) {
    io.out.flush();
    io.err << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    io.out.flush();
    io.err << "depthcue: internal error: " << e.what() << '\n';
    return 3;
  }
}

} // namespace depthcue::app
