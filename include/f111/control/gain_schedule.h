#pragma once

// Controller gain schedules as data (issue 26; docs/gain_schedules.md).
//
// A GainSchedule gives the fifteen gains of the five state-variable
// controllers (§3.2) as functions of the flight condition at a manoeuvre's
// start, where §3.3 evaluates them once and holds them. Two forms:
//
//  - kTable6: the report's Table 6, its formulas and branch criteria
//    exactly as schedule_controller_gains() evaluates them (the `report`
//    schedule). Table 6 is a set of closed-form expressions in Λ, M, h and
//    q̄, not a table, and its coefficients are the report's printed
//    numbers: they stay named constants in controller_gains.cc so that the
//    `report` schedule is bit-identical to the program before schedules
//    were data.
//  - kGrid: each gain a table over any of sweep_deg, mach, altitude_ft and
//    mass_kg, interpolated multilinearly by the database's table machinery
//    (database/table.h) and clamped at the grid's edges (never
//    extrapolated). This is what `f111sim tune` writes: a fitted schedule
//    for one plant.
//
// Either form carries the structural options that are not the report's
// (each off in the `report` schedule): they change the loops' laws, not a
// gain's value, so a schedule names them once for every condition.

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "f111/control/controller_gains.h"
#include "f111/database/table.h"

namespace f111 {

// The fifteen scheduled gains, in the order of the schedule file's keys.
inline constexpr std::size_t kScheduledGainCount = 15;

// "alpha_proportional_per_deg", ..., "velocity_derivative_per_mps2": the
// controller and the gain's field name in gain_overrides, joined by "_"
// (the table names of a schedule file).
std::span<const std::string_view, kScheduledGainCount> scheduled_gain_names();
// The index of a name in scheduled_gain_names(), or nothing.
std::optional<std::size_t> scheduled_gain_index(std::string_view name);
// The gain at `index` of `gains` (scheduled_gain_names() order).
double scheduled_gain(const ControllerGains& gains, std::size_t index);
double& scheduled_gain(ControllerGains& gains, std::size_t index);

enum class GainScheduleForm { kTable6, kGrid };

// The laws that are not the report's (docs/controllers.md), switched on for
// every manoeuvre flown with the schedule.
struct GainScheduleStructure {
  // AltitudeGains::turn_stick_feedforward.
  bool turn_stick_feedforward = false;
  // AltitudeGains::turn_feedforward_lead_s (with the feed-forward on).
  double turn_feedforward_lead_s = 0.0;
  // AltitudeGains::turn_normal_accel_margin_g.
  double turn_normal_accel_margin_g = 0.0;
  // AltitudeGains::climb_feedforward.
  bool climb_feedforward = false;
  // AltitudeGains::climb_angle_reference.
  bool climb_angle_reference = false;
  // AltitudeGains::normal_accel_limit_feedback.
  double normal_accel_limit_feedback = 0.0;
  // VelocityGains::climb_thrust_feedforward.
  bool climb_thrust_feedforward = false;
  // VelocityGains::speed_change_thrust_feedforward.
  bool speed_change_thrust_feedforward = false;
  // VelocityGains::turn_thrust_feedforward.
  bool turn_thrust_feedforward = false;
  // BankGains::integrate_near_reference_only.
  bool bank_integrate_near_reference_only = false;
};

// The longest lead a feed-forward may take (several times the aircraft's
// 0.6 s normal-acceleration lag, §5.2).
inline constexpr double kMaxTurnFeedforwardLead_s = 5.0;
// The largest a_n limit feedback (AltitudeGains::normal_accel_limit_feedback).
inline constexpr double kMaxNormalAccelLimitFeedback = 5.0;
// The widest a_n margin a turn's stick bound may take.
inline constexpr double kMaxTurnNormalAccelMargin_g = 2.0;

// Where a schedule came from, recorded in summary.json.
struct GainScheduleIdentity {
  std::string name;    // "report", "tuned", or the file's own "name"
  std::string source;  // the file read, empty for one built in code
  std::string hash;    // "fnv1a64:<16 hex digits>" of the file's bytes, empty for one built in code
};

struct GainSchedule {
  GainScheduleIdentity identity;
  std::string description;
  // The database the schedule was made for ("windtunnel", "flighttest"),
  // empty for one meant for any (Table 6).
  std::string plant;
  GainScheduleForm form = GainScheduleForm::kTable6;
  // kGrid: one table per gain, scheduled_gain_names() order, each over a
  // subset of {sweep_deg, mach, altitude_ft, mass_kg} (a 0-D table is a
  // constant gain).
  std::vector<Table> gains;
  GainScheduleStructure structure;

  // Table 6 form: gains empty. Grid form: exactly kScheduledGainCount
  // tables named as scheduled_gain_names(), each on allowed axes only.
  bool IsValid(std::string* why) const;
};

// The axes a grid gain may have.
bool is_schedule_axis(AxisKind kind);

// Table 6 (the report's schedule, built in code): identity name "report".
GainSchedule report_gain_schedule();

// The flight condition at a manoeuvre's start, with the mass a grid may
// be scheduled on (Table 6 does not use it).
struct GainScheduleInputs {
  GainScheduleCondition condition;
  double mass_kg = 30000.0;
};

// The gains at a condition, the structural options applied. Throws
// InputError for a condition Table 6 rejects (schedule_controller_gains)
// or an invalid schedule.
ControllerGains evaluate_gain_schedule(const GainSchedule& schedule,
                                       const GainScheduleInputs& inputs);

// FNV-1a (64 bit) of bytes, as "fnv1a64:" and 16 lower-case hex digits:
// the identity hash of a schedule file.
std::string fnv1a64_hash(std::string_view bytes);

}  // namespace f111
