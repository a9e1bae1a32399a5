include(GoogleTest)

# Labels: each test has the label of its part (core, cli, session, plots, ui, layers,
# cluster, packaging, python, fmu), and a test that takes more than about 5 s on a 2-core machine also
# has the label slow, so that `ctest -LE slow` gives the quick run (under a minute) and
# plain ctest everything. The label is given where the test is declared: in LABELS for
# add_test, in SLOW of smarm_window_suite for a window test function, and in SLOW of
# smarm_gtest_suite for a GoogleTest case.

# smarm_gtest_suite(TARGET LABEL label [SLOW Suite.Case…] [PROPERTIES …]): the cases of a
# GoogleTest executable as ctests (gtest_discover_tests) with the label, the SLOW ones with
# the label slow too (set after the discovered tests are read: gtest_discover_tests cannot
# give a list-valued property). A SLOW name that is no longer a case shows as a failing test,
# NAME_IS_NOT_A_TEST.
function(smarm_gtest_suite target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "LABEL" "SLOW;PROPERTIES")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${arg_LABEL} ${arg_PROPERTIES})
  if(arg_SLOW)
    set(text "")
    foreach(name IN LISTS arg_SLOW)
      string(APPEND text
        "list(FIND ${target}_TESTS [==[${name}]==] found)\n"
        "if(found EQUAL -1)\n"
        "  add_test([==[${name}_IS_NOT_A_TEST]==] [==[${name}_IS_NOT_A_TEST]==])\n"
        "else()\n"
        "  set_tests_properties([==[${name}]==] PROPERTIES LABELS [==[${arg_LABEL};slow]==])\n"
        "endif()\n")
    endforeach()
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${target}_slow.cmake "${text}")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
                 ${CMAKE_CURRENT_BINARY_DIR}/${target}_slow.cmake)
  endif()
endfunction()

add_executable(smarm_core_tests
  core/convergence_test.cpp
  core/changes_test.cpp
  core/chunking_test.cpp
  core/compare_test.cpp
  core/json_text_test.cpp
  core/compare_colours_test.cpp
  core/lesson_test.cpp
  core/lesson_expectation_test.cpp
  core/lesson_safety_test.cpp
  core/lesson_property_test.cpp
  core/controller_registry_test.cpp
  core/control_law_test.cpp
  core/csv_test.cpp
  core/cvode_integrator_test.cpp
  core/jacobian_test.cpp
  core/file_io_test.cpp
  core/fit_test.cpp
  core/fit_intervals_test.cpp
  core/model_equations_test.cpp
  core/paper_captions_test.cpp
  core/paper_figures_test.cpp
  core/parameters_test.cpp
  core/phase_test.cpp
  core/pid_controller_test.cpp
  core/sliding_mode_controller_test.cpp
  core/plant_test.cpp
  core/plant_quantities_test.cpp
  core/property_test.cpp
  core/quantile_table_test.cpp
  core/scenario_document_test.cpp
  core/run_history_test.cpp
  core/sampled_phase_memory_test.cpp
  core/scenario_test.cpp
  core/session_file_test.cpp
  core/scenario_fields_test.cpp
  core/strict_reader_test.cpp
  core/signal_test.cpp
  core/signal_corners_test.cpp
  core/simulator_test.cpp
  core/sliding_regimes_test.cpp
  core/sweep_test.cpp
  core/sweep_plan_test.cpp
  core/sweep_shard_test.cpp
  core/run_summary_test.cpp
  core/sundials_kernels_test.cpp
  core/thermal_test.cpp
  core/transformation_temperatures_test.cpp
  core/verify_test.cpp
  core/grazing_watch_test.cpp
  core/sweep_map_test.cpp
  core/fuzz_regressions_test.cpp
  fuzz/fuzz_entries.cpp)
target_link_libraries(smarm_core_tests PRIVATE smarm_core smarm_warnings GTest::gtest_main
                      SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense)
target_compile_definitions(smarm_core_tests PRIVATE
  SMARM_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz"
  SMARM_PRESETS_DIR="${PROJECT_SOURCE_DIR}/resources/presets"
  SMARM_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
  SMARM_LESSONS_DIR="${PROJECT_SOURCE_DIR}/resources/lessons")
