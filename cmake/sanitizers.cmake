# The checking build of `make test-sanitize` and `make fuzz` (docs/reliability.md):
# one clang build folder serves both. LIMNER_SANITIZE compiles everything with
# AddressSanitizer + UndefinedBehaviorSanitizer, and a report aborts the
# program (-fno-sanitize-recover), so a test or fuzz run that hits one fails.
# LIMNER_FUZZ adds libFuzzer's coverage instrumentation to the library
# (fuzzer-no-link: the tests still link it without libFuzzer's main) and
# builds the fuzz/ targets.
option(LIMNER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (clang)" OFF)
option(LIMNER_FUZZ "Build the libFuzzer targets in fuzz/ (clang, implies LIMNER_SANITIZE)" OFF)

if(LIMNER_FUZZ)
  set(LIMNER_SANITIZE ON)
endif()
if(LIMNER_SANITIZE OR LIMNER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LIMNER_SANITIZE / LIMNER_FUZZ need clang (configure with CXX=clang++-14); "
                        "this is ${CMAKE_CXX_COMPILER_ID}")
  endif()
endif()

if(LIMNER_SANITIZE)
  # Line tables are enough for the reports' file:line and cost little to build.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()

# Parsing Eigen, nlohmann-json and the standard library again for each of the
# ~130 files dominates the sanitizer build's time; precompiled once per target
# they cost about one file. (Only there: the release build shares a compiler
# cache across checkouts, which precompiled headers would defeat.)
set(LIMNER_PRECOMPILED_HEADERS <Eigen/Core> <Eigen/Geometry> <nlohmann/json.hpp> <algorithm> <filesystem>
    <functional> <map> <memory> <optional> <string> <vector>)
function(limner_precompile_headers target)
  if(LIMNER_SANITIZE)
    target_precompile_headers(${target} PRIVATE ${LIMNER_PRECOMPILED_HEADERS} ${ARGN})
  endif()
endfunction()

# Called after the module libraries exist (LIMNER_MODULES).
function(limner_add_fuzz_targets)
  if(NOT LIMNER_FUZZ)
    return()
  endif()
  foreach(module ${LIMNER_MODULES})
    target_compile_options(${module} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  # One file each: no precompiled headers, which would cost as much as the file.
  add_library(limner_fuzz_support STATIC ${CMAKE_SOURCE_DIR}/fuzz/fuzz_support.cpp)
  target_compile_options(limner_fuzz_support PRIVATE -fsanitize=fuzzer-no-link -Wall -Wextra)
  target_include_directories(limner_fuzz_support PUBLIC ${CMAKE_SOURCE_DIR}/fuzz)
  target_link_libraries(limner_fuzz_support PUBLIC limner_lib)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/fuzz/*_fuzzer.cpp)
  foreach(source ${sources})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer -Wall -Wextra)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name} PRIVATE limner_fuzz_support)
    target_compile_definitions(${name} PRIVATE LIMNER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
    # The suite replays each target's seeds and the reproducers of the crashes
    # fuzzing found (fuzz/regressions/<target>/), once each.
    string(REGEX REPLACE "_fuzzer$" "" target ${name})
    set(inputs ${CMAKE_BINARY_DIR}/fuzz/seeds/${target})
    if(EXISTS ${CMAKE_SOURCE_DIR}/fuzz/regressions/${target})
      list(APPEND inputs ${CMAKE_SOURCE_DIR}/fuzz/regressions/${target})
    endif()
    add_test(NAME FuzzReplay.${target} COMMAND ${name} -runs=0 ${inputs})
    set_tests_properties(FuzzReplay.${target} PROPERTIES FIXTURES_REQUIRED fuzz_seeds TIMEOUT 600)
  endforeach()
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME FuzzReplay.WriteSeeds
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/fuzz/make_seed_corpus.py ${CMAKE_BINARY_DIR}/fuzz/seeds)
  set_tests_properties(FuzzReplay.WriteSeeds PROPERTIES FIXTURES_SETUP fuzz_seeds)
endfunction()
