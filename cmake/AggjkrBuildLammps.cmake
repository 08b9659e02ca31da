# Build LAMMPS (with USER-AGGJKR compiled in) from the prepared tree as an
# external project, then lay out build/bin and build/python.
#
# The LAMMPS core is compiled once per machine: compiles go through ccache
# with paths taken relative to the project root, so a fresh clone hits the
# cache for every core file and recompiles only what changed.
include(ExternalProject)

find_program(AGGJKR_CCACHE ccache)
set(launcher_args "")
if(AGGJKR_CCACHE)
  set(launcher "${CMAKE_BINARY_DIR}/aggjkr-ccache")
  file(WRITE "${launcher}"
    "#!/bin/sh\n"
    "# compile through ccache with paths relative to the project root\n"
    "CCACHE_BASEDIR='${PROJECT_SOURCE_DIR}' CCACHE_NOHASHDIR=true\n"
    "export CCACHE_BASEDIR CCACHE_NOHASHDIR\n"
    "exec '${AGGJKR_CCACHE}' \"$@\"\n")
  file(CHMOD "${launcher}" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE
    GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  set(launcher_args -DCMAKE_CXX_COMPILER_LAUNCHER=${launcher} -DCMAKE_C_COMPILER_LAUNCHER=${launcher})
else()
  message(WARNING "ccache not found: every clean build recompiles all of LAMMPS "
    "(apt-get install ccache)")
endif()

# the package's file list: a new or removed style file re-configures LAMMPS
file(GLOB pkg_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/USER-AGGJKR/*.cpp"
  "${PROJECT_SOURCE_DIR}/src/USER-AGGJKR/*.h")
string(SHA1 pkg_files_hash "${pkg_files}")

ExternalProject_Add(lammps
  SOURCE_DIR "${AGGJKR_LAMMPS_TREE}/cmake"
  BINARY_DIR "${AGGJKR_LAMMPS_BUILD}"
  CMAKE_ARGS
    -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}
    ${launcher_args}
    -DBUILD_MPI=on -DBUILD_OMP=on -DBUILD_SHARED_LIBS=on -DLAMMPS_EXCEPTIONS=on
    -DPKG_MOLECULE=on -DPKG_GRANULAR=on -DPKG_OPENMP=on -DPKG_PLUGIN=on -DPKG_PYTHON=on
    -DPKG_USER-AGGJKR=on
    -DPython_EXECUTABLE=${AGGJKR_PYTHON} -DPYTHON_EXECUTABLE=${AGGJKR_PYTHON}
    -DPython3_EXECUTABLE=${AGGJKR_PYTHON}
    -DWITH_JPEG=off -DWITH_PNG=off -DWITH_FFMPEG=off -DDOWNLOAD_POTENTIALS=off
    -DAGGJKR_PACKAGE_FILES=${pkg_files_hash}
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  BUILD_BYPRODUCTS "${AGGJKR_LAMMPS_BUILD}/lmp" "${AGGJKR_LAMMPS_BUILD}/liblammps.so")

# build/bin/lmp and build/python (PYTHONPATH: import lammps, import aggjkr)
set(AGGJKR_BIN_DIR "${CMAKE_BINARY_DIR}/bin")
set(AGGJKR_PYTHON_DIR "${CMAKE_BINARY_DIR}/python")
set(AGGJKR_LMP "${AGGJKR_BIN_DIR}/lmp")
add_custom_target(lammps-layout ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory "${AGGJKR_BIN_DIR}" "${AGGJKR_PYTHON_DIR}"
  COMMAND ${CMAKE_COMMAND} -E create_symlink "${AGGJKR_LAMMPS_BUILD}/lmp" "${AGGJKR_LMP}"
  COMMAND ${CMAKE_COMMAND} -E copy_directory "${AGGJKR_LAMMPS_TREE}/python/lammps"
          "${AGGJKR_PYTHON_DIR}/lammps"
  COMMAND ${CMAKE_COMMAND} -E create_symlink "${AGGJKR_LAMMPS_BUILD}/liblammps.so"
          "${AGGJKR_PYTHON_DIR}/lammps/liblammps.so"
  COMMAND ${CMAKE_COMMAND} -E create_symlink "${PROJECT_SOURCE_DIR}/tools/python/aggjkr"
          "${AGGJKR_PYTHON_DIR}/aggjkr"
  DEPENDS lammps
  COMMENT "Laying out build/bin/lmp and build/python")
