# The structure builder aggjkr-build (C++). The Python analysis package
# (tools/python/aggjkr) is linked into build/python by cmake/AggjkrBuildLammps.cmake.
add_executable(aggjkr-build aggjkr_build.cpp)
target_include_directories(aggjkr-build PRIVATE ${PROJECT_SOURCE_DIR}/src/USER-AGGJKR)
target_compile_options(aggjkr-build PRIVATE -O2 -Wall -Wextra)
set_target_properties(aggjkr-build PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${AGGJKR_BIN_DIR})
