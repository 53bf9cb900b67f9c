# SPDX-License-Identifier: GPL-2.0-only
# LAMMPS taken from an existing build folder of this project (LUBECLM_LAMMPS_BUILD_DIR) instead
# of being configured and compiled again: only the plugin and the tests are built here. This is
# how the sanitizer build (scripts/sanitize.sh) instruments our code alone, against the
# non-instrumented build/liblammps.so and build/lmp of the main build.
if(NOT EXISTS "${LUBECLM_LAMMPS_BUILD_DIR}/CMakeCache.txt"
   OR NOT EXISTS "${LUBECLM_LAMMPS_BUILD_DIR}/liblammps.so")
  message(FATAL_ERROR "LUBECLM_LAMMPS_BUILD_DIR=${LUBECLM_LAMMPS_BUILD_DIR} is not a finished "
                      "build folder of this project (no CMakeCache.txt or liblammps.so)")
endif()
load_cache(${LUBECLM_LAMMPS_BUILD_DIR} READ_WITH_PREFIX _main_ LAMMPS_SOURCE_DIR
           LUBECLM_LAMMPS_PACKAGES)
set(LAMMPS_SOURCE_DIR "${_main_LAMMPS_SOURCE_DIR}")
# the packages that LAMMPS was built with: with OPENMP among them the /omp style is built and
# tested here too (the sanitizers and the mutants see the threaded path)
set(LUBECLM_LAMMPS_PACKAGES "${_main_LUBECLM_LAMMPS_PACKAGES}")
message(STATUS "LAMMPS: build ${LUBECLM_LAMMPS_BUILD_DIR}, source ${LAMMPS_SOURCE_DIR}")

find_package(MPI REQUIRED COMPONENTS CXX)
add_library(lammps SHARED IMPORTED GLOBAL)
# LAMMPS_SMALLBIG: the integer sizes the main build compiled LAMMPS with (its default)
set_target_properties(lammps PROPERTIES
  IMPORTED_LOCATION "${LUBECLM_LAMMPS_BUILD_DIR}/liblammps.so"
  INTERFACE_INCLUDE_DIRECTORIES "${LAMMPS_SOURCE_DIR}/src;${LUBECLM_LAMMPS_BUILD_DIR}/lammps/includes"
  INTERFACE_COMPILE_DEFINITIONS "LAMMPS_SMALLBIG"
  INTERFACE_LINK_LIBRARIES MPI::MPI_CXX)
add_executable(lmp IMPORTED GLOBAL)
set_target_properties(lmp PROPERTIES IMPORTED_LOCATION "${LUBECLM_LAMMPS_BUILD_DIR}/lmp")
