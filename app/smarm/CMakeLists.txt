# The headless tool. No Qt, no OpenSceneGraph, no OpenGL: figures come from the plug-in,
# loaded when asked for (core/io/figure_plugin.hpp).
add_executable(smarm smarm_main.cpp)
target_link_libraries(smarm PRIVATE smarm_core smarm_warnings CLI11::CLI11 ${CMAKE_DL_LIBS})
add_dependencies(smarm smarm_layer_check)
# Beside the plug-in, in the build tree as when installed.
set_target_properties(smarm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)
install(TARGETS smarm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(SMARM_BUILD_GUI)
  add_dependencies(smarm smarm_figures)
endif()
