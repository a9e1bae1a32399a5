# What a session of the window keeps: the simulation thread and its buffers, the scenario's
# file, undo and the run's change markers, replay of a log, pinned runs, a run on a rig.
smarm_layer(ui/session
  SOURCES change_log.cpp comparison_verifier.cpp last_folders.cpp pinned_runs.cpp replay.cpp rig_link.cpp
          run_histories.cpp
          scenario_file.cpp
          settings_undo.cpp simulation_thread.cpp simulation_worker.cpp
  PUBLIC_LINK Qt5::Widgets)
