#include "core/lesson/lesson_text.hpp"

#include <md4c-html.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <stdexcept>
#include <vector>

#include "core/base/text.hpp"

namespace smarm {

namespace {

struct TagRule {
  std::string_view name;
  bool block;                   // closes an open <p>, as in HTML
  bool is_void;                 // no content, no end tag
  std::string_view attributes;  // besides style, align, class and title: " href src …"
};

// The tags a lesson may use (docs/lessons.md, "The text").
constexpr auto kTags = std::to_array<TagRule>({
    {"a", false, false, " href"},
    {"b", false, false, ""},
    {"big", false, false, ""},
    {"blockquote", true, false, ""},
    {"br", false, true, ""},
    {"code", false, false, ""},
    {"dd", true, false, ""},
    {"del", false, false, ""},
    {"div", true, false, ""},
    {"dl", true, false, ""},
    {"dt", true, false, ""},
    {"em", false, false, ""},
    {"h1", true, false, ""},
    {"h2", true, false, ""},
    {"h3", true, false, ""},
    {"h4", true, false, ""},
    {"h5", true, false, ""},
    {"h6", true, false, ""},
    {"hr", true, true, ""},
    {"i", false, false, ""},
    {"img", false, true, " src alt width height"},
    {"kbd", false, false, ""},
    {"li", true, false, ""},
    {"ol", true, false, " start"},
    {"p", true, false, ""},
    {"pre", true, false, ""},
    {"s", false, false, ""},
    {"small", false, false, ""},
    {"span", false, false, ""},
    {"strong", false, false, ""},
    {"sub", false, false, ""},
    {"sup", false, false, ""},
    {"table", true, false, " border cellpadding cellspacing"},
    {"tbody", true, false, ""},
    {"td", true, false, " colspan rowspan"},
    {"th", true, false, " colspan rowspan"},
    {"thead", true, false, ""},
    {"tr", true, false, ""},
    {"u", false, false, ""},
    {"ul", true, false, ""},
});
// Wrappers of a whole document: the tag goes, what it holds stays.
constexpr auto kDropped = std::to_array<std::string_view>({"html", "body"});
// The properties a style attribute may set.
constexpr auto kStyleProperties = std::to_array<std::string_view>(
    {"margin-left", "margin-right", "text-align", "color", "background-color", "font-weight",
     "font-style", "text-decoration", "vertical-align"});

const TagRule* find_tag(std::string_view name) {
  for (const TagRule& t : kTags) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

std::string tag_list() {
  std::string out;
  for (const TagRule& t : kTags) {
    if (!out.empty()) out += ' ';
    out.append(t.name);
  }
  return out;
}

[[noreturn]] void refuse(const std::string& why) { throw std::invalid_argument(why); }

bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' ||
         c == '.';
}

// `&…;` that is an entity reference (kept as it is); anything else is a lone & (escaped).
std::size_t entity_length(std::string_view s) {
  std::size_t i = 1;
  if (i < s.size() && s[i] == '#') {
    ++i;
    const bool hex = i < s.size() && (s[i] == 'x' || s[i] == 'X');
    if (hex) ++i;
    const std::size_t from = i;
    while (i < s.size() && i - from < 7 &&
           (hex ? std::isxdigit(static_cast<unsigned char>(s[i]))
                : std::isdigit(static_cast<unsigned char>(s[i])))) {
      ++i;
    }
    if (i == from) return 0;
  } else {
    const std::size_t from = i;
    while (i < s.size() && i - from < 32 && std::isalnum(static_cast<unsigned char>(s[i]))) ++i;
    if (i == from) return 0;
  }
  return i < s.size() && s[i] == ';' ? i + 1 : 0;
}

// Text (or an attribute's value) escaped for HTML: entities kept, lone & < > " escaped.
void append_escaped(std::string& out, std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '&') {
      const std::size_t n = entity_length(text.substr(i));
      if (n > 0) {
        out.append(text.substr(i, n));
        i += n - 1;
      } else {
        out += "&amp;";
      }
    } else if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else if (c == '"') {
      out += "&quot;";
    } else {
      out += c;
    }
  }
}

