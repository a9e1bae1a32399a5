// A lesson step's text as the Lesson panel shows it (docs/lessons.md, "The text"): HTML of
// the tags and attributes a lesson may use, well nested, within limits that keep the text
// viewer quick on any text accepted (Qt's layout of tables nested a dozen deep takes
// seconds, and grows exponentially with the depth; its Markdown importer is quadratic in a
// paragraph's length, so Markdown becomes HTML here, with md4c, in linear time).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace smarm {

/// A step's text, at most, bytes (as written).
inline constexpr std::size_t kMaxStepTextBytes = 16u << 10;
/// Elements inside one another, at most; tables inside one another (1: no table in a table:
/// Qt lays out a table in a table of 1,200 cells in half a second).
inline constexpr int kMaxTextNesting = 24;
inline constexpr int kMaxTableNesting = 1;
/// A table cell's colspan and rowspan, an image's width and height (px), at most.
inline constexpr int kMaxCellSpan = 16;
inline constexpr int kMaxImageSide_px = 2000;
/// Images in a step's text, at most.
inline constexpr int kMaxStepImages = 16;

/// The text (HTML, or Markdown when `markdown`: GitHub's dialect, inline HTML kept) as
/// checked HTML: only the tags of docs/lessons.md, with only their attributes (a `style` of
/// a few simple properties), every element closed, text escaped. Throws
/// std::invalid_argument with a one-line reason naming the tag or limit ("<script>: not a
/// tag a lesson may use (…)", "tables nested deeper than 2").
std::string lesson_html(std::string_view text, bool markdown);

}  // namespace smarm
