add_executable(smarm smarm_main.cpp)
target_link_libraries(smarm PRIVATE smarm_core smarm_warnings CLI11::CLI11)

if(SMARM_BUILD_GUI)
  add_executable(smarm-workbench workbench_main.cpp)
  target_link_libraries(smarm-workbench PRIVATE smarm_ui smarm_warnings)
endif()