# SLOW: --verify on the paper's runs and the issue's cells, five runs of 150–240 s each;
# the fit's coverage, twenty fits.
# GCC 12's -Wmaybe-uninitialized misfires inside libstdc++'s <regex> under -O2 with the
# sanitizers (a std::function in its automaton's states); the test's own code is clean.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(core/model_equations_test.cpp PROPERTIES COMPILE_OPTIONS
                              -Wno-maybe-uninitialized)
endif()
smarm_gtest_suite(smarm_core_tests LABEL core SLOW
                  VerifySlow.TheTwoCellsAHairDecidesAreSensitive
                  VerifySlow.ThePaperRunsSpreadLittleAndTheStressRuleRunIsRobust
                  VerifySlow.TheRegimesThatDoNotConvergeAreFlagged
                  VerifySlow.ASweepsVerdictsAreTheSameTwiceAndTheSingleRunsOnes
                  FitSlow.IntervalsCoverTheTruthInEighteenOfTwentyRepeats)

add_executable(smarm_cli_tests cli/cli_test.cpp cli/fit_cli_test.cpp cli/messages_test.cpp cli/robustness_test.cpp
                               cli/shard_cli_test.cpp cli/verify_cli_test.cpp)
target_link_libraries(smarm_cli_tests PRIVATE smarm_core smarm_warnings GTest::gtest_main)
target_compile_definitions(smarm_cli_tests PRIVATE SMARM_CLI="$<TARGET_FILE:smarm>")
add_dependencies(smarm_cli_tests smarm)
if(SMARM_BUILD_GUI)
  target_compile_definitions(smarm_cli_tests PRIVATE SMARM_CLI_HAS_FIGURES)
endif()
# SLOW: a million samples (1000 s at 1 kHz) streamed to a CSV while the memory is watched:
# 5 s alone, 7 s beside the other tests.
smarm_gtest_suite(smarm_cli_tests LABEL cli SLOW CliTest.ALongRunStreamsToItsCsvInConstantMemory)

# The FMU of `smarm fmu` (docs/fmu.md), loaded as an FMI tool loads it.
if(SMARM_FMU)
  add_subdirectory(fmu)
endif()

# smarm's commands as functions (app/smarm), and the values of their options.
add_executable(smarm_command_tests cli/commands_test.cpp cli/option_values_test.cpp)
target_link_libraries(smarm_command_tests PRIVATE smarm_commands smarm_warnings GTest::gtest_main)
smarm_gtest_suite(smarm_command_tests LABEL cli)

# The layers (cmake/Layers.cmake): every include follows them, and the check refuses a
# planted wrong-way include.
add_test(NAME layers.includes
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake)
add_test(NAME layers.planted_wrong_way
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/layers-planted -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/planted_test.cmake)
set_tests_properties(layers.includes layers.planted_wrong_way PROPERTIES LABELS layers)

# A sweep as a Slurm job array on a real one-node Slurm (packaging/slurm/sweep.sbatch),
# merged and compared with the unsharded sweep; skipped (77) only where Slurm cannot start.
add_test(NAME cluster.slurm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_test.sh $<TARGET_FILE:smarm>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cluster.slurm PROPERTIES LABELS "cluster;slow" TIMEOUT 300 SKIP_RETURN_CODE 77
                     RESOURCE_LOCK slurm)
# The job script without Slurm: run by bash with the environment of an array's tasks, for
# the whole array, one task rerun alone, a stepped array and a list.
add_test(NAME cluster.sbatch_script
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/sbatch_script_test.sh
                 $<TARGET_FILE:smarm> ${PROJECT_SOURCE_DIR})
set_tests_properties(cluster.sbatch_script PROPERTIES LABELS cluster TIMEOUT 120)

