# USER-AGGJKR inside LAMMPS's CMake build (included by the line that
# install-into-lammps.sh adds to cmake/CMakeLists.txt).
# The contact loop vectorises only without errno handling for sqrt; nothing
# in the package reads errno, so its own files get -fno-math-errno.
if(PKG_USER-AGGJKR)
  file(GLOB aggjkr_sources "${LAMMPS_SOURCE_DIR}/USER-AGGJKR/*.cpp")
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang|Intel")
    set_source_files_properties(${aggjkr_sources} PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
  endif()
endif()
