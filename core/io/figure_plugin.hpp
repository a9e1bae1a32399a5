// Figures without linking the plotting code: `smarm` draws its PNG/SVG/PDF figures through a
// plug-in (libsmarm_figures.so, built with the workbench from its plots, Qt and Qwt) that it
// loads only when a figure is asked for. A run without figures loads no Qt, no
// OpenSceneGraph and no OpenGL, so it works on a cluster node without them.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/scenario/figure_layout.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/sample.hpp"

namespace smarm {

enum class FigureFormat { png, svg, pdf };

/// The format a file name asks for by its extension (.png, .svg, .pdf), if any.
std::optional<FigureFormat> figure_format_for(std::string_view path);

/// "WxH" in pixels, each 100 … 20000, e.g. "1600x1200".
std::optional<std::pair<int, int>> parse_figure_size(std::string_view text);

struct FigureRequest {
  FigureFormat format = FigureFormat::png;
  int width_px = 1200;
  int height_px = 1500;
  FigureLayout layout = FigureLayout::stacked;
  /// One time plot only (an index into the workbench's time plots), instead of the layout.
  std::optional<int> only_time_plot;
  std::string title;    ///< Empty: the scenario's name and description.
  std::string caption;  ///< Text under the plots (may hold several lines).
  /// No caption band at all, not even a comparison's own (figures for slides, which say it).
  bool no_caption = false;
};

/// Draws the stacked figure of a run once per request and returns the encoded files, in
/// order. Throws std::runtime_error when it cannot draw.
using FigureRenderer = std::vector<std::string> (*)(const std::vector<Sample>& samples,
                                                    const Scenario& scenario,
                                                    const std::vector<FigureRequest>& requests);

/// Draws the stacked figure of a comparison once per request: every run overlaid, named in
/// the legend by `names` ("PID 2") and drawn in its colour of the comparison palette
/// (`colours`, Scenario::compare_colours).
using ComparisonFigureRenderer = std::vector<std::string> (*)(
    const std::vector<std::vector<Sample>>& runs, const std::vector<std::string>& names,
    const std::vector<int>& colours, const Scenario& scenario,
    const std::vector<FigureRequest>& requests);

/// A two-axis sweep as a heat map (`smarm sweep --map`): a cell per grid point, coloured by
/// one metric, with the axes, their units and a colour bar; sensitive cells (--verify) hatched.
struct HeatMap {
  std::string title;
  std::string caption;
  std::string x_label;      ///< The first grid key, with its unit: "controller.K (V/rad)".
  std::string y_label;      ///< The second.
  std::string value_label;  ///< The metric, with its unit: "rms_error_deg (deg)".
  std::vector<double> x;    ///< The first axis's values, in grid order.
  std::vector<double> y;
  /// value[i * y.size() + j] at (x[i], y[j]) (the sweep's order: the last axis fastest);
  /// NaN where the run failed or the metric is undefined (drawn grey).
  std::vector<double> value;
  std::vector<char> hatched;  ///< Per cell as `value`: sensitive under --verify.
  bool verified = false;      ///< Whether cells were judged at all (the legend says so).
};

/// Draws a heat map once; returns the encoded file. Throws std::runtime_error when it cannot.
using HeatMapRenderer = std::string (*)(const HeatMap& map, const FigureRequest& request);

/// The name of the plug-in's entry point: `extern "C" FigureRenderer smarm_figure_renderer()`.
inline constexpr const char* kFigurePluginEntry = "smarm_figure_renderer";
inline constexpr const char* kFigurePluginFile = "libsmarm_figures.so";
/// The comparison's: `extern "C" ComparisonFigureRenderer smarm_comparison_renderer()`.
inline constexpr const char* kComparisonPluginEntry = "smarm_comparison_renderer";
/// The heat map's: `extern "C" HeatMapRenderer smarm_heat_map_renderer()`.
inline constexpr const char* kHeatMapPluginEntry = "smarm_heat_map_renderer";

/// Loads the plug-in (once): from $SMARM_FIGURE_PLUGIN, else beside the executable (the build
/// tree), else where it is installed relative to it (bin/../lib/smarm/). Throws FileError saying
/// where it looked and why it failed.
FigureRenderer load_figure_renderer();
/// The comparison's renderer from the same plug-in.
ComparisonFigureRenderer load_comparison_renderer();
/// The heat map's renderer from the same plug-in.
HeatMapRenderer load_heat_map_renderer();

}  // namespace smarm
