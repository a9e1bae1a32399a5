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
  csv.cpp
  figure_plugin.cpp
  file_io.cpp
  cvode_integrator.cpp
  metrics.cpp
  paper.cpp
  parameters.cpp
  phase.cpp
  plant.cpp
  presets.cpp
  run_summary.cpp
  scenario.cpp
  scenario_document.cpp
  signal.cpp
  simulator.cpp
  sweep.cpp
  thermal.cpp
  ${SMARM_PRESETS_CPP})
target_include_directories(smarm_core PUBLIC ${PROJECT_SOURCE_DIR})
# Linked into the figure plug-in (a shared module) as well as into the programs.
set_target_properties(smarm_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(smarm_core
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE smarm_warnings SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
          SUNDIALS::sunlinsoldense ${CMAKE_DL_LIBS})
target_compile_definitions(smarm_core PUBLIC SMARM_VERSION="${PROJECT_VERSION}")
