#include "core/fmu/fmu_resources.hpp"

#include <cstdint>
#include <cstdio>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/base/text.hpp"

namespace smarm {
namespace {

constexpr int kFormatVersion = 1;

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// FNV-1a, 64 bits, from a seed: two seeds give the GUID's 128 bits.
std::uint64_t fnv1a(std::string_view text, std::uint64_t seed) {
  std::uint64_t h = seed;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

std::filesystem::path path_of_file_uri(std::string_view uri) {
  constexpr std::string_view scheme = "file:";
  if (uri.substr(0, scheme.size()) != scheme) {
    throw std::invalid_argument("'" + excerpt(uri) + "' is not a file: URI");
  }
  std::string_view rest = uri.substr(scheme.size());
  if (rest.substr(0, 2) == "//") {
    rest.remove_prefix(2);
    const auto slash = rest.find('/');
    const std::string_view host = rest.substr(0, slash);
    if (!host.empty() && host != "localhost") {
      throw std::invalid_argument("'" + excerpt(uri) + "' names another host");
    }
    rest = slash == std::string_view::npos ? std::string_view{} : rest.substr(slash);
  }
  if (rest.empty() || rest.front() != '/') {
    throw std::invalid_argument("'" + excerpt(uri) + "' is not an absolute path");
  }
  std::string path;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (rest[i] != '%') {
      path += rest[i];
      continue;
    }
    const int hi = i + 2 < rest.size() ? hex_digit(rest[i + 1]) : -1;
    const int lo = i + 2 < rest.size() ? hex_digit(rest[i + 2]) : -1;
    if (hi < 0 || lo < 0) throw std::invalid_argument("'" + excerpt(uri) + "' has a bad %-escape");
    const char c = static_cast<char>(hi * 16 + lo);
    if (c == '\0') throw std::invalid_argument("'" + excerpt(uri) + "' has a NUL byte");
    path += c;
    i += 2;
  }
  return path;
}

std::string fmu_settings_json(bool plant_only) {
  nlohmann::json j;
  j["format"] = "smarm-fmu";
  j["version"] = kFormatVersion;
  j["plant_only"] = plant_only;
  return j.dump(1) + "\n";
}

std::string fmu_guid(std::string_view scenario_json, bool plant_only) {
  const std::string text =
      std::to_string(kFormatVersion) + (plant_only ? "P" : "C") + std::string(scenario_json);
  const std::uint64_t a = fnv1a(text, 14695981039346656037ull);
  const std::uint64_t b = fnv1a(text, a ^ 0x9e3779b97f4a7c15ull);
  char buf[40];
  std::snprintf(buf, sizeof buf, "{%08x-%04x-%04x-%04x-%012llx}", static_cast<unsigned>(a >> 32),
                static_cast<unsigned>((a >> 16) & 0xffff), static_cast<unsigned>(a & 0xffff),
                static_cast<unsigned>(b >> 48),
                static_cast<unsigned long long>(b & 0xffffffffffffull));
  return buf;
}

FmuResources read_fmu_resources(const std::filesystem::path& folder) {
  FmuResources r;
  const std::filesystem::path settings_path = folder / kFmuSettingsFile;
  const std::string settings_text = read_scenario_text(settings_path);
  try {
    const nlohmann::json j = parse_json_text(settings_text, settings_path.string());
    if (j.at("format") != "smarm-fmu" || j.at("version") != kFormatVersion) {
      throw std::runtime_error("not the settings of this FMU version");
    }
    r.plant_only = j.at("plant_only").get<bool>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(settings_path.string() + ": " + e.what());
  }
  const std::filesystem::path scenario_path = folder / kFmuScenarioFile;
  const std::string text = read_scenario_text(scenario_path);
  r.scenario = scenario_from_json(parse_json_text(text, scenario_path.string()),
                                  scenario_path.string(), folder);
  r.guid = fmu_guid(text, r.plant_only);
  return r;
}

}  // namespace smarm
