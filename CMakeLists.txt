# USER-AGGJKR: one entry point that builds LAMMPS with the package compiled
# in, the package as a plugin, the structure-building tools and the tests.
#   cmake -S . -B build [-D AGGJKR_LAMMPS_VERSION=4Feb2025|29Sep2021]
#                       [-D LAMMPS_SOURCE_DIR=/path/to/lammps]
#   cmake --build build -j 2 && ctest --test-dir build
cmake_minimum_required(VERSION 3.19)
project(aggjkr VERSION 0.1.0 LANGUAGES C CXX)

set(AGGJKR_LAMMPS_VERSION "4Feb2025" CACHE STRING
  "LAMMPS from Debian's source packages: 4Feb2025 (default) or 29Sep2021")
set_property(CACHE AGGJKR_LAMMPS_VERSION PROPERTY STRINGS 4Feb2025 29Sep2021)
set(LAMMPS_SOURCE_DIR "" CACHE PATH "An existing LAMMPS source tree to use instead")
if(DEFINED ENV{XDG_CACHE_HOME})
  set(default_cache "$ENV{XDG_CACHE_HOME}/aggjkr")
else()
  set(default_cache "$ENV{HOME}/.cache/aggjkr")
endif()
set(AGGJKR_CACHE_DIR "${default_cache}" CACHE PATH
  "Where pristine LAMMPS trees are downloaded and unpacked, once")
set(AGGJKR_PYTHON "/usr/bin/python3" CACHE FILEPATH
  "Python that sees Debian's numpy, scipy, matplotlib and pytest")
option(AGGJKR_BUILD_TESTS "Build and register the tests" ON)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# dependencies, each with what to do when it is missing
find_package(MPI COMPONENTS CXX)
if(NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "MPI (C++) not found. On Debian: apt-get install libopenmpi-dev openmpi-bin "
    "(./setup.sh installs everything).")
endif()
if(NOT EXISTS "${AGGJKR_PYTHON}")
  message(FATAL_ERROR "Python ${AGGJKR_PYTHON} not found: apt-get install python3-dev, or set "
    "-DAGGJKR_PYTHON=/path/to/python3")
endif()
execute_process(COMMAND "${AGGJKR_PYTHON}" -c "import sysconfig; print(sysconfig.get_paths()['include'])"
  OUTPUT_VARIABLE py_include OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT EXISTS "${py_include}/Python.h")
  message(FATAL_ERROR "Python.h not found for ${AGGJKR_PYTHON} (needed by the PYTHON package): "
    "apt-get install python3-dev")
endif()

include(cmake/AggjkrLammps.cmake)
include(cmake/AggjkrBuildLammps.cmake)

add_subdirectory(tools)
add_subdirectory(src/USER-AGGJKR/plugin)

if(AGGJKR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
