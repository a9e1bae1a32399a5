// What a figure shows (docs/model.md §8): the stacked time plots, the hysteresis loops (θ
// against V and ξ against T over the whole run), or both. A scenario names its default.
#pragma once

#include <optional>
#include <string_view>

namespace smarm {

enum class FigureLayout { stacked, xy, both };

/// Every layout, in the order messages list them.
inline constexpr FigureLayout kFigureLayouts[] = {FigureLayout::stacked, FigureLayout::xy,
                                                  FigureLayout::both};

inline std::string_view to_string(FigureLayout l) {
  switch (l) {
    case FigureLayout::stacked:
      return "stacked";
    case FigureLayout::xy:
      return "xy";
    case FigureLayout::both:
      return "both";
  }
  return "stacked";
}

inline std::optional<FigureLayout> figure_layout_from_string(std::string_view s) {
  for (FigureLayout l : kFigureLayouts) {
    if (to_string(l) == s) return l;
  }
  return std::nullopt;
}

}  // namespace smarm
