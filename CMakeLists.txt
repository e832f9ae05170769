cmake_minimum_required(VERSION 3.25)
project(footfall VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FOOTFALL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FOOTFALL_WERROR "Treat warnings as errors (CI)" OFF)
option(FOOTFALL_BUILD_TESTS "Build the tests and benchmarks" ON)

add_compile_options(-Wall -Wextra -Wshadow -Wpedantic)
# C++ only: GCC rejects it for C sources (trackers/sdat/cliquer_bridge.c) under -Werror.
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor>)
# GCC 12 reports -Wrestrict falsely inside std::string concatenation (GCC bug 105329).
add_compile_options(-Wno-restrict)
if(FOOTFALL_WERROR)
  add_compile_options(-Werror)
endif()
if(FOOTFALL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(SUMO REQUIRED)

# Module libraries. Dependency arrows point one way (docs/architecture.md):
# base <- sim <- sensors-sim -> stream types <- trackers, metrics; app wires them.
add_subdirectory(base)
add_subdirectory(sim)
# sensors/: stream types (Eigen only), simulated sensors (Embree), real formats (io).
if(EXISTS ${PROJECT_SOURCE_DIR}/sensors/CMakeLists.txt)
  add_subdirectory(sensors)
endif()
add_subdirectory(metrics)
# trackers/ sees only the stream types; render/ draws the sim World with OSMesa.
foreach(module trackers render)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
add_subdirectory(app)

if(FOOTFALL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
  include(GoogleTest)
  include(cmake/FootfallTest.cmake)
  add_subdirectory(tests)
endif()
