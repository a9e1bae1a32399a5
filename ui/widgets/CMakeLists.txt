# Editors of one thing each: a labelled slider, a signal, a controller, the plant's parameters.
smarm_layer(ui/widgets
  SOURCES controller_editor.cpp labeled_slider.cpp parameter_editor.cpp signal_editor.cpp
          eliding_status_bar.cpp relative_font.cpp spacing_accents.cpp wheel_guard.cpp
  PUBLIC_LINK Qt5::Widgets)
