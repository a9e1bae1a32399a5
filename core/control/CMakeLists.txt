# The controllers, their registry and the reference signals (docs/model.md §4–5).
smarm_layer(core/control
  SOURCES adaptive_controller.cpp control_law.cpp controller.cpp controller_registry.cpp
          pid_controller.cpp signal.cpp sliding_mode_controller.cpp)
