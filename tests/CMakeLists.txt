# SPDX-License-Identifier: GPL-2.0-only
# Test suite: kernel unit tests (no LAMMPS) and tests of the plugin inside the
# real LAMMPS built by this project, through its C library interface.
find_package(GTest REQUIRED)

# kernels, without a LAMMPS instance
add_executable(test_kernels test_kernels.cpp)
target_link_libraries(test_kernels PRIVATE lubeclm_kernels GTest::gtest_main)
add_test(NAME kernels COMMAND test_kernels)
set_tests_properties(kernels PROPERTIES LABELS unit TIMEOUT 120)
# the pair's 12x12 resistance matrix (eigenvalues with GSL)
find_package(GSL REQUIRED)
add_executable(test_pair_resistance test_pair_resistance.cpp)
target_link_libraries(test_pair_resistance PRIVATE lubeclm_kernels GSL::gsl GTest::gtest_main)
add_test(NAME pair_resistance COMMAND test_pair_resistance)
set_tests_properties(pair_resistance PROPERTIES LABELS unit TIMEOUT 120)
# the implicit step's operator, its preconditioner and conjugate gradients (dense checks: GSL)
add_executable(test_lubrication_operator test_lubrication_operator.cpp)
target_link_libraries(test_lubrication_operator PRIVATE lubeclm_kernels GSL::gsl GTest::gtest_main)
add_test(NAME lubrication_operator COMMAND test_lubrication_operator)
set_tests_properties(lubrication_operator PROPERTIES LABELS unit TIMEOUT 120)
add_executable(test_stress_controller test_stress_controller.cpp)
target_link_libraries(test_stress_controller PRIVATE lubeclm_kernels GTest::gtest_main)
add_test(NAME stress_controller COMMAND test_stress_controller)
set_tests_properties(stress_controller PROPERTIES LABELS unit TIMEOUT 120)

# LAMMPS-backed tests share a session helper and an MPI-aware gtest main
add_library(lubeclm_testing STATIC lammps_session.cpp mpi_gtest_main.cpp)
target_link_libraries(lubeclm_testing PUBLIC lammps GTest::gtest)
target_compile_definitions(lubeclm_testing PUBLIC
  LUBECLM_PLUGIN_FILE="$<TARGET_FILE:lubricateclmplugin>"
  LUBECLM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LAMMPS_VERSION_NUMBER=${LAMMPS_VERSION_NUMBER})
add_dependencies(lubeclm_testing lubricateclmplugin)

set(LUBECLM_MPI_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")

# lubeclm_lammps_test(name ranks source...): label "lammps"; TIMEOUT LUBECLM_LAMMPS_TIMEOUT
# (seconds, about 5 times the slowest of these tests on 2 busy cores), so that an MPI hang
# fails in minutes, not in ctest's default 1500 s
set(LUBECLM_LAMMPS_TIMEOUT 900)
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
                       PROCESSORS ${ranks} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       LABELS lammps TIMEOUT ${LUBECLM_LAMMPS_TIMEOUT})
  lubeclm_no_unexpected_skip(${name})
endfunction()

# ctest counts a GoogleTest program whose tests were skipped as passed. The only skips the
# tests make are for a LAMMPS without the OPENMP package (no /omp style, and they say so):
# with that package built, a skip is a failure
function(lubeclm_no_unexpected_skip)
  if("OPENMP" IN_LIST LUBECLM_LAMMPS_PACKAGES)
    set_tests_properties(${ARGN} PROPERTIES FAIL_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
  endif()
endfunction()

lubeclm_lammps_test(two_sphere 1 test_two_sphere.cpp)
lubeclm_lammps_test(stock_reference 1 test_stock_reference.cpp)
lubeclm_lammps_test(errors 1 test_errors.cpp)
lubeclm_lammps_test(invariants 2 test_invariants.cpp)
lubeclm_lammps_test(sheared_rotation 2 test_sheared_rotation.cpp)
lubeclm_lammps_test(computes 2 test_computes.cpp)
lubeclm_lammps_test(nonaffine 2 test_nonaffine.cpp)
lubeclm_lammps_test(vcorr 2 test_vcorr.cpp)
lubeclm_lammps_test(stress_control 2 test_stress_control.cpp)
lubeclm_lammps_test(parameter_file 1 test_parameter_file.cpp)
lubeclm_lammps_test(decomposition 4 test_decomposition.cpp)
lubeclm_lammps_test(write_data 1 test_write_data.cpp)
lubeclm_lammps_test(stress_split 1 test_stress_split.cpp)
# the implicit step's tests as two entries of one program: the long physics runs
# (ImplicitStepPhysics.*: momentum over strain 1, angular momentum, convergence to the explicit
# step) apart from the rest, so that the sanitizer build (scripts/sanitize.sh) can leave them
# out; the other entry runs the same code paths
add_executable(implicit_step test_implicit_step.cpp)
target_link_libraries(implicit_step PRIVATE lubeclm_testing lubeclm_kernels)
add_test(NAME implicit_step COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2
         ${MPIEXEC_PREFLAGS} $<TARGET_FILE:implicit_step> --gtest_filter=-ImplicitStepPhysics.*
         ${MPIEXEC_POSTFLAGS})
add_test(NAME implicit_step_physics COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2
         ${MPIEXEC_PREFLAGS} $<TARGET_FILE:implicit_step> --gtest_filter=ImplicitStepPhysics.*
         ${MPIEXEC_POSTFLAGS})
set_tests_properties(implicit_step implicit_step_physics PROPERTIES
                     ENVIRONMENT "${LUBECLM_MPI_ENV}" PROCESSORS 2
                     WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} LABELS lammps
                     TIMEOUT ${LUBECLM_LAMMPS_TIMEOUT})
