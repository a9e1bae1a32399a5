include(GNUInstallDirs)
# The programs (cmake/Layers.cmake): smarm's commands in app/smarm, the workbench's main().
# (its build folder is not build/app/smarm, which is the program)
add_subdirectory(smarm ${CMAKE_CURRENT_BINARY_DIR}/smarm-cli)
if(SMARM_BUILD_GUI)
  add_subdirectory(workbench)
endif()
