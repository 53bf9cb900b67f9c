# The plugin: kernels (header-only, no LAMMPS dependency) and the LAMMPS styles.
add_library(lubeclm_kernels INTERFACE)
target_include_directories(lubeclm_kernels INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

add_library(lubricateclmplugin MODULE
  lubricateclmplugin.cpp
  pair_lubricate_clm.cpp
  compute_stress_clm.cpp
  compute_contacts_clm.cpp
  pair_lubricate_clm_omp.cpp
  fix_nonaffine_clm.cpp
  compute_vcorr_clm.cpp
  fix_flipv_clm.cpp
)
target_link_libraries(lubricateclmplugin PRIVATE lammps lubeclm_kernels)
# the /omp style builds on LAMMPS's OPENMP package (ThrOMP, FixOMP)
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(lubricateclmplugin PRIVATE OpenMP::OpenMP_CXX)
target_include_directories(lubricateclmplugin PRIVATE ${LAMMPS_SOURCE_DIR}/src/OPENMP)
target_compile_definitions(lubricateclmplugin PRIVATE LMP_OPENMP)
set_target_properties(lubricateclmplugin PROPERTIES
  PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_options(lubricateclmplugin PRIVATE -Wall -Wextra -O3)

target_compile_definitions(lubricateclmplugin PRIVATE LAMMPS_VERSION_NUMBER=${LAMMPS_VERSION_NUMBER})
