# render tests: the camera renderer, its ground truth and the recorder's files.
# They draw with the render target's OpenCV helpers (render/overlay.h), so they
# link OpenCV themselves.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
file(GLOB render_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
if(render_tests)
  footfall_add_test(render_tests SOURCES ${render_tests}
                    LIBS render sensors_io opencv_core opencv_imgproc opencv_imgcodecs
                         opencv_videoio opencv_calib3d)
endif()

file(GLOB render_benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(bench ${render_benches})
  get_filename_component(bench_name ${bench} NAME_WE)
  add_executable(${bench_name} ${bench})
  target_link_libraries(${bench_name} PRIVATE render benchmark::benchmark)
  add_test(NAME ${bench_name}_smoke COMMAND ${bench_name} --benchmark_min_time=0.01
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
