# The arm as an FMI 2.0 co-simulation slave, no FMI C types (docs/fmu.md): its variables, the
# standard's sequence of calls and its state, modelDescription.xml. fmu/ is its C face.
smarm_layer(core/fmu SOURCES fmu_model.cpp fmu_resources.cpp fmu_state.cpp fmu_units.cpp
                             fmu_variables.cpp model_description.cpp)
