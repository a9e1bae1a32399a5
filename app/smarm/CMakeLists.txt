# The headless tool. No Qt, no OpenSceneGraph, no OpenGL: figures come from the plug-in,
# loaded when asked for (core/io/figure_plugin.hpp).
#
# Its commands, each a function of its own (NAME_command.hpp) over the option groups they
# share, are a library, so that tests can call a command without the binary.
add_library(smarm_commands STATIC
  compare_command.cpp
  figure_options.cpp
  fit_command.cpp
  figure_outputs.cpp
  merge_command.cpp
  option_values.cpp
  output_file.cpp
  paper_command.cpp
  presets_command.cpp
  progress.cpp
  replay_command.cpp
  rig_command.cpp
  rig_sim_command.cpp
  run_command.cpp
  scenario_options.cpp
  signals.cpp
  sweep_command.cpp
  verify_options.cpp)
target_link_libraries(smarm_commands PUBLIC smarm_core CLI11::CLI11 PRIVATE smarm_warnings)
add_dependencies(smarm_commands smarm_layer_check smarm_version_header)
# main() and the dispatch, nothing else.
add_executable(smarm smarm_main.cpp)
target_link_libraries(smarm PRIVATE smarm_commands smarm_warnings ${CMAKE_DL_LIBS})
add_dependencies(smarm smarm_layer_check)
# Beside the plug-in, in the build tree as when installed.
set_target_properties(smarm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)
install(TARGETS smarm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(SMARM_BUILD_GUI)
  add_dependencies(smarm smarm_figures)
endif()
