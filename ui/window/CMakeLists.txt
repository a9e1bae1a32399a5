# The window: layout and wiring of the parts below it, and the resources it shows.
smarm_layer(ui/window
  SOURCES bundled_resources.cpp compare_view.cpp error_box.cpp file_commands.cpp help_text.cpp
          history_scrubber.cpp lesson_runner.cpp main_window.cpp menu_table.cpp
          number_box_keys.cpp replay_view.cpp run_export.cpp run_readouts.cpp run_toolbar.cpp
          settings_dock.cpp widget_picture.cpp window_menus.cpp
          ${PROJECT_SOURCE_DIR}/resources/resources.qrc
  PUBLIC_LINK Qt5::Widgets)
set_target_properties(smarm_window PROPERTIES AUTORCC ON)
