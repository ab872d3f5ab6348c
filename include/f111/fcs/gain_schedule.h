#pragma once

#include <array>
#include <cstddef>

#include "f111/fcs/fcs_config.h"

// The command augmentation gain schedules of Tables 3 (pitch, Gp) and 4
// (roll, Gr) against Mach number and altitude, and their bilinear
// interpolation. Outside the tables:
//  - Mach above 0.9 uses the Mach 0.9 column (the report: no flight test
//    data beyond 0.9, gains fixed at their Mach 0.9 values, §2.2.2);
//  - Mach below 0.4 uses the Mach 0.4 column (not specified by the report);
//  - altitude is clamped to 0..50 000 ft (not specified; both edge rows are
//    the constant low-dynamic-pressure gain from 40 000 ft up anyway).

namespace f111 {

inline constexpr std::size_t kGainScheduleMachCount = 6;
inline constexpr std::size_t kGainScheduleAltitudeCount = 7;

inline constexpr std::array<double, kGainScheduleMachCount> kGainScheduleMach = {0.4, 0.5, 0.6,
                                                                                 0.7, 0.8, 0.9};
inline constexpr std::array<double, kGainScheduleAltitudeCount> kGainScheduleAltitude_ft = {
    0.0, 5000.0, 10000.0, 20000.0, 30000.0, 40000.0, 50000.0};

// Rows are altitudes, columns Mach numbers, as printed.
using GainTable =
    std::array<std::array<double, kGainScheduleMachCount>, kGainScheduleAltitudeCount>;

// Table 3: control system pitch gain Gp.
inline constexpr GainTable kPitchGainTable = {{
    {-1.250, -1.084, -0.750, -0.588, -0.448, -0.349},
    {-1.250, -1.228, -0.925, -0.675, -0.508, -0.411},
    {-1.250, -1.250, -1.080, -0.794, -0.616, -0.478},
    {-1.250, -1.250, -1.250, -1.113, -0.865, -0.680},
    {-1.250, -1.250, -1.250, -1.250, -1.216, -0.984},
    {-1.250, -1.250, -1.250, -1.250, -1.250, -1.250},
    {-1.250, -1.250, -1.250, -1.250, -1.250, -1.250},
}};

// Table 4: control system roll gain Gr. The 5000 ft, Mach 0.6 entry
// (-0.447, smaller in magnitude than -0.460 at sea level) is kept as printed.
inline constexpr GainTable kRollGainTable = {{
    {-0.500, -0.500, -0.460, -0.386, -0.312, -0.251},
    {-0.500, -0.500, -0.447, -0.426, -0.347, -0.284},
    {-0.500, -0.500, -0.500, -0.468, -0.388, -0.312},
    {-0.500, -0.500, -0.500, -0.500, -0.494, -0.418},
    {-0.500, -0.500, -0.500, -0.500, -0.500, -0.500},
    {-0.500, -0.500, -0.500, -0.500, -0.500, -0.500},
    {-0.500, -0.500, -0.500, -0.500, -0.500, -0.500},
}};

// Bilinear interpolation in a gain table with the holds described above.
// Throws ComputationError for a non-finite Mach number or altitude.
double interpolate_gain(const GainTable& table, double mach, double altitude_ft);

double pitch_gain(double mach, double altitude_m);  // Gp, Table 3
double roll_gain(double mach, double altitude_m);   // Gr, Table 4

// The config with Gp and Gr scheduled for the instantaneous flight condition.
FcsConfig schedule_gains(const FcsConfig& config, double mach, double altitude_m);

}  // namespace f111