if(SMARM_BUILD_GUI)
  # What the plots compute without drawing (HistorySeries): no X server, no QApplication.
  add_executable(smarm_plots_tests ui/axis_fit_test.cpp ui/history_series_test.cpp
                                   ui/pop_out_geometry_test.cpp ui/tick_fit_test.cpp)
  target_link_libraries(smarm_plots_tests PRIVATE smarm_plots smarm_warnings GTest::gtest_main)
  smarm_gtest_suite(smarm_plots_tests LABEL plots PROPERTIES ENVIRONMENT QT_QPA_PLATFORM=offscreen)

  # The window needs an X server for OpenGL; xvfb-run starts one (Mesa renders in software).
  # Always with Xvfb's -noreset: a server that resets when its last client leaves signals
  # xvfb-run (SIGUSR1) again, and when that lands while xvfb-run cleans up, dash's trap
  # loses the status of its rm: xvfb-run then exits 5 ("problem while cleaning up temporary
  # directory") instead of with the program's status, and leaves its Xvfb running. Only a
  # program that failed is hit (the status the trap restores is the program's), which
  # screenshot_test.cmake and record_test.cmake expect of some runs.
  find_program(XVFB_RUN xvfb-run REQUIRED)
  # smarm_window_suite(SUITE TARGET SOURCE [SLOW FUNCTION…]): a QtTest suite of the window,
  # its own executable (with the shared set-ups of ui/window_fixture.hpp), and each of its
  # test functions a ctest of its own, ui.SUITE.FUNCTION, run alone under its own X server:
  #   ctest -R 'ui\.workbench\.resetRestoresTheInitialState$'
  # The functions are listed after each build (QtTest's -functions, offscreen, by
  # ui/discover_window_tests.cmake), so a new one needs no edit here. SLOW names the
  # functions that take more than about 5 s (label slow: ctest -LE slow leaves them out);
  # a name that is not a function fails the build.
  # They run in parallel (ctest -j2: the 69 take 55 s, against 95 s one at a time): each
  # starts looking for a free display at a number of its own (xvfb-run -n N -a, N = 1000 +
  # 100 × the suite's place + the function's), so two started at once do not try the same
  # one (xvfb-run -a still steps over a display in use, and retries when its server could
  # not take one); and each process keeps its settings in a folder of its own
  # (SMARM_WINDOW_TEST_MAIN), so that one test's presentation or Run past the end does not
  # reach another's window.
  add_library(smarm_window_fixture STATIC ui/window_fixture.cpp)
  target_link_libraries(smarm_window_fixture PUBLIC smarm_ui Qt5::Test PRIVATE smarm_warnings)
  set_property(GLOBAL PROPERTY SMARM_WINDOW_SUITES 0)
  function(smarm_window_suite suite target source)
    cmake_parse_arguments(PARSE_ARGV 3 arg "" "" "SLOW")
    add_executable(${target} ${source})
    set_target_properties(${target} PROPERTIES AUTOMOC ON)
    target_link_libraries(${target} PRIVATE smarm_window_fixture smarm_warnings)
    get_property(place GLOBAL PROPERTY SMARM_WINDOW_SUITES)
    math(EXPR next "${place} + 1")
    set_property(GLOBAL PROPERTY SMARM_WINDOW_SUITES ${next})
    math(EXPR server_base "1000 + 100 * ${place}")
    set(ctest_file ${CMAKE_CURRENT_BINARY_DIR}/${target}_tests.cmake)
    string(REPLACE ";" "," slow "${arg_SLOW}")
    add_custom_command(TARGET ${target} POST_BUILD
      COMMAND ${CMAKE_COMMAND} -DTEST_EXECUTABLE=$<TARGET_FILE:${target}>
              -DCTEST_FILE=${ctest_file} -DPREFIX=ui.${suite}. -DXVFB_RUN=${XVFB_RUN}
              -DSCREEN=1600x1000x24 -DSERVER_BASE=${server_base} -DLABELS=ui -DSLOW=${slow}
              -DTIMEOUT=180 -DWORKING_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/ui/discover_window_tests.cmake
      COMMENT "Listing the test functions of ${target}"
      VERBATIM)
    # An edit of the script relinks, and so lists again.
    set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS
                 ${CMAKE_CURRENT_SOURCE_DIR}/ui/discover_window_tests.cmake)
    # ctest reads the list written at the last build (or says the suite is not built).
    set(include_file ${CMAKE_CURRENT_BINARY_DIR}/${target}_include.cmake)
    file(WRITE ${include_file}
         "if(EXISTS \"${ctest_file}\")\n"
         "  include(\"${ctest_file}\")\n"
         "else()\n"
         "  add_test(${target}_NOT_BUILT ${target}_NOT_BUILT)\n"
         "endif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${include_file})
  endfunction()
  # Undo over every scenario field: QObjects without a window, so no X server.
  add_executable(smarm_settings_undo_tests ui/settings_undo_test.cpp)
  target_link_libraries(smarm_settings_undo_tests PRIVATE smarm_session smarm_warnings GTest::gtest)
  smarm_gtest_suite(smarm_settings_undo_tests LABEL ui
                    PROPERTIES ENVIRONMENT QT_QPA_PLATFORM=offscreen)
  # The lesson files are all in the window's resources, as they are on disk: no window.
  add_executable(smarm_resources_tests ui/bundled_lessons_test.cpp)
  target_link_libraries(smarm_resources_tests PRIVATE smarm_ui smarm_warnings GTest::gtest_main)
  target_compile_definitions(smarm_resources_tests PRIVATE
    SMARM_LESSONS_DIR="${PROJECT_SOURCE_DIR}/resources/lessons")
  smarm_gtest_suite(smarm_resources_tests LABEL ui PROPERTIES ENVIRONMENT QT_QPA_PLATFORM=offscreen)
  # The parts of a session that need no window (and no X server).
  add_executable(smarm_session_tests ui/change_log_test.cpp)
  target_link_libraries(smarm_session_tests PRIVATE smarm_session smarm_warnings GTest::gtest_main)
  smarm_gtest_suite(smarm_session_tests LABEL session)

  # SLOW (the times beside the other tests, ctest -j2): 660 000 samples at 1 kHz run, thinned,
  # checked against the core's and exported (8 s), the same for two controllers in Compare
  # mode (11 s); sixteen resets of a running window, each waited out (5 s); each built-in
  # lesson clicked through to its end (13 s); four recordings of each part from the window
  # (8 s).
  smarm_window_suite(workbench smarm_ui_tests ui/workbench_test.cpp
                     SLOW aLongRunKeepsItsExtremesAndExportsOnlyWholeSamples
                          resetWhileRunningKeepsTheNewRunsFirstSamples)
  smarm_window_suite(compare_mode smarm_ui_compare_tests ui/compare_mode_test.cpp
                     SLOW aLongCompareRunExportsRowsOfOneTime)
  smarm_window_suite(compare_colours smarm_ui_compare_colours_tests ui/compare_colours_test.cpp)
  # The paper's figures as drawn by `smarm paper` (the binary and its plug-in).
  smarm_window_suite(paper_figures smarm_ui_paper_tests ui/paper_figures_test.cpp)
  target_compile_definitions(smarm_ui_paper_tests PRIVATE SMARM_CLI="$<TARGET_FILE:smarm>")
  add_dependencies(smarm_ui_paper_tests smarm smarm_figures)
  smarm_window_suite(controls_truth smarm_ui_controls_tests ui/controls_truth_test.cpp
                     SLOW everyBuiltInLessonRunsToItsEnd)
  smarm_window_suite(controls_input smarm_ui_input_tests ui/controls_input_test.cpp)
  smarm_window_suite(presentation smarm_ui_presentation_tests ui/presentation_test.cpp)
  # Text and line size at 1280×720: the layout reflows, every text scales, nothing covers.
  smarm_window_suite(text_size smarm_ui_text_size_tests ui/text_size_test.cpp)
  # Each built-in lesson walked in the window, its claims checked at each step (12 s).
  smarm_window_suite(lessons smarm_ui_lesson_tests ui/lesson_window_test.cpp
                     SLOW everyBuiltInClaimHoldsInTheWindow)
  smarm_window_suite(sessions smarm_ui_sessions_tests ui/sessions_test.cpp)
  find_program(FFPROBE ffprobe REQUIRED)
  smarm_window_suite(recording smarm_ui_recording_tests ui/recording_test.cpp
                     SLOW recordingFromTheWindowAndStoppingItKeepsTheWindowAlive)
  target_compile_definitions(smarm_ui_recording_tests PRIVATE SMARM_FFPROBE="${FFPROBE}")
  smarm_window_suite(model_view smarm_ui_model_view_tests ui/model_view_test.cpp)
  # File ▸ Fit to a log… (issue 26): a fit of one parameter, Apply and its undo, Cancel.
  smarm_window_suite(fit smarm_ui_fit_tests ui/fit_dialog_test.cpp)
  # How far the numbers can be trusted (docs/model.md §10): near-grazings on the time axis, the
  # Compare tab's Verify (2–3 s each: whole 240 s runs, and Verify's ten of them).
  smarm_window_suite(sensitivity smarm_ui_sensitivity_tests ui/sensitivity_window_test.cpp)

  # A rig in the loop (issue 29, docs/rig.md): the window against `smarm rig-sim --pty`.
  # Real time on both sides (the rig at 100 Hz, the PC's 120 ms watchdog): each runs alone,
  # so that another test's load does not stall the rig and stop the run.
  smarm_window_suite(rig smarm_ui_rig_tests ui/rig_window_test.cpp)
  target_compile_definitions(smarm_ui_rig_tests PRIVATE SMARM_CLI="$<TARGET_FILE:smarm>")
  add_dependencies(smarm_ui_rig_tests smarm)
  set(rig_serial ${CMAKE_CURRENT_BINARY_DIR}/smarm_ui_rig_serial.cmake)
  file(WRITE ${rig_serial} "if(EXISTS \"${CMAKE_CURRENT_BINARY_DIR}/smarm_ui_rig_tests_tests.cmake\")\n"
       "  set_tests_properties(ui.rig.theLivePathShowsMeasuredAndModelCurves\n"
       "    ui.rig.aRigThatStopsStreamingGetsStopWithin200ms ui.rig.aRigThatHangsUpIsReported\n"
       "    ui.rig.closingTheWindowSendsStop\n"
       "    ui.rig.pauseSendsStopAndRunDrivesTheRigAgain\n"
       "    ui.rig.theSafeTemperatureOfTheControlsStopsTheRig\n"
       "    ui.rig.aMissingDeviceOrASilentPortIsRefused PROPERTIES RUN_SERIAL TRUE)\n"
       "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${rig_serial})

  # The headless screenshot of the README: it must be a real picture of the window.
  add_test(NAME ui.screenshot
           COMMAND ${CMAKE_COMMAND} -DWORKBENCH=$<TARGET_FILE:smarm-workbench> -DXVFB_RUN=${XVFB_RUN}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/screenshot-test.png
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/ui/screenshot_test.cmake)
  set_tests_properties(ui.screenshot PROPERTIES LABELS ui TIMEOUT 120 RESOURCE_LOCK xvfb)

  # Recordings for slides, headless, checked with FFmpeg's own ffprobe.
  find_program(FFMPEG ffmpeg REQUIRED)
  add_test(NAME ui.record
           COMMAND ${CMAKE_COMMAND} -DWORKBENCH=$<TARGET_FILE:smarm-workbench> -DXVFB_RUN=${XVFB_RUN}
                   -DFFPROBE=${FFPROBE} -DFFMPEG=${FFMPEG} -DDIR=${CMAKE_CURRENT_BINARY_DIR}/record-test
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/ui/record_test.cmake)
  set_tests_properties(ui.record PROPERTIES LABELS "ui;slow" TIMEOUT 300 RESOURCE_LOCK xvfb)

  # A signal during --record or --screenshot leaves the old file and no temporary.
  add_test(NAME ui.signals
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ui/signal_test.sh $<TARGET_FILE:smarm-workbench>
                   ${XVFB_RUN} ${CMAKE_CURRENT_BINARY_DIR}/signal-test)
  set_tests_properties(ui.signals PROPERTIES LABELS "ui;slow" TIMEOUT 180 RESOURCE_LOCK xvfb)

  # The Debian package: built, unpacked and run; installed with apt, run and purged.
  foreach(mode unpack apt)
    add_test(NAME packaging.deb_${mode}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packaging/deb_test.sh ${PROJECT_BINARY_DIR}
                     ${mode} ${XVFB_RUN})
    set_tests_properties(packaging.deb_${mode} PROPERTIES LABELS "packaging;slow" TIMEOUT 300
                         SKIP_RETURN_CODE 77 RESOURCE_LOCK "xvfb;dpkg")
  endforeach()
endif()

# libFuzzer targets (clang only): ./build-fuzz/tests/scenario_fuzz CORPUS…, or .ci/fuzz.
if(SMARM_FUZZ)
  foreach(target scenario override csv_log shard lesson_json lesson_markdown)
    add_executable(${target}_fuzz fuzz/${target}_fuzz.cpp fuzz/fuzz_entries.cpp)
    target_link_libraries(${target}_fuzz PRIVATE smarm_core smarm_warnings)
    target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# The Python module (python/, docs/python.md): pytest under Debian's Python, the module from
# the build tree, the smarm binary beside it to compare with; and the worked examples of
# examples/, each run to its figures.
if(SMARM_PYTHON)
  set(python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "SMARM_BIN=$<TARGET_FILE:smarm>"
                 "MPLBACKEND=Agg" "PYTHONDONTWRITEBYTECODE=1")
  foreach(part scenario run simulator sweep concurrency memory interrupt fit)
    add_test(NAME python.${part}
             COMMAND ${SMARM_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${part}.py)
    set_tests_properties(python.${part} PROPERTIES LABELS python TIMEOUT 300
                         ENVIRONMENT "${python_env}")
  endforeach()
  # Two runs on two cores at once: alone, so that other tests do not take its cores.
  set_tests_properties(python.concurrency PROPERTIES RUN_SERIAL TRUE)
  foreach(example gain_sweep_heat_map monte_carlo_histogram live_gain_change)
    add_test(NAME python.example.${example}
             COMMAND ${SMARM_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/${example}.py
                     ${CMAKE_CURRENT_BINARY_DIR}/python-examples)
    set_tests_properties(python.example.${example} PROPERTIES LABELS python TIMEOUT 300
                         ENVIRONMENT "${python_env}")
  endforeach()
endif()

# A rig in the loop (docs/rig.md): the protocol, the controller in discrete time, the session
# against a rig played over a pty, and `smarm rig` against `smarm rig-sim`. Real time, about
# 35 s in all: label rig; the cases in real time run alone (below).
add_executable(smarm_rig_tests rig/rig_protocol_test.cpp rig/sampled_controller_test.cpp
                               rig/rig_session_test.cpp rig/rig_simulator_test.cpp
                               rig/rig_cli_test.cpp)
target_link_libraries(smarm_rig_tests PRIVATE smarm_core smarm_warnings GTest::gtest_main)
target_compile_definitions(smarm_rig_tests PRIVATE SMARM_CLI="$<TARGET_FILE:smarm>")
add_dependencies(smarm_rig_tests smarm)
smarm_gtest_suite(smarm_rig_tests LABEL rig SLOW
                  RigCli.AClosedLoopStepTracksLikeTheModelAloneAndItsLogFits
                  RigCli.CtrlCAndSigtermSendStopAndKeepTheLog)
# The cases in real time (a session, the rig simulator or the commands over a pty, against
# the PC's 120 ms watchdog) run alone, as the window's do: beside another test on 2 cores, a
# starved process once went 120 ms without reading its rig and the run ended stale.
set(rig_core_serial ${CMAKE_CURRENT_BINARY_DIR}/smarm_rig_tests_serial.cmake)
file(WRITE ${rig_core_serial}
     "foreach(name IN LISTS smarm_rig_tests_TESTS)\n"
     "  if(name MATCHES [==[^Rig(Session|Simulator|Cli)[.]]==])\n"
     "    set_tests_properties(\${name} PROPERTIES RUN_SERIAL TRUE)\n"
     "  endif()\n"
     "endforeach()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${rig_core_serial})
