# USER-AGGJKR inside LAMMPS's CMake build (included by the line that
# install-into-lammps.sh adds to cmake/CMakeLists.txt).
# The contact loops vectorise only without errno handling for sqrt; nothing
# in the package reads errno, so its own files get -fno-math-errno. Their
# '#pragma omp simd' needs OpenMP or, in a LAMMPS built with BUILD_OMP off,
# -fopenmp-simd (with AGGJKR_OPENMP_SIMD, which tells the code it is on).
if(PKG_USER-AGGJKR)
  file(GLOB aggjkr_sources "${LAMMPS_SOURCE_DIR}/USER-AGGJKR/*.cpp")
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang|Intel")
    set_source_files_properties(${aggjkr_sources} PROPERTIES
      COMPILE_OPTIONS "-fno-math-errno;-fopenmp-simd" COMPILE_DEFINITIONS AGGJKR_OPENMP_SIMD)
  endif()
  # the granular sub-models (gran_sub_mod_aggjkr.*) need LAMMPS's sub-model
  # framework, GRANULAR/gran_sub_mod.h (2Aug2023 or newer) with the GRANULAR
  # package on; elsewhere (29Sep2021) their source is left out of the build
  # (their header registers nothing where LAMMPS does not look for
  # gran_sub_mod_*.h, or is included by nothing without GRANULAR)
  if(NOT (PKG_GRANULAR AND EXISTS "${LAMMPS_SOURCE_DIR}/GRANULAR/gran_sub_mod.h"))
    get_target_property(aggjkr_all_sources lammps SOURCES)
    list(FILTER aggjkr_all_sources EXCLUDE REGEX "/USER-AGGJKR/gran_sub_mod_[^/]*[.]cpp$")
    set_property(TARGET lammps PROPERTY SOURCES ${aggjkr_all_sources})
  endif()
endif()
