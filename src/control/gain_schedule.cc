#include "f111/control/gain_schedule.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>

#include "f111/common/error.h"

namespace f111 {

namespace {

constexpr std::array<std::string_view, kScheduledGainCount> kGainNames = {
    "alpha_proportional_per_deg",       "alpha_integral_per_deg_s",
    "alpha_alpha_rate_per_degps",       "altitude_proportional_per_m",
    "altitude_derivative_per_mps",      "altitude_climb_angle_per_deg",
    "climb_angle_proportional_per_deg", "climb_angle_integral_per_deg_s",
    "climb_angle_climb_rate_per_degps", "bank_proportional_per_deg",
    "bank_integral_per_deg_s",          "bank_derivative_per_degps",
    "velocity_proportional_per_mps",    "velocity_integral_per_m",
    "velocity_derivative_per_mps2"};

// The members of ControllerGains in kGainNames order.
std::array<double*, kScheduledGainCount> gain_members(ControllerGains& g) {
  return {&g.alpha.proportional_per_deg,       &g.alpha.integral_per_deg_s,
          &g.alpha.alpha_rate_per_degps,       &g.altitude.proportional_per_m,
          &g.altitude.derivative_per_mps,      &g.altitude.climb_angle_per_deg,
          &g.climb_angle.proportional_per_deg, &g.climb_angle.integral_per_deg_s,
          &g.climb_angle.climb_rate_per_degps, &g.bank.proportional_per_deg,
          &g.bank.integral_per_deg_s,          &g.bank.derivative_per_degps,
          &g.velocity.proportional_per_mps,    &g.velocity.integral_per_m,
          &g.velocity.derivative_per_mps2};
}

void apply_structure(const GainScheduleStructure& s, ControllerGains& g) {
  g.altitude.turn_stick_feedforward = s.turn_stick_feedforward;
  g.altitude.turn_feedforward_lead_s = s.turn_feedforward_lead_s;
  g.altitude.turn_normal_accel_margin_g = s.turn_normal_accel_margin_g;
  g.altitude.climb_feedforward = s.climb_feedforward;
  g.altitude.climb_angle_reference = s.climb_angle_reference;
  g.altitude.normal_accel_limit_feedback = s.normal_accel_limit_feedback;
  g.velocity.climb_thrust_feedforward = s.climb_thrust_feedforward;
  g.velocity.speed_change_thrust_feedforward = s.speed_change_thrust_feedforward;
  g.velocity.turn_thrust_feedforward = s.turn_thrust_feedforward;
  g.bank.integrate_near_reference_only = s.bank_integrate_near_reference_only;
}

double axis_value(AxisKind kind, const GainScheduleInputs& in) {
  switch (kind) {
    case AxisKind::kSweepDeg:
      return in.condition.sweep_deg;
    case AxisKind::kMach:
      return in.condition.mach;
    case AxisKind::kAltitudeFt:
      return in.condition.altitude_ft;
    case AxisKind::kMassKg:
      return in.mass_kg;
    default:
      return 0.0;  // excluded by IsValid
  }
}

ControllerGains evaluate_grid(const GainSchedule& schedule, const GainScheduleInputs& in) {
  ControllerGains g;
  const std::array<double*, kScheduledGainCount> members = gain_members(g);
  for (std::size_t i = 0; i < kScheduledGainCount; ++i) {
    const Table& table = schedule.gains[i];
    std::array<double, kMaxTableDimensions> values{};
    for (std::size_t d = 0; d < table.dimensions(); ++d) {
      values[d] = axis_value(table.axes()[d].kind, in);
    }
    *members[i] = table.lookup(std::span<const double>(values.data(), table.dimensions()));
  }
  return g;
}

}  // namespace

std::span<const std::string_view, kScheduledGainCount> scheduled_gain_names() { return kGainNames; }

std::optional<std::size_t> scheduled_gain_index(std::string_view name) {
  const auto* it = std::find(kGainNames.begin(), kGainNames.end(), name);
  if (it == kGainNames.end()) {
    return std::nullopt;
  }
  return static_cast<std::size_t>(it - kGainNames.begin());
}

double scheduled_gain(const ControllerGains& gains, std::size_t index) {
  ControllerGains copy = gains;
  return *gain_members(copy).at(index);
}

double& scheduled_gain(ControllerGains& gains, std::size_t index) {
  return *gain_members(gains).at(index);
}

bool is_schedule_axis(AxisKind kind) {
  return kind == AxisKind::kSweepDeg || kind == AxisKind::kMach || kind == AxisKind::kAltitudeFt ||
         kind == AxisKind::kMassKg;
}

bool GainSchedule::IsValid(std::string* why) const {
  auto fail = [why](std::string text) {
    if (why != nullptr) {
      *why = std::move(text);
    }
    return false;
  };
  if (!(structure.turn_feedforward_lead_s >= 0.0 &&
        structure.turn_feedforward_lead_s <= kMaxTurnFeedforwardLead_s)) {
    return fail("structure.turn_feedforward_lead_s = " +
                std::to_string(structure.turn_feedforward_lead_s) + ": 0 to 5 s");
  }
  if (!(structure.normal_accel_limit_feedback >= 0.0 &&
        structure.normal_accel_limit_feedback <= kMaxNormalAccelLimitFeedback)) {
    return fail("structure.normal_accel_limit_feedback = " +
                std::to_string(structure.normal_accel_limit_feedback) + ": 0 to 5");
  }
  if (!(structure.turn_normal_accel_margin_g >= 0.0 &&
        structure.turn_normal_accel_margin_g <= kMaxTurnNormalAccelMargin_g)) {
    return fail("structure.turn_normal_accel_margin_g = " +
                std::to_string(structure.turn_normal_accel_margin_g) + ": 0 to 2 g");
  }
  if (form == GainScheduleForm::kTable6) {
    return gains.empty() ? true : fail("a table6 schedule has no gain tables");
  }
  if (gains.size() != kScheduledGainCount) {
    return fail("a grid schedule needs " + std::to_string(kScheduledGainCount) +
                " gain tables, has " + std::to_string(gains.size()));
  }
  for (std::size_t i = 0; i < kScheduledGainCount; ++i) {
    if (gains[i].name() != kGainNames[i]) {
      return fail("gain table " + std::to_string(i) + " is \"" + gains[i].name() +
                  "\", expected \"" + std::string(kGainNames[i]) + "\"");
    }
    for (const TableAxis& axis : gains[i].axes()) {
      if (!is_schedule_axis(axis.kind)) {
        return fail("gain \"" + gains[i].name() + "\" is scheduled on " +
                    std::string(axis_name(axis.kind)) +
                    "; allowed: sweep_deg, mach, altitude_ft, mass_kg");
      }
    }
  }
  return true;
}

GainSchedule report_gain_schedule() {
  GainSchedule s;
  s.identity.name = "report";
  s.description = "DSTO-RR-0129 Table 6, as printed (docs/controllers.md)";
  s.form = GainScheduleForm::kTable6;
  return s;
}

ControllerGains evaluate_gain_schedule(const GainSchedule& schedule,
                                       const GainScheduleInputs& inputs) {
  std::string why;
  if (!schedule.IsValid(&why)) {
    throw InputError(
        {"gain schedule", "schedule", schedule.identity.name, "a valid gain schedule", why});
  }
  ControllerGains g = schedule.form == GainScheduleForm::kTable6
                          ? schedule_controller_gains(inputs.condition)
                          : evaluate_grid(schedule, inputs);
  apply_structure(schedule.structure, g);
  return g;
}

std::string fnv1a64_hash(std::string_view bytes) {
  constexpr std::uint64_t kOffsetBasis = 14695981039346656037ULL;
  constexpr std::uint64_t kPrime = 1099511628211ULL;
  std::uint64_t h = kOffsetBasis;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= kPrime;
  }
  constexpr std::string_view kHex = "0123456789abcdef";
  std::string out = "fnv1a64:";
  for (int shift = 60; shift >= 0; shift -= 4) {
    out += kHex[(h >> shift) & 0xFU];
  }
  return out;
}

}  // namespace f111
