# Records 3 s of video headless (`smarm-workbench --record`) in each format and checks the
# files with ffprobe: the codec, the frame count (15 s simulated at 5 s per second of video
# and 10 fps is 30 frames), the size, and that the picture moves. Then the refusals: an
# unknown format, --to before --from, a missing folder, a run that fails; none leaves a file
# or a temporary.
set(xvfb ${XVFB_RUN} -a -s "-noreset -screen 0 1600x1000x24")
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})

function(probe file entry out)
  execute_process(COMMAND ${FFPROBE} -v error -count_frames -select_streams v:0 -show_entries
                          stream=${entry} -of default=noprint_wrappers=1:nokey=1 ${file}
                  OUTPUT_VARIABLE value OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "ffprobe ${file} failed (${status})")
  endif()
  set(${out} "${value}" PARENT_SCOPE)
endfunction()

foreach(case "mp4;h264;window" "webm;vp9;plots" "gif;gif;scene")
  list(GET case 0 ext)
  list(GET case 1 codec)
  list(GET case 2 part)
  set(out ${DIR}/demo.${ext})
  execute_process(
    COMMAND ${xvfb} ${WORKBENCH} --preset paper-tracking --record ${out} --record-part ${part}
            --from 0 --to 15 --fps 10 --speed 5
    RESULT_VARIABLE status ERROR_VARIABLE err)
  if(NOT status EQUAL 0 OR NOT EXISTS ${out})
    message(FATAL_ERROR "--record ${out}: exit ${status}: ${err}")
  endif()
  probe(${out} codec_name got_codec)
  probe(${out} nb_read_frames frames)
  probe(${out} width width)
  probe(${out} height height)
  if(NOT got_codec STREQUAL codec)
    message(FATAL_ERROR "${out}: codec ${got_codec}, expected ${codec}")
  endif()
  if(NOT frames EQUAL 30)
    message(FATAL_ERROR "${out}: ${frames} frames, expected 30 (15 s at 5x, 10 fps)")
  endif()
  if(part STREQUAL "window" AND (width LESS 1280 OR height LESS 800))
    message(FATAL_ERROR "${out}: the window recorded at ${width}x${height}")
  endif()
  if(width LESS 300 OR height LESS 300)
    message(FATAL_ERROR "${out}: ${part} recorded at only ${width}x${height}")
  endif()
  if(NOT ext STREQUAL "gif")
    math(EXPR odd "${width} % 2 + ${height} % 2")
    if(NOT odd EQUAL 0)
      message(FATAL_ERROR "${out}: ${width}x${height} is not even (4:2:0)")
    endif()
  endif()
  # The first and last frames differ: the arm moved and the plots grew.
  foreach(n 0 29)
    execute_process(COMMAND ${FFMPEG} -v error -y -i ${out} -vf "select=eq(n\\,${n})" -vframes 1
                            -f rawvideo -pix_fmt rgb24 ${DIR}/frame${n}.rgb
                    RESULT_VARIABLE status)
    if(NOT status EQUAL 0)
      message(FATAL_ERROR "cannot decode frame ${n} of ${out}")
    endif()
    file(SHA256 ${DIR}/frame${n}.rgb hash${n})
  endforeach()
  if(hash0 STREQUAL hash29)
    message(FATAL_ERROR "${out}: the first and last frames are the same picture")
  endif()
  message(STATUS "${out}: ${got_codec}, ${frames} frames, ${width}x${height}")
endforeach()

# --size: the window at a projector's size, whatever the screen.
set(out ${DIR}/projector.mp4)
execute_process(
  COMMAND ${xvfb} ${WORKBENCH} --preset paper-tracking --record ${out} --to 2 --fps 5
          --speed 2 --size 1280x720
  RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "--record --size 1280x720: exit ${status}: ${err}")
endif()
probe(${out} width width)
probe(${out} height height)
if(NOT width EQUAL 1280 OR NOT height EQUAL 720)
  message(FATAL_ERROR "--record --size 1280x720 recorded ${width}x${height}")
endif()

# Refusals: exit 2 (or 3 for a run that fails), the reason named, nothing written.
set(failing ${DIR}/failing-scenario.json)
file(WRITE ${failing} "{\"solver\": {\"max_steps\": 3}, \"reference\": {\"type\": \"sine\", \"offset_deg\": 30, \"amplitude_deg\": 15}}")
foreach(case "2;\\.avi;--record;${DIR}/bad.avi"
             "2;must be after --from;--record;${DIR}/bad.mp4;--from;10;--to;5"
             "2;no folder;--record;${DIR}/missing/bad.mp4"
             "2;--fps 500;--record;${DIR}/bad.mp4;--fps;500"
             "2;--record-part desk;--record;${DIR}/bad.mp4;--record-part;desk"
             "2;--size 12x3: expected WIDTHxHEIGHT;--record;${DIR}/bad.mp4;--size;12x3"
             "2;--size big: expected WIDTHxHEIGHT;--screenshot;${DIR}/bad.png;--size;big"
             "3;at t = ;${failing};--record;${DIR}/bad.mp4;--to;30")
  list(POP_FRONT case want pattern)
  execute_process(COMMAND ${xvfb} ${WORKBENCH} ${case} RESULT_VARIABLE status ERROR_VARIABLE err)
  if(NOT status EQUAL want OR NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "${case}: exit ${status} (want ${want}), message: ${err}")
  endif()
endforeach()
file(GLOB left ${DIR}/bad* ${DIR}/.bad* ${DIR}/.demo*)
if(left)
  message(FATAL_ERROR "refused recordings left files: ${left}")
endif()
