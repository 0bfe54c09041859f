# The ewhflex Python package: the compiled module ewhflex._ewhflex (pybind11) and the pure-Python
# files, assembled in the build tree (build/.../python/ewhflex, what the tests import) and
# installed into Debian python3's site folder for the install prefix.
find_package(pybind11 2.10 REQUIRED CONFIG)

set(package_dir ${CMAKE_BINARY_DIR}/python/ewhflex)
pybind11_add_module(ewhflex_python MODULE NO_EXTRAS
  src/module.cpp src/interruptible.cpp src/py_arguments.cpp src/py_battery.cpp src/py_run.cpp
  src/py_scenario.cpp src/py_tables.cpp)
set_target_properties(ewhflex_python PROPERTIES
  OUTPUT_NAME _ewhflex LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(ewhflex_python PRIVATE ewhflex_engine tomlplusplus::tomlplusplus)

# The pure-Python files, copied next to the module when they change.
file(GLOB_RECURSE py_sources CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/ewhflex
     ${CMAKE_CURRENT_SOURCE_DIR}/ewhflex/*.py)
set(py_copies)
foreach(f IN LISTS py_sources)
  add_custom_command(OUTPUT ${package_dir}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/ewhflex/${f}
            ${package_dir}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ewhflex/${f})
  list(APPEND py_copies ${package_dir}/${f})
endforeach()
add_custom_target(ewhflex_python_files ALL DEPENDS ${py_copies})
add_dependencies(ewhflex_python ewhflex_python_files)

# Where the data is, relative to the package: the source tree's data/ in the build tree, the
# installed share/ewhflex after `cmake --install` (a path relative to the package, so the
# installed tree can move with its prefix). The package hands it to the engine, whose own
# search (engine/base/data_location.hpp) starts from the executable, here python3.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(default_site lib/python3/dist-packages)  # Debian's own packages
else()
  set(default_site lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
endif()
set(EWHFLEX_PYTHON_INSTALL_DIR ${default_site} CACHE STRING
    "Install folder of the ewhflex Python package, relative to the prefix")
file(RELATIVE_PATH installed_data_dir /prefix/${EWHFLEX_PYTHON_INSTALL_DIR}/ewhflex
     /prefix/${EWHFLEX_INSTALL_DATADIR})
set(EWHFLEX_PY_DATA_DIR ${PROJECT_SOURCE_DIR}/data)
configure_file(paths.py.in ${package_dir}/_paths.py @ONLY)
set(EWHFLEX_PY_DATA_DIR ${installed_data_dir})
configure_file(paths.py.in ${CMAKE_CURRENT_BINARY_DIR}/installed/_paths.py @ONLY)

install(DIRECTORY ewhflex/ DESTINATION ${EWHFLEX_PYTHON_INSTALL_DIR}/ewhflex
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/installed/_paths.py
        DESTINATION ${EWHFLEX_PYTHON_INSTALL_DIR}/ewhflex)
install(TARGETS ewhflex_python LIBRARY DESTINATION ${EWHFLEX_PYTHON_INSTALL_DIR}/ewhflex)

# The package's tests (pytest from Debian), with Debian's python3 and the build tree's package;
# the docs' worked example (a year of Italy) is a test of its own so that ctest -j runs it
# beside the others.
if(EWHFLEX_BUILD_TESTS)
  set(pytest ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  add_test(NAME python_module COMMAND ${pytest} -k "not test_worked_example")
  add_test(NAME python_docs_example COMMAND ${pytest} -k test_worked_example)
  set_tests_properties(python_module python_docs_example PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;EWHFLEX_CLI=$<TARGET_FILE:ewhflex>;PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 900)
endif()
