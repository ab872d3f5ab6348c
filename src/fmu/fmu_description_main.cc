// Writes the FMU's modelDescription.xml (FMI 2.0, §2.2) from the variable
// table the FMU's binary reads (fmu_model.h):
//   f111sim_fmu_description <output file> <data dir holding database/>
// The inputs' start values are the controls of the trim at the parameters'
// start values (the default condition), computed here with the C API, so
// an importer that sets every input to its start value flies exactly the
// trim the FMU computes at that condition (docs/fmu.md).

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "f111sim.h"
#include "fmu_model.h"

namespace {

using f111::fmu::Causality;
using f111::fmu::Type;
using f111::fmu::Variable;

std::string escaped(const std::string& text) {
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
      default:
        out += c;
    }
  }
  return out;
}

// Shortest text that reads back as the same double.
std::string real_text(double value) {
  char text[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof(text), "%.*g", digits, value);
    if (std::strtod(text, nullptr) == value) break;
  }
  return text;
}

bool default_trim_controls(const char* data_dir, f111sim_controls* controls) {
  f111sim_database* database = nullptr;
  if (f111sim_database_load(data_dir, f111::fmu::kDefaultDatabase, &database) != F111SIM_OK) {
    std::cerr << f111sim_last_error() << '\n';
    return false;
  }
  f111sim_trim_condition condition;
  f111sim_trim_condition_init(&condition);
  for (const Variable& v : f111::fmu::variables()) {
    if (v.causality != Causality::kParameter || v.type != Type::kReal) continue;
    if (v.name == "mass_kg") condition.mass_kg = v.start;
    if (v.name == "sweep_deg") condition.sweep_deg = v.start;
    if (v.name == "mach") condition.mach = v.start;
    if (v.name == "altitude_ft") condition.altitude_ft = v.start;
  }
  f111sim_trim_result* trim = nullptr;
  const int result = f111sim_trim(database, &condition, &trim);
  const bool ok = result == F111SIM_OK && f111sim_trim_controls(trim, controls) == F111SIM_OK;
  if (!ok) std::cerr << f111sim_last_error() << '\n';
  f111sim_trim_free(trim);
  f111sim_database_free(database);
  return ok;
}

const char* causality_name(Causality causality) {
  switch (causality) {
    case Causality::kParameter:
      return "parameter";
    case Causality::kInput:
      return "input";
    case Causality::kOutput:
      return "output";
  }
  return "local";
}

void write_variable(std::ostream& out, const Variable& v, std::size_t index,
                    const f111sim_controls& start_controls) {
  out << "    <!-- " << index << " -->\n";
  out << "    <ScalarVariable name=\"" << escaped(v.name) << "\" valueReference=\""
      << v.value_reference << "\" description=\"" << escaped(v.description) << "\" causality=\""
      << causality_name(v.causality) << "\"";
  switch (v.causality) {
    case Causality::kParameter:
      out << " variability=\"fixed\" initial=\"exact\">\n";
      break;
    case Causality::kInput:
      out << " variability=\"continuous\">\n";
      break;
    case Causality::kOutput:
      out << " variability=\"" << (v.type == Type::kInteger ? "discrete" : "continuous")
          << "\" initial=\"calculated\">\n";
      break;
  }
  const std::string unit = v.unit.empty() ? "" : " unit=\"" + escaped(v.unit) + "\"";
  if (v.type == Type::kString) {
    out << "      <String start=\"" << escaped(v.start_string) << "\"/>\n";
  } else if (v.type == Type::kInteger) {
    out << "      <Integer/>\n";
  } else if (v.causality == Causality::kParameter) {
    out << "      <Real start=\"" << real_text(v.start) << "\"" << unit << "/>\n";
  } else if (v.causality == Causality::kInput) {
    const double starts[] = {start_controls.stick_lon, start_controls.stick_lat,
                             start_controls.pedal, start_controls.throttle};
    out << "      <Real start=\"" << real_text(starts[v.slot]) << "\"" << unit << "/>\n";
  } else {
    out << "      <Real" << unit << "/>\n";
  }
  out << "    </ScalarVariable>\n";
}

