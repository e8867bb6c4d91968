# The Python module `limner` (src/python, pybind11; docs/python.md): built
# into ${CMAKE_BINARY_DIR}/python, so `PYTHONPATH=build/python python3` imports
# it, installed by `cmake --install` into LIMNER_PYTHON_INSTALL_DIR, and tested
# by tests/python (pytest) as one ctest entry.
#
# Debian's interpreter is preferred: its numpy, pytest and pybind11 are the
# ones scripts/install-deps.sh installs, and an interpreter earlier on PATH (a
# pyenv shim, a virtual environment) may have none of them. Configure with
# -DPython3_EXECUTABLE=... for another one.
# A sanitizer build makes no module: an AddressSanitizer shared object only
# loads into an interpreter started with the sanitizer's runtime preloaded.
option(LIMNER_PYTHON "Build the Python module limner (pybind11)" ON)
if(NOT LIMNER_PYTHON OR LIMNER_SANITIZE)
  return()
endif()
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)

file(GLOB LIMNER_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/python/*.cpp)
Python3_add_library(limner_python MODULE WITH_SOABI ${LIMNER_PYTHON_SOURCES})
target_link_libraries(limner_python PRIVATE limner_lib pybind11::headers)
target_compile_options(limner_python PRIVATE -Wall -Wextra)
target_compile_definitions(limner_python PRIVATE LIMNER_VERSION="${PROJECT_VERSION}")
set_target_properties(limner_python PROPERTIES OUTPUT_NAME limner LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

set(LIMNER_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the Python module, relative to CMAKE_INSTALL_PREFIX (Debian's python3 reads /usr/local/lib/python3.X/dist-packages)")
install(TARGETS limner_python LIBRARY DESTINATION ${LIMNER_PYTHON_INSTALL_DIR})

add_test(NAME Python.Pytest
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python)
set_tests_properties(Python.Pytest PROPERTIES TIMEOUT 600
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;LIMNER_BINARY=$<TARGET_FILE:limner>")

# The Blender add-on (blender/, docs/blender.md) headless, over the module:
# Debian's Blender runs the system python3, so it imports build/python's module.
find_program(BLENDER_EXECUTABLE blender)
if(BLENDER_EXECUTABLE)
  # The add-on's headless tests: ctest name, script in tests/blender.
  foreach(test RenderEngine:render_engine_test StyleProperties:style_properties_test RenderPasses:render_passes_test)
    string(REPLACE ":" ";" parts ${test})
    list(GET parts 0 name)
    list(GET parts 1 script)
    add_test(NAME Blender.${name}
      COMMAND ${BLENDER_EXECUTABLE} -b --factory-startup -noaudio --python-exit-code 1
              --python ${CMAKE_SOURCE_DIR}/tests/blender/${script}.py)
    set_tests_properties(Blender.${name} PROPERTIES TIMEOUT 300 ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
  endforeach()
endif()
