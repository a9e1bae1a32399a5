#include "core/base/equation.hpp"

namespace smarm {
namespace {

// A byte that may continue a subscript: an ASCII letter or digit, or any byte of a
// multi-byte UTF-8 character (Greek letters, combining marks). Everything else (spaces,
// brackets, operators, punctuation) ends it.
bool subscript_byte(unsigned char c) {
  return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c >= 0x80;
}

// Unicode operators and punctuation that end a subscript though they are multi-byte.
bool ends_subscript(std::string_view rest) {
  for (std::string_view op : {"−", "·", "≤", "≥", "×", "…", "∫", "²", "³", "⁻", "¹", "⁺", "°"}) {
    if (rest.starts_with(op)) return true;
  }
  return false;
}

void append_escaped(std::string& out, char c) {
  switch (c) {
    case '&':
      out += "&amp;";
      break;
    case '<':
      out += "&lt;";
      break;
    case '>':
      out += "&gt;";
      break;
    default:
      out += c;
  }
}

}  // namespace

std::string equation_html(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 16);
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ' ' && i + 1 < text.size() && text[i + 1] == ' ') {
      out += "&nbsp;";  // the spaces between two formulas on one line are kept
      continue;
    }
    const bool starts_subscript = c == '_' && i > 0 && i + 1 < text.size() &&
                                  subscript_byte(static_cast<unsigned char>(text[i + 1])) &&
                                  !ends_subscript(text.substr(i + 1));
    if (!starts_subscript) {
      append_escaped(out, c);
      continue;
    }
    out += "<sub>";
    ++i;
    while (i < text.size() && subscript_byte(static_cast<unsigned char>(text[i])) &&
           !ends_subscript(text.substr(i))) {
      out += text[i];
      ++i;
    }
    out += "</sub>";
    --i;
  }
  return out;
}

}  // namespace smarm
