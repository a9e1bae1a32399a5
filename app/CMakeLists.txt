add_executable(smarm smarm_main.cpp)
target_link_libraries(smarm PRIVATE smarm_core smarm_warnings CLI11::CLI11)
