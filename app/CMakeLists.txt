# The footfall command-line program: wires the modules together. Everything but
# main.cc is a library so the tests can call the commands' code directly.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
# Boost.Math (header-only): Student-t quantiles for the sweep summaries' intervals.
find_package(Boost REQUIRED)
add_library(footfall_cli STATIC ${cli_sources})
target_link_libraries(footfall_cli PUBLIC base sim sensors sensors_io trackers render metrics
                      CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE Boost::headers)
add_executable(footfall main.cc)
target_link_libraries(footfall PRIVATE footfall_cli)
