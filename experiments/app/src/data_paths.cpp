#include "depthcue/app/data_paths.hpp"

#include <cstdlib>
#include <system_error>

namespace depthcue::app {

namespace fs = std::filesystem;

namespace {

// A folder is the repository when it holds the bundled display files.
bool isRepository(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "protocols" / "displays", ec);
}

fs::path findRepository() {
  if (const char* given = std::getenv("DEPTHCUE_REPOSITORY"); given != nullptr && *given != 0) {
    return given;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (fs::path dir = exe.parent_path(); !dir.empty(); dir = dir.parent_path()) {
      if (isRepository(dir)) {
        return dir;
      }
      if (dir == dir.root_path()) {
        break;
      }
    }
  }
  return fs::current_path(ec);
}

} // namespace

fs::path repositoryDir() {
  static const fs::path dir = findRepository();
  return dir;
}

fs::path bundledFile(std::string_view relative) {
  return repositoryDir() / relative;
}

fs::path sharedDataDir(Args& args) {
  if (const auto given = args.option("data-dir")) {
    return *given;
  }
  if (const char* env = std::getenv("DEPTHCUE_DATA_DIR"); env != nullptr && *env != 0) {
    return env;
  }
  return repositoryDir().parent_path() / "shared" / "data";
}

} // namespace depthcue::app
