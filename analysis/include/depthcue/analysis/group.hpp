#pragma once

#include <string>
#include <vector>

namespace depthcue::analysis {

// One level of a between-subjects factor: its name and its observations (missing values
// already removed by the reader, never stored as 0).
struct Group {
  std::string name;
  std::vector<double> values;
};

} // namespace depthcue::analysis
