#include "core/scenario/strict_reader.hpp"

#include <cmath>
#include <cstdint>

#include "core/base/text.hpp"

namespace smarm {

using nlohmann::json;

std::string json_type_name(const json& v) {
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  return "null";
}

std::string join_key(const std::string& prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
}

StrictReader::StrictReader(const json& obj, std::string prefix, const std::string& source,
                           const std::string& not_an_object)
    : obj_(obj), prefix_(std::move(prefix)), source_(source) {
  if (!obj_.is_object()) {
    fail("",
         not_an_object.empty() ? "must be an object, got " + json_type_name(obj_) : not_an_object);
  }
}

void StrictReader::fail(std::string_view key, const std::string& reason) const {
  throw ScenarioError(source_, key.empty() ? prefix_ : join_key(prefix_, key), reason);
}

const json* StrictReader::find(std::string_view key) {
  if (seen_.insert(std::string(key)).second) asked_.emplace_back(key);
  const auto it = obj_.find(std::string(key));
  return it == obj_.end() ? nullptr : &*it;
}

void StrictReader::number(std::string_view key, double& out) {
  if (const json* v = find(key)) {
    if (!v->is_number()) fail(key, "must be a number, got " + json_type_name(*v));
    out = v->get<double>();
    if (!std::isfinite(out)) fail(key, "must be a finite number");
  }
}

void StrictReader::integer(std::string_view key, long& out, long lo, long hi) {
  if (const json* v = find(key)) {
    if (!v->is_number()) fail(key, "must be a whole number, got " + json_type_name(*v));
    // 1e5 is a whole number too; 18446744073709551615 is not a long.
    const double d = v->get<double>();
    const std::string range = " from " + std::to_string(lo) + " to " + std::to_string(hi);
    if (v->is_number_float() && d != std::floor(d)) {
      fail(key, "must be a whole number" + range + " (got " + num(d) + ")");
    }
    if (v->is_number_unsigned() ? v->get<std::uint64_t>() > static_cast<std::uint64_t>(hi)
                                : !(d >= static_cast<double>(lo) && d <= static_cast<double>(hi))) {
      fail(key, "must be a whole number" + range + " (got " + v->dump() + ")");
    }
    out = v->is_number_float() ? static_cast<long>(d) : v->get<long>();
  }
}

void StrictReader::boolean(std::string_view key, bool& out) {
  if (const json* v = find(key)) {
    if (!v->is_boolean()) fail(key, "must be true or false, got " + json_type_name(*v));
    out = v->get<bool>();
  }
}

void StrictReader::string(std::string_view key, std::string& out) {
  if (const json* v = find(key)) {
    if (!v->is_string()) fail(key, "must be a string, got " + json_type_name(*v));
    out = v->get<std::string>();
    if (const auto bad = invalid_utf8_at(out)) {
      fail(key, "is not valid UTF-8 text (byte " + std::to_string(*bad + 1) + ")");
    }
  }
}

std::string StrictReader::asked() const {
  std::string list;
  for (const std::string& key : asked_) list += (list.empty() ? "" : ", ") + key;
  return list;
}

void StrictReader::finish(const std::string& reason) const {
  for (const auto& [key, value] : obj_.items()) {
    if (!seen_.contains(key)) fail(key, reason);
  }
}

}  // namespace smarm
