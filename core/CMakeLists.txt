# The simulation core: plant, controllers, signals, simulator, scenario I/O. No Qt.

# resources/presets/*.json become string literals in the library, regenerated whenever a
# preset file changes.
file(GLOB SMARM_PRESET_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/presets/*.json)
set(SMARM_PRESETS_CPP ${CMAKE_CURRENT_BINARY_DIR}/presets_data.cpp)
add_custom_command(
  OUTPUT ${SMARM_PRESETS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${SMARM_PRESETS_CPP} "-DINPUTS=${SMARM_PRESET_FILES}"
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedPresets.cmake
  DEPENDS ${SMARM_PRESET_FILES} ${PROJECT_SOURCE_DIR}/cmake/EmbedPresets.cmake
  COMMENT "Embedding scenario presets"
  VERBATIM)

add_library(smarm_core STATIC
  adaptive_controller.cpp
  controller.cpp
  compare.cpp
  controller_registry.cpp
  changes.cpp
  csv.cpp
  lesson.cpp
  figure_plugin.cpp
  file_io.cpp
  cvode_integrator.cpp
  metrics.cpp
  paper.cpp
  parameters.cpp
  phase.cpp
  pid_controller.cpp
  plant.cpp
  presets.cpp
  run_history.cpp
  run_summary.cpp
  scenario.cpp
  scenario_document.cpp
  signal.cpp
  simulator.cpp
  sliding_mode_controller.cpp
  sundials_kernels.cpp
  sweep.cpp
  thermal.cpp
  ${SMARM_PRESETS_CPP})
target_include_directories(smarm_core PUBLIC ${PROJECT_SOURCE_DIR})
# The kernels compute CVODE's numbers bit for bit as the library does (core/sundials_kernels.hpp):
# no a·x + y fused into one rounding.
set_source_files_properties(sundials_kernels.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# Linked into the figure plug-in (a shared module) as well as into the programs.
set_target_properties(smarm_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(smarm_core
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE smarm_warnings SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
          Eigen3::Eigen ${CMAKE_DL_LIBS})
# The version and the git revision, as a header regenerated at every build (smarm_version.hpp).
set(SMARM_VERSION_HEADER ${PROJECT_BINARY_DIR}/generated/smarm_version.hpp)
add_custom_target(smarm_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${SMARM_VERSION_HEADER}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/VersionHeader.cmake
  BYPRODUCTS ${SMARM_VERSION_HEADER}
  COMMENT "Version header"
  VERBATIM)
add_dependencies(smarm_core smarm_version_header)
# Where an installed smarm finds its figure plug-in, relative to itself.
file(RELATIVE_PATH SMARM_PLUGIN_RELDIR /prefix/${CMAKE_INSTALL_BINDIR}
     /prefix/${SMARM_PLUGIN_INSTALL_DIR})
set_property(SOURCE figure_plugin.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             SMARM_PLUGIN_RELDIR="${SMARM_PLUGIN_RELDIR}")
target_include_directories(smarm_core PUBLIC ${PROJECT_BINARY_DIR}/generated)
