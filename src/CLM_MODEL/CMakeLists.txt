# SPDX-License-Identifier: GPL-2.0-only
# The constitutive model of Ness & Sun as a library (no LAMMPS dependency) and the
# command-line tool lubeclm-model. Included by the top-level build with
# add_subdirectory(src/CLM_MODEL), or configured on its own for development:
#   cmake -S src/CLM_MODEL -B /tmp/model-build && cmake --build /tmp/model-build -j2
#   ctest --test-dir /tmp/model-build
cmake_minimum_required(VERSION 3.16)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/../../VERSION" LUBECLM_VERSION LIMIT_COUNT 1)
  project(lubeclm_model VERSION ${LUBECLM_VERSION} LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
  endif()
  set(LUBECLM_MODEL_STANDALONE ON)
endif()

find_package(GSL REQUIRED)

add_library(lubeclm_model STATIC
  constitutive_model.cpp
  csv_table.cpp
  flow_curve.cpp
  flow_curve_fit.cpp
  flow_regime.cpp
  friction_fraction.cpp
  macroscopic_friction.cpp
  model_parameters.cpp
  parameter_file.cpp
  pressure_law.cpp
  root_finder.cpp
)
target_include_directories(lubeclm_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lubeclm_model PUBLIC GSL::gsl)
target_compile_features(lubeclm_model PUBLIC cxx_std_17)
target_compile_options(lubeclm_model PRIVATE -Wall -Wextra)
set_target_properties(lubeclm_model PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(lubeclm-model lubeclm_model_main.cpp)
target_link_libraries(lubeclm-model PRIVATE lubeclm_model)
target_compile_options(lubeclm-model PRIVATE -Wall -Wextra)
# the project's version (VERSION file), printed by lubeclm-model --version
target_compile_definitions(lubeclm-model PRIVATE LUBECLM_VERSION="${LUBECLM_VERSION}")
set_target_properties(lubeclm-model PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(LUBECLM_MODEL_STANDALONE)
  enable_testing()
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../tests/model tests_model)
endif()
