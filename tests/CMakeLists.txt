# Test suite: kernel unit tests (no LAMMPS) and tests of the plugin inside the
# real LAMMPS built by this project, through its C library interface.
find_package(GTest REQUIRED)

# kernels, without a LAMMPS instance
add_executable(test_kernels test_kernels.cpp)
target_link_libraries(test_kernels PRIVATE lubeclm_kernels GTest::gtest_main)
add_test(NAME kernels COMMAND test_kernels)

# LAMMPS-backed tests share a session helper and an MPI-aware gtest main
add_library(lubeclm_testing STATIC lammps_session.cpp mpi_gtest_main.cpp)
target_link_libraries(lubeclm_testing PUBLIC lammps GTest::gtest)
target_compile_definitions(lubeclm_testing PUBLIC
  LUBECLM_PLUGIN_FILE="$<TARGET_FILE:lubricateclmplugin>"
  LUBECLM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LAMMPS_VERSION_NUMBER=${LAMMPS_VERSION_NUMBER})
add_dependencies(lubeclm_testing lubricateclmplugin)

set(LUBECLM_MPI_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")

# lubeclm_lammps_test(name ranks source...)
function(lubeclm_lammps_test name ranks)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE lubeclm_testing lubeclm_kernels)
  if(ranks EQUAL 1)
    add_test(NAME ${name} COMMAND ${name})
  else()
    add_test(NAME ${name} COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks}
             ${MPIEXEC_PREFLAGS} $<TARGET_FILE:${name}> ${MPIEXEC_POSTFLAGS})
  endif()
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${LUBECLM_MPI_ENV}"
                       PROCESSORS ${ranks} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

lubeclm_lammps_test(two_sphere 1 test_two_sphere.cpp)
lubeclm_lammps_test(stock_reference 1 test_stock_reference.cpp)
lubeclm_lammps_test(errors 1 test_errors.cpp)
lubeclm_lammps_test(invariants 2 test_invariants.cpp)
lubeclm_lammps_test(computes 2 test_computes.cpp)
lubeclm_lammps_test(nonaffine 2 test_nonaffine.cpp)
lubeclm_lammps_test(vcorr 2 test_vcorr.cpp)
lubeclm_lammps_test(decomposition 4 test_decomposition.cpp)

add_subdirectory(model)

# the main example, short, in a copy of its folder (it writes its output files
# where it runs): it must run on 2 ranks and report no error or NaN
set(example_dir ${CMAKE_CURRENT_BINARY_DIR}/example_shear)
foreach(f in.shear_phi0.55 in.packing)
  configure_file(${PROJECT_SOURCE_DIR}/examples/shear/${f} ${example_dir}/${f} COPYONLY)
endforeach()
# sanitizer build (scripts/sanitize.sh): lmp is not instrumented, so the sanitizer runtime the
# plugin needs is preloaded into the ranks (not into mpirun)
set(LUBECLM_PRELOAD "" CACHE STRING "Libraries to LD_PRELOAD into lmp's MPI ranks")
set(_lmp_preload)
if(LUBECLM_PRELOAD)
  set(_lmp_preload -x LD_PRELOAD=${LUBECLM_PRELOAD})
endif()
add_test(NAME example_shear_short
         COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${_lmp_preload} $<TARGET_FILE:lmp>
                 -in in.shear_phi0.55 -log none -var strain 0.01 -var N 300
                 -var plugin $<TARGET_FILE:lubricateclmplugin>
         WORKING_DIRECTORY ${example_dir})
set_tests_properties(example_shear_short PROPERTIES ENVIRONMENT "${LUBECLM_MPI_ENV}" PROCESSORS 2
  PASS_REGULAR_EXPRESSION "Loop time of .* on 2 procs for 2000 steps"
  FAIL_REGULAR_EXPRESSION "ERROR|nan|inf ")

# analysis scripts (Debian's python3 with numpy/scipy)
set(LUBECLM_PYTHON /usr/bin/python3 CACHE FILEPATH "Python 3 with numpy, scipy and matplotlib")
add_test(NAME analysis_force_pdf
         COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_force_pdf.py)
add_test(NAME analysis_fit_scripts
         COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_fit_scripts.py
                 ${PROJECT_SOURCE_DIR}/examples/analysis)

# the long run above jamming (tests/long/long_run.py), short: phi = 0.60, friction on, 20000
# steps, finite, largest overlap below the pair style's warning threshold 0.1 d_ij
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/long)
add_test(NAME long_run_short
         COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/long/long_run.py --lmp $<TARGET_FILE:lmp>
                 --plugin $<TARGET_FILE:lubricateclmplugin> --N 300 --steps 20000 --phis 0.60
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/long)
