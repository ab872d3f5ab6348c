#pragma once

// The FMU's interface: every variable with its value reference, causality,
// variability and start, and the GUID derived from them. The FMU's binary
// and the generator of modelDescription.xml (fmu_description_main.cc) both
// read this one table, so the two cannot disagree; the all.csv outputs come
// from the C API's column list.

#include <cstddef>
#include <string>
#include <vector>

namespace f111::fmu {

enum class Type { kReal, kInteger, kString };
enum class Causality { kParameter, kInput, kOutput };

// The trim condition and loop parameters, in value-reference order.
enum Parameter : std::size_t {
  kMass,
  kSweep,
  kMach,
  kTas,
  kAltitude,
  kDragIndex,
  kHeading,
  kTurnG,
  kTurnRate,
  kBank,
  kPullupG,
  kGamma,
  kSideslip,
  kSimulationRate,
  kRealParameterCount
};

enum Input : std::size_t { kStickLon, kStickLat, kPedal, kThrottle, kInputCount };

struct Variable {
  std::string name;
  unsigned value_reference = 0;
  Type type = Type::kReal;
  Causality causality = Causality::kParameter;
  std::string description;
  std::string unit;          // a UnitDefinitions name, or empty
  double start = 0.0;        // parameters (and, in the XML, inputs)
  std::string start_string;  // the string parameter
  std::size_t slot = 0;      // index in its group (parameter, input, output column)
};

// Value references: parameters from 0, the database name, the inputs, the
// flight status, then one per all.csv column in file order.
inline constexpr unsigned kDatabaseReference = 100;
inline constexpr unsigned kFirstInputReference = 200;
inline constexpr unsigned kStatusReference = 300;
inline constexpr unsigned kFirstColumnReference = 1000;

const std::vector<Variable>& variables();
// The variable of a value reference and type, or nullptr.
const Variable* find_variable(unsigned value_reference, Type type);

// "{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}" from every variable's name,
// reference, type and causality and the C API's version: the same for
// every build of the same interface, different when the interface changes.
const std::string& guid();

// The database variant's start value.
inline constexpr const char* kDefaultDatabase = "windtunnel";

}  // namespace f111::fmu
