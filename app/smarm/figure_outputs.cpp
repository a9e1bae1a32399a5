#include "app/smarm/figure_outputs.hpp"

#include <functional>
#include <tuple>

#include "app/smarm/exit_status.hpp"

namespace smarm::cli {
namespace {

// `plug_in` loads a renderer; a plug-in that is missing is bad input named by its options.
template <class Load>
void load(Load plug_in) {
  try {
    plug_in();
  } catch (const FileError& e) {
    throw BadInput(std::string("--png/--svg/--pdf: ") + e.what());
  }
}

// Renders with `render` (the requests in, a file's bytes each out) into the open files and
// commits them together.
void render_and_commit(
    OpenFigures& open,
    const std::function<std::vector<std::string>(const std::vector<FigureRequest>&)>& render) {
  std::vector<FigureRequest> requests;
  for (const auto& [out, request] : open.outputs) requests.push_back(request);
  std::vector<std::string> files;
  try {
    files = render(requests);
  } catch (const std::exception& e) {
    throw BadInput(open.outputs.front().first.option + " " + open.outputs.front().first.path +
                   ": " + e.what());
  }
  for (std::size_t i = 0; i < files.size(); ++i) open.outputs[i].first.file->write(files[i]);
  for (auto& [out, request] : open.outputs) commit(out);
}

}  // namespace

OpenFigures open_figures(const FigureOptions& f, FigureLayout default_layout, FigureKind kind) {
  OpenFigures open;
  if (!f.any()) return open;
  FigureLayout layout = default_layout;
  if (!f.layout.empty()) {
    const auto l = figure_layout_from_string(f.layout);
    if (!l) throw BadInput("--layout " + f.layout + ": expected stacked, xy or both");
    layout = *l;
  }
  const auto size = parse_figure_size(f.size);
  if (!size) {
    throw BadInput("--size " + f.size +
                   ": expected WIDTHxHEIGHT in pixels, e.g. 1600x1200 (100 … 20000)");
  }
  const std::tuple<const std::string*, const char*, const char*, FigureFormat> wanted[] = {
      {&f.png, "--png", ".png", FigureFormat::png},
      {&f.svg, "--svg", ".svg", FigureFormat::svg},
      {&f.pdf, "--pdf", ".pdf", FigureFormat::pdf}};
  for (const auto& [path, option, ext, format] : wanted) {
    if (path->empty()) continue;
    if (figure_format_for(*path) != format) {
      throw BadInput(std::string(option) + " " + *path + ": the file name must end in " + ext);
    }
    FigureRequest request;
    request.format = format;
    request.width_px = size->first;
    request.height_px = size->second;
    request.layout = layout;
    open.outputs.emplace_back(open_output(option, *path), request);
  }
  load(load_figure_renderer);
  if (kind == FigureKind::comparison) load(load_comparison_renderer);
  return open;
}

void write_figures(OpenFigures& open, const std::vector<Sample>& samples,
                   const Scenario& scenario) {
  if (open.outputs.empty()) return;
  render_and_commit(open, [&](const std::vector<FigureRequest>& requests) {
    return load_figure_renderer()(samples, scenario, requests);
  });
}

void write_figures(OpenFigures& open, const std::vector<ComparedRun>& runs, const Scenario& base) {
  if (open.outputs.empty()) return;
  std::vector<std::vector<Sample>> samples;
  std::vector<std::string> names;
  std::vector<int> colours;
  for (const auto& r : runs) {
    samples.push_back(r.samples);
    names.push_back(r.name);
    colours.push_back(r.colour);
  }
  render_and_commit(open, [&](const std::vector<FigureRequest>& requests) {
    return load_comparison_renderer()(samples, names, colours, base, requests);
  });
}

std::vector<std::string> figure_paths(const OpenFigures& open) {
  std::vector<std::string> paths;
  for (const auto& [out, request] : open.outputs) paths.push_back(out.path);
  return paths;
}

}  // namespace smarm::cli
