# The window's panels and dialogs: the Controls and Compare tabs, the lesson panel, export,
# Help ▸ Model.
smarm_layer(ui/panels
  SOURCES compare_dock.cpp control_dock.cpp export_dialog.cpp lesson_document.cpp lesson_panel.cpp
          model_view.cpp fit_dialog.cpp
  PUBLIC_LINK Qt5::Widgets)
