// `smarm sweep --map METRIC OUT.png`: a two-axis grid's rows as a heat map
// (core/io/figure_plugin.hpp's HeatMap, drawn by the figure plug-in): the metric per cell, the
// grid keys with their units on the axes, the cells --verify found sensitive hatched.
#pragma once

#include <string>
#include <vector>

#include "core/io/figure_plugin.hpp"
#include "core/scenario/scenario.hpp"
#include "core/study/sweep.hpp"

namespace smarm {

/// Checks before anything runs that the plan can be mapped by `metric`: exactly two --grid
/// axes and no sampled keys, and a metric of kMetrics that a sweep's CSV has. Throws
/// std::invalid_argument saying what is wrong ("--map …: …").
void check_sweep_map(const SweepPlan& plan, const std::string& metric);

/// The unit of a dotted scenario key (a plant parameter's, a controller parameter's of the
/// scenario's kind, or a few top-level and solver keys'), empty when it has none or is unknown.
std::string key_unit(const Scenario& base, const std::string& key);

/// The heat map of `metric` over the sweep's two grid axes (check_sweep_map() first): a cell
/// per row, NaN where the run failed or did not finish, hatched where --verify found it
/// sensitive. The title names the scenario, the caption how many cells are sensitive.
HeatMap sweep_heat_map(const Sweep& sweep, const std::vector<SweepRow>& rows, const Scenario& base,
                       const std::string& metric);

}  // namespace smarm
