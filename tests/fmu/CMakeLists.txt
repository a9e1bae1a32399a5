# The FMU (docs/fmu.md), made by `smarm fmu` and loaded as an FMI tool loads it: a dlopen
# host in C++ (fmu_host.hpp) and the check of modelDescription.xml against the standard.
add_executable(smarm_fmu_tests fmu_test.cpp)
target_link_libraries(smarm_fmu_tests PRIVATE smarm_core smarm_warnings GTest::gtest_main
                      ${CMAKE_DL_LIBS})
target_compile_definitions(smarm_fmu_tests PRIVATE SMARM_CLI="$<TARGET_FILE:smarm>")
add_dependencies(smarm_fmu_tests smarm smarm_fmu_binary)
smarm_gtest_suite(smarm_fmu_tests LABEL fmu)

find_program(SMARM_TEST_PYTHON3 python3 REQUIRED)
add_test(NAME fmu.model_description
         COMMAND ${SMARM_TEST_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_model_description.py
                 $<TARGET_FILE:smarm>)
set_tests_properties(fmu.model_description PROPERTIES LABELS fmu TIMEOUT 120)
