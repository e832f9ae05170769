# trackers: the published trackers. They see only the stream types (sensors/stream)
# and base: never sim, Embree, SUMO or OSMesa, which is what lets the same code run
# on real captures. One sub-folder per tracker, all in the one `trackers` target.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc video)
find_package(nanoflann REQUIRED)
find_package(TBB REQUIRED)
find_library(CLIQUER_LIBRARY cliquer REQUIRED)
find_path(CLIQUER_INCLUDE_DIR cliquer/cliquer.h REQUIRED)

file(GLOB_RECURSE trackers_sources CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(trackers STATIC ${trackers_sources})
target_link_libraries(trackers PUBLIC stream base
                      PRIVATE ${OpenCV_LIBS} nanoflann::nanoflann TBB::tbb
                      ${CLIQUER_LIBRARY})
target_include_directories(trackers PRIVATE ${OpenCV_INCLUDE_DIRS} ${CLIQUER_INCLUDE_DIR})
