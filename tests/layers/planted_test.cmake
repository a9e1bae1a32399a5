# The layer check must fail on a wrong-way include: a copy of the tree with one planted
# (core/model, the plant, including the study layer's sweep), a Qt header planted in the
# core, and a file in no layer; each must be named in the check's report.
#   cmake -DSOURCE_DIR=… -DWORK=… -P tests/layers/planted_test.cmake
file(REMOVE_RECURSE ${WORK})
foreach(dir core ui app cmake)
  file(COPY ${SOURCE_DIR}/${dir} DESTINATION ${WORK})
endforeach()

function(check_fails what expected)
  execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${WORK} -P ${WORK}/cmake/CheckLayers.cmake
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(status EQUAL 0)
    message(FATAL_ERROR "the layer check passed with ${what}")
  endif()
  string(FIND "${out}${err}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the layer check failed with ${what} without naming it "
                        "(expected '${expected}'):\n${out}${err}")
  endif()
  message(STATUS "refused as it should be: ${what}")
endfunction()

# The untouched copy passes.
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${WORK} -P ${WORK}/cmake/CheckLayers.cmake
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the layer check fails on the tree as it is:\n${out}${err}")
endif()

set(plant ${WORK}/core/model/plant.hpp)
file(READ ${plant} original)
file(WRITE ${plant} "${original}\n#include \"core/study/sweep.hpp\"\n")
check_fails("core/model including core/study" "core/model/plant.hpp: #include \"core/study/sweep.hpp\": a wrong-way include")

file(WRITE ${plant} "${original}\n#include <QString>\n")
check_fails("a Qt header in core/model" "core/model/plant.hpp: #include <QString>: core/model may not include qt headers")
file(WRITE ${plant} "${original}")

set(view ${WORK}/ui/plots/plot_panel.hpp)
file(READ ${view} original)
file(WRITE ${view} "${original}\n#include \"ui/window/main_window.hpp\"\n")
check_fails("ui/plots including the window" "ui/plots/plot_panel.hpp: #include \"ui/window/main_window.hpp\": a wrong-way include")
file(WRITE ${view} "${original}")

file(WRITE ${WORK}/core/stray.cpp "int stray;\n")
check_fails("a file directly in core/" "core/stray.cpp: is in no layer")
file(REMOVE ${WORK}/core/stray.cpp)
file(REMOVE_RECURSE ${WORK})
