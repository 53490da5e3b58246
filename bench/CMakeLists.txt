# Google Benchmark programs: bench/STAGE/*_bench.cc -> bench_STAGE.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: benchmarks disabled")
  return()
endif()
foreach(stage ltl automata planning model nlp pipeline)
  file(GLOB _bsrcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*_bench.cc")
  if(_bsrcs)
    add_executable(bench_${stage} ${_bsrcs})
    target_link_libraries(bench_${stage} PRIVATE l2l_${stage} benchmark::benchmark benchmark::benchmark_main
                          nlohmann_json::nlohmann_json)
    target_compile_definitions(bench_${stage} PRIVATE L2L_SHARED_DIR="${L2L_SHARED_DIR}"
                               L2L_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endif()
endforeach()
