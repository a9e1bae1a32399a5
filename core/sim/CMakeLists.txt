# A run: the simulator, its samples, the history the window keeps, the metrics.
smarm_layer(core/sim SOURCES grazing_watch.cpp metrics.cpp model_readout.cpp run_history.cpp
                             run_journal.cpp simulator.cpp)
