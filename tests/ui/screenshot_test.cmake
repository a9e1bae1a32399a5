# Runs `smarm-workbench --screenshot` under Xvfb and checks that it wrote a PNG of the
# window's size with a non-trivial picture in it.
get_filename_component(dir ${OUT} DIRECTORY)
# Settings of their own: a headless picture neither depends on the layout the last window left
# nor changes it. A screenshot at 1280x720 first: were its size remembered, the next one
# (without --size, on a 1600x1000 screen) would be 1280x720 too.
set(config ${dir}/screenshot-config)
file(REMOVE_RECURSE ${config})
set(ENV{XDG_CONFIG_HOME} ${config})
file(REMOVE ${OUT})
execute_process(
  COMMAND ${XVFB_RUN} -a -s "-noreset -screen 0 1600x1000x24" ${WORKBENCH} --preset paper-tracking
          --screenshot ${OUT} --at 1 --size 1280x720
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "smarm-workbench --screenshot --size 1280x720 exited with ${status}")
endif()
file(GLOB_RECURSE written ${config}/*.conf)
foreach(f ${written})
  file(STRINGS ${f} layout REGEX "^\\[layout\\]")
  if(layout)
    message(FATAL_ERROR "--screenshot saved the window's layout in ${f}")
  endif()
endforeach()
file(REMOVE ${OUT})
execute_process(
  COMMAND ${XVFB_RUN} -a -s "-noreset -screen 0 1600x1000x24" ${WORKBENCH} --preset paper-tracking
          --screenshot ${OUT} --at 90
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "smarm-workbench --screenshot exited with ${status}")
endif()
if(NOT EXISTS ${OUT})
  message(FATAL_ERROR "no screenshot written")
endif()
file(READ ${OUT} head LIMIT 24 HEX)
string(SUBSTRING "${head}" 0 16 magic)
if(NOT magic STREQUAL "89504e470d0a1a0a")
  message(FATAL_ERROR "not a PNG: ${magic}")
endif()
# Width and height from the IHDR chunk (bytes 16–23).
string(SUBSTRING "${head}" 32 8 w_hex)
string(SUBSTRING "${head}" 40 8 h_hex)
math(EXPR width "0x${w_hex}")
math(EXPR height "0x${h_hex}")
if(width LESS 1280 OR height LESS 800)
  message(FATAL_ERROR "screenshot is ${width}x${height}, expected at least 1280x800")
endif()
file(SIZE ${OUT} size)
if(size LESS 60000)
  message(FATAL_ERROR "screenshot is only ${size} bytes: the window looks empty")
endif()
message(STATUS "screenshot ${width}x${height}, ${size} bytes")

# A run that fails before --at gives no picture and a failure status, not an empty window.
set(failing ${dir}/failing-scenario.json)
file(WRITE ${failing} "{\"solver\": {\"max_steps\": 3}, \"reference\": {\"type\": \"sine\", \"offset_deg\": 30, \"amplitude_deg\": 15}}")
file(REMOVE ${OUT})
execute_process(
  COMMAND ${XVFB_RUN} -a -s "-noreset -screen 0 1600x1000x24" ${WORKBENCH} ${failing}
          --screenshot ${OUT} --at 30
  RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 3 OR EXISTS ${OUT})
  message(FATAL_ERROR "a failed run's screenshot: exit ${status} (want 3), file written: ${err}")
endif()
# At a projector's size and 200 % text, as a teacher's slide: a picture of the window's size.
file(REMOVE ${OUT})
execute_process(
  COMMAND ${XVFB_RUN} -a -s "-noreset -screen 0 1600x1000x24" ${WORKBENCH} --preset paper-tracking
          --screenshot ${OUT} --at 5 --size 1280x720 --text-size 200
  RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR NOT EXISTS ${OUT})
  message(FATAL_ERROR "--screenshot --text-size 200: exit ${status}: ${err}")
endif()
execute_process(
  COMMAND ${XVFB_RUN} -a -s "-noreset -screen 0 1600x1000x24" ${WORKBENCH} --preset paper-tracking
          --screenshot ${dir}/never.png --text-size 300
  RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 2 OR NOT err MATCHES "--text-size 300: expected a text size of 100" OR
   EXISTS ${dir}/never.png)
  message(FATAL_ERROR "--text-size 300: exit ${status}: ${err}")
endif()
# Numbers out of range are refused by name, before any window opens.
execute_process(COMMAND ${XVFB_RUN} -a -s "-noreset -screen 0 1600x1000x24" ${WORKBENCH} --quit-after 1e10
                RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 2 OR NOT err MATCHES "--quit-after 1e10")
  message(FATAL_ERROR "--quit-after 1e10: exit ${status}: ${err}")
endif()
