# The Python module `gdch` (pybind11 over core/api/gdch.h and render/figure.h), built against
# Debian's interpreter by default (/usr/bin/python3, whose numpy, pandas and dask are
# Debian's), so that another python first on PATH is not picked up. The package is laid out
# in the build tree as it is installed (python/gdch/ beside the extension), so tests import
# it with PYTHONPATH=<build>/python.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  # pybind11's own search reads Python_EXECUTABLE: the same interpreter
  set(Python_EXECUTABLE ${Python3_EXECUTABLE})
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  if(GDCH_BUILD_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "GDCH_BUILD_PYTHON=ON needs pybind11 and Python's headers (scripts/deps.sh)")
  endif()
  message(STATUS "gdch: no pybind11 or Python headers; the Python module is not built")
  return()
endif()
message(STATUS "gdch: the Python module for ${Python3_EXECUTABLE} (${Python3_VERSION})")

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/gdch)
pybind11_add_module(gdch_python MODULE
  src/module.cpp
  src/arguments.cpp
  src/interruptible.cpp
  src/scenario_bindings.cpp
  src/game_bindings.cpp
  src/sweep_bindings.cpp
  src/data_bindings.cpp
  src/render_bindings.cpp)
target_link_libraries(gdch_python PRIVATE gdch_core gdch_render)
set_target_properties(gdch_python PROPERTIES OUTPUT_NAME _gdch LIBRARY_OUTPUT_DIRECTORY ${package_dir})
# the pure-Python part and the stubs beside the extension (copied again whenever one changes:
# configure_file makes the build re-run cmake then)
set(package_files __init__.py __init__.pyi _gdch.pyi py.typed)
foreach(f IN LISTS package_files)
  configure_file(gdch/${f} ${package_dir}/${f} COPYONLY)
endforeach()
set(GDCH_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "the interpreter the module is built for")
set(GDCH_PYTHON_PACKAGE_PARENT ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL "PYTHONPATH for the built module")

# installed the Debian way, under the prefix: <prefix>/lib/python3/dist-packages/gdch
set(GDCH_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "Where the Python package is installed, under the prefix")
install(TARGETS gdch_python LIBRARY DESTINATION ${GDCH_PYTHON_INSTALL_DIR}/gdch)
foreach(f IN LISTS package_files)
  install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/gdch/${f} DESTINATION ${GDCH_PYTHON_INSTALL_DIR}/gdch)
endforeach()
