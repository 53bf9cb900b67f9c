# SPDX-License-Identifier: GPL-2.0-only
#
# Plugin-only build (-DLUBECLM_PLUGIN_ONLY=ON): the plugin is compiled against a LAMMPS the user
# already has, the way LAMMPS's own examples/plugins do it:
#   * the installed LAMMPS (`cmake --install` of LAMMPS's cmake folder with BUILD_SHARED_LIBS=on:
#     <prefix>/lib/cmake/LAMMPS/LAMMPSConfig.cmake, bin/lmp, lib/liblammps.so), found through
#     LAMMPS_DIR (that prefix, or its lib/cmake/LAMMPS folder) or CMAKE_PREFIX_PATH;
#   * the source tree it was built from (LAMMPS_SOURCE_DIR): an installed LAMMPS has only a few
#     of the headers a plugin needs (no lammpsplugin.h, fix_neigh_history.h, math_const.h, ...).
# Checked here, so that a mismatch is a configure error and not a crash at `plugin load`:
#   * the headers, the installed package configuration and the installed lmp are one LAMMPS
#     version;
#   * that LAMMPS has the packages PLUGIN (plugin load) and GRANULAR (the contact history fix);
#     OPENMP gives the /omp style, COLLOID and EXTRA-FIX are used by some tests only.
# Defines the targets the rest of the build uses: `lammps` (headers + library) and `lmp`.

set(LAMMPS_SOURCE_DIR "" CACHE PATH
    "Top folder of the LAMMPS source tree the installed LAMMPS was built from")
option(LUBECLM_SKIP_LMP_CHECK
       "Do not run the installed lmp at configure time (cross builds): no package check" OFF)

# LAMMPS_DIR may name the install prefix instead of its lib/cmake/LAMMPS folder
if(LAMMPS_DIR AND NOT EXISTS "${LAMMPS_DIR}/LAMMPSConfig.cmake")
  list(PREPEND CMAKE_PREFIX_PATH "${LAMMPS_DIR}")
  unset(LAMMPS_DIR CACHE)
endif()
find_package(LAMMPS CONFIG QUIET)
if(NOT LAMMPS_FOUND)
  message(FATAL_ERROR
    "LUBECLM_PLUGIN_ONLY: no installed LAMMPS found (LAMMPSConfig.cmake). Give the prefix it was "
    "installed to with -DLAMMPS_DIR=<prefix> or -DCMAKE_PREFIX_PATH=<prefix>; LAMMPS must be "
    "built with its cmake folder, -DBUILD_SHARED_LIBS=on -DPKG_PLUGIN=on -DPKG_GRANULAR=on, and "
    "installed with cmake --install.")
endif()
if(NOT TARGET LAMMPS::lammps OR NOT TARGET LAMMPS::lmp)
  message(FATAL_ERROR "LUBECLM_PLUGIN_ONLY: the LAMMPS found at ${LAMMPS_DIR} has no shared "
                      "library or no lmp (build LAMMPS with -DBUILD_SHARED_LIBS=on)")
endif()

if(NOT LAMMPS_SOURCE_DIR)
  message(FATAL_ERROR
    "LUBECLM_PLUGIN_ONLY: give the LAMMPS source tree the installed LAMMPS ${LAMMPS_VERSION} was "
    "built from with -DLAMMPS_SOURCE_DIR=/path/to/lammps (a plugin needs its headers)")
endif()
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/src/version.h" OR NOT EXISTS "${LAMMPS_SOURCE_DIR}/src/lammpsplugin.h")
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} is not a LAMMPS source tree "
                      "(no src/version.h and src/lammpsplugin.h)")
endif()

