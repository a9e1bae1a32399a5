# Studies of many runs: sweeps, comparisons, the paper's figures, run summaries.
smarm_layer(core/study SOURCES compare.cpp paper.cpp paper_captions.cpp quantile_table.cpp
                               run_summary.cpp sweep.cpp sweep_identity.cpp sweep_plan.cpp
                               sweep_map.cpp sweep_shard.cpp verify.cpp paper_verify.cpp)
