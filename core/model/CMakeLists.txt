# The plant: parameters, heat transfer, phase model (docs/model.md §1–3).
smarm_layer(core/model SOURCES parameters.cpp phase.cpp plant.cpp thermal.cpp
  transformation_temperatures.cpp)
