// The figures of `smarm paper`: for each of the paper's Figs 4-6 its file name, the run it
// draws, its title and its caption, which says what the paper shows and what this model
// gives, quoting the numbers measured from the runs (core/study/paper.hpp).
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/io/figure_plugin.hpp"
#include "core/study/paper.hpp"

namespace smarm {

// The captions write as the plots do: Greek letters and units (θ, α, Γ, π, °, °C, ≥, →).

/// Fig. 4's caption: the voltage triangle's range (V, 1 decimal) and its cycles, the
/// temperatures where θ passes 30° heating and cooling (°C, whole degrees), the loop's width
/// at at_voltage_V (°, 1 decimal), the first cycle's offset (°, 1 decimal) and the last
/// cycle's closure (°, 2 decimals).
std::string hysteresis_caption(const HysteresisFigures& h);
/// Fig. 5's caption: the RMS and peak tracking errors (°, 2 decimals) over t ≥ from_s (s,
/// whole) and the wire's peak temperature in the start-up (°C, whole degrees).
std::string tracking_caption(const TrackingFigures& t);
/// Fig. 6's caption: the voltage's range (V, 2 decimals), the share of the run at a limit
/// (%, 1 decimal) and the time in the start-up at each limit (s, 1 decimal).
std::string voltage_caption(const VoltageFigures& v);

/// The run a figure draws: of the preset paper-hysteresis or of paper-tracking.
enum class PaperRun { hysteresis, tracking };

/// The names of the figures' files (without the extension) in the paper's order; also their
/// keys in summary.json.
inline constexpr std::array<std::string_view, 3> kPaperFigureNames = {
    "fig4-hysteresis", "fig5-tracking", "fig6-voltage"};

/// One figure of `smarm paper`.
struct PaperFigure {
  std::string_view name;  ///< One of kPaperFigureNames.
  PaperRun run;
  /// The layout or the one time plot, the title and the caption; the format and the size
  /// are the caller's.
  FigureRequest request;
};

/// Figs 4, 5 and 6, in that order, each captioned with its own figures measured.
std::vector<PaperFigure> paper_figures(const HysteresisFigures& h, const TrackingFigures& t,
                                       const VoltageFigures& v);

/// summary.json's figures: under each of kPaperFigureNames the numbers of that figure alone
/// (Fig. 4 the loop's, Fig. 5 the angle's, Fig. 6 the voltage's).
nlohmann::json paper_summary(const HysteresisFigures& h, const TrackingFigures& t,
                             const VoltageFigures& v);

}  // namespace smarm
