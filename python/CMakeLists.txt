# The Python module `smarm` (docs/python.md): the core's libraries bound with pybind11, built
# against Debian's Python, NumPy and pybind11 (packaging/install-deps.sh), whatever `python3`
# comes first on the PATH: a module for another interpreter would not import in Debian's.
#
# In the build tree the module and its stub are in build/python (PYTHONPATH=build/python);
# installed, in Debian's dist-packages folder, where /usr/bin/python3 finds it.
set(Python_EXECUTABLE ${SMARM_PYTHON_EXECUTABLE})
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.10 REQUIRED CONFIG)

# No link-time optimisation (pybind11 adds it by default): the core libraries are built
# without it, and its serial LTRANS jobs are a warning on every link.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(smarm_python MODULE
  interruptible.cpp
  json_objects.cpp
  module.cpp
  py_scenario.cpp
  py_simulator.cpp
  py_studies.cpp
  run_result.cpp)
# Every target of ours is warnings-clean; pybind11's and Python's headers are theirs (SYSTEM).
target_link_libraries(smarm_python PRIVATE smarm_core smarm_warnings)
set_target_properties(smarm_python PROPERTIES
  OUTPUT_NAME smarm
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
  CXX_VISIBILITY_PRESET hidden)
add_dependencies(smarm_python smarm_layer_check)
# The type stub, beside the module, for editors and type checkers.
add_custom_command(TARGET smarm_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/smarm.pyi
          ${PROJECT_BINARY_DIR}/python/smarm.pyi
  VERBATIM)

# Debian's own folder for packaged modules of every Python 3 (not site-packages, which is
# pip's): /usr/lib/python3/dist-packages under the /usr prefix.
set(SMARM_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where the Python module is installed, under the prefix")
install(TARGETS smarm_python LIBRARY DESTINATION ${SMARM_PYTHON_INSTALL_DIR})
install(FILES smarm.pyi DESTINATION ${SMARM_PYTHON_INSTALL_DIR})
