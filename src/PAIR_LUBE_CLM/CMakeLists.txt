# The plugin: kernels (header-only, no LAMMPS dependency) and the LAMMPS styles.
add_library(lubeclm_kernels INTERFACE)
target_include_directories(lubeclm_kernels INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

add_library(lubricateclmplugin MODULE
  lubricateclmplugin.cpp
  pair_lubricate_clm.cpp
  compute_stress_clm.cpp
  compute_contacts_clm.cpp
  fix_nonaffine_clm.cpp
  compute_vcorr_clm.cpp
  fix_flipv_clm.cpp
)
target_link_libraries(lubricateclmplugin PRIVATE lammps lubeclm_kernels)
set_target_properties(lubricateclmplugin PROPERTIES
  PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_options(lubricateclmplugin PRIVATE -Wall -Wextra -O3)
target_compile_definitions(lubricateclmplugin PRIVATE LAMMPS_VERSION_NUMBER=${LAMMPS_VERSION_NUMBER})

# the /omp style builds on LAMMPS's OPENMP package (ThrOMP, FixOMP). A LAMMPS without that
# package (the compatibility build of scripts/compat.sh) gets no /omp style: its source is
# then only compiled, against that LAMMPS's OPENMP headers, as a check of the API.
find_package(OpenMP REQUIRED COMPONENTS CXX)
if("OPENMP" IN_LIST LUBECLM_LAMMPS_PACKAGES)
  set(_omp_target lubricateclmplugin)
  target_sources(lubricateclmplugin PRIVATE pair_lubricate_clm_omp.cpp)
  target_compile_definitions(lubricateclmplugin PRIVATE LUBECLM_OMP_STYLE)
else()
  set(_omp_target lubeclm_omp_api_check)
  add_library(lubeclm_omp_api_check OBJECT pair_lubricate_clm_omp.cpp)
  target_link_libraries(lubeclm_omp_api_check PRIVATE lammps lubeclm_kernels)
  target_compile_definitions(lubeclm_omp_api_check PRIVATE LAMMPS_VERSION_NUMBER=${LAMMPS_VERSION_NUMBER})
  target_compile_options(lubeclm_omp_api_check PRIVATE -Wall -Wextra -O3)
endif()
target_link_libraries(${_omp_target} PRIVATE OpenMP::OpenMP_CXX)
target_include_directories(${_omp_target} PRIVATE ${LAMMPS_SOURCE_DIR}/src/OPENMP)
target_compile_definitions(${_omp_target} PRIVATE LMP_OPENMP)

