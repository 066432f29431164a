#include "depthcue/app/command.hpp"
#include "depthcue/app/front_ends.hpp"

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  std::vector<std::string> argvStrings(argv, argv + argc);
  depthcue::app::Streams io{std::cout, std::cerr};
  const int code = depthcue::app::runMain(argvStrings, io);
  if (const auto close = depthcue::app::frontEnds().closeWindowSystem) {
    close();
  }
  std::cout.flush();
  return code;
}
