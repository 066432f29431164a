# Protocol and display-description XML formats: strict parsing into immutable structs.
find_package(pugixml REQUIRED)
find_package(glm REQUIRED)
depthcue_add_module(protocols DEPS depthcue::core fmt::fmt glm::glm)
# pugixml is an implementation detail (src/xml_reader.hpp): no public header includes it.
target_link_libraries(depthcue_protocols PRIVATE pugixml::pugixml)
