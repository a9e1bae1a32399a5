# The plant: parameters, heat transfer, phase model (docs/model.md §1–3), and its equations
# and derived quantities as Help ▸ Model shows them.
smarm_layer(core/model SOURCES model_equations.cpp parameters.cpp phase.cpp plant.cpp
  plant_quantities.cpp plant_rate_partials.cpp sampled_phase_memory.cpp thermal.cpp transformation_temperatures.cpp)