# version of the headers as yyyymmdd, compared with the one in LAMMPSConfigVersion.cmake
file(STRINGS ${LAMMPS_SOURCE_DIR}/src/version.h _line REGEX "define LAMMPS_VERSION ")
string(REGEX REPLACE ".*\"([0-9]+) ([A-Za-z]+) ([0-9]+)\".*" "\\1 \\2 \\3" _header_date "${_line}")
string(REGEX REPLACE ".*\"([0-9]+) ([A-Za-z]+) ([0-9]+)\".*" "\\3;\\2;\\1" _ymd "${_line}")
list(GET _ymd 0 _y)
list(GET _ymd 1 _m)
list(GET _ymd 2 _d)
set(_months x Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
list(FIND _months ${_m} _mi)
math(EXPR _header_number "${_y} * 10000 + ${_mi} * 100 + ${_d}")
# the installed version: "2026.7.4.0" (LAMMPS 2025 and later) or "20250204" (earlier form)
if(LAMMPS_VERSION MATCHES "^([0-9]+)\\.([0-9]+)\\.([0-9]+)")
  math(EXPR _installed_number "${CMAKE_MATCH_1} * 10000 + ${CMAKE_MATCH_2} * 100 + ${CMAKE_MATCH_3}")
elseif(LAMMPS_VERSION MATCHES "^([0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9])")
  set(_installed_number "${CMAKE_MATCH_1}")
else()
  set(_installed_number "unknown")
endif()
set(_header_version "${_header_number}")
if(NOT _installed_number STREQUAL _header_number)
  message(FATAL_ERROR
    "LUBECLM_PLUGIN_ONLY: version mismatch: the installed LAMMPS (${LAMMPS_DIR}) is "
    "${LAMMPS_VERSION}, the source tree LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} is "
    "\"${_header_date}\" (${_header_version}). A plugin must be compiled against the headers of "
    "the LAMMPS it is loaded into: give the source tree of the installed version.")
endif()

get_target_property(LUBECLM_LMP_EXECUTABLE LAMMPS::lmp LOCATION)
get_target_property(_lammps_library LAMMPS::lammps LOCATION)
message(STATUS "LAMMPS: installed ${LAMMPS_VERSION} (${_lammps_library}, ${LUBECLM_LMP_EXECUTABLE}), "
               "source ${LAMMPS_SOURCE_DIR}")

# what the installed lmp says about itself: its version and packages (lmp -h runs liblammps)
set(LUBECLM_LAMMPS_PACKAGES "GRANULAR;PLUGIN")
if(NOT LUBECLM_SKIP_LMP_CHECK)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
            ${LUBECLM_LMP_EXECUTABLE} -h
    OUTPUT_VARIABLE _help ERROR_VARIABLE _help_err RESULT_VARIABLE _help_rc TIMEOUT 60)
  if(NOT _help_rc EQUAL 0)
    message(FATAL_ERROR
      "LUBECLM_PLUGIN_ONLY: could not run ${LUBECLM_LMP_EXECUTABLE} -h (${_help_rc}): "
      "${_help_err}\nIf lmp cannot find liblammps.so, set LD_LIBRARY_PATH (or build LAMMPS with "
      "-DLAMMPS_INSTALL_RPATH=on); -DLUBECLM_SKIP_LMP_CHECK=ON skips this check.")
  endif()
  string(REGEX MATCH "Massively Parallel Simulator - ([0-9]+ [A-Za-z]+ [0-9]+)" _m "${_help}")
  if(NOT CMAKE_MATCH_1 STREQUAL _header_date)
    message(FATAL_ERROR
      "LUBECLM_PLUGIN_ONLY: version mismatch: ${LUBECLM_LMP_EXECUTABLE} runs LAMMPS "
      "\"${CMAKE_MATCH_1}\" (is it finding another liblammps.so?), the headers in "
      "${LAMMPS_SOURCE_DIR} are \"${_header_date}\"")
  endif()
  # "Installed packages:", a blank line, the names (wrapped at 78 columns), a blank line
  string(FIND "${_help}" "Installed packages:" _at)
  if(_at LESS 0)
    message(FATAL_ERROR "LUBECLM_PLUGIN_ONLY: ${LUBECLM_LMP_EXECUTABLE} -h lists no installed packages")
  endif()
  string(SUBSTRING "${_help}" ${_at} -1 _pkgs)
  string(REGEX REPLACE "^Installed packages:[ \t\r]*\n[ \t\r]*\n" "" _pkgs "${_pkgs}")
  string(FIND "${_pkgs}" "\n\n" _end)
  string(SUBSTRING "${_pkgs}" 0 ${_end} _pkgs)
  string(STRIP "${_pkgs}" _pkgs)
  string(REGEX REPLACE "[ \t\r\n]+" ";" LUBECLM_LAMMPS_PACKAGES "${_pkgs}")
  string(REPLACE ";" " " _pkgs "${LUBECLM_LAMMPS_PACKAGES}")
  message(STATUS "LAMMPS packages: ${_pkgs}")
  set(_missing)
  foreach(_pkg PLUGIN GRANULAR)
    if(NOT _pkg IN_LIST LUBECLM_LAMMPS_PACKAGES)
      list(APPEND _missing ${_pkg})
    endif()
  endforeach()
  if(_missing)
    message(FATAL_ERROR
      "LUBECLM_PLUGIN_ONLY: the installed LAMMPS has no ${_missing} package: PLUGIN is needed "
      "for `plugin load`, GRANULAR for the contact history of pair lubricate/clm. Rebuild LAMMPS "
      "with -DPKG_PLUGIN=on -DPKG_GRANULAR=on.")
  endif()
  if(NOT "OPENMP" IN_LIST LUBECLM_LAMMPS_PACKAGES)
    message(STATUS "LAMMPS has no OPENMP package: no pair style lubricate/clm/omp")
  endif()
  foreach(_pkg COLLOID EXTRA-FIX)
    if(NOT _pkg IN_LIST LUBECLM_LAMMPS_PACKAGES)
      message(STATUS "LAMMPS has no ${_pkg} package: some tests (stock reference styles) will fail")
    endif()
  endforeach()
endif()

find_package(MPI REQUIRED COMPONENTS CXX)
# the headers of the source tree first (same version as the installed few)
add_library(lammps INTERFACE)
target_include_directories(lammps INTERFACE ${LAMMPS_SOURCE_DIR}/src)
target_link_libraries(lammps INTERFACE LAMMPS::lammps MPI::MPI_CXX)
add_executable(lmp IMPORTED GLOBAL)
set_target_properties(lmp PROPERTIES IMPORTED_LOCATION "${LUBECLM_LMP_EXECUTABLE}")
