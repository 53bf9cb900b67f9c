# lubricate/clm: a LAMMPS plugin for dense non-Brownian suspensions (Ness & Sun model).
#
# SPDX-License-Identifier: GPL-2.0-only
#
# Two ways to build (README, "Use with your own LAMMPS"):
#
# superbuild (the default): one configure + build produces, in the build folder,
#   lmp                       LAMMPS (pinned version, MPI, shared library, RPATH to its own lib)
#   liblammps.so
#   lubricateclmplugin.so     the plugin, loaded with `plugin load` or LAMMPS_PLUGIN_PATH
#   lubeclm-model             the constitutive-model tool
# and the test programs (ctest).
#
# plugin only (-DLUBECLM_PLUGIN_ONLY=ON): the plugin (and lubeclm-model when GSL is found)
# against a LAMMPS the user has installed (cmake --install of LAMMPS's own cmake folder, found
# through LAMMPS_DIR or CMAKE_PREFIX_PATH) and the source tree of the same version
# (LAMMPS_SOURCE_DIR): cmake/lammps_installed.cmake.
#
# `cmake --install` puts the project's files under the prefix (see "Install rules" below).
cmake_minimum_required(VERSION 3.16)
# the one version number of the project (VERSION file): lubeclm-model --version, plugin load
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/VERSION" LUBECLM_VERSION LIMIT_COUNT 1)
project(lubricate_clm VERSION ${LUBECLM_VERSION} LANGUAGES C CXX)
include(GNUInstallDirs)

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
option(LUBECLM_PLUGIN_ONLY
       "Build only the plugin (and lubeclm-model) against an installed LAMMPS and its source tree" OFF)
if(LUBECLM_PLUGIN_ONLY)
  include(cmake/lammps_installed.cmake)
elseif(LUBECLM_LAMMPS_BUILD_DIR)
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
# installed lmp finds the installed liblammps.so relative to itself, whatever --prefix is given
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
# LAMMPS writes lmp and liblammps.so to CMAKE_BINARY_DIR, i.e. our top build folder
add_subdirectory(${LAMMPS_SOURCE_DIR}/cmake lammps)
endif()

include(cmake/lammps_version.cmake)

# ---------------------------------------------------------------------------------------------
add_subdirectory(src/PAIR_LUBE_CLM)
# the paper's constitutive model: library + lubeclm-model tool (no LAMMPS dependency); the
# plugin-only build makes it only when GSL is there
if(LUBECLM_PLUGIN_ONLY)
  find_package(GSL)
  if(NOT GSL_FOUND)
    message(STATUS "GSL not found: lubeclm-model is not built (Debian: libgsl-dev)")
  endif()
endif()
set(LUBECLM_WITH_MODEL ON)
if(LUBECLM_PLUGIN_ONLY AND NOT GSL_FOUND)
  set(LUBECLM_WITH_MODEL OFF)
endif()
if(LUBECLM_WITH_MODEL)
  add_subdirectory(src/CLM_MODEL)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# ---------------------------------------------------------------------------------------------
# Install rules (component lubricate-clm; the superbuild's `cmake --install` also installs its
# LAMMPS: bin/lmp, lib/liblammps.so, with an RPATH relative to the prefix):
#   lib/lubricate-clm/lubricateclmplugin.so     export LAMMPS_PLUGIN_PATH=<prefix>/lib/lubricate-clm
#   bin/lubeclm-model
#   share/lubricate-clm/potentials/             export LAMMPS_POTENTIALS=<prefix>/share/lubricate-clm/potentials
#   share/lubricate-clm/examples/
#   share/doc/lubricate-clm/                    README.md, CHANGELOG.md, LICENSE, the .rst pages
set(LUBECLM_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/lubricate-clm" CACHE STRING
    "Folder (relative to the prefix) of the installed plugin: the one LAMMPS_PLUGIN_PATH names")
set(LUBECLM_DATA_INSTALL_DIR "${CMAKE_INSTALL_DATADIR}/lubricate-clm")
set(LUBECLM_DOC_INSTALL_DIR "${CMAKE_INSTALL_DATADIR}/doc/lubricate-clm")
install(TARGETS lubricateclmplugin LIBRARY DESTINATION ${LUBECLM_PLUGIN_INSTALL_DIR}
        COMPONENT lubricate-clm)
if(TARGET lubeclm-model)
  install(TARGETS lubeclm-model RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT lubricate-clm)
endif()
install(DIRECTORY potentials/ DESTINATION ${LUBECLM_DATA_INSTALL_DIR}/potentials
        COMPONENT lubricate-clm)
# the examples as in the repository (no outputs of runs made in the source folder)
install(DIRECTORY examples/ DESTINATION ${LUBECLM_DATA_INSTALL_DIR}/examples COMPONENT lubricate-clm
        PATTERN ".gitignore" EXCLUDE PATTERN "__pycache__" EXCLUDE PATTERN "log.lammps" EXCLUDE
        PATTERN "*.dump" EXCLUDE PATTERN "restart.*" EXCLUDE PATTERN "data.*" EXCLUDE
        PATTERN "*_phi*.dat" EXCLUDE)
install(DIRECTORY doc/ DESTINATION ${LUBECLM_DOC_INSTALL_DIR} COMPONENT lubricate-clm)
install(FILES README.md CHANGELOG.md LICENSE DESTINATION ${LUBECLM_DOC_INSTALL_DIR}
        COMPONENT lubricate-clm)
