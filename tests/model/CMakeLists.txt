# SPDX-License-Identifier: GPL-2.0-only
# Tests of the constitutive model library and of the lubeclm-model tool (ctest names model.*).
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(test_model
  test_regime_asymptotics.cpp
  test_crossovers.cpp
  test_flow_curves.cpp
  test_fit.cpp
  test_parameters.cpp
  test_cli.cpp
  test_cli_values.cpp
)
target_link_libraries(test_model PRIVATE lubeclm_model GTest::gtest GTest::gtest_main)
target_compile_options(test_model PRIVATE -Wall -Wextra)
# The CLI tests run the built tool; make sure it exists before they do.
add_dependencies(test_model lubeclm-model)
target_compile_definitions(test_model PRIVATE
  LUBECLM_MODEL_TOOL="$<TARGET_FILE:lubeclm-model>"
  LUBECLM_VERSION="${LUBECLM_VERSION}"
  LUBECLM_MODEL_EXAMPLE_PARAMS="${CMAKE_CURRENT_SOURCE_DIR}/../../examples/model/ness_sun_2016.params")
gtest_discover_tests(test_model TEST_PREFIX "model." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS model TIMEOUT 120)
