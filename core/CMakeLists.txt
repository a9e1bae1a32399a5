# The simulation core, no Qt: a library per layer (cmake/Layers.cmake, docs/architecture.md),
# and smarm_core, all of them, for the programs and the tests.
foreach(layer base model control solve scenario sim io study lesson fit rig)
  add_subdirectory(${layer})
endforeach()

add_library(smarm_core INTERFACE)
target_link_libraries(smarm_core INTERFACE smarm_base smarm_model smarm_control smarm_solve
                      smarm_scenario smarm_sim smarm_io smarm_study smarm_lesson smarm_fit
                      smarm_rig)

# The version and the git revision, as a header regenerated at every build (smarm_version.hpp).
set(SMARM_VERSION_HEADER ${PROJECT_BINARY_DIR}/generated/smarm_version.hpp)
add_custom_target(smarm_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${SMARM_VERSION_HEADER}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/VersionHeader.cmake
  BYPRODUCTS ${SMARM_VERSION_HEADER}
  COMMENT "Version header"
  VERBATIM)
add_dependencies(smarm_core smarm_version_header)
target_include_directories(smarm_core INTERFACE ${PROJECT_BINARY_DIR}/generated)
