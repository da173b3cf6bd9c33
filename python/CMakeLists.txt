# The Python module: build/python/polydem/ (the package and its extension _polydem), importable
# by Debian's /usr/bin/python3 with PYTHONPATH=build/python (docs/python.md). Python is Debian's
# interpreter, not whichever python3 comes first on PATH: the module is built for one ABI.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "pybind11 not found: install Debian's pybind11-dev and python3-dev "
                      "(scripts/install_debian_packages.sh), or configure with -DPOLYDEM_PYTHON=OFF")
endif()

set(POLYDEM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "where the polydem package is built")
pybind11_add_module(polydem_python MODULE src/module.cpp src/errors.cpp src/plugins.cpp src/simulation.cpp
                    src/state_arrays.cpp)
set_target_properties(polydem_python PROPERTIES OUTPUT_NAME _polydem LIBRARY_OUTPUT_DIRECTORY ${POLYDEM_PYTHON_DIR}/polydem)
target_link_libraries(polydem_python PRIVATE polydem_plugins)
# The package's Python files, copied at build time so that an edit is picked up by the next build.
add_custom_command(TARGET polydem_python POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/polydem/__init__.py
                           ${POLYDEM_PYTHON_DIR}/polydem/__init__.py)
set(POLYDEM_PYTHON_INTERPRETER ${Python_EXECUTABLE} CACHE INTERNAL "the interpreter the module is built for")
