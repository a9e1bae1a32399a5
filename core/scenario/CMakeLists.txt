# Scenarios: parsing, validation, presets, the command line's documents.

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

smarm_layer(core/scenario
  SOURCES presets.cpp scenario.cpp scenario_document.cpp scenario_error.cpp
          strict_reader.cpp ${SMARM_PRESETS_CPP}
  PUBLIC_LINK nlohmann_json::nlohmann_json)