int whole_number(std::string_view value, std::string_view attribute, int lo, int hi) {
  long v = -1;
  if (!value.empty() && value.size() <= 6 && std::all_of(value.begin(), value.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
      })) {
    v = std::stol(std::string(value));
  }
  if (v < lo || v > hi) {
    refuse(std::string(attribute) + "=\"" + excerpt(value, 20) + "\": a whole number from " +
           std::to_string(lo) + " to " + std::to_string(hi) + " is required");
  }
  return static_cast<int>(v);
}

std::string lowercase(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  return std::string(s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1));
}

// A style attribute of simple properties: margins, alignment, colours, weight and style.
std::string checked_style(std::string_view style) {
  std::string out;
  std::size_t from = 0;
  while (from <= style.size()) {
    const std::size_t semi = std::min(style.find(';', from), style.size());
    const std::string decl = trimmed(style.substr(from, semi - from));
    from = semi + 1;
    if (decl.empty()) continue;
    const auto colon = decl.find(':');
    const std::string property = lowercase(trimmed(decl.substr(0, colon)));
    const std::string value =
        colon == std::string::npos ? std::string() : trimmed(decl.substr(colon + 1));
    if (std::find(kStyleProperties.begin(), kStyleProperties.end(), property) ==
        kStyleProperties.end()) {
      std::string known;
      for (std::string_view p : kStyleProperties)
        known += (known.empty() ? "" : ", ") + std::string(p);
      refuse("style: \"" + excerpt(property, 20) + "\" is not a property a lesson may set (" +
             known + ")");
    }
    const bool simple =
        !value.empty() && value.size() <= 24 && std::all_of(value.begin(), value.end(), [](char c) {
          return std::isalnum(static_cast<unsigned char>(c)) || c == '#' || c == '.' || c == '%' ||
                 c == ' ' || c == '-';
        });
    if (!simple) {
      refuse("style: " + property + ": \"" + excerpt(value, 20) +
             "\" is not a simple value (letters, digits, # . % -)");
    }
    if (property.starts_with("margin")) {
      // At most 20 of any unit: a margin that pushes the text off the page is a mistake.
      std::size_t used = 0;
      double v = -1.0;
      try {
        v = std::stod(value, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      const std::string unit = value.substr(used);
      if (used == 0 || !(v >= 0.0 && v <= 20.0) ||
          (unit != "em" && unit != "ex" && unit != "px" && unit != "pt" && unit != "%")) {
        refuse("style: " + property + ": \"" + excerpt(value, 20) +
               "\": a length from 0 to 20 em, ex, px, pt or % is required");
      }
    }
    out += (out.empty() ? "" : "; ") + property + ": " + value;
  }
  return out;
}

class Sanitizer {
 public:
  std::string run(std::string_view s) {
    std::size_t i = 0;
    while (i < s.size()) {
      const std::size_t lt = s.find('<', i);
      text(s.substr(i, std::min(lt, s.size()) - i));
      if (lt == std::string_view::npos) break;
      i = markup(s, lt);
    }
    while (!open_.empty()) close_top();
    return std::move(out_);
  }

 private:
  void text(std::string_view t) { append_escaped(out_, t); }

  // Whatever starts at s[lt] == '<'; returns where to go on.
  std::size_t markup(std::string_view s, std::size_t lt) {
    const std::string_view rest = s.substr(lt);
    if (rest.starts_with("<!--")) {
      const auto end = rest.find("-->", 4);
      return end == std::string_view::npos ? s.size() : lt + end + 3;
    }
    if (rest.starts_with("<!") || rest.starts_with("<?")) {  // a doctype, an instruction
      const auto end = rest.find('>');
      return end == std::string_view::npos ? s.size() : lt + end + 1;
    }
    std::size_t i = 1;
    const bool closing = i < rest.size() && rest[i] == '/';
    if (closing) ++i;
    if (i >= rest.size() || !std::isalpha(static_cast<unsigned char>(rest[i]))) {
      out_ += "&lt;";  // a < that starts no tag
      return lt + 1;
    }
    const std::size_t name_from = i;
    while (i < rest.size() && std::isalnum(static_cast<unsigned char>(rest[i]))) ++i;
    const std::string name = lowercase(rest.substr(name_from, i - name_from));
    // The attributes, up to the > that is not inside quotes.
    std::vector<std::pair<std::string, std::string>> attributes;
    while (true) {
      while (i < rest.size() && std::isspace(static_cast<unsigned char>(rest[i]))) ++i;
      if (i >= rest.size()) {
        out_ += "&lt;";  // never closed: text after all
        return lt + 1;
      }
      if (rest[i] == '>') {
        ++i;
        break;
      }
      if (rest[i] == '/') {
        ++i;
        continue;
      }
      const std::size_t from = i;
      while (i < rest.size() && is_name_char(rest[i])) ++i;
      if (i == from) {
        ++i;  // a stray character inside the tag
        continue;
      }
      std::string attr = lowercase(rest.substr(from, i - from));
      std::string value;
      while (i < rest.size() && std::isspace(static_cast<unsigned char>(rest[i]))) ++i;
      if (i < rest.size() && rest[i] == '=') {
        ++i;
        while (i < rest.size() && std::isspace(static_cast<unsigned char>(rest[i]))) ++i;
        if (i < rest.size() && (rest[i] == '"' || rest[i] == '\'')) {
          const char q = rest[i];
          const auto end = rest.find(q, i + 1);
          if (end == std::string_view::npos) {
            out_ += "&lt;";
            return lt + 1;
          }
          value = rest.substr(i + 1, end - i - 1);
          i = end + 1;
        } else {
          const std::size_t vfrom = i;
          while (i < rest.size() && !std::isspace(static_cast<unsigned char>(rest[i])) &&
                 rest[i] != '>') {
            ++i;
          }
          value = rest.substr(vfrom, i - vfrom);
        }
      }
      attributes.emplace_back(std::move(attr), std::move(value));
    }
    if (std::find(kDropped.begin(), kDropped.end(), name) != kDropped.end()) return lt + i;
    const TagRule* rule = find_tag(name);
    if (!rule) {
      refuse("<" + excerpt(name, 20) + ">: not a tag a lesson may use (" + tag_list() + ")");
    }
    if (closing) {
      end_tag(*rule);
    } else {
      start_tag(*rule, attributes);
    }
    return lt + i;
  }

  void start_tag(const TagRule& rule,
                 const std::vector<std::pair<std::string, std::string>>& attributes) {
    // What HTML closes by itself: a paragraph at a block, an item at the next item, a cell
    // at the next cell or row.
    if (rule.block && !open_.empty() && open_.back()->name == "p") close_top();
    if (rule.name == "li") close_back_to({"li"}, {"ul", "ol"});
    if (rule.name == "td" || rule.name == "th") close_back_to({"td", "th"}, {"tr", "table"});
    if (rule.name == "tr") close_back_to({"tr"}, {"table", "thead", "tbody"});
    if (rule.name == "dt" || rule.name == "dd") close_back_to({"dt", "dd"}, {"dl"});
    std::string tag(1, '<');
    tag.append(rule.name);
    for (const auto& [attr, value] : attributes) {
      std::string v = value;
      if (attr == "style") {
        v = checked_style(value);
        if (v.empty()) continue;
      } else if (attr == "align") {
        const std::string a = lowercase(value);
        if (a != "left" && a != "right" && a != "center" && a != "justify") {
          refuse("align=\"" + excerpt(value, 20) + "\": left, right, center or justify");
        }
        v = a;
      } else if (attr == "colspan" || attr == "rowspan") {
        whole_number(value, attr, 1, kMaxCellSpan);
      } else if (attr == "width" || attr == "height") {
        whole_number(value, attr, 1, kMaxImageSide_px);
      } else if (attr == "border" || attr == "cellpadding" || attr == "cellspacing") {
        whole_number(value, attr, 0, 20);
      } else if (attr == "start") {
        whole_number(value, attr, 0, 100000);
      } else if (attr != "class" && attr != "title" &&
                 rule.attributes.find(" " + attr) == std::string_view::npos) {
        std::string why(1, '<');
        why.append(rule.name).append(" ").append(excerpt(attr, 20));
        why.append(">: not an attribute a lesson may use there (style, align, class, title");
        if (!rule.attributes.empty()) why.append(",").append(rule.attributes);
        refuse(why + ")");
      }
      tag += " " + attr + "=\"";
      append_escaped(tag, v);
      tag += "\"";
    }
    out_ += tag + ">";
    if (rule.name == "img" && ++images_ > kMaxStepImages) {
      refuse("more than " + std::to_string(kMaxStepImages) + " images");
    }
    if (rule.is_void) return;
    open_.push_back(&rule);
    if (rule.name == "table") ++tables_;
    if (static_cast<int>(open_.size()) > kMaxTextNesting) {
      refuse("elements nested deeper than " + std::to_string(kMaxTextNesting));
    }
    if (tables_ > kMaxTableNesting) {
      refuse("tables nested deeper than " + std::to_string(kMaxTableNesting));
    }
  }

  void end_tag(const TagRule& rule) {
    if (rule.is_void) return;
    const auto it = std::find(open_.rbegin(), open_.rend(), &rule);
    if (it == open_.rend()) return;  // nothing to close: a stray end tag
    const std::size_t keep = static_cast<std::size_t>(open_.rend() - it) - 1;
    while (open_.size() > keep) close_top();
  }

  // Closes back to (and with) the nearest of `names`, unless one of `stops` comes first.
  void close_back_to(std::initializer_list<std::string_view> names,
                     std::initializer_list<std::string_view> stops) {
    for (std::size_t k = open_.size(); k-- > 0;) {
      const std::string_view n = open_[k]->name;
      if (std::find(stops.begin(), stops.end(), n) != stops.end()) return;
      if (std::find(names.begin(), names.end(), n) != names.end()) {
        while (open_.size() > k) close_top();
        return;
      }
    }
  }

  void close_top() {
    if (open_.back()->name == "table") --tables_;
    out_ += "</";
    out_.append(open_.back()->name);
    out_ += '>';
    open_.pop_back();
  }

  std::string out_;
  std::vector<const TagRule*> open_;
  int tables_ = 0;
  int images_ = 0;
};

void append_output(const MD_CHAR* text, MD_SIZE size, void* out) {
  static_cast<std::string*>(out)->append(text, size);
}

}  // namespace

std::string lesson_html(std::string_view text, bool markdown) {
  if (text.size() > kMaxStepTextBytes) {
    refuse("longer than " + std::to_string(kMaxStepTextBytes / 1024) + " KiB");
  }
  if (const auto bad = invalid_utf8_at(text)) {
    refuse("not valid UTF-8 text (byte " + std::to_string(*bad + 1) + ")");
  }
  if (!markdown) return Sanitizer().run(text);
  // GitHub's dialect without task lists (no form controls in a lesson).
  const unsigned flags = MD_FLAG_TABLES | MD_FLAG_STRIKETHROUGH | MD_FLAG_PERMISSIVEURLAUTOLINKS |
                         MD_FLAG_PERMISSIVEEMAILAUTOLINKS | MD_FLAG_PERMISSIVEWWWAUTOLINKS;
  std::string html;
  if (md_html(text.data(), static_cast<MD_SIZE>(text.size()), append_output, &html, flags, 0) !=
      0) {
    refuse("the Markdown cannot be read");
  }
  return Sanitizer().run(html);
}

}  // namespace smarm
