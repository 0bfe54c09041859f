cmake_minimum_required(VERSION 3.25)
project(ewhflex VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(EWHFLEX_WERROR "Treat warnings as errors (CI)" OFF)
option(EWHFLEX_BUILD_TESTS "Build the GoogleTest suite" ON)
option(EWHFLEX_BUILD_BENCH "Build the Google Benchmark binaries" ON)
option(EWHFLEX_BUILD_FUZZ "Build the libFuzzer harnesses (clang only)" OFF)
option(EWHFLEX_BUILD_PYTHON "Build the ewhflex Python module (pybind11)" ON)

# Debian's xsimd 8.1 config links a non-existent "xtl" target; nothing needs it.
find_package(xsimd 8.1 REQUIRED)
set_target_properties(xsimd PROPERTIES INTERFACE_LINK_LIBRARIES "")
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB 2021 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(Boost 1.74 REQUIRED CONFIG)
# MPI (docs/scale-out.md): AUTO links it when found, so one binary runs standalone and
# under mpirun; ON requires it, OFF builds the single-process cluster.
set(EWHFLEX_MPI AUTO CACHE STRING "Link MPI for multi-process runs: AUTO, ON or OFF")
set_property(CACHE EWHFLEX_MPI PROPERTY STRINGS AUTO ON OFF)
if(EWHFLEX_MPI STREQUAL "ON")
  find_package(MPI REQUIRED COMPONENTS CXX)
elseif(EWHFLEX_MPI STREQUAL "AUTO")
  find_package(MPI COMPONENTS CXX)
endif()
set(EWHFLEX_WITH_MPI ${MPI_CXX_FOUND})
message(STATUS "ewhflex: MPI ${EWHFLEX_MPI}, compiled in: ${EWHFLEX_WITH_MPI}")
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)
add_library(Random123 INTERFACE)
target_include_directories(Random123 SYSTEM INTERFACE ${RANDOM123_INCLUDE_DIR})

# Flags every target shares. -ffp-contract=off: no silent a*b+c fusion, so the scalar
# reference and the SIMD kernels round every operation the same way (bit-identity).
add_library(ewhflex_flags INTERFACE)
target_compile_options(ewhflex_flags INTERFACE -Wall -Wextra -ffp-contract=off
                       $<$<BOOL:${EWHFLEX_WERROR}>:-Werror>)
target_compile_definitions(ewhflex_flags INTERFACE EWHFLEX_VERSION="${PROJECT_VERSION}")

# No path of the source tree is compiled in (engine/base/data_location.hpp): the program finds its
# data and plotter relative to its own executable, in the installed layout
# (PREFIX/bin/ewhflex, PREFIX/share/ewhflex/, PREFIX/libexec/ewhflex/plot.py) or in the build
# tree's (BUILD/bin/ewhflex, BUILD/data and BUILD/plot.py, links into the source tree made
# here).
include(GNUInstallDirs)
set(EWHFLEX_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/ewhflex)
set(EWHFLEX_INSTALL_LIBEXECDIR ${CMAKE_INSTALL_LIBEXECDIR}/ewhflex)
file(RELATIVE_PATH EWHFLEX_INSTALL_DATA_REL /${CMAKE_INSTALL_BINDIR} /${EWHFLEX_INSTALL_DATADIR})
file(RELATIVE_PATH EWHFLEX_INSTALL_LIBEXEC_REL /${CMAKE_INSTALL_BINDIR}
     /${EWHFLEX_INSTALL_LIBEXECDIR})
if(NOT CMAKE_BINARY_DIR STREQUAL PROJECT_SOURCE_DIR)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/data ${CMAKE_BINARY_DIR}/data SYMBOLIC)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/tools/plot.py ${CMAKE_BINARY_DIR}/plot.py SYMBOLIC)
endif()

# Debian's own python3, never a pyenv or venv shim that happens to be first on PATH: the one
# the module is built for and the one the Python tests and scripted ctests run.
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the module is built for")
if(EWHFLEX_BUILD_PYTHON)
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
  # The engine's static libraries are linked into the module, a shared object.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

add_subdirectory(kernels)
add_subdirectory(engine)
add_subdirectory(tools)

install(TARGETS ewhflex RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY data/ DESTINATION ${EWHFLEX_INSTALL_DATADIR})
install(PROGRAMS tools/plot.py DESTINATION ${EWHFLEX_INSTALL_LIBEXECDIR})

if(EWHFLEX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(tests/cli)
endif()
# After enable_testing(): the package registers its pytest suite.
if(EWHFLEX_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(EWHFLEX_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(EWHFLEX_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
