# lang2ltl: natural-language navigation commands to grounded LTL, and plans that satisfy them.
cmake_minimum_required(VERSION 3.25)
project(lang2ltl VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(L2L_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(L2L_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(L2L_TESTS "Build the unit tests" ON)
option(L2L_BENCH "Build the Google Benchmark programs" ON)
option(L2L_TRAINING "Build the libtorch training code (needs libtorch-dev)" OFF)

# Where the shared data lives (datasets, maps); read at test and train time only.
set(L2L_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "The project's shared/ folder")

add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers)
if(L2L_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

include(cmake/stages.cmake)

# The stage ladder (docs/design.md): each stage links only the stages below it.
l2l_stage(core)
l2l_stage(ltl core)
l2l_stage(automata ltl)
l2l_stage(maps core)
l2l_stage(planning automata maps)
l2l_stage(model core)
l2l_stage(data ltl maps)
l2l_stage(nlp model ltl automata maps data)
l2l_stage(pipeline nlp planning)
l2l_stage(eval pipeline data)

add_subdirectory(apps)
add_subdirectory(training)

if(L2L_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(L2L_BENCH)
  add_subdirectory(bench)
endif()
if(L2L_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
