# USER-AGGJKR as a plugin shared object (aggjkrplugin.so) for 'plugin load'
# into a LAMMPS of the same version that has the PLUGIN package.
# Inside the project build it is built against the prepared LAMMPS tree;
# standalone:
#   cmake -S src/USER-AGGJKR/plugin -B build-plugin -D LAMMPS_SOURCE_DIR=/path/to/lammps
#   cmake --build build-plugin
cmake_minimum_required(VERSION 3.19)
if(NOT AGGJKR_LAMMPS_TREE)
  project(aggjkrplugin LANGUAGES CXX)
  if(NOT LAMMPS_SOURCE_DIR OR NOT EXISTS "${LAMMPS_SOURCE_DIR}/src/lammpsplugin.h")
    message(FATAL_ERROR "Give -DLAMMPS_SOURCE_DIR=/path/to/lammps (the tree of the LAMMPS "
      "you will load the plugin into; it needs src/lammpsplugin.h)")
  endif()
  set(AGGJKR_LAMMPS_TREE "${LAMMPS_SOURCE_DIR}")
  set(CMAKE_CXX_STANDARD 17)
  find_package(MPI REQUIRED COMPONENTS CXX)
  set(AGGJKR_BIN_DIR "${CMAKE_BINARY_DIR}")
endif()

set(pkg "${CMAKE_CURRENT_SOURCE_DIR}/..")
file(GLOB pkg_sources CONFIGURE_DEPENDS "${pkg}/*.cpp")
# not the granular sub-models: LAMMPS registers those only at its own build
# (style_gran_sub_mod.h); a plugin has no way to add them
list(FILTER pkg_sources EXCLUDE REGEX "/gran_sub_mod_[^/]*[.]cpp$")
add_library(aggjkrplugin MODULE aggjkr_plugin.cpp ${pkg_sources})
target_include_directories(aggjkrplugin PRIVATE "${pkg}" "${AGGJKR_LAMMPS_TREE}/src")
# LAMMPS_EXCEPTIONS matches the class layout of a 29Sep2021 LAMMPS built with
# exceptions (later versions always have them)
target_compile_definitions(aggjkrplugin PRIVATE LAMMPS_SMALLBIG LAMMPS_EXCEPTIONS)
target_link_libraries(aggjkrplugin PRIVATE MPI::MPI_CXX)
# as in LAMMPS's build (USER-AGGJKR.cmake): lets the contact loops vectorise
# (-fopenmp-simd: their '#pragma omp simd' without OpenMP threads; without
# it the frictional loop stays scalar, 2.1x slower in bench/pair_speed)
target_compile_options(aggjkrplugin PRIVATE -fno-math-errno -fopenmp-simd)
target_compile_definitions(aggjkrplugin PRIVATE AGGJKR_OPENMP_SIMD)
# -Bsymbolic: the plugin's own classes bind to the plugin's code even when a
# LAMMPS with the package compiled in already holds same-named symbols
target_link_options(aggjkrplugin PRIVATE -Wl,-Bsymbolic)
set_target_properties(aggjkrplugin PROPERTIES PREFIX "" SUFFIX ".so"
  LIBRARY_OUTPUT_DIRECTORY "${AGGJKR_BIN_DIR}")
