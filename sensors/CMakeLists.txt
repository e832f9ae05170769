# sensors: three targets with different dependencies (docs/sensors.md).
#   stream      - the types trackers see (returns, scans, sweeps, calibrations): Eigen only.
#   sensors_io  - real formats (Velodyne pcap and calibration files, LD-A scan logs):
#                 stream and base; libpcap, tinyxml2 and yaml-cpp private. Never sim/ or Embree.
#   sensors     - the simulated LD-A and HDL-64E: ray casting the sim World with Embree
#                 (private, like TBB; no Embree header is visible to users). The static
#                 scene's triangles come from sim/static_mesh (which reads mesh files).
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PCAP REQUIRED IMPORTED_TARGET libpcap)

file(GLOB stream_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stream/*.cc)
add_library(stream STATIC ${stream_sources})
target_include_directories(stream PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stream PUBLIC Eigen3::Eigen)
target_compile_features(stream PUBLIC cxx_std_20)

file(GLOB io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cc)
add_library(sensors_io STATIC ${io_sources})
target_link_libraries(sensors_io PUBLIC stream base
                      PRIVATE PkgConfig::PCAP tinyxml2::tinyxml2 yaml-cpp)
# Camera calibrations are OpenCV FileStorage YAML (camera_calibration_io.cc);
# recorded videos are decoded by OpenCV's FFmpeg backend (video_reader.cc).
find_package(OpenCV REQUIRED COMPONENTS core imgproc videoio)
target_link_libraries(sensors_io PRIVATE opencv_core opencv_imgproc opencv_videoio)
# ROS 1 bags (ros_laser_bag.cc) with Debian's rosbag_storage, no ROS install; its
# pkg-config file is broken (no pluginlib.pc), hence the folders and libraries by
# name. ROS's message headers need C++17 (std::allocator<void>::rebind).
# (The tests' bag writer, tests/sensors/ros_bag_test_writer.cc, uses the same.)
add_library(ros_bag_headers INTERFACE)
target_include_directories(ros_bag_headers SYSTEM INTERFACE /usr/include/pluginlib
                           /usr/include/class_loader /usr/include/rcpputils /usr/include/rcutils
                           /usr/include/ament_index_cpp)
target_link_libraries(ros_bag_headers INTERFACE rosbag_storage roscpp_serialization rostime
                      cpp_common console_bridge boost_filesystem)
target_link_libraries(sensors_io PRIVATE ros_bag_headers)
set_source_files_properties(io/ros_bag_messages.cc PROPERTIES COMPILE_OPTIONS -std=c++17)

# The default HDL-64E calibration table is built into the program, so that a run
# needs no data file at run time (sensors/data/SOURCES.md).
set(default_calibration ${CMAKE_CURRENT_SOURCE_DIR}/data/hdl64e_s2.1_sztaki.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${default_calibration})
file(READ ${default_calibration} FOOTFALL_DEFAULT_CALIBRATION)
configure_file(sim/default_calibration.cc.in
               ${CMAKE_CURRENT_BINARY_DIR}/default_calibration.cc @ONLY)

file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cc)
add_library(sensors STATIC ${sim_sources} ${CMAKE_CURRENT_BINARY_DIR}/default_calibration.cc)
target_link_libraries(sensors PUBLIC stream sim base
                      PRIVATE sensors_io embree TBB::tbb)
