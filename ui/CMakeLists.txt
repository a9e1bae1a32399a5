# The workbench: a library per layer (cmake/Layers.cmake, docs/architecture.md), the window
# over all of them, and smarm_ui, the window with everything under it.
foreach(layer plots scene widgets media session panels window)
  add_subdirectory(${layer})
endforeach()

add_library(smarm_ui INTERFACE)
target_link_libraries(smarm_ui INTERFACE smarm_window)
