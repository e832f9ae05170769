# Tracker tests. Unit tests need only the trackers and real formats; the scenario
# tests (*_scenario_test.cc) also simulate sensors and score, so they link those,
# and the program's library for whole `footfall run`s with a camera.
file(GLOB unit_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
file(GLOB scenario_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_scenario_test.cc)
if(scenario_tests)
  list(REMOVE_ITEM unit_tests ${scenario_tests})
  footfall_add_test(trackers_scenario_tests SOURCES ${scenario_tests}
                    LIBS trackers sensors sensors_io metrics footfall_cli)
endif()
if(unit_tests)
  footfall_add_test(trackers_tests SOURCES ${unit_tests} LIBS trackers sensors_io)
endif()

file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(bench ${benches})
  get_filename_component(bench_name ${bench} NAME_WE)
  add_executable(${bench_name} ${bench})
  target_link_libraries(${bench_name} PRIVATE trackers sensors_io benchmark::benchmark_main)
  add_test(NAME ${bench_name}_smoke COMMAND ${bench_name} --benchmark_min_time=0.01
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
