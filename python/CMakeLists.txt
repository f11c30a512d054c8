# `import modopt`: the pybind11 extension modopt._modopt and the pure-Python package around it.
# Built into ${CMAKE_CURRENT_BINARY_DIR}/modopt, so PYTHONPATH=<build>/python imports it in place.
find_package(Python3 COMPONENTS Interpreter Development QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
# A sanitized module cannot be loaded by an unsanitized interpreter.
if(pybind11_FOUND AND NOT MODOPT_SANITIZE)
  set(modopt_python_default ON)
else()
  set(modopt_python_default OFF)
endif()
option(MODOPT_BUILD_PYTHON "Build the Python module (import modopt; needs python3-pybind11)" ${modopt_python_default})
if(MODOPT_BUILD_PYTHON AND NOT pybind11_FOUND)
  message(FATAL_ERROR "MODOPT_BUILD_PYTHON needs pybind11: install the Debian package 'python3-pybind11' "
                      "(or run scripts/setup.sh as root)")
endif()
if(NOT MODOPT_BUILD_PYTHON)
  message(STATUS "modopt: Python module OFF (MODOPT_BUILD_PYTHON; pybind11 found: ${pybind11_FOUND})")
  return()
endif()

pybind11_add_module(modopt_python modopt_module.cpp convert.cpp bind_structure.cpp bind_simulate.cpp trajectory_arrays.cpp
                    bind_search.cpp bind_draw.cpp bind_design.cpp)
target_link_libraries(modopt_python PRIVATE modopt::experiment modopt::design)
set_target_properties(modopt_python PROPERTIES OUTPUT_NAME _modopt
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/modopt)
set(modopt_python_sources modopt/__init__.py modopt/_rows.py modopt/_trajectory.py modopt/plot.py)
foreach(source IN LISTS modopt_python_sources)
  configure_file(${source} ${CMAKE_CURRENT_BINARY_DIR}/${source} COPYONLY)
endforeach()

# Site-packages relative to the interpreter's prefix, placed under CMAKE_INSTALL_PREFIX.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sys; print(sys.prefix, end='')"
                OUTPUT_VARIABLE modopt_python_prefix)
file(RELATIVE_PATH modopt_python_site ${modopt_python_prefix} ${Python3_SITEARCH})
set(MODOPT_PYTHON_INSTALL_DIR ${modopt_python_site} CACHE STRING
    "Where `cmake --install` puts the package modopt, relative to CMAKE_INSTALL_PREFIX")
install(TARGETS modopt_python LIBRARY DESTINATION ${MODOPT_PYTHON_INSTALL_DIR}/modopt)
install(FILES ${modopt_python_sources} DESTINATION ${MODOPT_PYTHON_INSTALL_DIR}/modopt)
message(STATUS "modopt: Python module ON (${Python3_EXECUTABLE}, pybind11 ${pybind11_VERSION}; "
               "installs to <prefix>/${MODOPT_PYTHON_INSTALL_DIR})")
