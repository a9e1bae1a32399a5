# Recordings: the FFmpeg encoder, its thread, and the live recorder of the window.
smarm_layer(ui/media
  SOURCES background_encoder.cpp recorder.cpp video_encoder.cpp
  PUBLIC_LINK Qt5::Widgets
  PRIVATE_LINK PkgConfig::LIBAV)
