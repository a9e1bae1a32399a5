#include "core/lesson/lesson_expectation.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "core/base/text.hpp"
#include "core/control/controller_registry.hpp"

namespace smarm {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kMaxNesting = 16;  // parentheses and abs( … ) inside one another
// `a == b` without a tolerance: equal but for rounding.
constexpr double kEqualRelative = 1e-9;

enum class Op { number, column, abs, min, max, neg, add, sub, mul, div };
enum class Compare { lt, le, gt, ge, eq };

}  // namespace

struct Expectation::Node {
  Op op = Op::number;
  double value = 0.0;                  // a number
  std::string name;                    // a column
  const SampleField* field = nullptr;  // a column of every sample, or a controller state
  std::shared_ptr<const Node> a, b;
  // The root: a comparison of a and b, within tol for ==.
  Compare compare = Compare::eq;
  double tol = kNaN;
};

namespace {

using Node = Expectation::Node;
using NodePtr = std::shared_ptr<const Node>;

// The value of a name in one sample: a column, or a state of the law that ran then.
double value_of(const Node& n, const Sample& s) {
  if (n.field) return s.*(n.field->member);
  const auto& kinds = controller_kinds();
  if (s.controller_kind < 0 || static_cast<std::size_t>(s.controller_kind) >= kinds.size()) {
    return kNaN;
  }
  const auto& states = kinds[static_cast<std::size_t>(s.controller_kind)].states;
  for (std::size_t i = 0; i < states.size() && i < s.controller_state.size(); ++i) {
    if (states[i] == n.name) return s.controller_state[i];
  }
  return kNaN;
}

double eval(const Node& n, std::span<const Sample> step) {
  switch (n.op) {
    case Op::number:
      return n.value;
    case Op::column:
      return value_of(n, step.back());
    case Op::min:
    case Op::max: {
      double out = kNaN;
      for (const Sample& s : step) {
        const double v = value_of(*n.a, s);
        if (std::isnan(v)) return kNaN;  // an extreme of a column that is not there
        out = std::isnan(out) ? v : n.op == Op::min ? std::min(out, v) : std::max(out, v);
      }
      return out;
    }
    case Op::abs:
      return std::abs(eval(*n.a, step));
    case Op::neg:
      return -eval(*n.a, step);
    case Op::add:
      return eval(*n.a, step) + eval(*n.b, step);
    case Op::sub:
      return eval(*n.a, step) - eval(*n.b, step);
    case Op::mul:
      return eval(*n.a, step) * eval(*n.b, step);
    case Op::div:
      return eval(*n.a, step) / eval(*n.b, step);
  }
  return kNaN;
}

// A recursive-descent parser of the grammar in docs/lessons.md.
class Parser {
 public:
  Parser(std::string_view text, const ControllerKind& kind, bool has_reference)
      : s_(text), kind_(kind), has_reference_(has_reference) {}

