add_executable(smarm_bench simulator_bench.cpp history_bench.cpp)
target_link_libraries(smarm_bench PRIVATE smarm_core smarm_warnings benchmark::benchmark)
# The fit of issue 26: six parameters, a 480 s log at 100 Hz (docs/identification.md).
add_executable(smarm_fit_bench fit_bench.cpp)
target_link_libraries(smarm_fit_bench PRIVATE smarm_core smarm_warnings benchmark::benchmark)
# The FMU's state functions and doStep (docs/fmu.md, "State").
add_executable(smarm_fmu_bench fmu_bench.cpp)
target_link_libraries(smarm_fmu_bench PRIVATE smarm_core smarm_warnings benchmark::benchmark)

if(SMARM_BUILD_GUI)
  # Opening the worst lessons the reader accepts: read, checked, shown (no display needed).
  add_executable(smarm_lesson_bench lesson_bench.cpp)
  target_link_libraries(smarm_lesson_bench PRIVATE smarm_panels smarm_warnings benchmark::benchmark)
  add_executable(smarm_plot_bench plot_bench.cpp)
  target_link_libraries(smarm_plot_bench PRIVATE smarm_plots smarm_warnings benchmark::benchmark)
endif()

if(SMARM_BUILD_GUI)
  # A live recording’s frame: drawing the window's part and encoding it (needs an X server).
  add_executable(smarm_record_bench record_bench.cpp)
  target_link_libraries(smarm_record_bench PRIVATE smarm_ui smarm_warnings benchmark::benchmark
                        Qt5::Test)
endif()
