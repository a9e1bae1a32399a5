# Recordings: the FFmpeg encoder, its thread, the live recorder, and the window's Record.
smarm_layer(ui/media
  SOURCES background_encoder.cpp recorder.cpp recording_control.cpp video_encoder.cpp
  PUBLIC_LINK Qt5::Widgets
  PRIVATE_LINK PkgConfig::LIBAV)
