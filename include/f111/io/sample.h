#pragma once

// One output sample of a flight (issue 7's all.csv row) and the column
// table that names, orders and extracts every field. The report's subset
// files (§6.2: longitudinal, lateral, positional, mass, thrust/drag) are
// lists of these column names.

#include <array>
#include <span>
#include <string_view>

#include "f111/aircraft/aircraft.h"
#include "f111/manoeuvre/manoeuvre.h"

namespace f111 {

struct Sample {
  double time_s = 0.0;
  int manoeuvre = 0;  // 1-based index in the scenario; 0 before the first
  AircraftState state;
  PilotInputs inputs;
  AircraftOutputs outputs;
  ManoeuvreReferences references;
  // The turbulence alone (no gusts, no wind) at this instant, body axes:
  // u_g, v_g, w_g in m/s and p_g, q_g, r_g in rad/s; zero in calm air. The
  // total air-mass velocity is outputs.airframe.air_mass_velocity_ned_mps.
  BodyVector turbulence_mps;
  BodyVector turbulence_rates_radps;
};

Sample make_sample(double time_s, int manoeuvre, const AircraftState& state,
                   const PilotInputs& inputs, const AircraftOutputs& outputs,
                   const ManoeuvreReferences& references);

struct Column {
  std::string_view name;
  double (*value)(const Sample&);
};

// Every column of all.csv, in order (SI names, as issue 7 lists them).
std::span<const Column> all_columns();

// Every column's value, in all_columns() order, into values (which has
// all_columns().size() elements): the same doubles as each column's value(),
// without a call through a pointer per column.
void column_values(const Sample& sample, std::span<double> values);

// The value of a column by name; throws std::out_of_range for an unknown one.
double column_value(const Sample& sample, std::string_view name);

// The report's subset files (§6.2), each a file name and its columns.
struct SubsetFile {
  std::string_view file_name;
  std::span<const std::string_view> columns;
};
std::span<const SubsetFile> subset_files();

}  // namespace f111
