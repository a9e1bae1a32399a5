#include "app/smarm/figure_options.hpp"

#include <CLI/CLI.hpp>

namespace smarm::cli {

void add_figure_options(CLI::App& cmd, FigureOptions& f, FigureKind kind) {
  const char* png_help = kind == FigureKind::run ? "Render the stacked figure to a PNG file"
                                                 : "Render the overlaid figure to a PNG file";
  cmd.add_option("--png", f.png, png_help)->type_name("OUT.png");
  cmd.add_option("--svg", f.svg, "... to an SVG file")->type_name("OUT.svg");
  cmd.add_option("--pdf", f.pdf, "... to a PDF file")->type_name("OUT.pdf");
  cmd.add_option("--size", f.size, "Figure size in pixels (default 1200x1500)")->type_name("WxH");
  if (kind == FigureKind::run) {
    cmd.add_option("--layout", f.layout,
                   "stacked (the time plots), xy (the hysteresis loops of the whole run) or "
                   "both; default: the scenario's figure_layout")
        ->type_name("LAYOUT");
  }
}

}  // namespace smarm::cli