lubeclm_no_unexpected_skip(implicit_step implicit_step_physics)
lubeclm_lammps_test(batched_kernel 2 test_batched_kernel.cpp)

add_subdirectory(model)

# sanitizer build (scripts/sanitize.sh): lmp is not instrumented, so the sanitizer runtime the
# plugin needs is preloaded into the ranks (not into mpirun)
set(LUBECLM_PRELOAD "" CACHE STRING "Libraries to LD_PRELOAD into lmp's MPI ranks")

# analysis scripts (Debian's python3 with numpy/scipy)
set(LUBECLM_PYTHON /usr/bin/python3 CACHE FILEPATH "Python 3 with numpy, scipy and matplotlib")

# Every example at its short CI setting, on 1 and 2 ranks, against its reference log
# examples/<dir>/log.<date>.<name>.g++.<ranks> (tests/examples/compare_thermo.py: thermo
# within one unit of the 5th printed digit). `make reference_logs` rewrites the logs.
# (create_atoms random places atoms differently on 1 and 2 ranks: one reference each.)
set(LUBECLM_REFERENCE_DATE 21Dec26)
set(LUBECLM_EXAMPLES ${PROJECT_SOURCE_DIR}/examples)
set(LUBECLM_REFERENCE_WRITERS)
# lubeclm_example_test(name dir input copies lmp-args...): copies = ;-list of files
# put in the run folder (NONE for none), input relative to it or absolute
function(lubeclm_example_test name dir input copies)
  foreach(np 1 2)
    set(ref ${LUBECLM_EXAMPLES}/${dir}/log.${LUBECLM_REFERENCE_DATE}.${name}.g++.${np})
    set(opts ${CMAKE_CURRENT_SOURCE_DIR}/examples/compare_thermo.py --ref ${ref} --ranks ${np}
        --workdir ${CMAKE_CURRENT_BINARY_DIR}/example_runs/${name}.${np}
        --mpiexec ${MPIEXEC_EXECUTABLE})
    if(LUBECLM_PRELOAD)
      list(APPEND opts --preload ${LUBECLM_PRELOAD})
    endif()
    if(NOT copies STREQUAL "NONE")
      list(APPEND opts --copy ${copies})
    endif()
    set(run -- $<TARGET_FILE:lmp> -in ${input} -var plugin $<TARGET_FILE:lubricateclmplugin>
        ${ARGN})
    add_test(NAME example_${name}_np${np} COMMAND ${LUBECLM_PYTHON} ${opts} ${run})
    set_tests_properties(example_${name}_np${np} PROPERTIES ENVIRONMENT "${LUBECLM_MPI_ENV}"
                         PROCESSORS ${np} LABELS examples TIMEOUT 600)
    list(APPEND LUBECLM_REFERENCE_WRITERS COMMAND ${CMAKE_COMMAND} -E env ${LUBECLM_MPI_ENV}
         ${LUBECLM_PYTHON} ${opts} --write ${run})
  endforeach()
  set(LUBECLM_REFERENCE_WRITERS ${LUBECLM_REFERENCE_WRITERS} PARENT_SCOPE)
endfunction()

set(shear_dir ${LUBECLM_EXAMPLES}/shear)
lubeclm_example_test(shear_phi0.55 shear in.shear_phi0.55
  "${shear_dir}/in.shear_phi0.55;${shear_dir}/in.packing;${shear_dir}/in.measure"
  -var N 300 -var strain 0.01 -var nout 100)
