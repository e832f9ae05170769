# Sensor tests: one executable per target, so that each links only what it tests
# (the stream and io tests must build without sim/ and Embree).
file(GLOB sim_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lda_test.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/hdl64e_test.cc ${CMAKE_CURRENT_SOURCE_DIR}/laser_*_test.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/ray_coverage_test.cc ${CMAKE_CURRENT_SOURCE_DIR}/moving_mesh_test.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/beam_divergence_test.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/static_hit_cache_test.cc)
footfall_add_test(sensors_tests SOURCES ${sim_tests} LIBS sensors sensors_io)

file(GLOB io_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/velodyne_*_test.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/scan_log_test.cc ${CMAKE_CURRENT_SOURCE_DIR}/ros_*_test.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/mount_trajectory_test.cc)
# Small LaserScan bags for the tests (C++17: ROS's message headers need it).
add_library(ros_bag_test_writer STATIC ros_bag_test_writer.cc)
target_include_directories(ros_bag_test_writer PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(ros_bag_test_writer PRIVATE ros_bag_headers)
set_source_files_properties(ros_bag_test_writer.cc PROPERTIES COMPILE_OPTIONS -std=c++17)
if(io_tests)
  footfall_add_test(sensors_io_tests SOURCES ${io_tests} LIBS sensors_io ros_bag_test_writer)
endif()

# Camera model and calibration files, checked against OpenCV's own projectPoints.
file(GLOB camera_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/camera_*_test.cc)
if(camera_tests)
  find_package(OpenCV REQUIRED COMPONENTS core calib3d)
  footfall_add_test(sensors_camera_tests SOURCES ${camera_tests}
                    LIBS sensors_io opencv_core opencv_calib3d)
endif()

file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(bench ${benches})
  get_filename_component(bench_name ${bench} NAME_WE)
  add_executable(${bench_name} ${bench})
  target_link_libraries(${bench_name} PRIVATE sensors benchmark::benchmark)
  add_test(NAME ${bench_name}_smoke COMMAND ${bench_name} --benchmark_min_time=0.01
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