// Units by their SI base-unit exponents and factor to SI (§2.2.2).
void write_units(std::ostream& out) {
  struct Unit {
    const char* name;
    const char* base;  // the BaseUnit attributes
  };
  static const Unit kUnits[] = {
      {"kg", "kg=\"1\""},
      {"m", "m=\"1\""},
      {"ft", "m=\"1\" factor=\"0.3048\""},
      {"s", "s=\"1\""},
      {"Hz", "s=\"-1\""},
      {"m/s", "m=\"1\" s=\"-1\""},
      {"m/s2", "m=\"1\" s=\"-2\""},
      {"kg/s", "kg=\"1\" s=\"-1\""},
      {"rad", "rad=\"1\""},
      {"deg", "rad=\"1\" factor=\"0.017453292519943295\""},
      {"rad/s", "rad=\"1\" s=\"-1\""},
      {"deg/s", "rad=\"1\" s=\"-1\" factor=\"0.017453292519943295\""},
      {"rad/s2", "rad=\"1\" s=\"-2\""},
      {"N", "kg=\"1\" m=\"1\" s=\"-2\""},
      {"Pa", "kg=\"1\" m=\"-1\" s=\"-2\""},
      {"K", "K=\"1\""},
  };
  out << "  <UnitDefinitions>\n";
  for (const Unit& u : kUnits) {
    out << "    <Unit name=\"" << escaped(u.name) << "\"><BaseUnit " << u.base << "/></Unit>\n";
  }
  out << "  </UnitDefinitions>\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: f111sim_fmu_description <modelDescription.xml> <data dir>\n";
    return 2;
  }
  f111sim_controls start_controls{};
  if (!default_trim_controls(argv[2], &start_controls)) return 1;
  std::ofstream out(argv[1]);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"f111sim\" guid=\""
      << f111::fmu::guid() << "\"\n"
      << "  description=\"F-111C flight dynamics after DSTO-RR-0129: trimmed at the parameters, "
         "flown under the pilot's inputs at the simulation rate\"\n"
      << "  generationTool=\"f111sim " << f111sim_version()
      << "\" variableNamingConvention=\"flat\" numberOfEventIndicators=\"0\">\n"
      << "  <CoSimulation modelIdentifier=\"f111sim\" needsExecutionTool=\"false\"\n"
      << "    canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\"\n"
      << "    maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\"\n"
      << "    canBeInstantiatedOnlyOncePerProcess=\"false\" "
         "canNotUseMemoryManagementFunctions=\"true\"\n"
      << "    canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\"\n"
      << "    providesDirectionalDerivative=\"false\"/>\n";
  write_units(out);
  out << "  <LogCategories>\n"
      << "    <Category name=\"logStatusError\" description=\"Calls that fail, and why\"/>\n"
      << "    <Category name=\"logStatusWarning\" description=\"Warnings\"/>\n"
      << "    <Category name=\"logStatusDiscard\" description=\"The flight ended (ground contact, "
         "divergence)\"/>\n"
      << "    <Category name=\"logEvents\" description=\"Trims, resets, restored states\"/>\n"
      << "    <Category name=\"logCalls\" description=\"Every FMI call\"/>\n"
      << "  </LogCategories>\n"
      << "  <DefaultExperiment startTime=\"0\" stopTime=\"20\" stepSize=\"0.05\"/>\n"
      << "  <ModelVariables>\n";
  const auto& variables = f111::fmu::variables();
  for (std::size_t i = 0; i < variables.size(); ++i) {
    write_variable(out, variables[i], i + 1, start_controls);
  }
  out << "  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n";
  for (std::size_t i = 0; i < variables.size(); ++i) {
    if (variables[i].causality == Causality::kOutput) {
      out << "      <Unknown index=\"" << i + 1 << "\"/>\n";
    }
  }
  out << "    </Outputs>\n    <InitialUnknowns>\n";
  for (std::size_t i = 0; i < variables.size(); ++i) {
    if (variables[i].causality == Causality::kOutput) {
      out << "      <Unknown index=\"" << i + 1 << "\"/>\n";
    }
  }
  out << "    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n";
  out.close();
  if (!out) {
    std::cerr << "f111sim_fmu_description: could not write " << argv[1] << '\n';
    return 1;
  }
  return 0;
}
