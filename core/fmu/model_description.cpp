#include "core/fmu/model_description.hpp"

#include <cstdio>
#include <set>
#include <sstream>

#include "core/fmu/fmu_resources.hpp"
#include "core/fmu/fmu_units.hpp"
#include "core/fmu/fmu_variables.hpp"

namespace smarm {
namespace {

std::string escaped(std::string_view text) {
  std::string out;
  for (char c : text) {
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
      case '"':
        out += "&quot;";
        break;
      case '\n':
        out += "&#10;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Written to read back as the same double.
std::string real(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string_view causality(FmuCausality c) {
  return c == FmuCausality::parameter ? "parameter" : c == FmuCausality::input ? "input" : "output";
}

std::string_view variability(FmuVariability v) {
  return v == FmuVariability::fixed     ? "fixed"
         : v == FmuVariability::tunable ? "tunable"
                                        : "continuous";
}

void base_unit(std::ostream& out, const FmuUnit& u) {
  out << "      <BaseUnit";
  const std::pair<const char*, int> exps[] = {{"kg", u.kg}, {"m", u.m}, {"s", u.s},
                                              {"A", u.A},   {"K", u.K}, {"rad", u.rad}};
  for (const auto& [name, e] : exps)
    if (e != 0) out << ' ' << name << "=\"" << e << '"';
  if (u.factor != 1.0) out << " factor=\"" << real(u.factor) << '"';
  if (u.offset != 0.0) out << " offset=\"" << real(u.offset) << '"';
  out << "/>\n";
}

}  // namespace

std::string model_description_xml(const Scenario& scenario, bool plant_only, std::string_view guid,
                                  std::string_view tool) {
  const Scenario model = fmu_model_scenario(scenario, plant_only);
  const std::vector<FmuVariable> vars = fmu_variables(model, plant_only);
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"" << escaped(scenario.name)
      << "\" guid=\"" << escaped(guid) << "\" description=\""
      << escaped(std::string(
                     plant_only
                         ? "SMA-wire-actuated arm, plant only (input: wire voltage). "
                         : "SMA-wire-actuated arm with its controller (input: reference angle). ") +
                 scenario.description)
      << "\" author=\"SMArm Workbench\" generationTool=\"" << escaped(tool)
      << "\" variableNamingConvention=\"structured\" numberOfEventIndicators=\"0\">\n";
  out << "  <CoSimulation modelIdentifier=\"" << kFmuModelIdentifier
      << "\" needsExecutionTool=\"false\" canHandleVariableCommunicationStepSize=\"true\""
         " canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\""
         " canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\""
         " canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\""
         " canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"false\"/>\n";
  std::set<std::string_view> used;
  for (const FmuVariable& v : vars)
    if (const FmuUnit* u = fmu_unit(v.unit)) used.insert(u->name);
  out << "  <UnitDefinitions>\n";
  for (const FmuUnit& u : fmu_units()) {
    if (!used.contains(u.name)) continue;
    out << "    <Unit name=\"" << escaped(u.name) << "\">\n";
    base_unit(out, u);
    out << "    </Unit>\n";
  }
  out << "  </UnitDefinitions>\n";
  out << "  <LogCategories>\n"
      << "    <Category name=\"logStatusWarning\" description=\"warnings\"/>\n"
      << "    <Category name=\"logStatusDiscard\" description=\"discarded steps\"/>\n"
      << "    <Category name=\"logStatusError\" description=\"errors: a refused call, a solver "
         "failure\"/>\n"
      << "    <Category name=\"logAll\" description=\"everything\"/>\n"
      << "  </LogCategories>\n";
  out << "  <DefaultExperiment startTime=\"0\" stopTime=\"" << real(scenario.duration_s)
      << "\" tolerance=\"" << real(scenario.solver.rtol) << "\" stepSize=\""
      << real(1.0 / scenario.output_rate_hz) << "\"/>\n";
  out << "  <ModelVariables>\n";
  std::vector<std::size_t> outputs;
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const FmuVariable& v = vars[i];
    out << "    <!-- index " << i + 1 << " -->\n"
        << "    <ScalarVariable name=\"" << escaped(v.name) << "\" valueReference=\"" << v.vr
        << "\" description=\"" << escaped(v.description) << "\" causality=\""
        << causality(v.causality) << "\" variability=\"" << variability(v.variability) << '"';
    if (v.causality == FmuCausality::parameter) out << " initial=\"exact\"";
    if (v.causality == FmuCausality::output) {
      out << " initial=\"calculated\"";
      outputs.push_back(i + 1);
    }
    out << ">\n      <"
        << (v.type == FmuType::real      ? "Real"
            : v.type == FmuType::integer ? "Integer"
                                         : "Boolean");
    if (v.type == FmuType::real) {
      if (const FmuUnit* u = fmu_unit(v.unit)) out << " unit=\"" << escaped(u->name) << '"';
    }
    if (v.has_range && v.type != FmuType::boolean) {
      if (v.type == FmuType::real) {
        out << " min=\"" << real(v.min) << "\" max=\"" << real(v.max) << '"';
      } else {
        out << " min=\"" << static_cast<long long>(v.min) << "\" max=\""
            << static_cast<long long>(v.max) << '"';
      }
    }
    if (v.causality != FmuCausality::output) {
      out << " start=\"";
      if (v.type == FmuType::real) out << real(v.start);
      if (v.type == FmuType::integer) out << static_cast<long long>(v.start);
      if (v.type == FmuType::boolean) out << (v.start != 0.0 ? "true" : "false");
      out << '"';
    }
    out << "/>\n    </ScalarVariable>\n";
  }
  out << "  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n";
  for (std::size_t i : outputs) out << "      <Unknown index=\"" << i << "\"/>\n";
  out << "    </Outputs>\n    <InitialUnknowns>\n";
  for (std::size_t i : outputs) out << "      <Unknown index=\"" << i << "\"/>\n";
  out << "    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n";
  return out.str();
}

}  // namespace smarm
