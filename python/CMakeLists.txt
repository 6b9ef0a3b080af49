# The Python package keepaway (pybind11 core _keepaway + keepaway/__init__.py) into build/python/keepaway/, for
# Debian's /usr/bin/python3: PYTHONPATH=build/python /usr/bin/python3 -c "import keepaway".
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for (Debian's)")
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "keepaway Python module: off (needs python3-dev and pybind11-dev; scripts/setup.sh installs them)")
  return()
endif()
pybind11_add_module(_keepaway keepaway_module.cpp)
target_link_libraries(_keepaway PRIVATE keepaway_inprocess)
set_target_properties(_keepaway PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/keepaway)
configure_file(keepaway/__init__.py ${CMAKE_BINARY_DIR}/python/keepaway/__init__.py COPYONLY)
set(KA_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
