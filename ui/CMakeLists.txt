# The workbench's widgets: plots (Qwt), the 3D view (OpenSceneGraph), the controls, the
# parameter editor, the simulation thread.
add_library(smarm_ui STATIC
  arm_view.cpp
  figure.cpp
  control_dock.cpp
  labeled_slider.cpp
  main_window.cpp
  parameter_editor.cpp
  plot_panel.cpp
  signal_editor.cpp
  simulation_worker.cpp
  ${PROJECT_SOURCE_DIR}/resources/resources.qrc)
set_target_properties(smarm_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(smarm_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(smarm_ui SYSTEM PUBLIC ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_link_libraries(smarm_ui
  PUBLIC smarm_core Qt5::Widgets Qt5::Gui Qt5::Svg Qwt::Qwt ${OPENSCENEGRAPH_LIBRARIES} OpenGL::GL
  PRIVATE smarm_warnings)