set(example_vars -var exdir ${LUBECLM_EXAMPLES}
    -var params ${PROJECT_SOURCE_DIR}/potentials/ness_sun_2016.clm -var N 300)
lubeclm_example_test(flowcurve.viscous flowcurve ${LUBECLM_EXAMPLES}/flowcurve/in.flowcurve NONE
  ${example_vars} -var set viscous -var fcl 2.356194490 -var strain 0.005 -var nout 100)
lubeclm_example_test(flowcurve.onset_st1 flowcurve ${LUBECLM_EXAMPLES}/flowcurve/in.flowcurve NONE
  ${example_vars} -var set onset_st1 -var gdot 3 -var strain 0.3 -var nout 100)
lubeclm_example_test(flowcurve.onset_st300 flowcurve ${LUBECLM_EXAMPLES}/flowcurve/in.flowcurve
  NONE ${example_vars} -var set onset_st300 -var gdot 300 -var dt 3e-7 -var strain 0.036
  -var nout 40)
lubeclm_example_test(constraint2d constraint2d ${LUBECLM_EXAMPLES}/constraint2d/in.constraint2d
  NONE ${example_vars} -var t1 0.002 -var t2 0.004 -var strain 0.006 -var nout 200)
set(stress_input ${LUBECLM_EXAMPLES}/stress_control/in.stress_control)
foreach(control stress rate)
  lubeclm_example_test(stress_control.${control} stress_control ${stress_input} NONE
    -var control ${control} -var strain 0.01 -var N 300 -var nout 200
    -var packing ${shear_dir}/in.packing)
endforeach()
# the comparer flags a perturbed log (0.1 % on one column after step 0)
add_test(NAME compare_thermo_self_test
         COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/examples/test_compare_thermo.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/examples/compare_thermo.py ${LUBECLM_EXAMPLES})
set_tests_properties(compare_thermo_self_test PROPERTIES LABELS unit TIMEOUT 120)
add_custom_target(reference_logs ${LUBECLM_REFERENCE_WRITERS}
  COMMENT "Rewriting the examples' reference logs" VERBATIM)

add_test(NAME analysis_force_pdf
         COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_force_pdf.py)
add_test(NAME analysis_fit_scripts
         COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_fit_scripts.py
                 ${PROJECT_SOURCE_DIR}/examples/analysis)
add_test(NAME analysis_flowcurve_scripts
         COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_flowcurve_scripts.py
                 ${PROJECT_SOURCE_DIR}/examples/flowcurve)
add_test(NAME analysis_stress_sweep
         COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_stress_sweep.py
                 ${PROJECT_SOURCE_DIR}/examples/stress_control)
set_tests_properties(analysis_force_pdf analysis_fit_scripts analysis_flowcurve_scripts
                     analysis_stress_sweep PROPERTIES LABELS unit TIMEOUT 300)
if(TARGET lubeclm-model)
  # fit_dem.py's change of units: constants recovered from points the model made in DEM units
  add_test(NAME analysis_fit_dem
           COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_fit_dem.py
                   $<TARGET_FILE:lubeclm-model>)
  set_tests_properties(analysis_fit_dem PROPERTIES LABELS unit TIMEOUT 300)
endif()

# cmake --install into a temporary prefix: the documented layout, and the installed example
# run from there with LAMMPS_PLUGIN_PATH, then continued from its restart file
set(_install_model_flag)
if(TARGET lubeclm-model)
  set(_install_model_flag --model)
endif()
add_test(NAME install_layout
         COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.py
                 --build ${PROJECT_BINARY_DIR} --prefix ${CMAKE_CURRENT_BINARY_DIR}/install_prefix
                 --lmp $<TARGET_FILE:lmp> --mpiexec ${MPIEXEC_EXECUTABLE}
                 --source ${PROJECT_SOURCE_DIR} ${_install_model_flag})
set_tests_properties(install_layout PROPERTIES ENVIRONMENT "${LUBECLM_MPI_ENV}" PROCESSORS 2
                     LABELS install TIMEOUT 600)

