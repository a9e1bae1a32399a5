include(GoogleTest)

add_executable(smarm_core_tests
  core/convergence_test.cpp
  core/changes_test.cpp
  core/compare_test.cpp
  core/lesson_test.cpp
  core/controller_registry_test.cpp
  core/csv_test.cpp
  core/cvode_integrator_test.cpp
  core/file_io_test.cpp
  core/paper_captions_test.cpp
  core/parameters_test.cpp
  core/phase_test.cpp
  core/pid_controller_test.cpp
  core/sliding_mode_controller_test.cpp
  core/plant_test.cpp
  core/property_test.cpp
  core/quantile_table_test.cpp
  core/scenario_document_test.cpp
  core/run_history_test.cpp
  core/scenario_test.cpp
  core/scenario_fields_test.cpp
  core/strict_reader_test.cpp
  core/signal_test.cpp
  core/signal_corners_test.cpp
  core/simulator_test.cpp
  core/sliding_regimes_test.cpp
  core/sweep_test.cpp
  core/sweep_plan_test.cpp
  core/run_summary_test.cpp
  core/sundials_kernels_test.cpp
  core/thermal_test.cpp
  core/transformation_temperatures_test.cpp
  core/fuzz_regressions_test.cpp
  fuzz/fuzz_entries.cpp)
target_link_libraries(smarm_core_tests PRIVATE smarm_core smarm_warnings GTest::gtest_main
                      SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense)
target_compile_definitions(smarm_core_tests PRIVATE
  SMARM_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz"
  SMARM_PRESETS_DIR="${PROJECT_SOURCE_DIR}/resources/presets"
  SMARM_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
  SMARM_LESSONS_DIR="${PROJECT_SOURCE_DIR}/resources/lessons")
gtest_discover_tests(smarm_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

add_executable(smarm_cli_tests cli/cli_test.cpp cli/robustness_test.cpp)
target_link_libraries(smarm_cli_tests PRIVATE smarm_core smarm_warnings GTest::gtest_main)
target_compile_definitions(smarm_cli_tests PRIVATE SMARM_CLI="$<TARGET_FILE:smarm>")
add_dependencies(smarm_cli_tests smarm)
if(SMARM_BUILD_GUI)
  target_compile_definitions(smarm_cli_tests PRIVATE SMARM_CLI_HAS_FIGURES)
endif()
gtest_discover_tests(smarm_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

# smarm's commands as functions (app/smarm), and the values of their options.
add_executable(smarm_command_tests cli/commands_test.cpp cli/option_values_test.cpp)
target_link_libraries(smarm_command_tests PRIVATE smarm_commands smarm_warnings GTest::gtest_main)
gtest_discover_tests(smarm_command_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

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
set_tests_properties(cluster.slurm PROPERTIES LABELS cluster TIMEOUT 180 SKIP_RETURN_CODE 77
                     RESOURCE_LOCK slurm)

if(SMARM_BUILD_GUI)
  # What the plots compute without drawing (HistorySeries): no X server, no QApplication.
  add_executable(smarm_plots_tests ui/history_series_test.cpp)
  target_link_libraries(smarm_plots_tests PRIVATE smarm_plots smarm_warnings GTest::gtest_main)
  gtest_discover_tests(smarm_plots_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS plots ENVIRONMENT QT_QPA_PLATFORM=offscreen)

  # The window needs an X server for OpenGL; xvfb-run starts one (Mesa renders in software).
  find_program(XVFB_RUN xvfb-run REQUIRED)
  # A QtTest suite of the window: its own executable, run under its own X server. xvfb-run -a
  # can pick the same display number when two start at once: one at a time.
  function(smarm_ui_test name target source)
    add_executable(${target} ${source})
    set_target_properties(${target} PROPERTIES AUTOMOC ON)
    target_link_libraries(${target} PRIVATE smarm_ui smarm_warnings Qt5::Test)
    add_test(NAME ${name}
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:${target}>)
    set_tests_properties(${name} PROPERTIES LABELS ui TIMEOUT 300 RESOURCE_LOCK xvfb)
  endfunction()
  # Undo over every scenario field: QObjects without a window, so no X server.
  add_executable(smarm_settings_undo_tests ui/settings_undo_test.cpp)
  target_link_libraries(smarm_settings_undo_tests PRIVATE smarm_session smarm_warnings GTest::gtest)
  gtest_discover_tests(smarm_settings_undo_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ui ENVIRONMENT QT_QPA_PLATFORM=offscreen)
  # The parts of a session that need no window (and no X server).
  add_executable(smarm_session_tests ui/change_log_test.cpp)
  target_link_libraries(smarm_session_tests PRIVATE smarm_session smarm_warnings GTest::gtest_main)
  gtest_discover_tests(smarm_session_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS session)

  smarm_ui_test(ui.workbench smarm_ui_tests ui/workbench_test.cpp)
  smarm_ui_test(ui.compare_mode smarm_ui_compare_tests ui/compare_mode_test.cpp)
  smarm_ui_test(ui.controls_truth smarm_ui_controls_tests ui/controls_truth_test.cpp)
  smarm_ui_test(ui.controls_input smarm_ui_input_tests ui/controls_input_test.cpp)
  find_program(FFPROBE ffprobe REQUIRED)
  smarm_ui_test(ui.recording smarm_ui_recording_tests ui/recording_test.cpp)
  target_compile_definitions(smarm_ui_recording_tests PRIVATE SMARM_FFPROBE="${FFPROBE}")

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
  set_tests_properties(ui.record PROPERTIES LABELS ui TIMEOUT 300 RESOURCE_LOCK xvfb)

  # A signal during --record or --screenshot leaves the old file and no temporary.
  add_test(NAME ui.signals
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ui/signal_test.sh $<TARGET_FILE:smarm-workbench>
                   ${XVFB_RUN} ${CMAKE_CURRENT_BINARY_DIR}/signal-test)
  set_tests_properties(ui.signals PROPERTIES LABELS ui TIMEOUT 180 RESOURCE_LOCK xvfb)

  # The Debian package: built, unpacked and run; installed with apt, run and purged.
  foreach(mode unpack apt)
    add_test(NAME packaging.deb_${mode}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packaging/deb_test.sh ${PROJECT_BINARY_DIR}
                     ${mode} ${XVFB_RUN})
    set_tests_properties(packaging.deb_${mode} PROPERTIES LABELS packaging TIMEOUT 300
                         SKIP_RETURN_CODE 77 RESOURCE_LOCK "xvfb;dpkg")
  endforeach()
endif()

# libFuzzer targets (clang only): ./build-fuzz/tests/scenario_fuzz CORPUS…, or .ci/fuzz.
if(SMARM_FUZZ)
  foreach(target scenario override csv_log)
    add_executable(${target}_fuzz fuzz/${target}_fuzz.cpp fuzz/fuzz_entries.cpp)
    target_link_libraries(${target}_fuzz PRIVATE smarm_core smarm_warnings)
    target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
