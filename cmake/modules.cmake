# One static library per module of src/ (README's layout line), each linking
# only the modules and packages it uses. `limner_lib` is all of them, for the
# command line, the tests, the benches and the Python module.
#
# A static library does not fail to link when it calls a module it does not
# declare (the executable links everything), so each module is also linked
# once as a shared object with --no-undefined against its declared
# dependencies alone (limner_<module>_link_check, part of every build): a
# module that reaches a module it does not declare — one to its left — stops
# the build there, naming the symbol. A sanitizer build skips that check: its
# shared objects leave the sanitizer runtime undefined by design.

set(LIMNER_MODULES "")
set(LIMNER_LINK_CHECK_SOURCE ${CMAKE_BINARY_DIR}/generated/link_check.cpp)
file(WRITE ${LIMNER_LINK_CHECK_SOURCE}.in "// The module is linked in whole; this file only gives the target a source.\n")
configure_file(${LIMNER_LINK_CHECK_SOURCE}.in ${LIMNER_LINK_CHECK_SOURCE} COPYONLY)

# limner_module(NAME [MODULES module...] [PACKAGES target...] [SOURCES extra...])
function(limner_module name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "MODULES;PACKAGES;SOURCES")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  set(target limner_${name})
  add_library(${target} STATIC ${sources} ${ARG_SOURCES})
  target_include_directories(${target} PUBLIC ${CMAKE_SOURCE_DIR}/src)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  # Position-independent, so the Python module (a shared object) links the
  # same libraries as the command line. Without semantic interposition the
  # compiler still inlines a library's own functions as in an executable.
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE -fno-semantic-interposition)
  set(dependencies "")
  foreach(module ${ARG_MODULES})
    list(APPEND dependencies limner_${module})
  endforeach()
  target_link_libraries(${target} PUBLIC ${dependencies} ${ARG_PACKAGES})
  limner_precompile_headers(${target})

  if(NOT LIMNER_SANITIZE)
    add_library(${target}_link_check SHARED ${LIMNER_LINK_CHECK_SOURCE})
    target_link_libraries(${target}_link_check PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${target}>")
    target_link_options(${target}_link_check PRIVATE -Wl,--no-undefined)
    set_target_properties(${target}_link_check PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/link_check)
  endif()
  set(LIMNER_MODULES ${LIMNER_MODULES} ${target} PARENT_SCOPE)
endfunction()
