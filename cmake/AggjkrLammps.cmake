# How LAMMPS is found or obtained, checked, and prepared with USER-AGGJKR.
#
# In:  LAMMPS_SOURCE_DIR (a LAMMPS tree given by the user) or
#      AGGJKR_LAMMPS_VERSION (4Feb2025 | 29Sep2021, from Debian's sources)
# Out: AGGJKR_LAMMPS_TREE     a tree with the package registered (in the build dir)
#      AGGJKR_LAMMPS_DATE     its version as YYYYMMDD
#      AGGJKR_LAMMPS_PRISTINE the untouched tree it was made from

set(AGGJKR_SUPPORTED_HELP
  "supported: 29Sep2021 (stable) and 2Aug2023 or newer")

function(aggjkr_lammps_date tree outvar)
  set(vfile "${tree}/src/version.h")
  if(NOT EXISTS "${vfile}" OR NOT EXISTS "${tree}/cmake/CMakeLists.txt")
    message(FATAL_ERROR "'${tree}' is not a LAMMPS source tree: expected src/version.h and "
      "cmake/CMakeLists.txt. Point LAMMPS_SOURCE_DIR at the top of a LAMMPS tree, or leave it "
      "empty to use Debian's source package.")
  endif()
  file(STRINGS "${vfile}" vline REGEX "define LAMMPS_VERSION ")
  if(NOT vline MATCHES "\"([0-9]+) ([A-Za-z]+) ([0-9][0-9][0-9][0-9])\"")
    message(FATAL_ERROR "Cannot read the LAMMPS version from ${vfile}")
  endif()
  set(day ${CMAKE_MATCH_1})
  set(mon ${CMAKE_MATCH_2})
  set(year ${CMAKE_MATCH_3})
  set(months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
  list(FIND months ${mon} m)
  math(EXPR m "${m} + 1")
  math(EXPR date "${year} * 10000 + ${m} * 100 + ${day}")
  set(${outvar} ${date} PARENT_SCOPE)
endfunction()

if(LAMMPS_SOURCE_DIR)
  get_filename_component(AGGJKR_LAMMPS_PRISTINE "${LAMMPS_SOURCE_DIR}" ABSOLUTE)
else()
  find_program(AGGJKR_APT_CACHE apt-cache)
  if(NOT AGGJKR_APT_CACHE)
    message(FATAL_ERROR "No LAMMPS_SOURCE_DIR given and apt-cache not found, so Debian's "
      "LAMMPS source package cannot be used. Give -DLAMMPS_SOURCE_DIR=/path/to/lammps.")
  endif()
  execute_process(
    COMMAND sh "${CMAKE_CURRENT_LIST_DIR}/fetch-lammps.sh" "${AGGJKR_LAMMPS_VERSION}"
            "${AGGJKR_CACHE_DIR}"
    OUTPUT_VARIABLE fetch_out ERROR_VARIABLE fetch_err RESULT_VARIABLE fetch_rc
    OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT fetch_rc EQUAL 0)
    message(FATAL_ERROR "Could not obtain LAMMPS ${AGGJKR_LAMMPS_VERSION}:\n${fetch_err}")
  endif()
  string(REGEX REPLACE ".*\n" "" AGGJKR_LAMMPS_PRISTINE "${fetch_out}")
endif()

aggjkr_lammps_date("${AGGJKR_LAMMPS_PRISTINE}" AGGJKR_LAMMPS_DATE)
if(NOT (AGGJKR_LAMMPS_DATE EQUAL 20210929 OR AGGJKR_LAMMPS_DATE GREATER_EQUAL 20230802))
  message(FATAL_ERROR "LAMMPS version ${AGGJKR_LAMMPS_DATE} in ${AGGJKR_LAMMPS_PRISTINE} is "
    "not supported by USER-AGGJKR (${AGGJKR_SUPPORTED_HELP}). Use one of those, e.g. leave "
    "LAMMPS_SOURCE_DIR empty for Debian's 4Feb2025.")
endif()
message(STATUS "USER-AGGJKR: LAMMPS ${AGGJKR_LAMMPS_DATE} from ${AGGJKR_LAMMPS_PRISTINE}")

# A private tree: hard links to the pristine one (cheap, never written: the
# registration script replaces the files it edits), the package symlinked
# so edits to src/USER-AGGJKR need no re-copy.
# The tree sits inside the LAMMPS build dir so CMake names its objects by
# relative paths: compile commands are then the same in every clone and
# ccache hits across clones.
set(AGGJKR_LAMMPS_BUILD "${CMAKE_BINARY_DIR}/lammps")
set(AGGJKR_LAMMPS_TREE "${AGGJKR_LAMMPS_BUILD}/lammps-src")
file(MAKE_DIRECTORY "${AGGJKR_LAMMPS_BUILD}")
set(stamp "${AGGJKR_LAMMPS_TREE}/.aggjkr-from")
set(prev "")
if(EXISTS "${stamp}")
  file(READ "${stamp}" prev)
endif()
if(NOT prev STREQUAL "${AGGJKR_LAMMPS_PRISTINE}")
  file(REMOVE_RECURSE "${AGGJKR_LAMMPS_TREE}")
  execute_process(COMMAND cp -al "${AGGJKR_LAMMPS_PRISTINE}" "${AGGJKR_LAMMPS_TREE}"
    RESULT_VARIABLE cp_rc ERROR_QUIET)
  if(NOT cp_rc EQUAL 0)
    file(REMOVE_RECURSE "${AGGJKR_LAMMPS_TREE}")
    execute_process(COMMAND cp -a "${AGGJKR_LAMMPS_PRISTINE}" "${AGGJKR_LAMMPS_TREE}"
      RESULT_VARIABLE cp_rc)
    if(NOT cp_rc EQUAL 0)
      message(FATAL_ERROR "Cannot copy ${AGGJKR_LAMMPS_PRISTINE} to ${AGGJKR_LAMMPS_TREE}")
    endif()
  endif()
  file(WRITE "${stamp}" "${AGGJKR_LAMMPS_PRISTINE}")
endif()
execute_process(
  COMMAND sh "${PROJECT_SOURCE_DIR}/src/USER-AGGJKR/install-into-lammps.sh" --link
          "${AGGJKR_LAMMPS_TREE}"
  RESULT_VARIABLE reg_rc OUTPUT_QUIET)
if(NOT reg_rc EQUAL 0)
  message(FATAL_ERROR "Could not register USER-AGGJKR in ${AGGJKR_LAMMPS_TREE}")
endif()
