#pragma once

#include "depthcue/results/table.hpp"

#include <span>
#include <string>

namespace depthcue::results {

// Reads every file and concatenates their rows, each remembering its file and line. The
// headers must hold the same column names (the order may differ; rows are stored in the first
// file's order); otherwise InputError "b.csv:1: header differs from a.csv: missing column 'x',
// extra column 'y'". Throws UsageError for an empty list.
Table poolCsvFiles(std::span<const std::string> paths);

// Concatenates tables already read, with the same header check.
Table poolTables(std::span<const Table> tables);

} // namespace depthcue::results
