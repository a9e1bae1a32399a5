include(GoogleTest)
add_executable(smarm_core_tests
  core/parameters_test.cpp)
target_link_libraries(smarm_core_tests PRIVATE smarm_core smarm_warnings GTest::gtest_main)
gtest_discover_tests(smarm_core_tests DISCOVERY_TIMEOUT 60)
