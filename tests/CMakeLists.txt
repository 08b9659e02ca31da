# Tests: GoogleTest units, LAMMPS regression decks (label "regression"),
# pytest tests through the LAMMPS Python module (label "python").
find_package(GTest)
if(NOT GTest_FOUND)
  message(FATAL_ERROR "GoogleTest not found: apt-get install libgtest-dev")
endif()

add_executable(test_jkr_law unit/test_jkr_law.cpp)
target_include_directories(test_jkr_law PRIVATE ${PROJECT_SOURCE_DIR}/src/USER-AGGJKR)
target_link_libraries(test_jkr_law PRIVATE GTest::gtest GTest::gtest_main)
add_test(NAME unit.jkr_law COMMAND test_jkr_law)
set_tests_properties(unit.jkr_law PROPERTIES LABELS unit)

add_executable(test_tangential_law unit/test_tangential_law.cpp)
target_include_directories(test_tangential_law PRIVATE ${PROJECT_SOURCE_DIR}/src/USER-AGGJKR)
target_link_libraries(test_tangential_law PRIVATE GTest::gtest GTest::gtest_main)
add_test(NAME unit.tangential_law COMMAND test_tangential_law)
set_tests_properties(unit.tangential_law PROPERTIES LABELS unit)

find_program(MPIRUN NAMES mpirun mpiexec REQUIRED)
set(run_deck "${CMAKE_CURRENT_SOURCE_DIR}/run-deck.sh")

# aggjkr_deck(NAME deck.in [NP n] [VARS name value ...])
function(aggjkr_deck name deck)
  cmake_parse_arguments(D "" "NP" "VARS" ${ARGN})
  if(NOT D_NP)
    set(D_NP 1)
  endif()
  add_test(NAME regression.${name}
    COMMAND sh ${run_deck} ${AGGJKR_LMP} ${D_NP} ${CMAKE_CURRENT_SOURCE_DIR}/regression/${deck}
            ${CMAKE_CURRENT_BINARY_DIR}/work/${name} ${D_VARS})
  set_tests_properties(regression.${name} PROPERTIES LABELS regression PROCESSORS ${D_NP}
    ENVIRONMENT "AGGJKR_MPIRUN=${MPIRUN};AGGJKR_POTENTIALS=${PROJECT_SOURCE_DIR}/potentials")
endfunction()

include(regression/decks.cmake)

# pytest, one ctest entry per file
file(GLOB py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
foreach(t ${py_tests})
  get_filename_component(n ${t} NAME_WE)
  add_test(NAME python.${n}
    COMMAND ${AGGJKR_PYTHON} -m pytest -q -p no:cacheprovider ${t}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${n} PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${AGGJKR_PYTHON_DIR};AGGJKR_LMP=${AGGJKR_LMP};AGGJKR_MPIRUN=${MPIRUN};AGGJKR_BIN=${AGGJKR_BIN_DIR};AGGJKR_ROOT=${PROJECT_SOURCE_DIR};AGGJKR_PLUGIN=$<TARGET_FILE:aggjkrplugin>;AGGJKR_LAMMPS_PRISTINE=${AGGJKR_LAMMPS_PRISTINE};AGGJKR_LAMMPS_DATE=${AGGJKR_LAMMPS_DATE};OMP_NUM_THREADS=1")
endforeach()

# faults (label "faults"): the kill-and-resume harness with a few kills and
# a fixed-seed sample of 200 decks of the input fuzzer; the long versions
# (50 kills, 2000 decks) are run by hand (tests/faults/README.md)
add_test(NAME faults.kill_resume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/faults/kill-resume.sh 5 1
          ${CMAKE_CURRENT_BINARY_DIR}/work/kill-resume)
set_tests_properties(faults.kill_resume PROPERTIES LABELS faults
  ENVIRONMENT "AGGJKR_BIN=${AGGJKR_BIN_DIR};AGGJKR_MPIRUN=${MPIRUN}")
add_test(NAME faults.fuzz_input
  COMMAND ${AGGJKR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/faults/fuzz_input.py
          --lmp ${AGGJKR_LMP} --builder ${AGGJKR_BIN_DIR}/aggjkr-build
          --potentials ${PROJECT_SOURCE_DIR}/potentials -n 200 --seed 1)
set_tests_properties(faults.fuzz_input PROPERTIES LABELS faults)
