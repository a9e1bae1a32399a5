add_subdirectory(smarm_rig)