# the plugin-only build against this build's LAMMPS installed the upstream way: configures with
# the matching source tree, refuses other headers, a missing source tree or LAMMPS (superbuild)
if(NOT LUBECLM_PLUGIN_ONLY AND NOT LUBECLM_LAMMPS_BUILD_DIR)
  add_test(NAME plugin_only_configure
           COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/install/test_plugin_only_configure.py
                   --build ${PROJECT_BINARY_DIR} --source ${PROJECT_SOURCE_DIR}
                   --lammps-source ${LAMMPS_SOURCE_DIR}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/plugin_only_configure)
  set_tests_properties(plugin_only_configure PROPERTIES
                       ENVIRONMENT "${LUBECLM_MPI_ENV}" PROCESSORS 2 LABELS install TIMEOUT 900)
endif()

# the documentation's error tables list only messages the code (or LAMMPS) prints
add_test(NAME packaging_error_tables
         COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check_error_tables.py
                 ${PROJECT_SOURCE_DIR} ${LAMMPS_SOURCE_DIR})
# every keyword of a command page has its row (and test) in doc/robustness.rst's option table
add_test(NAME packaging_option_table
         COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check_option_table.py
                 ${PROJECT_SOURCE_DIR})
add_test(NAME packaging_option_table_selftest
         COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check_option_table.py
                 --self-test)

# every source file has its SPDX line; install-deps.sh installs every program the scripts call
add_test(NAME packaging_spdx
         COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check_spdx.py
                 ${PROJECT_SOURCE_DIR})
add_test(NAME packaging_python_scripts
         COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check_python_scripts.py
                 ${PROJECT_SOURCE_DIR})
add_test(NAME packaging_install_deps
         COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/packaging/test_install_deps.py
                 ${PROJECT_SOURCE_DIR})
add_test(NAME packaging_script_tools
         COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check_script_tools.py
                 ${PROJECT_SOURCE_DIR})
# every shipped input averages its stresses on an odd stride (and the check catches an even one)
add_test(NAME packaging_sampling
         COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check_sampling.py --self-test
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(packaging_error_tables packaging_option_table packaging_option_table_selftest
                     packaging_spdx packaging_python_scripts
                     packaging_install_deps packaging_script_tools packaging_sampling
                     PROPERTIES LABELS install TIMEOUT 300)

# the long run above jamming (tests/long/long_run.py) at CI size: N 300, phi = 0.58, kn 1e5,
# friction on, 10^6 steps (strain 5, ~130 s): finite, largest overlap below 0.3 d_ij (a sample
# maximum over 10^6 steps that catches a blow-up: 0.16 with the integrator fix nve/sphere/clm
# replaced, 0.19-0.21 with this one, the second half's mean 0.10 with both), and stationary
# over strain 2.5-5; and the stationarity test itself on synthetic series
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/long)
add_test(NAME long_run_short
         COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/long/long_run.py --lmp $<TARGET_FILE:lmp>
                 --plugin $<TARGET_FILE:lubricateclmplugin> --N 300 --phis 0.58 --kn 1.0e5
                 --max-overlap 0.3
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/long)
add_test(NAME long_run_stationarity_selftest
         COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/long/long_run.py --self-test)
set_tests_properties(long_run_stationarity_selftest PROPERTIES LABELS unit TIMEOUT 120)

# the studies' workflows (Snakemake, examples/*/Snakefile) at their CI size: the flow-curve
# study on this machine (make_study.sh ci, then again: nothing reruns) and through a
# single-node Slurm that the test starts and stops (tests/workflow/slurm_study.sh: every
# point an sbatch job, CSV equal to the local one; "Skipped" where Slurm cannot start, a
# failure under CI), and the stress-control sweep on this machine
add_test(NAME workflow_flowcurve_slurm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/workflow/slurm_study.sh --lmp $<TARGET_FILE:lmp>
                 --plugin $<TARGET_FILE:lubricateclmplugin> --tool $<TARGET_FILE:lubeclm-model>)
set_tests_properties(workflow_flowcurve_slurm PROPERTIES ENVIRONMENT "${LUBECLM_MPI_ENV}"
                     PROCESSORS 2 SKIP_RETURN_CODE 77 LABELS workflow TIMEOUT 1800)
add_test(NAME workflow_stress_control
         COMMAND ${LUBECLM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflow/stress_control_ci.py
                 --lmp $<TARGET_FILE:lmp> --plugin $<TARGET_FILE:lubricateclmplugin>
                 --model $<TARGET_FILE:lubeclm-model>)
set_tests_properties(workflow_stress_control PROPERTIES ENVIRONMENT "${LUBECLM_MPI_ENV}"
                     PROCESSORS 2 LABELS workflow TIMEOUT 600)
set_tests_properties(long_run_short PROPERTIES LABELS long TIMEOUT 900)
