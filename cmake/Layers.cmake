# The layers of SMArm Workbench (docs/architecture.md): every folder of core/, ui/ and app/
# is one layer, and this table is the one place that says which other layers it may use.
# Each layer folder builds one library linked to exactly these; cmake/CheckLayers.cmake
# fails the build on an #include that points anywhere else (a wrong-way include), and on
# Qt or OpenSceneGraph headers where the table does not allow them.
#
# A row: "FOLDER : LAYERS IT MAY INCLUDE : EXTERNAL HEADERS IT MAY INCLUDE".
# External: qt (Qt and Qwt), osg (OpenSceneGraph and OpenGL), av (FFmpeg), sundials, eigen,
# md4c (the Markdown parser), ceres (Ceres Solver, the fit's optimiser), python (pybind11 and
# Python's C API: the Python module only, so that the core never needs Python).
set(SMARM_LAYER_TABLE
  # The core: no Qt, no OpenSceneGraph (the command line and CI use it alone).
  "core/base     : : "
  "core/model    : core/base : "
  "core/control  : core/base : "
  "core/solve    : core/base : sundials eigen"
  "core/scenario : core/base core/model core/control : "
  "core/sim      : core/base core/model core/control core/solve core/scenario : "
  "core/io       : core/base core/model core/control core/scenario core/sim : "
  "core/study    : core/base core/model core/control core/solve core/scenario core/sim core/io : "
  "core/lesson   : core/base core/model core/control core/scenario core/sim : md4c"
  "core/fit      : core/base core/model core/control core/scenario core/sim core/io : eigen ceres"
  "core/rig      : core/base core/model core/control core/solve core/scenario core/sim core/io : "
  # The workbench: each part over the core; the window over every part.
  "ui/plots      : core/* : qt"
  "ui/scene      : core/* : qt osg"
  "ui/widgets    : core/* : qt"
  "ui/media      : core/* : qt av"
  "ui/session    : core/* : qt"
  "ui/panels     : core/* ui/plots ui/widgets : qt"
  "ui/window     : core/* ui/plots ui/scene ui/widgets ui/media ui/session ui/panels : qt osg"
  # The programs: smarm has no Qt (ldd checks it); the workbench's main() uses the window.
  "app/smarm     : core/* : "
  "app/workbench : core/* ui/* : qt"
  # The Python module `smarm` (docs/python.md): the core's libraries, bound with pybind11.
  "python        : core/* : python")

# smarm_layer(FOLDER SOURCES file.cpp… [PUBLIC_LINK target…] [PRIVATE_LINK target…])
# builds the layer FOLDER (a row of the table) as the static library smarm_<name>
# (core/model → smarm_model), linked publicly to the libraries of the layers it may use, and
# built only after the layer check has passed.
function(smarm_layer folder)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC_LINK;PRIVATE_LINK" ${ARGN})
  set(uses "")
  set(found FALSE)
  foreach(row IN LISTS SMARM_LAYER_TABLE)
    string(REPLACE ":" ";" parts "${row}")
    list(GET parts 0 f)
    string(STRIP "${f}" f)
    if(f STREQUAL folder)
      list(GET parts 1 uses)
      separate_arguments(uses UNIX_COMMAND "${uses}")
      set(found TRUE)
    endif()
  endforeach()
  if(NOT found)
    message(FATAL_ERROR "smarm_layer: ${folder} is not a row of cmake/Layers.cmake")
  endif()
  set(deps "")
  foreach(u IN LISTS uses)
    if(u STREQUAL "core/*")
      list(APPEND deps smarm_core)
    elseif(u STREQUAL "ui/*")
      list(APPEND deps smarm_ui)
    else()
      get_filename_component(n "${u}" NAME)
      list(APPEND deps smarm_${n})
    endif()
  endforeach()
  get_filename_component(name "${folder}" NAME)
  add_library(smarm_${name} STATIC ${L_SOURCES})
  target_include_directories(smarm_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(smarm_${name} PUBLIC ${deps} ${L_PUBLIC_LINK}
                        PRIVATE smarm_warnings ${L_PRIVATE_LINK})
  # Linked into the figure plug-in (a shared module) as well as into the programs.
  set_target_properties(smarm_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(folder MATCHES "^ui/")
    set_target_properties(smarm_${name} PROPERTIES AUTOMOC ON)
  endif()
  add_dependencies(smarm_${name} smarm_layer_check)
endfunction()
