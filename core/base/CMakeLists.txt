# Text, units and files: what every layer uses.
smarm_layer(core/base SOURCES equation.cpp file_io.cpp)
