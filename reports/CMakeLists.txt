find_package(nlohmann_json REQUIRED)
depthcue_add_module(reports DEPS depthcue::analysis depthcue::results depthcue::core fmt::fmt
  nlohmann_json::nlohmann_json)
