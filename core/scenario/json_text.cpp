#include "core/scenario/json_text.hpp"

#include <iterator>
#include <map>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/base/text.hpp"
#include "core/scenario/scenario_error.hpp"

namespace smarm {
namespace {

using nlohmann::json;

// The text as the parser reads it, telling `head` how far that is: a SAX handler hears a key
// once its closing quote has been read, and nothing else tells it where that was.
class ReadingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  ReadingIterator(const char* at, const char** head) : at_(at), head_(head) {}
  reference operator*() const { return *at_; }
  ReadingIterator& operator++() {
    *head_ = ++at_;
    return *this;
  }
  ReadingIterator operator++(int) {
    ReadingIterator old = *this;
    ++*this;
    return old;
  }
  bool operator==(const ReadingIterator& other) const { return at_ == other.at_; }

 private:
  const char* at_;
  const char** head_;
};

// Builds the document as nlohmann's own DOM parser does, and refuses what that one lets
// through: a key given twice in one object (it keeps the last), with where both are.
class StrictBuilder final : public nlohmann::json_sax<json> {
 public:
  StrictBuilder(std::string_view text, const std::string& source, const char* const* head)
      : text_(text), source_(source), head_(head) {}

  json take() { return std::move(root_); }

  bool null() override { return add(nullptr); }
  bool boolean(bool v) override { return add(v); }
  bool number_integer(number_integer_t v) override { return add(v); }
  bool number_unsigned(number_unsigned_t v) override { return add(v); }
  bool number_float(number_float_t v, const string_t&) override { return add(v); }
  bool string(string_t& v) override { return add(std::move(v)); }
  bool binary(binary_t& v) override { return add(json::binary(std::move(v))); }
  bool start_object(std::size_t) override {
    stack_.push_back({place(json::object())});
    return true;
  }
  bool start_array(std::size_t) override {
    stack_.push_back({place(json::array())});
    return true;
  }
  bool end_object() override { return end(); }
  bool end_array() override { return end(); }

  bool key(string_t& k) override {
    Frame& f = stack_.back();
    const std::size_t at = opening_quote(static_cast<std::size_t>(*head_ - text_.data()) - 1);
    const auto [first, fresh] = f.keys.emplace(k, at);
    f.key = k;
    f.has_key = true;
    if (!fresh) {
      throw ScenarioError(text_position(text_, at, source_), path(),
                          "given twice in one object (first on line " +
                              std::to_string(line_of(first->second)) +
                              "): only one of them could count");
    }
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) override {
    if (ex.id == 406) {
      // A number beyond a double (1e309): the parser has just read it.
      const std::size_t start = position >= last_token.size() ? position - last_token.size() : 0;
      throw ScenarioError(text_position(text_, start, source_), path(),
                          "number out of range: " + excerpt(last_token, 30) +
                              " is beyond a double (about ±1.8e308)");
    }
    // nlohmann's message: "[json.exception.parse_error.101] parse error at line 1, column 2:
    // syntax error while parsing value - invalid literal; last read: 'x'": the reason is
    // kept, and of what was read only its end.
    std::string what = ex.what();
    if (const auto p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
    if (const auto p = what.find("; last read:"); p != std::string::npos) {
      what = what.substr(0, p);
      std::size_t from = last_token.size() > 30 ? last_token.size() - 30 : 0;
      while (from < last_token.size() &&
             (static_cast<unsigned char>(last_token[from]) & 0xC0) == 0x80)
        ++from;  // from the first byte of a character
      what += "; last read: '" + std::string(from > 0 ? "…" : "") + last_token.substr(from) + "'";
    }
    throw ScenarioError(text_position(text_, position == 0 ? 0 : position - 1, source_), "",
                        "malformed JSON: " + printable(what));
  }

 private:
  struct Frame {
    json* node;                                 ///< An object or array still open.
    std::map<std::string, std::size_t> keys{};  ///< An object's keys so far, and where.
    std::string key{};                          ///< The key being read.
    bool has_key = false;
  };

  // Where the parser's value goes: the root, the end of the open array, or the open object's
  // key. A container stays where it is put while it is open: nothing is added beside it.
  json* place(json&& v) {
    if (stack_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Frame& f = stack_.back();
    if (f.node->is_array()) {
      f.node->push_back(std::move(v));
      return &f.node->back();
    }
    json& slot = (*f.node)[f.key];
    slot = std::move(v);
    return &slot;
  }
  bool add(json&& v) {
    place(std::move(v));
    return true;
  }
  bool end() {
    stack_.pop_back();
    return true;
  }

  // The dotted key of the value being read: "plant.T_amb_C", "reference.points[2]".
  std::string path() const {
    std::string p;
    for (std::size_t i = 0; i < stack_.size(); ++i) {
      const Frame& f = stack_[i];
      if (f.node->is_array()) {
        // The innermost array's value is not in it yet; an outer one's is its last.
        const std::size_t n = f.node->size() - (i + 1 < stack_.size() ? 1 : 0);
        p += "[" + std::to_string(n) + "]";
      } else if (f.has_key) {
        p += (p.empty() ? "" : ".") + f.key;
      }
    }
    return p;
  }

  // The offset of the quote that opens the string whose closing quote is at `close`: the
  // nearest quote before it that no backslash escapes.
  std::size_t opening_quote(std::size_t close) const {
    for (std::size_t i = close; i-- > 0;) {
      if (text_[i] != '"') continue;
      std::size_t backslashes = 0;
      while (backslashes < i && text_[i - 1 - backslashes] == '\\') ++backslashes;
      if (backslashes % 2 == 0) return i;
    }
    return close;
  }

  std::size_t line_of(std::size_t offset) const {
    std::size_t line = 1;
    for (std::size_t i = 0; i < offset && i < text_.size(); ++i) line += text_[i] == '\n';
    return line;
  }

  std::string_view text_;
  const std::string& source_;
  const char* const* head_;
  json root_;
  std::vector<Frame> stack_;
};

}  // namespace

std::string text_position(std::string_view text, std::size_t offset, const std::string& source) {
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return source + ":" + std::to_string(line) + ":" + std::to_string(column);
}

json parse_json_text(std::string_view text, const std::string& source) {
  const char* head = text.data();
  StrictBuilder builder(text, source, &head);
  json::sax_parse(ReadingIterator(text.data(), &head),
                  ReadingIterator(text.data() + text.size(), &head), &builder);
  return builder.take();
}

}  // namespace smarm
