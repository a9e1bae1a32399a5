// A small FMI 2.0 co-simulation importer for the tests (no FMI importer is packaged in
// Debian): makes an FMU with the real `smarm fmu`, unpacks it with Python's zipfile (an
// independent reader of the archive), dlopen()s its binary and calls the fmi2 functions
// through dlsym, as Simulink or FMPy would. The logger keeps every message.
#pragma once

#include <dlfcn.h>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/fmu/fmi2_api.hpp"

namespace smarm::test {

/// A shell command's standard output and exit status.
struct Shell {
  std::string out;
  int status = 0;
};
inline Shell shell(const std::string& command) {
  Shell r;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return {"popen failed", -1};
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int s = pclose(p);
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  return r;
}

inline std::string quoted(const std::filesystem::path& p) {
  std::string s = "'";
  s += p.string();
  s += '\'';
  return s;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The modelDescription.xml attribute `name` of the ScalarVariable called `variable`, read
/// with a plain text search (the full check of the document is check_model_description.py).
inline std::string variable_attribute(const std::string& xml, const std::string& variable,
                                      const std::string& name) {
  const auto at = xml.find("name=\"" + variable + "\"");
  if (at == std::string::npos) return {};
  const auto start = xml.rfind("<ScalarVariable", at);
  const auto end = xml.find("</ScalarVariable>", at);
  const std::string element = xml.substr(start, end - start);
  const auto a = element.find(" " + name + "=\"");
  if (a == std::string::npos) return {};
  const auto v = a + name.size() + 3;
  return element.substr(v, element.find('"', v) - v);
}

/// An unpacked FMU and its binary, loaded.
class FmuHost {
 public:
  /// Makes `name`.fmu in `dir` with `smarm fmu ARGS` and unpacks it into dir/name.
  FmuHost(const std::filesystem::path& dir, const std::string& name, const std::string& args) {
    fmu_ = dir / (name + ".fmu");
    root_ = dir / name;
    const Shell made = shell(std::string(SMARM_CLI) + " fmu " + quoted(fmu_) + " " + args);
    if (made.status != 0) throw std::runtime_error("smarm fmu failed: " + made.out);
    const Shell unzip = shell("python3 -m zipfile -e " + quoted(fmu_) + " " + quoted(root_));
    if (unzip.status != 0) throw std::runtime_error("unzip failed: " + unzip.out);
    model_description_ = read_text(root_ / "modelDescription.xml");
    guid_ = attribute("guid");
    handle_ = dlopen((root_ / "binaries/linux64/smarm_arm.so").c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle_) throw std::runtime_error(std::string("dlopen: ") + dlerror());
  }
  ~FmuHost() {
    if (handle_) dlclose(handle_);
  }
  FmuHost(const FmuHost&) = delete;
  FmuHost& operator=(const FmuHost&) = delete;

  /// A function of the binary, by name (nullptr when it does not export it).
  template <class F>
  F* fn(const char* name) const {
    return reinterpret_cast<F*>(dlsym(handle_, name));
  }

  const std::string& guid() const { return guid_; }
  const std::string& model_description() const { return model_description_; }
  std::filesystem::path root() const { return root_; }
  std::filesystem::path binary() const { return root_ / "binaries/linux64/smarm_arm.so"; }
  std::string resource_uri() const { return "file://" + (root_ / "resources").string(); }

  /// The value reference of a variable, from modelDescription.xml.
  fmi2ValueReference vr(const std::string& variable) const {
    const std::string v = variable_attribute(model_description_, variable, "valueReference");
    if (v.empty()) throw std::runtime_error("no variable " + variable);
    return static_cast<fmi2ValueReference>(std::stoul(v));
  }

 private:
  std::string attribute(const std::string& name) const {
    const auto a = model_description_.find(" " + name + "=\"");
    const auto v = a + name.size() + 3;
    return model_description_.substr(v, model_description_.find('"', v) - v);
  }

  std::filesystem::path fmu_, root_;
  std::string model_description_, guid_;
  void* handle_ = nullptr;
};

/// Every message an instance logged, with its status.
struct Log {
  std::vector<std::pair<fmi2Status, std::string>> messages;
  std::string last() const { return messages.empty() ? "" : messages.back().second; }
};

inline void logger(fmi2ComponentEnvironment env, fmi2String, fmi2Status status, fmi2String,
                   fmi2String format, ...) {
  char buf[2048];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  static_cast<Log*>(env)->messages.emplace_back(status, buf);
}

/// One instance of the FMU through the C functions.
class Instance {
 public:
  Instance(const FmuHost& host, const std::string& name = "arm")
      : host_(host), callbacks_{&logger, nullptr, nullptr, nullptr, &log_} {
    auto instantiate = host.fn<decltype(fmi2Instantiate)>("fmi2Instantiate");
    c_ = instantiate(name.c_str(), fmi2CoSimulation, host.guid().c_str(),
                     host.resource_uri().c_str(), &callbacks_, fmi2False, fmi2False);
    if (!c_) throw std::runtime_error("fmi2Instantiate failed: " + log_.last());
  }
  ~Instance() {
    if (c_) host_.fn<decltype(fmi2FreeInstance)>("fmi2FreeInstance")(c_);
  }
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  fmi2Component c() const { return c_; }
  Log& log() { return log_; }

  /// Setup (start 0, no tolerance), enter and exit initialisation.
  void initialize() {
    check(host_.fn<decltype(fmi2SetupExperiment)>("fmi2SetupExperiment")(c_, fmi2False, 0.0, 0.0,
                                                                         fmi2False, 0.0),
          "fmi2SetupExperiment");
    check(host_.fn<decltype(fmi2EnterInitializationMode)>("fmi2EnterInitializationMode")(c_),
          "fmi2EnterInitializationMode");
    check(host_.fn<decltype(fmi2ExitInitializationMode)>("fmi2ExitInitializationMode")(c_),
          "fmi2ExitInitializationMode");
  }
  fmi2Status step(double t, double h) {
    return host_.fn<decltype(fmi2DoStep)>("fmi2DoStep")(c_, t, h, fmi2False);
  }
  double real(const std::string& variable) {
    const fmi2ValueReference vr = host_.vr(variable);
    double v = 0;
    check(host_.fn<decltype(fmi2GetReal)>("fmi2GetReal")(c_, &vr, 1, &v), "fmi2GetReal");
    return v;
  }
  fmi2Status set_real(const std::string& variable, double value) {
    const fmi2ValueReference vr = host_.vr(variable);
    return host_.fn<decltype(fmi2SetReal)>("fmi2SetReal")(c_, &vr, 1, &value);
  }

  void check(fmi2Status s, const char* call) {
    if (s != fmi2OK) throw std::runtime_error(std::string(call) + " failed: " + log_.last());
  }

 private:
  const FmuHost& host_;
  Log log_;
  fmi2CallbackFunctions callbacks_;
  fmi2Component c_ = nullptr;
};

}  // namespace smarm::test
