add_executable(smarm_bench simulator_bench.cpp)
target_link_libraries(smarm_bench PRIVATE smarm_core smarm_warnings benchmark::benchmark)
