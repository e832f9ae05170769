# render: the camera (OSMesa rasterizer, image ground truth, sensor effects) and
# the pictures and videos of a run (OpenCV). OSMesa and OpenCV stay PRIVATE: no
# OpenGL or OpenCV header is visible to users of the target.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)

file(GLOB render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(render STATIC ${render_sources})
target_include_directories(render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(render PUBLIC stream sim base
                      PRIVATE sensors_io PkgConfig::OSMESA opencv_core opencv_imgproc
                              opencv_imgcodecs opencv_videoio)
target_compile_features(render PUBLIC cxx_std_20)
