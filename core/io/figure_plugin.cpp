#include "core/io/figure_plugin.hpp"

#include <dlfcn.h>

#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "core/base/file_io.hpp"

namespace smarm {

std::optional<FigureFormat> figure_format_for(std::string_view path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".png") return FigureFormat::png;
  if (ext == ".svg") return FigureFormat::svg;
  if (ext == ".pdf") return FigureFormat::pdf;
  return std::nullopt;
}

std::optional<std::pair<int, int>> parse_figure_size(std::string_view text) {
  const auto x = text.find_first_of("xX");
  if (x == std::string_view::npos) return std::nullopt;
  int w = 0;
  int h = 0;
  const auto parse = [](std::string_view s, int& out) {
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return !s.empty() && ec == std::errc() && ptr == s.data() + s.size();
  };
  if (!parse(text.substr(0, x), w) || !parse(text.substr(x + 1), h)) return std::nullopt;
  if (w < 100 || h < 100 || w > 20000 || h > 20000) return std::nullopt;
  return std::pair{w, h};
}

namespace {

std::mutex g_plugin_mutex;
void* g_plugin = nullptr;  // stays loaded for the life of the process
FigureRenderer g_renderer = nullptr;

}  // namespace

FigureRenderer load_figure_renderer() {
  std::lock_guard lock(g_plugin_mutex);
  if (g_renderer) return g_renderer;
  std::vector<std::filesystem::path> candidates;
  if (const char* env = std::getenv("SMARM_FIGURE_PLUGIN"); env && *env) {
    candidates.emplace_back(env);
  } else {
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
      candidates.push_back(exe.parent_path() / kFigurePluginFile);  // the build tree
      candidates.push_back((exe.parent_path() / SMARM_PLUGIN_RELDIR / kFigurePluginFile)
                               .lexically_normal());  // installed
    }
  }
  std::string why;
  for (const auto& path : candidates) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
      why += (why.empty() ? "" : "; ") + path.string() + " does not exist";
      continue;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* err = dlerror();
      why += (why.empty() ? "" : "; ") + std::string(err ? err : path.string());
      continue;
    }
    using Entry = FigureRenderer (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(handle, kFigurePluginEntry));
    if (!entry) {
      why += (why.empty() ? "" : "; ") + path.string() + " has no " + kFigurePluginEntry;
      continue;
    }
    g_plugin = handle;
    g_renderer = entry();
    return g_renderer;
  }
  throw FileError("figures need the plotting plug-in " + std::string(kFigurePluginFile) +
                  ", built with the workbench (SMARM_BUILD_GUI=ON): " +
                  (why.empty() ? "nowhere to look" : why));
}

ComparisonFigureRenderer load_comparison_renderer() {
  load_figure_renderer();  // throws saying where it looked
  std::lock_guard lock(g_plugin_mutex);
  using Entry = ComparisonFigureRenderer (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(g_plugin, kComparisonPluginEntry));
  if (!entry) {
    throw FileError("the plotting plug-in " + std::string(kFigurePluginFile) + " has no " +
                    kComparisonPluginEntry + " (an older build?)");
  }
  return entry();
}

HeatMapRenderer load_heat_map_renderer() {
  load_figure_renderer();  // throws saying where it looked
  std::lock_guard lock(g_plugin_mutex);
  using Entry = HeatMapRenderer (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(g_plugin, kHeatMapPluginEntry));
  if (!entry) {
    throw FileError("the plotting plug-in " + std::string(kFigurePluginFile) + " has no " +
                    kHeatMapPluginEntry + " (an older build?)");
  }
  return entry();
}

}  // namespace smarm
