# The workbench in two layers (docs/architecture.md):
#   smarm_plots: the plots and figures (Qt Widgets, Qwt, Svg); no OpenSceneGraph, no OpenGL.
#   smarm_ui:    the window: the 3D view (OpenSceneGraph), the controls, the parameter
#                editor, the simulation thread, on top of smarm_plots.
# smarm_figures is the plug-in `smarm` loads for --png/--svg/--pdf (core/figure_plugin.hpp);
# it sits beside the executables so that they find it in the build tree as when installed.
add_library(smarm_plots STATIC
  figure.cpp
  hysteresis_figure.cpp
  plot_panel.cpp
  pop_out_window.cpp
  plot_specs.cpp)
set_target_properties(smarm_plots PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_include_directories(smarm_plots PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(smarm_plots
  PUBLIC smarm_core Qt5::Widgets Qt5::Gui Qt5::Svg Qwt::Qwt
  PRIVATE smarm_warnings)

add_library(smarm_figures MODULE figure_plugin.cpp)
target_link_libraries(smarm_figures PRIVATE smarm_plots smarm_warnings)
set_target_properties(smarm_figures PROPERTIES
  PREFIX "lib" OUTPUT_NAME smarm_figures
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app
  CXX_VISIBILITY_PRESET hidden)
install(TARGETS smarm_figures LIBRARY DESTINATION ${SMARM_PLUGIN_INSTALL_DIR})

add_library(smarm_ui STATIC
  arm_view.cpp
  background_encoder.cpp
  compare_dock.cpp
  control_dock.cpp
  controller_editor.cpp
  export_dialog.cpp
  labeled_slider.cpp
  lesson_panel.cpp
  main_window.cpp
  parameter_editor.cpp
  pinned_runs.cpp
  recorder.cpp
  replay.cpp
  scenario_file.cpp
  settings_undo.cpp
  signal_editor.cpp
  simulation_worker.cpp
  video_encoder.cpp
  ${PROJECT_SOURCE_DIR}/resources/resources.qrc)
set_target_properties(smarm_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(smarm_ui SYSTEM PUBLIC ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_link_libraries(smarm_ui
  PUBLIC smarm_plots ${OPENSCENEGRAPH_LIBRARIES} OpenGL::GL
  PRIVATE smarm_warnings PkgConfig::LIBAV)
