# The window: layout and wiring of the parts below it, and the resources it shows.

# Every file of resources/icons, resources/help and resources/lessons is compiled in: a lesson
# dropped into resources/lessons/ reaches Help ▸ Lessons with no list to edit (the glob is
# checked again at every build).
file(GLOB SMARM_RESOURCE_FILES CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/resources
     ${PROJECT_SOURCE_DIR}/resources/icons/* ${PROJECT_SOURCE_DIR}/resources/help/*
     ${PROJECT_SOURCE_DIR}/resources/lessons/*)
set(SMARM_QRC_TEXT "<!DOCTYPE RCC><RCC version=\"1.0\">\n<qresource prefix=\"/\">\n")
foreach(file IN LISTS SMARM_RESOURCE_FILES)
  string(APPEND SMARM_QRC_TEXT
         "  <file alias=\"${file}\">${PROJECT_SOURCE_DIR}/resources/${file}</file>\n")
endforeach()
string(APPEND SMARM_QRC_TEXT "</qresource>\n</RCC>\n")
set(SMARM_QRC ${CMAKE_CURRENT_BINARY_DIR}/resources.qrc)
file(CONFIGURE OUTPUT ${SMARM_QRC} CONTENT "${SMARM_QRC_TEXT}")

smarm_layer(ui/window
  SOURCES bundled_resources.cpp compare_view.cpp error_box.cpp file_commands.cpp help_text.cpp
          history_scrubber.cpp lesson_runner.cpp main_window.cpp main_window_session.cpp
          main_window_rig.cpp menu_table.cpp number_box_keys.cpp pause_at_dialog.cpp presentation.cpp
          replay_view.cpp rig_control.cpp run_export.cpp run_readouts.cpp run_state.cpp run_toolbar.cpp settings_dock.cpp
          settings_requests.cpp widget_picture.cpp window_layout.cpp
          window_menus.cpp ${SMARM_QRC}
  PUBLIC_LINK Qt5::Widgets)
set_target_properties(smarm_window PROPERTIES AUTORCC ON)
