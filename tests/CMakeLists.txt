include(GoogleTest)

add_executable(smarm_core_tests
  core/parameters_test.cpp
  core/phase_test.cpp
  core/plant_test.cpp
  core/scenario_test.cpp
  core/signal_test.cpp
  core/simulator_test.cpp
  core/thermal_test.cpp)
target_link_libraries(smarm_core_tests PRIVATE smarm_core smarm_warnings GTest::gtest_main)
gtest_discover_tests(smarm_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

add_executable(smarm_cli_tests cli/cli_test.cpp)
target_link_libraries(smarm_cli_tests PRIVATE smarm_core smarm_warnings GTest::gtest_main)
target_compile_definitions(smarm_cli_tests PRIVATE SMARM_CLI="$<TARGET_FILE:smarm>")
add_dependencies(smarm_cli_tests smarm)
gtest_discover_tests(smarm_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)
