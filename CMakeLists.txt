cmake_minimum_required(VERSION 3.25)
project(limner VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# A compiler cache, where one is installed, makes rebuilds in other checkouts cheap.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()
include(cmake/sanitizers.cmake)

find_package(embree 3 REQUIRED)
# Debian's OpenSubdivConfig.cmake names static libraries the package does not
# ship, so the shared library is found directly.
find_library(OSD_CPU_LIBRARY NAMES osdCPU REQUIRED)
find_path(OSD_INCLUDE_DIR opensubdiv/version.h REQUIRED)
add_library(OpenSubdiv::osdCPU SHARED IMPORTED)
set_target_properties(OpenSubdiv::osdCPU PROPERTIES IMPORTED_LOCATION ${OSD_CPU_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${OSD_INCLUDE_DIR})
find_package(TinyGLTF REQUIRED)
find_package(assimp REQUIRED)
# Images are read and written through the format libraries themselves, not
# OpenImageIO: Debian's OpenImageIO loads about 240 more shared libraries
# (OpenCV, GDAL, FFmpeg, …), which cost every run of limner about half a second.
find_package(OpenEXR 3 REQUIRED CONFIG)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(TIFF 4.5 REQUIRED)
find_package(TBB REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
# MurmurHash3, the hash the Cryptomatte specification prescribes for IDs.
pkg_check_modules(MURMURHASH REQUIRED IMPORTED_TARGET libmurmurhash)
# OpenColorIO for --output-colorspace with a config (io/output_colorspace.h).
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO)

# The preview page (src/serve/web) compiled into the binary.
set(LIMNER_WEB_FILES
  "/=text/html=${CMAKE_SOURCE_DIR}/src/serve/web/index.html"
  "/app.js=application/javascript=${CMAKE_SOURCE_DIR}/src/serve/web/app.js"
  "/style.css=text/css=${CMAKE_SOURCE_DIR}/src/serve/web/style.css")
set(LIMNER_WEB_DEPENDS "")
foreach(entry ${LIMNER_WEB_FILES})
  string(REPLACE "=" ";" parts "${entry}")
  list(GET parts 2 file)
  list(APPEND LIMNER_WEB_DEPENDS "${file}")
endforeach()
set(LIMNER_WEB_ASSETS_CPP ${CMAKE_BINARY_DIR}/generated/web_assets.cpp)
list(JOIN LIMNER_WEB_FILES "|" LIMNER_WEB_FILES_JOINED)
add_custom_command(OUTPUT ${LIMNER_WEB_ASSETS_CPP}
  COMMAND ${CMAKE_COMMAND} "-DINPUTS=${LIMNER_WEB_FILES_JOINED}" -DOUTPUT=${LIMNER_WEB_ASSETS_CPP}
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${LIMNER_WEB_DEPENDS} ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding the preview page" VERBATIM)

# One library per module, right to left along README's layout line, each with
# the modules and packages it uses (cmake/modules.cmake; the test
# IncludeGraph.EachModuleLibraryDeclaresTheModulesItIncludes keeps MODULES true).
include(cmake/modules.cmake)
limner_module(core PACKAGES Eigen3::Eigen nlohmann_json::nlohmann_json TBB::tbb)
limner_module(io MODULES core PACKAGES OpenEXR::OpenEXR PNG::PNG JPEG::JPEG TIFF::TIFF PkgConfig::OCIO)
limner_module(geometry MODULES core PACKAGES OpenSubdiv::osdCPU TBB::tbb)
limner_module(texture MODULES geometry io core PACKAGES TBB::tbb)
limner_module(pigment MODULES io core)
limner_module(material MODULES pigment geometry io core)
limner_module(scene MODULES material geometry core PACKAGES TinyGLTF::TinyGLTF assimp::assimp TBB::tbb)
limner_module(lines MODULES texture pigment geometry io core PACKAGES TBB::tbb)
limner_module(look MODULES lines scene material texture pigment geometry core PACKAGES TBB::tbb)
limner_module(media MODULES look scene texture pigment io core PACKAGES TBB::tbb)
limner_module(render MODULES media look lines scene material geometry io core
              PACKAGES embree TBB::tbb PkgConfig::MURMURHASH)
limner_module(serve MODULES render look scene pigment io core PACKAGES PkgConfig::HTTPLIB Threads::Threads
              SOURCES ${LIMNER_WEB_ASSETS_CPP})
add_library(limner_lib INTERFACE)
target_link_libraries(limner_lib INTERFACE ${LIMNER_MODULES})

file(GLOB LIMNER_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/app/*.cpp)
add_executable(limner ${LIMNER_APP_SOURCES})
target_link_libraries(limner PRIVATE limner_lib CLI11::CLI11)
target_compile_definitions(limner PRIVATE LIMNER_VERSION="${PROJECT_VERSION}")
set_target_properties(limner PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
limner_precompile_headers(limner)

install(TARGETS limner RUNTIME DESTINATION bin)

enable_testing()
include(cmake/python_module.cmake)
file(GLOB_RECURSE LIMNER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*_test.cpp)
add_executable(limner_tests ${LIMNER_TEST_SOURCES} ${CMAKE_SOURCE_DIR}/tests/support/test_paths.cpp)
target_link_libraries(limner_tests PRIVATE limner_lib GTest::gtest GTest::gtest_main)
target_include_directories(limner_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
limner_precompile_headers(limner_tests <gtest/gtest.h>)
# Only test_paths.cpp sees the build's paths, so the other test files compile
# the same in every checkout.
set_source_files_properties(${CMAKE_SOURCE_DIR}/tests/support/test_paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "LIMNER_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\";LIMNER_BINARY=\"$<TARGET_FILE:limner>\"" SKIP_PRECOMPILE_HEADERS ON)
add_dependencies(limner_tests limner)
include(GoogleTest)
gtest_discover_tests(limner_tests DISCOVERY_TIMEOUT 60)
# fuzz/: with LIMNER_FUZZ (cmake/sanitizers.cmake), its targets and their replay tests.
limner_add_fuzz_targets()

# The preview page end to end in headless Chromium (tests/e2e, playwright-core
# from npm, installed by scripts/install-deps.sh).
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE)
  add_test(NAME ServeEndToEnd.ChromiumTunesSavesAndRenders
    COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/e2e/serve_e2e.mjs $<TARGET_FILE:limner>)
  set_tests_properties(ServeEndToEnd.ChromiumTunesSavesAndRenders PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
endif()

# One benchmark program per bench/*.cpp file (limner_bench_<name>); `make bench` runs them all.
# A sanitizer build's timings mean nothing, so it builds none.
set(LIMNER_BENCH_SOURCES "")
if(NOT LIMNER_SANITIZE)
  file(GLOB LIMNER_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
endif()
foreach(source ${LIMNER_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(limner_bench_${name} ${source})
  target_link_libraries(limner_bench_${name} PRIVATE limner_lib)
  target_compile_definitions(limner_bench_${name} PRIVATE LIMNER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()
