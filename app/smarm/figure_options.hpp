// The figure options shared by run, replay and compare: where to draw the figure (--png,
// --svg, --pdf), its size and, for a run's figure, its layout.
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace smarm::cli {

/// The options as given, checked when the figures are opened (figure_outputs.hpp).
struct FigureOptions {
  std::string png;  ///< Paths; empty: not that format.
  std::string svg;
  std::string pdf;
  std::string size = "1200x1500";  ///< WIDTHxHEIGHT in pixels.
  std::string layout;              ///< Empty: the scenario's figure_layout.
  bool any() const { return !png.empty() || !svg.empty() || !pdf.empty(); }
};

/// Which figure a command draws: a run's (stacked time plots, hysteresis loops or both, as
/// --layout says) or a comparison's (the runs overlaid on the stacked time plots: no
/// --layout).
enum class FigureKind { run, comparison };

/// Declares --png, --svg, --pdf, --size and, for a run's figure, --layout.
void add_figure_options(CLI::App& cmd, FigureOptions& f, FigureKind kind);

}  // namespace smarm::cli
