#include "core/study/sweep_identity.hpp"

#include <cstdio>
#include <sstream>

#include "core/io/csv.hpp"
#include "core/sim/metrics.hpp"
#include "core/study/fnv1a.hpp"

namespace smarm {
namespace {

// The shortest text that reads back as the same double (the time column's of a CSV log).
void put(std::ostream& out, double v) {
  out << ' ';
  write_csv_time(out, v);
}

const char* law_name(SampleAxis::Law law) {
  switch (law) {
    case SampleAxis::Law::normal:
      return "normal";
    case SampleAxis::Law::uniform:
      return "uniform";
    case SampleAxis::Law::lognormal:
      break;
  }
  return "lognormal";
}

}  // namespace

std::uint64_t sweep_identity(const Scenario& base, const SweepPlan& plan, double metrics_from_s,
                             const std::optional<VerifySettings>& verify) {
  // One line per part, each starting with its name: no two different sweeps write the same
  // text (a key holds no space or line break; the JSON holds no line break).
  std::ostringstream text;
  text << "smarm sweep format " << kSweepFormat << '\n';
  text << "scenario " << scenario_to_json(base).dump() << '\n';
  for (const GridAxis& a : plan.grid) {
    text << "grid " << a.key;
    for (const double v : a.values) put(text, v);
    text << '\n';
  }
  for (const SampleAxis& a : plan.sampled) {
    text << "sample " << a.key << ' ' << law_name(a.law);
    put(text, a.a);
    put(text, a.b);
    text << '\n';
  }
  text << "samples " << (plan.sampled.empty() ? 0 : plan.samples) << '\n';
  text << "seed " << (plan.sampled.empty() ? 0 : plan.seed) << '\n';  // no draws: no seed
  text << "metrics_from_s";
  put(text, metrics_from_s);
  text << "\ncolumns";
  for (const MetricInfo& m : kMetrics)
    if (m.reproducible) text << ' ' << m.name;
  text << '\n';
  // Only a verified sweep has this line: the identities of the others stay as they were.
  if (verify) text << "verify " << verify->perturbations << " seed " << verify->seed << '\n';
  return fnv1a64(text.str());
}

std::string identity_text(std::uint64_t identity) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(identity));
  return buf;
}

}  // namespace smarm
