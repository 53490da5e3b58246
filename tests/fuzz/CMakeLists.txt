# libFuzzer targets: tests/fuzz/fuzz_NAME.cc -> fuzz_NAME, seeds in tests/fuzz/corpus/NAME/.
file(GLOB _fuzz CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cc")
foreach(src IN LISTS _fuzz)
  get_filename_component(_n "${src}" NAME_WE)
  add_executable(${_n} "${src}")
  target_compile_options(${_n} PRIVATE -fsanitize=fuzzer)
  target_link_options(${_n} PRIVATE -fsanitize=fuzzer)
  # Parsers only: keeps the clang build of the fuzzers small.
  target_link_libraries(${_n} PRIVATE l2l_ltl l2l_maps)
endforeach()
