# Used by build_and_run.sh only while the top-level CMakeLists.txt does not yet know
# EWHFLEX_BUILD_FUZZ: passed as CMAKE_PROJECT_INCLUDE, it includes tests/fuzz/CMakeLists.txt
# once the top level has defined its targets (a deferred call at the end of the top-level
# directory; add_subdirectory is not allowed there, include is).
set(EWHFLEX_FUZZ_DIR ${CMAKE_CURRENT_LIST_DIR})
cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR}
               CALL include ${EWHFLEX_FUZZ_DIR}/CMakeLists.txt)
