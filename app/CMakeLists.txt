add_executable(smarm smarm_main.cpp)
target_link_libraries(smarm PRIVATE smarm_core smarm_warnings CLI11::CLI11)

if(SMARM_BUILD_GUI)
  # Figures (--png/--svg/--pdf, replay) render with the workbench's plots, offscreen.
  target_link_libraries(smarm PRIVATE smarm_ui)
  target_compile_definitions(smarm PRIVATE SMARM_WITH_FIGURES)
  add_executable(smarm-workbench workbench_main.cpp)
  target_link_libraries(smarm-workbench PRIVATE smarm_ui smarm_warnings)
endif()
