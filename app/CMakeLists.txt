include(GNUInstallDirs)
# main() of each program, nothing else.
add_executable(smarm smarm_main.cpp)
# No Qt, no OpenSceneGraph, no OpenGL: figures come from the plug-in, loaded when asked for.
target_link_libraries(smarm PRIVATE smarm_core smarm_warnings CLI11::CLI11 ${CMAKE_DL_LIBS})
install(TARGETS smarm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(SMARM_BUILD_GUI)
  add_dependencies(smarm smarm_figures)
  add_executable(smarm-workbench workbench_main.cpp)
  target_link_libraries(smarm-workbench PRIVATE smarm_ui smarm_warnings)
  install(TARGETS smarm-workbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
