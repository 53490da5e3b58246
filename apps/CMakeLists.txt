# The one executable: `lang2ltl SUBCOMMAND ...`, one .cc per subcommand.
file(GLOB _app_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cc"
     "${CMAKE_CURRENT_SOURCE_DIR}/common/*.cc")
add_executable(lang2ltl ${_app_srcs})
target_include_directories(lang2ltl PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(lang2ltl PRIVATE l2l_eval l2l_pipeline CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(lang2ltl PRIVATE L2L_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_precompile_headers(lang2ltl PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp>)
set_target_properties(lang2ltl PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")

# `lang2ltl serve`: Debian's cpp-httplib is a compiled library whose header must see the same
# CPPHTTPLIB_* definitions it was built with, so take them from its pkg-config file.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
target_link_libraries(lang2ltl PRIVATE PkgConfig::HTTPLIB)
# The page the server serves, embedded at build time (apps/serve/index.html -> a header).
set(_page "${CMAKE_CURRENT_SOURCE_DIR}/serve/index.html")
set(_page_hh "${CMAKE_CURRENT_BINARY_DIR}/generated/serve_page.hh")
add_custom_command(OUTPUT "${_page_hh}"
  COMMAND "${CMAKE_COMMAND}" -DIN=${_page} -DOUT=${_page_hh}
          -P "${CMAKE_CURRENT_SOURCE_DIR}/serve/embed.cmake"
  DEPENDS "${_page}" "${CMAKE_CURRENT_SOURCE_DIR}/serve/embed.cmake" VERBATIM)
target_sources(lang2ltl PRIVATE "${_page_hh}")
target_include_directories(lang2ltl PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
