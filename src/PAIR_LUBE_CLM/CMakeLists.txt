# SPDX-License-Identifier: GPL-2.0-only
# The plugin: kernels (header-only, no LAMMPS dependency) and the LAMMPS styles.
add_library(lubeclm_kernels INTERFACE)
target_include_directories(lubeclm_kernels INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

add_library(lubricateclmplugin MODULE
  lubricateclmplugin.cpp
  pair_lubricate_clm.cpp
  clm_parameter_file.cpp
  compute_stress_clm.cpp
  compute_contacts_clm.cpp
  fix_nonaffine_clm.cpp
  compute_vcorr_clm.cpp
  fix_flipv_clm.cpp
  fix_deform_stress_clm.cpp
  fix_nve_sphere_clm.cpp
)
target_link_libraries(lubricateclmplugin PRIVATE lammps lubeclm_kernels)
set_target_properties(lubricateclmplugin PROPERTIES
  PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# -fno-semantic-interposition: calls inside the plugin bind locally and inline;
# -fno-math-errno -fno-trapping-math: sqrt and a guarded division need no branch, so the
# batched pair loops vectorise (no value changes: the plugin reads neither errno nor FP traps);
# -fopenmp-simd: the SIMD declaration of libmvec's log (simd_math.h; no OpenMP runtime needed)
target_compile_options(lubricateclmplugin PRIVATE -Wall -Wextra -O3 -fno-semantic-interposition
                       -fno-math-errno -fno-trapping-math -fopenmp-simd)

# The pair loop runs ~13% fewer instructions with AVX2 + FMA (cachegrind, README "Speed"):
# used when the build machine has them; -DLUBECLM_ARCH_FLAGS="" (portable) or
# "-march=native" overrides.
if(NOT DEFINED LUBECLM_ARCH_FLAGS)
  include(CheckCXXSourceRuns)
  check_cxx_source_runs("int main() { __builtin_cpu_init();
    return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
    LUBECLM_CPU_HAS_AVX2_FMA)
  if(LUBECLM_CPU_HAS_AVX2_FMA)
    set(arch_default "-march=x86-64-v3")
  else()
    set(arch_default "")
  endif()
  set(LUBECLM_ARCH_FLAGS "${arch_default}" CACHE STRING "Instruction-set flags of the plugin")
endif()
separate_arguments(lubeclm_arch UNIX_COMMAND "${LUBECLM_ARCH_FLAGS}")
target_compile_options(lubricateclmplugin PRIVATE ${lubeclm_arch})
message(STATUS "lubricate/clm plugin instruction set: ${LUBECLM_ARCH_FLAGS}")
# glibc's libmvec: the SIMD log of the batched pair loop
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fopenmp-simd ${LUBECLM_ARCH_FLAGS}")
set(CMAKE_REQUIRED_LIBRARIES mvec)
check_cxx_source_compiles("#include <cmath>
#pragma omp declare simd notinbranch
extern \"C\" double log(double) noexcept;
double y[64];
int main() {
#pragma omp simd
  for (int i = 0; i < 64; i++) y[i] = std::log(1.0 + i);
  return y[3] > 0.0 ? 0 : 1; }" LUBECLM_HAS_LIBMVEC)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LIBRARIES)
if(LUBECLM_HAS_LIBMVEC)
  target_compile_definitions(lubricateclmplugin PRIVATE LUBECLM_LIBMVEC)
  target_link_libraries(lubricateclmplugin PRIVATE mvec)
endif()
target_compile_definitions(lubricateclmplugin PRIVATE LAMMPS_VERSION_NUMBER=${LAMMPS_VERSION_NUMBER}
  LUBECLM_VERSION="${LUBECLM_VERSION}")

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

