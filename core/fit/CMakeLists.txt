# Fitting the model to a measured log: the log's data, the problem, Ceres's solve, the
# intervals (docs/identification.md).
smarm_layer(core/fit SOURCES fit_intervals.cpp fit_log.cpp fit_problem.cpp fit_report.cpp fit_solver.cpp
            PRIVATE_LINK Ceres::ceres Eigen3::Eigen)
