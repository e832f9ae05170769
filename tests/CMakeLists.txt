# One test executable per module, one test file per source file (tests/MODULE/NAME_test.cc).
# Benchmarks (tests/MODULE/*_bench.cc) are Google Benchmark programs; ctest runs each
# once briefly so they cannot rot, and docs/benchmarks.md records their real figures.
function(footfall_module_tests module)
  file(GLOB tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/${module}/*_test.cc)
  if(tests)
    footfall_add_test(${module}_tests SOURCES ${tests} LIBS ${ARGN})
  endif()
  file(GLOB benches CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/${module}/*_bench.cc)
  foreach(bench ${benches})
    get_filename_component(bench_name ${bench} NAME_WE)
    add_executable(${bench_name} ${bench})
    target_link_libraries(${bench_name} PRIVATE ${ARGN} benchmark::benchmark_main)
    add_test(NAME ${bench_name}_smoke COMMAND ${bench_name} --benchmark_min_time=0.01
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endforeach()
endfunction()

footfall_module_tests(base base)
footfall_module_tests(sim sim)
footfall_module_tests(metrics metrics)
# An independent re-implementation of py-motmetrics 1.4.0 and TrackEval in plain
# Python, compared with `footfall score` on random small sequences.
add_test(NAME metrics_reference_check
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/metrics/reference_check.py $<TARGET_FILE:footfall> 1 100
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
footfall_module_tests(app footfall_cli ros_bag_test_writer)
# footfall regress on the fixed scenarios of scenarios/regression/: fails when a
# tracker got worse than the committed expectations.
add_test(NAME regress COMMAND footfall regress --out ${CMAKE_BINARY_DIR}/regress
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# A sweep through a real single-node Slurm cluster (started by the script, as root)
# against the same sweep run locally; skipped without root or Slurm.
add_test(NAME slurm_sweep
         COMMAND ${PROJECT_SOURCE_DIR}/tests/app/slurm_sweep_test.sh $<TARGET_FILE:footfall>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_sweep PROPERTIES SKIP_RETURN_CODE 77)
# trackers and render list their own test executables (several targets each).
foreach(module trackers render)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
# The sensors module lists its own test executables (they need different targets).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sensors/CMakeLists.txt)
  add_subdirectory(sensors)
endif()