  NodePtr claim() {
    auto root = std::make_shared<Node>();
    root->a = sum();
    skip_space();
    if (eat("<=")) {
      root->compare = Compare::le;
    } else if (eat(">=")) {
      root->compare = Compare::ge;
    } else if (eat("==") || eat("≈")) {
      root->compare = Compare::eq;
    } else if (eat("<")) {
      root->compare = Compare::lt;
    } else if (eat(">")) {
      root->compare = Compare::gt;
    } else {
      fail(at_end() ? "a comparison (< <= > >= ==) is missing"
                    : "expected a comparison (< <= > >= ==) at \"" + rest() + "\"");
    }
    root->b = sum();
    skip_space();
    if (eat("±") || eat("+-")) {
      if (root->compare != Compare::eq) fail("a tolerance ± goes only with == or ≈");
      skip_space();
      root->tol = number();
      if (!(root->tol >= 0.0)) fail("the tolerance must be 0 or more");
    }
    skip_space();
    if (!at_end()) fail("unexpected \"" + rest() + "\"");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const { throw std::invalid_argument(why); }
  std::string rest() const { return excerpt(s_.substr(pos_), 20); }
  bool at_end() const { return pos_ >= s_.size(); }
  void skip_space() {
    while (!at_end() && (s_[pos_] == ' ' || s_[pos_] == '\t')) ++pos_;
  }
  bool eat(std::string_view token) {
    if (s_.substr(pos_, token.size()) != token) return false;
    pos_ += token.size();
    return true;
  }

  NodePtr sum() {
    NodePtr left = product();
    while (true) {
      skip_space();
      if (s_.substr(pos_, 2) == "+-") return left;  // the tolerance
      Op op;
      if (eat("+")) {
        op = Op::add;
      } else if (eat("-") || eat("−")) {
        op = Op::sub;
      } else {
        return left;
      }
      left = binary(op, left, product());
    }
  }

  NodePtr product() {
    NodePtr left = unary();
    while (true) {
      skip_space();
      Op op;
      if (eat("*") || eat("×")) {
        op = Op::mul;
      } else if (eat("/")) {
        op = Op::div;
      } else {
        return left;
      }
      left = binary(op, left, unary());
    }
  }

  NodePtr unary() {
    skip_space();
    if (eat("-") || eat("−")) {
      auto n = std::make_shared<Node>();
      n->op = Op::neg;
      n->a = unary();
      return n;
    }
    return primary();
  }

  NodePtr primary() {
    skip_space();
    if (at_end()) fail("the expression ends too soon");
    const char c = s_[pos_];
    if (c == '(') {
      ++pos_;
      NodePtr inner = nested([&] { return sum(); });
      close();
      return inner;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      auto n = std::make_shared<Node>();
      n->value = number();
      return n;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::string name = word();
      skip_space();
      if (eat("(")) {
        auto n = std::make_shared<Node>();
        if (name == "abs") {
          n->op = Op::abs;
          n->a = nested([&] { return sum(); });
        } else if (name == "min" || name == "max") {
          n->op = name == "min" ? Op::min : Op::max;
          skip_space();
          n->a = column(word());
        } else {
          fail("unknown function \"" + excerpt(name, 20) + "\" (abs, min and max are known)");
        }
        close();
        return n;
      }
      return column(name);
    }
    fail("unexpected \"" + rest() + "\"");
  }

  template <typename F>
  NodePtr nested(F&& inner) {
    if (++depth_ > kMaxNesting) fail("nested deeper than " + std::to_string(kMaxNesting));
    NodePtr n = inner();
    --depth_;
    return n;
  }

  void close() {
    skip_space();
    if (!eat(")")) fail(at_end() ? "a ) is missing" : "expected ) at \"" + rest() + "\"");
  }

  std::string word() {
    const std::size_t start = pos_;
    while (!at_end() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) {
      ++pos_;
    }
    if (pos_ == start) fail("expected a name at \"" + rest() + "\"");
    return std::string(s_.substr(start, pos_ - start));
  }

  // A decimal number as JSON writes one (no hex, inf or nan), finite.
  double number() {
    const std::size_t start = pos_;
    auto digits = [&] {
      const std::size_t from = pos_;
      while (!at_end() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) ++pos_;
      return pos_ > from;
    };
    bool whole = digits();
    bool fraction = false;
    if (!at_end() && s_[pos_] == '.') {
      ++pos_;
      fraction = digits();
    }
    if (!whole && !fraction) fail("expected a number at \"" + excerpt(s_.substr(start), 20) + "\"");
    if (!at_end() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
      ++pos_;
      if (!at_end() && (s_[pos_] == '+' || s_[pos_] == '-')) ++pos_;
      if (!digits()) fail("a number's exponent has no digits");
    }
    if (!at_end() && (std::isalpha(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) {
      fail("\"" + excerpt(s_.substr(start), 20) + "\" is not a number");
    }
    const std::string text(s_.substr(start, pos_ - start));
    const double v = std::strtod(text.c_str(), nullptr);
    if (!std::isfinite(v)) fail(excerpt(text, 20) + " is beyond the range of numbers");
    return v;
  }

  NodePtr column(const std::string& name) {
    auto n = std::make_shared<Node>();
    n->op = Op::column;
    n->name = name;
    n->field = sample_field(name);
    const bool state =
        std::find(kind_.states.begin(), kind_.states.end(), name) != kind_.states.end();
    if (!n->field && !state) {
      std::string states;
      for (std::string_view s : kind_.states) states += ", " + std::string(s);
      if (is_controller_state_name(name)) {
        fail("\"" + name + "\" is not a state of the " + std::string(kind_.type) +
             " controller this step runs" +
             (states.empty() ? std::string(" (it has none)")
                             : " (it has " + states.substr(2) + ")"));
      }
      fail("unknown name \"" + excerpt(name, 20) +
           "\" (a CSV column such as theta_deg, theta_ref_deg, voltage_V, temperature_C, "
           "martensite" +
           states + ")");
    }
    if (!has_reference_ && (name == "theta_ref_deg" || name == "error_deg")) {
      fail(name + ": the step's run has no reference");
    }
    if (name == "t_s") fail("t_s: the step's end is its run_to_s");
    return n;
  }

  static NodePtr binary(Op op, NodePtr a, NodePtr b) {
    auto n = std::make_shared<Node>();
    n->op = op;
    n->a = std::move(a);
    n->b = std::move(b);
    return n;
  }

  std::string_view s_;
  const ControllerKind& kind_;
  bool has_reference_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

std::string trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return std::string(s.substr(first, s.find_last_not_of(" \t") - first + 1));
}

}  // namespace

Expectation Expectation::parse(std::string_view text, const ControllerKind& kind,
                               bool has_reference) {
  Expectation e;
  e.text_ = trimmed(text);
  if (e.text_.empty()) throw std::invalid_argument("an empty expectation");
  if (e.text_.size() > kMaxExpectationChars) {
    throw std::invalid_argument("longer than " + std::to_string(kMaxExpectationChars) +
                                " characters");
  }
  if (const auto bad = invalid_utf8_at(e.text_)) {
    throw std::invalid_argument("not valid UTF-8 text (byte " + std::to_string(*bad + 1) + ")");
  }
  e.claim_ = Parser(e.text_, kind, has_reference).claim();
  return e;
}

Expectation::Outcome Expectation::evaluate(std::span<const Sample> step) const {
  Outcome out;
  if (step.empty() || !claim_) {
    out.lhs = out.rhs = kNaN;
    return out;
  }
  out.lhs = eval(*claim_->a, step);
  out.rhs = eval(*claim_->b, step);
  const double a = out.lhs;
  const double b = out.rhs;
  switch (claim_->compare) {
    case Compare::lt:
      out.holds = a < b;
      break;
    case Compare::le:
      out.holds = a <= b;
      break;
    case Compare::gt:
      out.holds = a > b;
      break;
    case Compare::ge:
      out.holds = a >= b;
      break;
    case Compare::eq: {
      const double tol = std::isnan(claim_->tol)
                             ? kEqualRelative * std::max({1.0, std::abs(a), std::abs(b)})
                             : claim_->tol;
      out.holds = std::abs(a - b) <= tol;
      break;
    }
  }
  return out;
}

}  // namespace smarm
