#pragma once

// The bank and heading references of the turns (report §4.5, §4.9, §4.10):
// a preliminary square-wave bank φ̃_ref through eq. 29's filter and, for a
// turn ended by a heading change, the ideal heading of eq. 31 through
// eq. 33's filter and the bank augmentation of eq. 35.

#include <optional>

#include "f111/manoeuvre/reference_filters.h"

namespace f111 {

// The heading change since a reference heading, unwrapped across ±180°
// (a hook turn turns 270° one way).
class HeadingTracker {
 public:
  void reset(double heading_rad);
  // The unwrapped heading for a new (wrapped) sample.
  double update(double heading_rad);
  double unwrapped_rad() const { return unwrapped_rad_; }
  double change_rad() const { return unwrapped_rad_ - start_rad_; }

 private:
  double start_rad_ = 0.0;
  double unwrapped_rad_ = 0.0;
  double last_sample_rad_ = 0.0;
};

// Which bank eq. 31 integrates into the ideal heading (docs/manoeuvres.md):
// eq. 29's filtered bank reference (chosen: the "instantaneous turn rate"
// of the "ideal" turn, the integrand eq. 32 uses for the roll-out), the
// preliminary square wave φ̃_ref, or the aircraft's bank; the last two are
// kept for comparison runs.
enum class HeadingIntegrand { kPreliminaryBank, kFilteredBank, kAircraftBank };

struct TurnReferenceSpec {
  double direction = 1.0;    // +1 right, -1 left
  double bank_ss_rad = 0.0;  // |φ_ss| (eq. 28 for a turn given in g)
  // Exactly one: the heading change Δψ (> 0) or the banking duration t_ss.
  std::optional<double> heading_change_rad;
  std::optional<double> bank_duration_s;
  HeadingIntegrand integrand = HeadingIntegrand::kFilteredBank;
};

// The aircraft motion the turn references read.
struct TurnMeasurement {
  double track_heading_rad = 0.0;  // ψw (x54)
  double bank_rad = 0.0;           // φ (x7)
  double tas_mps = 0.0;
};

struct TurnReferenceOutput {
  double bank_rad = 0.0;  // what the bank controller tracks: eq. 29, plus eq. 35 if heading-ended
  // Its rate where known (eq. 29's filter); absent with eq. 35's term, whose
  // rate the bank controller takes by differencing.
  std::optional<double> bank_rate_radps;
  double filtered_bank_rad = 0.0;     // eq. 29's output alone
  std::optional<double> heading_rad;  // eq. 33's ψ_ref (heading-terminated turns only)
  bool rolling_out = false;           // the roll-out has been commanded
};

class TurnReference {
 public:
  // Throws InputError unless the spec has exactly one termination, a
  // positive heading change or duration and 0 < |φ_ss| < 90°.
  TurnReference(const TurnReferenceSpec& spec, double start_bank_rad, double start_heading_rad);

  // Starts the roll-in at the given time (the level turn's t0; the altitude
  // change and turn's crossing of h0).
  void begin(double time_s);
  bool begun() const { return begin_time_s_.has_value(); }

  // The references at `time_s`, the heading-goal trigger evaluated first.
  TurnReferenceOutput step(double time_s, double dt_s, const TurnMeasurement& measured);

  // Eq. 32 at a speed: the heading to be gained during the roll-out.
  double roll_out_heading_change_rad(double tas_mps) const;

 private:
  TurnReferenceSpec spec_;
  double roll_out_integral_;  // eq. 32 at V = 1 m/s, so ψ_rec = this / V
  CriticallyDampedFilter bank_filter_;
  CriticallyDampedFilter heading_filter_;
  HeadingTracker heading_;
  std::optional<double> begin_time_s_;
  bool rolling_out_ = false;
  double ideal_heading_change_rad_ = 0.0;  // ψ̃_ref - ψ0, signed by direction
};

// The hook turn (§4.10): φ̃_ref a step doublet, +φ_ss in the first
// direction until the heading has changed by 90°, then -φ_ss until it has
// changed by 270° the other way (net 180°), then wings level. No roll-out
// anticipation and no eq. 35 closure, as in the report.
inline constexpr double kHookTurnFirstHeadingChange_rad = 1.5707963267948966;  // 90°
inline constexpr double kHookTurnSecondHeadingChange_rad = 4.71238898038469;   // 270°

class HookTurnReference {
 public:
  // Throws InputError unless 0 < |φ_ss| < 90°.
  HookTurnReference(double direction, double bank_ss_rad, double start_bank_rad,
                    double start_heading_rad, double start_time_s);

  // stage 0 before the start, 1 first turn, 2 reversal, 3 wings level.
  int stage() const { return stage_; }
  ReferenceSample step(double time_s, double dt_s, double track_heading_rad);

 private:
  double direction_;
  double bank_ss_rad_;
  double start_time_s_;
  CriticallyDampedFilter bank_filter_;
  HeadingTracker heading_;
  int stage_ = 0;
};

}  // namespace f111
