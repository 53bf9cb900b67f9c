# lubricate/clm: a LAMMPS plugin for dense non-Brownian suspensions (Ness & Sun model).
#
# One configure + build produces, in the build folder:
#   lmp                       LAMMPS (pinned version, MPI, shared library, RPATH to its own lib)
#   liblammps.so
#   lubricateclmplugin.so     the plugin, loaded with `plugin load` or LAMMPS_PLUGIN_PATH
# and the test programs (ctest).
cmake_minimum_required(VERSION 3.16)
project(lubricate_clm VERSION 0.1.0 LANGUAGES C CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "Build out of source: cmake -S . -B build")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

set(LUBECLM_LAMMPS_BUILD_DIR "" CACHE PATH
    "Build folder of this project whose LAMMPS to use, building only the plugin and tests (sanitizer build)")
if(LUBECLM_LAMMPS_BUILD_DIR)
  include(cmake/lammps_from_build.cmake)
else()
# ---------------------------------------------------------------------------------------------
# LAMMPS source: a tree given by the user, or the pinned Debian source package fetched into a
# cache outside the repository (sha256-verified by scripts/fetch-lammps.sh).
# Supported versions (README, "LAMMPS versions"; their sha256 are recorded in fetch-lammps.sh):
#   20250204+dfsg.1-2   "4 Feb 2025", the default
#   20260704+dfsg-2     "4 Jul 2026"  (-DLUBECLM_LAMMPS_VERSION=20260704+dfsg-2)
set(LUBECLM_LAMMPS_VERSION "20250204+dfsg.1-2" CACHE STRING
    "Debian source package version of LAMMPS to fetch when LAMMPS_SOURCE_DIR is not given")
set(LUBECLM_LAMMPS_SHA256 "" CACHE STRING
    "sha256 of the orig tarball of LUBECLM_LAMMPS_VERSION (empty: the one recorded for a supported version)")
set(LAMMPS_SOURCE_DIR "" CACHE PATH "Top folder of a LAMMPS source tree (empty: fetch the pinned one)")

if(NOT LAMMPS_SOURCE_DIR)
  execute_process(
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/fetch-lammps.sh
            ${LUBECLM_LAMMPS_VERSION} ${LUBECLM_LAMMPS_SHA256}
    OUTPUT_VARIABLE _fetch_out RESULT_VARIABLE _fetch_rc)
  if(NOT _fetch_rc EQUAL 0)
    message(FATAL_ERROR "Could not fetch LAMMPS ${LUBECLM_LAMMPS_VERSION} (see messages above). "
                        "Give a source tree with -DLAMMPS_SOURCE_DIR=/path/to/lammps instead.")
  endif()
  string(STRIP "${_fetch_out}" _fetch_out)
  string(REGEX REPLACE ".*\n" "" _fetch_dir "${_fetch_out}")
  set(LAMMPS_SOURCE_DIR "${_fetch_dir}" CACHE PATH
      "Top folder of a LAMMPS source tree (empty: fetch the pinned one)" FORCE)
endif()
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/cmake/CMakeLists.txt")
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} is not a LAMMPS source tree")
endif()
message(STATUS "LAMMPS source: ${LAMMPS_SOURCE_DIR}")

# ---------------------------------------------------------------------------------------------
# LAMMPS itself, configured as part of this build. The stock styles we compare against
# (GRANULAR, COLLOID), plugin support, fix deform/pressure (EXTRA-FIX), EXTRA-COMPUTE and the
# OPENMP accelerator live in the same binary.
set(BUILD_MPI ON CACHE BOOL "" FORCE)
set(BUILD_SHARED_LIBS ON CACHE BOOL "" FORCE)
set(BUILD_OMP ON CACHE BOOL "" FORCE)
set(BUILD_TOOLS OFF CACHE BOOL "" FORCE)
set(BUILD_LAMMPS_GUI OFF CACHE BOOL "" FORCE)
set(BUILD_DOC OFF CACHE BOOL "" FORCE)
set(ENABLE_TESTING OFF CACHE BOOL "" FORCE)
set(LAMMPS_EXCEPTIONS ON CACHE BOOL "" FORCE)
set(FFT FFTW3 CACHE STRING "" FORCE)
set(WITH_JPEG OFF CACHE BOOL "" FORCE)
set(WITH_PNG OFF CACHE BOOL "" FORCE)
set(WITH_FFMPEG OFF CACHE BOOL "" FORCE)
set(WITH_CURL OFF CACHE BOOL "" FORCE)
# GRANULAR, COLLOID and PLUGIN are what the plugin and its tests need, OPENMP the /omp style;
# the others are there for users' inputs (the compatibility build of scripts/test.sh leaves
# them out, and OPENMP too)
set(LUBECLM_LAMMPS_PACKAGES "GRANULAR;COLLOID;PLUGIN;EXTRA-FIX;EXTRA-COMPUTE;KSPACE;OPENMP"
    CACHE STRING "LAMMPS packages to build")
foreach(_pkg GRANULAR COLLOID PLUGIN)
  if(NOT _pkg IN_LIST LUBECLM_LAMMPS_PACKAGES)
    message(FATAL_ERROR "LUBECLM_LAMMPS_PACKAGES must contain ${_pkg}")
  endif()
endforeach()
# the list decides for these packages, also in a build folder configured before with others
foreach(_pkg ${LUBECLM_LAMMPS_PACKAGES} EXTRA-FIX EXTRA-COMPUTE KSPACE OPENMP)
  if(_pkg IN_LIST LUBECLM_LAMMPS_PACKAGES)
    set(PKG_${_pkg} ON CACHE BOOL "" FORCE)
  else()
    set(PKG_${_pkg} OFF CACHE BOOL "" FORCE)
  endif()
endforeach()
set(CMAKE_BUILD_RPATH_USE_ORIGIN OFF)
set(CMAKE_INSTALL_RPATH "${CMAKE_INSTALL_PREFIX}/lib" CACHE STRING "")
# LAMMPS writes lmp and liblammps.so to CMAKE_BINARY_DIR, i.e. our top build folder
add_subdirectory(${LAMMPS_SOURCE_DIR}/cmake lammps)
endif()

include(cmake/lammps_version.cmake)

# ---------------------------------------------------------------------------------------------
add_subdirectory(src/PAIR_LUBE_CLM)
# the paper's constitutive model: library + lubeclm-model tool (no LAMMPS dependency)
add_subdirectory(src/CLM_MODEL)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
