// A command's figures: the figure options checked and their files opened before any work,
// then drawn by the plug-in (core/io/figure_plugin.hpp) and written together at the end.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "app/smarm/figure_options.hpp"
#include "app/smarm/output_file.hpp"
#include "core/io/figure_plugin.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/sample.hpp"
#include "core/study/compare.hpp"

namespace smarm::cli {

/// The figures asked for: each file, open, with what to draw into it.
struct OpenFigures {
  std::vector<std::pair<OutputFile, FigureRequest>> outputs;
};

/// Checks the options (the layout, else `default_layout`; the size; each file's extension),
/// opens the files and loads the plug-in (and its comparison renderer for a comparison's
/// figure), so that anything missing fails before the run. Nothing without a figure asked.
OpenFigures open_figures(const FigureOptions& f, FigureLayout default_layout, FigureKind kind);

/// Draws a run's figure into the open files and commits them together, so a failure leaves
/// no figure of this run behind (BadInput naming the first file).
void write_figures(OpenFigures& open, const std::vector<Sample>& samples, const Scenario& scenario);
/// The same for a comparison's figure: every run overlaid, named and coloured as the run says.
void write_figures(OpenFigures& open, const std::vector<ComparedRun>& runs, const Scenario& base);

/// The figures' paths, in the order --png, --svg, --pdf.
std::vector<std::string> figure_paths(const OpenFigures& open);

}  // namespace smarm::cli
