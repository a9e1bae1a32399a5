# The FMU's binary (docs/fmu.md): FMI 2.0's C functions over core/fmu, as a shared object that
# needs nothing beyond glibc: the core, the bundled CVODE (static), libstdc++ and libgcc are
# linked in, and only the fmi2* functions are exported (fmi2.map). `smarm fmu` zips it.
add_library(smarm_fmu_binary MODULE fmi2_functions.cpp)
target_link_libraries(smarm_fmu_binary PRIVATE smarm_fmu smarm_warnings)
set_target_properties(smarm_fmu_binary PROPERTIES
  OUTPUT_NAME smarm_arm
  PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fmi2.map)
# --gc-sections drops what no fmi2* function reaches, libstdc++'s std::random_device among
# it (pulled in by its copy-on-write strings, it calls arc4random, glibc 2.36): the binary
# then needs glibc 2.35 and loads on Ubuntu 22.04 (docs/fmu.md, "The binary"; a test holds it).
target_link_options(smarm_fmu_binary PRIVATE -static-libstdc++ -static-libgcc
                    -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/fmi2.map -Wl,-z,defs
                    -Wl,--gc-sections)
add_dependencies(smarm_fmu_binary smarm_layer_check)
# Beside the figure plug-in, where `smarm fmu` looks for it (app/smarm/fmu_command.cpp).
install(TARGETS smarm_fmu_binary LIBRARY DESTINATION ${SMARM_PLUGIN_INSTALL_DIR})
