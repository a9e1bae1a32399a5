# CVODE behind a small interface, and the vector and matrix kernels it runs on.
smarm_layer(core/solve
  SOURCES cvode_integrator.cpp sundials_kernels.cpp
  PRIVATE_LINK SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense Eigen3::Eigen)
# The kernels compute CVODE's numbers bit for bit as the library does
# (core/solve/sundials_kernels.hpp): no a·x + y fused into one rounding.
set_source_files_properties(sundials_kernels.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# Which CVODE it is (cmake/Cvode.cmake), for --version, About and the package.
set_property(SOURCE cvode_integrator.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             "SMARM_CVODE_BUILD=\"${SMARM_CVODE_BUILD}\"")
