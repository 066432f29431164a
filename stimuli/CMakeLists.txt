# Procedural, seeded stimuli and the scene data model: plain C++ and GLM, no Qt, no GL.
find_package(glm REQUIRED)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json REQUIRED)

depthcue_add_module(stimuli DEPS depthcue::core glm::glm fmt::fmt ZLIB::ZLIB)
# The scene JSON reader parses with nlohmann (header-only); no public header exposes it.
target_link_libraries(depthcue_stimuli PRIVATE nlohmann_json::nlohmann_json)

# Stimuli must be bit-identical on every machine: forbid the compiler from fusing a*b+c into
# one FMA instruction (which rounds once instead of twice) anywhere in the stimulus code.
target_compile_options(depthcue_stimuli PRIVATE -ffp-contract=off)
