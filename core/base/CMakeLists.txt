# Text, units and files: what every layer uses.
smarm_layer(core/base SOURCES file_io.cpp)
