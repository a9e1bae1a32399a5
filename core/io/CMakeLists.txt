# Files out and in: CSV logs, change logs, the figure plug-in's interface.
smarm_layer(core/io SOURCES changes.cpp csv.cpp figure_plugin.cpp session_file.cpp PRIVATE_LINK ${CMAKE_DL_LIBS})
# Where an installed smarm finds its figure plug-in, relative to itself.
file(RELATIVE_PATH SMARM_PLUGIN_RELDIR /prefix/${CMAKE_INSTALL_BINDIR}
     /prefix/${SMARM_PLUGIN_INSTALL_DIR})
set_property(SOURCE figure_plugin.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             SMARM_PLUGIN_RELDIR="${SMARM_PLUGIN_RELDIR}")
