# One GoogleTest binary per stage (tests/STAGE/*_test.cc), registered with CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

foreach(stage core ltl automata maps planning model data nlp training pipeline eval apps)
  file(GLOB _tsrcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*_test.cc")
  if(_tsrcs)
    add_executable(test_${stage} ${_tsrcs})
    if(TARGET l2l_${stage})
      target_link_libraries(test_${stage} PRIVATE l2l_${stage})
    else()
      target_link_libraries(test_${stage} PRIVATE l2l_eval)
    endif()
    target_link_libraries(test_${stage} PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
    target_include_directories(test_${stage} PRIVATE "${CMAKE_SOURCE_DIR}/src" "${CMAKE_CURRENT_SOURCE_DIR}")
    target_compile_definitions(test_${stage} PRIVATE
      L2L_SHARED_DIR="${L2L_SHARED_DIR}"
      L2L_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
      L2L_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      L2L_BINARY_DIR="${CMAKE_BINARY_DIR}")
    gtest_discover_tests(test_${stage} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${stage})
  endif()
endforeach()

# CLI tests drive the real executable; the serve test talks to it with httplib's client.
if(TARGET test_apps)
  add_dependencies(test_apps lang2ltl)
  target_link_libraries(test_apps PRIVATE PkgConfig::HTTPLIB Threads::Threads)
endif()

file(GLOB _sanity CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/sanity/*.sh")
foreach(s IN LISTS _sanity)
  get_filename_component(_n "${s}" NAME_WE)
  add_test(NAME sanity.${_n} COMMAND bash "${s}" "${CMAKE_SOURCE_DIR}")
endforeach()

# The ltl tests read the gzip-compressed split files of the lifted dataset.
if(TARGET test_ltl)
  target_link_libraries(test_ltl PRIVATE ZLIB::ZLIB)
endif()
