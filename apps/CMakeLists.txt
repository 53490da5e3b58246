# The one executable: `lang2ltl SUBCOMMAND ...`, one .cc per subcommand.
file(GLOB _app_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cc"
     "${CMAKE_CURRENT_SOURCE_DIR}/common/*.cc")
add_executable(lang2ltl ${_app_srcs})
target_include_directories(lang2ltl PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(lang2ltl PRIVATE l2l_eval l2l_pipeline CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(lang2ltl PRIVATE L2L_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_precompile_headers(lang2ltl PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp>)
set_target_properties(lang2ltl PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
