# The window's panels and dialogs: the Controls and Compare tabs, the lesson panel, export,
# Help ▸ Model, Rig ▸ Connect… (its port picker lists ports with QtSerialPort).
smarm_layer(ui/panels
  SOURCES compare_dock.cpp control_dock.cpp export_dialog.cpp lesson_document.cpp lesson_panel.cpp
          model_view.cpp fit_dialog.cpp rig_connect_dialog.cpp
  PUBLIC_LINK Qt5::Widgets Qt5::SerialPort)
