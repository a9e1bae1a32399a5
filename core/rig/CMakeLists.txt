# A real rig in the loop (docs/rig.md): the serial protocol, the port, the controller in
# discrete time, the model twin, the closed-loop session and the rig simulator.
smarm_layer(core/rig SOURCES period_stats.cpp rig_log.cpp rig_protocol.cpp rig_session.cpp rig_simulator.cpp
            sampled_controller.cpp serial_port.cpp voltage_driven_plant.cpp)
