# Protocol and display-description XML formats: strict parsing into immutable structs.
find_package(pugixml REQUIRED)
find_package(glm REQUIRED)
depthcue_add_module(protocols DEPS depthcue::core fmt::fmt pugixml::pugixml glm::glm)
