# The desktop program: main() opens the window (ui/window), or renders it headless.
add_executable(smarm-workbench workbench_main.cpp)
target_link_libraries(smarm-workbench PRIVATE smarm_ui smarm_warnings)
add_dependencies(smarm-workbench smarm_layer_check)
set_target_properties(smarm-workbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)
install(TARGETS smarm-workbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
