// The one error of bad input to a scenario or a lesson: where, which key, why, on one line.
#pragma once

#include <stdexcept>
#include <string>

namespace smarm {

/// Bad input: where (file, or file:line:column), which key (dotted path, may be empty), why.
/// what() is "where: key: reason" ("where: reason" without a key), printable on one line:
/// control bytes and bytes that are not UTF-8 escaped, a key longer than a few dozen bytes
/// cut (key() is the key as given).
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string where, std::string key, std::string reason);
  const std::string& where() const { return where_; }
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string where_;
  std::string key_;
  std::string reason_;
};

}  // namespace smarm
