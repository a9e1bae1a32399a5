// `smarm paper OUTDIR`: the paper's experiments, one file per figure of the paper (Figs 4-6)
// and format, titled and captioned (core/study/paper_captions.hpp; --no-caption: without),
// and summary.json with the figures measured.
#pragma once

#include <string>

#include "app/smarm/verify_options.hpp"

namespace CLI {
class App;
}

namespace smarm::cli {

/// The options of `smarm paper`, as given.
struct PaperOptions {
  std::string dir;              ///< Created if missing.
  std::string formats = "png";  ///< png, svg, pdf or a list: png,svg.
  std::string size = "1200x800";
  bool no_caption = false;  ///< The figures without their captions (for slides).
  VerifyOptions verify;     ///< Each number of summary.json with its spread.
};

/// Declares the command and its options on `app`, to fill `opt`.
CLI::App* add_paper_command(CLI::App& app, PaperOptions& opt);

/// Runs the presets paper-hysteresis and paper-tracking, then writes every file together.
/// Returns 0; throws BadInput (bad options, no plug-in, a file that cannot be written).
int paper_command(const PaperOptions& opt);

}  // namespace smarm::cli
