// Small text helpers: g++ 12 has no <format>, and messages only need numbers in %g form.
#pragma once

#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

namespace smarm {

/// A number as people read it in messages: shortest of fixed/scientific, 6 significant digits.
inline std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// A number with `decimals` digits after the point ("150.7"): a measurement on screen, where
/// num()'s six digits would claim more than the sensor knows.
inline std::string fixed(double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

/// The offset of the first byte that is not part of well-formed UTF-8 (no overlong forms,
/// no surrogates, nothing above U+10FFFF), or nothing when the whole text is well formed.
inline std::optional<std::size_t> invalid_utf8_at(std::string_view text) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = byte(i);
    std::size_t n = 0;
    unsigned char lo = 0x80;  // allowed range of the second byte
    unsigned char hi = 0xBF;
    if (c < 0x80) {
      ++i;
      continue;
    } else if (c >= 0xC2 && c <= 0xDF) {
      n = 1;
    } else if (c >= 0xE0 && c <= 0xEF) {
      n = 2;
      if (c == 0xE0) lo = 0xA0;  // overlong
      if (c == 0xED) hi = 0x9F;  // surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
      n = 3;
      if (c == 0xF0) lo = 0x90;  // overlong
      if (c == 0xF4) hi = 0x8F;  // above U+10FFFF
    } else {
      return i;
    }
    for (std::size_t k = 1; k <= n; ++k) {
      if (i + k >= text.size()) return i;
      const unsigned char b = byte(i + k);
      if (b < (k == 1 ? lo : 0x80) || b > (k == 1 ? hi : 0xBF)) return i;
    }
    i += n + 1;
  }
  return std::nullopt;
}

/// `text` safe to print in a one-line message: bytes that are not well-formed UTF-8, and
/// control characters, become \xNN.
inline std::string printable(std::string_view text) {
  std::string out;
  while (!text.empty()) {
    const auto bad = invalid_utf8_at(text);
    const std::size_t good = bad.value_or(text.size());
    for (std::size_t i = 0; i < good; ++i) {
      const unsigned char c = static_cast<unsigned char>(text[i]);
      if (c < 0x20 || c == 0x7F) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\x%02X", c);
        out += buf;
      } else {
        out += text[i];
      }
    }
    if (!bad) break;
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02X", static_cast<unsigned char>(text[good]));
    out += buf;
    text.remove_prefix(good + 1);
  }
  return out;
}

/// What a message quotes of someone's input: at most `max_chars` characters of `text` (whole
/// UTF-8 sequences), made printable, with "…" when it was cut. A megabyte line becomes a
/// few dozen characters, so an error stays one short line (and a dialog showing it, quick).
inline std::string excerpt(std::string_view text, std::size_t max_chars = 40) {
  std::size_t end = 0;
  for (std::size_t chars = 0; end < text.size(); ++end) {
    const bool continuation = (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80;
    if (!continuation && chars++ == max_chars) break;
  }
  return printable(text.substr(0, end)) + (end < text.size() ? "…" : "");
}

}  // namespace smarm
