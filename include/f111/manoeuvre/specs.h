#pragma once

// The design parameters of the ten discrete manoeuvres (report §4, Tables
// 8–17) and of the general manoeuvre (§5), one plain struct per manoeuvre. Field names are the
// scenario file's JSON keys (snake_case, unit suffix); a nested struct is a nested JSON object
// ("throttle": {...}). Fields the report makes conditional on an option (e.g. the bank angle of a
// turn specified by bank angle) are std::optional: check_spec() names a missing one. Defaults are
// the report's where it has one (K_an = 1.3, eq. 40; K_T by altitude, eq. 41).
//
// visit_fields(spec, visitor) calls visitor(name, field, rule) for every
// field in declaration order, so that a parser or writer can work from these names
// alone; enums have their scenario names in enum_names().

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "f111/manoeuvre/manoeuvre.h"
#include "f111/track/track.h"

namespace f111 {

enum class TurnDirection { kLeft, kRight };
// How a turn ends: on a heading change Δψ or after a banking duration t_ss.
enum class TurnTermination { kHeadingChange, kDuration };
// A turn is specified by its steady bank φ_ss or normal acceleration
// a_n,ss; the latter becomes a bank by eq. 28.
enum class TurnSpecification { kBankAngle, kNormalAccel };
// Push-over/pull-up and pull-up: by an α change or by a_n extremes (§4.3).
enum class PitchSpecification { kAlphaChange, kNormalAccel };
// Acceleration/deceleration and back, or one way only (§4.2).
enum class SpeedChangeProfile { kAccelDecel, kOneWay };
// Absolute change in lever positions, percentage of the start lever, or a
// target lever position whatever the start (e.g. "to military", §7's
// throttle profiles, whose start lever differs from case to case).
enum class ThrottleChangeMode { kAbsolute, kPercentage, kTarget };
// The throttle of a manoeuvre whose velocity controller is optional (Table
// 7): the velocity controller holds the start speed, the lever is held,
// or a scripted step or ramp of the lever (§4.3, §4.8).
enum class ThrottleMode { kConstantSpeed, kConstantThrottle, kStep, kRamp };
// Which segments a dive-and-climb flies, and in which order (§4.8).
enum class DiveClimbSequence { kDive, kClimb, kDiveClimb, kClimbDive };
// How the V/φ/an general form flies a_n (§5.2, §3.2.6): an α reference by
// eq. 21 for the α controller, or the steady-state stick of eq. 20.
enum class NormalAccelMethod { kAlphaController, kStickPrediction };

template <class Enum>
struct EnumName {
  Enum value;
  std::string_view name;
};

inline constexpr std::array<EnumName<TurnDirection>, 2> kTurnDirectionNames = {
    {{TurnDirection::kLeft, "left"}, {TurnDirection::kRight, "right"}}};
inline constexpr std::array<EnumName<TurnTermination>, 2> kTurnTerminationNames = {
    {{TurnTermination::kHeadingChange, "heading_change"},
     {TurnTermination::kDuration, "duration"}}};
inline constexpr std::array<EnumName<TurnSpecification>, 2> kTurnSpecificationNames = {
    {{TurnSpecification::kBankAngle, "bank_angle"},
     {TurnSpecification::kNormalAccel, "normal_accel"}}};
inline constexpr std::array<EnumName<PitchSpecification>, 2> kPitchSpecificationNames = {
    {{PitchSpecification::kAlphaChange, "alpha_change"},
     {PitchSpecification::kNormalAccel, "normal_accel"}}};
inline constexpr std::array<EnumName<SpeedChangeProfile>, 2> kSpeedChangeProfileNames = {
    {{SpeedChangeProfile::kAccelDecel, "accel_decel"}, {SpeedChangeProfile::kOneWay, "one_way"}}};
inline constexpr std::array<EnumName<ThrottleChangeMode>, 3> kThrottleChangeModeNames = {
    {{ThrottleChangeMode::kAbsolute, "absolute"},
     {ThrottleChangeMode::kPercentage, "percentage"},
     {ThrottleChangeMode::kTarget, "target"}}};

// The lever offset a change asks for from `start_lever`.
constexpr double throttle_offset(ThrottleChangeMode mode, double change, double start_lever) {
  switch (mode) {
    case ThrottleChangeMode::kPercentage:
      return start_lever * change / 100.0;
    case ThrottleChangeMode::kTarget:
      return change - start_lever;
    case ThrottleChangeMode::kAbsolute:
      break;
  }
  return change;
}
inline constexpr std::array<EnumName<ThrottleMode>, 4> kThrottleModeNames = {
    {{ThrottleMode::kConstantSpeed, "constant_speed"},
     {ThrottleMode::kConstantThrottle, "constant_throttle"},
     {ThrottleMode::kStep, "step"},
     {ThrottleMode::kRamp, "ramp"}}};
inline constexpr std::array<EnumName<DiveClimbSequence>, 4> kDiveClimbSequenceNames = {
    {{DiveClimbSequence::kDive, "dive"},
     {DiveClimbSequence::kClimb, "climb"},
     {DiveClimbSequence::kDiveClimb, "dive_climb"},
     {DiveClimbSequence::kClimbDive, "climb_dive"}}};

inline constexpr std::array<EnumName<NormalAccelMethod>, 2> kNormalAccelMethodNames = {
    {{NormalAccelMethod::kAlphaController, "alpha_controller"},
     {NormalAccelMethod::kStickPrediction, "stick_prediction"}}};
// The general forms' triplets by their track names.
inline constexpr std::array<EnumName<TrackKind>, 3> kTrackKindNames = {
    {{TrackKind::kVelocityBankAltitude, track_kind_name(TrackKind::kVelocityBankAltitude)},
     {TrackKind::kVelocityBankNormalAccel, track_kind_name(TrackKind::kVelocityBankNormalAccel)},
     {TrackKind::kCartesian, track_kind_name(TrackKind::kCartesian)}}};

constexpr std::span<const EnumName<TurnDirection>> enum_names(TurnDirection) {
  return kTurnDirectionNames;
}
constexpr std::span<const EnumName<TurnTermination>> enum_names(TurnTermination) {
  return kTurnTerminationNames;
}
constexpr std::span<const EnumName<TurnSpecification>> enum_names(TurnSpecification) {
  return kTurnSpecificationNames;
}
constexpr std::span<const EnumName<PitchSpecification>> enum_names(PitchSpecification) {
  return kPitchSpecificationNames;
}
constexpr std::span<const EnumName<SpeedChangeProfile>> enum_names(SpeedChangeProfile) {
  return kSpeedChangeProfileNames;
}
constexpr std::span<const EnumName<ThrottleChangeMode>> enum_names(ThrottleChangeMode) {
  return kThrottleChangeModeNames;
}
constexpr std::span<const EnumName<ThrottleMode>> enum_names(ThrottleMode) {
  return kThrottleModeNames;
}
constexpr std::span<const EnumName<DiveClimbSequence>> enum_names(DiveClimbSequence) {
  return kDiveClimbSequenceNames;
}
constexpr std::span<const EnumName<NormalAccelMethod>> enum_names(NormalAccelMethod) {
  return kNormalAccelMethodNames;
}
constexpr std::span<const EnumName<TrackKind>> enum_names(TrackKind) { return kTrackKindNames; }

template <class Enum>
concept ManoeuvreEnum = requires(Enum value) {
  enum_names(value);
};

// The scenario name of an enum value, e.g. "left".
template <ManoeuvreEnum Enum>
constexpr std::string_view enum_name(Enum value) {
  for (const auto& entry : enum_names(Enum{})) {
    if (entry.value == value) return entry.name;
  }
  return {};
}

// The value with that scenario name, or nothing.
template <ManoeuvreEnum Enum>
constexpr std::optional<Enum> enum_from_name(std::string_view name) {
  for (const auto& entry : enum_names(Enum{})) {
    if (entry.name == name) return entry.value;
  }
  return std::nullopt;
}

// "left | right": the allowed names, for messages.
template <ManoeuvreEnum Enum>
std::string enum_allowed_names() {
  std::string text;
  for (const auto& entry : enum_names(Enum{})) {
    if (!text.empty()) text += " | ";
    text += entry.name;
  }
  return text;
}

// Eq. 40: the normal-acceleration adjustment factor of eqs. 38, 43, 44.
inline constexpr double kDefaultNormalAccelFactor = 1.3;

// The zero-lift angle of attack in eq. 24's α for an a_n reference: the
// report's -0.6° of eq. 21. Eq. 24 as printed has none (0); with 0 the
// Table 11 pull-up reaches 3 g instead of 4 g on this model and never meets
// the eq. 25 stick limit the report shows (docs/manoeuvres.md).
inline constexpr double kDefaultZeroLiftAlpha_deg = -0.6;

// The scripted or controlled throttle of manoeuvres 3, 4, 7, 8 and 9
// (JSON: "throttle": {...}). Step and ramp: the lever moves by `change`
// (lever positions, or percent of the start lever) starting `delay_s` after
// the manoeuvre starts, over `rise_time_s` (a step's is at least 0.5 s,
// the lever's full-scale time, §4.3). `upper_limit` caps the lever (the
// throttle profile's limit, §2.2.5; e.g. 5 = military); for the altitude
// changes it also sets T_max of eq. 39 (§4.7). Manoeuvres 7 and 9 allow
// constant_speed and constant_throttle only.
struct ThrottleSpec {
  ThrottleMode mode = ThrottleMode::kConstantSpeed;
  ThrottleChangeMode change_mode = ThrottleChangeMode::kAbsolute;
  std::optional<double> change;       // ΔδT (lever positions, percent) or the target lever
  std::optional<double> delay_s;      // t0T, since the manoeuvre start (step, ramp)
  std::optional<double> rise_time_s;  // t_rT (step, ramp)
  std::optional<double> upper_limit;  // lever 1..15; absent = 15
};

// 1. Level flight step change in throttle (§4.1, Table 8). Altitude held.
struct ThrottleStepSpec {
  ThrottleChangeMode change_mode = ThrottleChangeMode::kAbsolute;
  double throttle_change = 0.0;  // ΔδT (lever positions, percent) or target lever (change_mode)
  double hold_s = 0.0;           // t_h, the new lever held for; > duration = permanent
  double delay_s = 0.0;          // t0
  double duration_s = 0.0;       // t_d
};

// 2. Level flight acceleration/deceleration (§4.2, Table 9; eqs. 22–23).
struct AccelDecelSpec {
  SpeedChangeProfile profile = SpeedChangeProfile::kAccelDecel;
  double change_duration_s = 0.0;  // t_h, of the acceleration (and deceleration)
  double speed_change_pct = 0.0;   // ΔV, percent of the start TAS; negative = slow down
  double delay_s = 0.0;            // t0
  double duration_s = 0.0;         // t_d
};

// 3. Push-over/pull-up (§4.3, Table 10; eqs. 24–27): a ramp doublet in α
// or a_n. alpha_change_deg > 0 pushes over first; < 0 pulls up first.
// normal_accel_limit_g is a_n,lim: a_n,max > 1 (push-over then pull-up) or
// a_n,min < 1 (pull-up then push-over); the first extreme is 2 - a_n,lim.
struct PushOverPullUpSpec {
  ThrottleSpec throttle;
  PitchSpecification specification = PitchSpecification::kAlphaChange;
  std::optional<double> alpha_change_deg;                  // Δα (alpha_change)
  std::optional<double> alpha_rate_degps;                  // α̇ of the ramps (alpha_change)
  std::optional<double> normal_accel_limit_g;              // a_n,lim (normal_accel)
  std::optional<double> normal_accel_rate_gps;             // ȧ_n of the ramps (normal_accel)
  double zero_lift_alpha_deg = kDefaultZeroLiftAlpha_deg;  // α_zl (eq. 21); 0 = eq. 24 as printed
  double hold_s = 0.0;                                     // t_h, of each steady offset
  double delay_s = 0.0;                                    // t0
  double duration_s = 0.0;                                 // t_d
};

// 4. Pull-up (§4.4, Table 11): one half of 3. alpha_change_deg < 0 or
// normal_accel_limit_g < 1 gives a push-over.
struct PullUpSpec {
  ThrottleSpec throttle;
  PitchSpecification specification = PitchSpecification::kAlphaChange;
  std::optional<double> alpha_change_deg;
  std::optional<double> alpha_rate_degps;
  std::optional<double> normal_accel_limit_g;  // a_n,max (> 1) or a_n,min (< 1)
  std::optional<double> normal_accel_rate_gps;
  double zero_lift_alpha_deg = kDefaultZeroLiftAlpha_deg;
  double hold_s = 0.0;
  double delay_s = 0.0;
  double duration_s = 0.0;
};

// 5. Level turn by normal acceleration or bank angle (§4.5, Table 12;
// eqs. 28–35). Speed and altitude held.
struct LevelTurnSpec {
  TurnDirection direction = TurnDirection::kRight;
  TurnTermination termination = TurnTermination::kHeadingChange;
  std::optional<double> heading_change_deg;  // Δψ, > 0 (heading_change)
  std::optional<double> bank_duration_s;     // t_ss (duration)
  TurnSpecification specification = TurnSpecification::kNormalAccel;
  std::optional<double> bank_deg;        // φ_ss, > 0 (bank_angle)
  std::optional<double> normal_accel_g;  // a_n,ss, > 1 (normal_accel)
  double delay_s = 0.0;                  // t0
  double duration_s = 0.0;               // t_d
};

// 6. Level turn by angle of attack (§4.6, Table 13; eq. 36). Altitude is
// open loop.
struct AlphaTurnSpec {
  TurnDirection direction = TurnDirection::kRight;
  double alpha_change_deg = 0.0;  // Δα, > 0
  double rise_time_s = 0.0;       // t_r
  double fall_time_s = 0.0;       // t_f, >= t_r
  double hold_s = 0.0;            // t_h, excluding rise and fall
  double delay_s = 0.0;           // t0
  double duration_s = 0.0;        // t_d
};

// 7. Altitude change (§4.7, Table 14; eqs. 37–41, 25). throttle.mode is
// constant_speed or constant_throttle.
struct AltitudeChangeSpec {
  double altitude_change_ft = 0.0;  // Δh, negative for a descent
  double normal_accel_max_g = 0.0;  // a_n,max, of the pull-up
  double normal_accel_min_g = 0.0;  // a_n,min, of the push-over
  ThrottleSpec throttle;
  double delay_s = 0.0;                     // t0
  double duration_s = 0.0;                  // t_d
  double k_an = kDefaultNormalAccelFactor;  // K_an, eq. 40
  std::optional<double> k_t;                // K_T; absent = eq. 41 at the start altitude
};

// 8. Dive and climb (§4.8, Table 15; eqs. 42–46). The climb needs
// gamma_max_deg and altitude_max_ft, the dive gamma_min_deg and
// altitude_min_ft.
struct DiveClimbSpec {
  ThrottleSpec throttle;
  DiveClimbSequence sequence = DiveClimbSequence::kClimbDive;
  std::optional<double> gamma_min_deg;    // γ_min, the dive angle, < 0
  std::optional<double> gamma_max_deg;    // γ_max, the climb angle, > 0
  std::optional<double> altitude_min_ft;  // h_min, reached in the pull-up from the dive
  std::optional<double> altitude_max_ft;  // h_max, reached in the push-over from the climb
  double normal_accel_max_g = 0.0;        // a_n,max, of the pull-ups
  double normal_accel_min_g = 0.0;        // a_n,min, of the push-overs
  double delay_s = 0.0;                   // t0, before the first segment
  double duration_s = 0.0;                // t_d
  double k_an = kDefaultNormalAccelFactor;
};

// 9. Altitude change and turn (§4.9, Table 16; eqs. 37–41, 28–35, 47).
// The altitude change starts at delay_s; the turn when the altitude has
// changed by turn_start_altitude_ft (h0, strictly between 0 and Δh).
struct AltitudeChangeTurnSpec {
  double altitude_change_ft = 0.0;
  double normal_accel_max_g = 0.0;
  double normal_accel_min_g = 0.0;
  ThrottleSpec throttle;
  double turn_start_altitude_ft = 0.0;  // h0, relative to the start altitude
  TurnDirection direction = TurnDirection::kRight;
  TurnTermination termination = TurnTermination::kHeadingChange;
  std::optional<double> heading_change_deg;
  std::optional<double> bank_duration_s;
  TurnSpecification specification = TurnSpecification::kNormalAccel;
  std::optional<double> bank_deg;
  std::optional<double> normal_accel_g;  // a_n,ss (or 1/cos φ_ss) < a_n,max
  double delay_s = 0.0;
  double duration_s = 0.0;
  double k_an = kDefaultNormalAccelFactor;
  std::optional<double> k_t;
};

// 10. Hook turn (§4.10, Table 17): 90° one way, then 270° the other.
struct HookTurnSpec {
  TurnDirection direction = TurnDirection::kLeft;  // of the first turn
  TurnSpecification specification = TurnSpecification::kNormalAccel;
  std::optional<double> bank_deg;
  std::optional<double> normal_accel_g;
  double delay_s = 0.0;
  double duration_s = 0.0;
};

// The report's time advance of the a_n reference, the typical lag of the
// aircraft's normal-acceleration response (§5.2).
inline constexpr double kReportNormalAccelTimeAdvance_s = 0.6;

// 11. A general manoeuvre flown from a reference trajectory file (§5,
// Table 7): V/φ/h (§5.1), V/φ/an (§5.2) or Xe/Ye/h (§5.3). track_file is
// relative to the scenario file; parse_scenario loads it into `track`
// (not a scenario key). Options apply to one kind only: the a_n method,
// lead-lag (eqs. 48–49) and time advance to vban; the ground-track
// augmentation (eqs. 60–65) and the limits (eqs. 66–67) to xyh. A
// scripted throttle (step, ramp) or a held lever is a vban option (§5.2);
// vbh and xyh fly V by the velocity controller.
struct GeneralSpec {
  std::string track_file;
  TrackKind kind = TrackKind::kVelocityBankAltitude;
  ThrottleSpec throttle;  // constant_speed: the velocity controller tracks the file's V
  NormalAccelMethod normal_accel_method = NormalAccelMethod::kAlphaController;
  bool lead_lag_filter = false;                            // eqs. 48–49
  double time_advance_s = 0.0;                             // 0 or the report's 0.6 s
  double zero_lift_alpha_deg = kDefaultZeroLiftAlpha_deg;  // α_zl of eq. 21
  bool ground_track_augmentation = false;                  // eqs. 60–65
  std::optional<double> turn_normal_accel_limit_g;         // a_n,turn, eq. 66
  std::optional<double> normal_accel_limit_g;              // a_n,max, eq. 67; > a_n,turn
  std::optional<double> duration_s;                        // absent: the track's duration
  std::shared_ptr<const Track> track;                      // loaded; not visited
};

using ManoeuvreSpec = std::variant<ThrottleStepSpec, AccelDecelSpec, PushOverPullUpSpec, PullUpSpec,
                                   LevelTurnSpec, AlphaTurnSpec, AltitudeChangeSpec, DiveClimbSpec,
                                   AltitudeChangeTurnSpec, HookTurnSpec, GeneralSpec>;

// The scenario type name of each spec: "throttle_step", "accel_decel",
// "pushover_pullup", "pullup", "level_turn", "alpha_turn",
// "altitude_change", "dive_climb", "altitude_change_turn", "hook_turn",
// "general".
std::string_view manoeuvre_type_name(const ManoeuvreSpec& spec);

// All eleven names in the order of the variant (§4, then §5).
std::span<const std::string_view> manoeuvre_type_names();

// A default-constructed spec of the named type, or nothing for an unknown
// name (a parser then fills it in with visit_fields).
std::optional<ManoeuvreSpec> make_default_spec(std::string_view type_name);

// One problem with a spec: the field (as in the JSON, nested fields joined
// by '/', e.g. "throttle/rise_time_s"), its value as text ("missing" for an
// absent required field) and what is allowed.
struct SpecProblem {
  std::string field;
  std::string value;
  std::string allowed;
  std::string message;  // what is wrong, in words
};

// The problems of a general spec's loaded track against the spec: the
// track's kind and duration_s within the track (empty without a track).
std::vector<SpecProblem> check_general_track(const GeneralSpec& spec);

// Every problem the report's rules find in a spec (empty when valid):
// ranges, fields required by the chosen options, and the report's
// consistency rules (fall time not shorter than rise time in 6, a step's
// rise time at least 0.5 s, γ_min < 0 < γ_max and h_min < h_max in 8,
// h0 between 0 and Δh and a_n,ss < a_n,max in 9, ...). Rules that need the
// start flight condition (e.g. h_max above the start altitude) are checked
// by start().
std::vector<SpecProblem> check_spec(const ManoeuvreSpec& spec);

// The generator for a spec. Throws InputError (source "manoeuvre <type>",
// the first problem's field) if check_spec finds any problem.
std::unique_ptr<Manoeuvre> make_manoeuvre(const ManoeuvreSpec& spec);

// How a scenario file treats a field: it must be given (a design
// parameter the report asks for), it may be left out for the report's
// default, or it is a std::optional that check_spec() requires only under
// some options (or never: throttle upper_limit, k_t).
enum class FieldRule { kRequired, kDefaulted, kOptional };

// visit_fields(spec, visitor): visitor(std::string_view name, Field& field,
// FieldRule rule) for every field of the spec in declaration order (const
// or not). A ThrottleSpec field is passed whole; visit it in turn.
template <class Spec, class Visitor>
requires std::is_same_v<std::remove_const_t<Spec>, ThrottleSpec>
void visit_fields(Spec& s, Visitor&& v) {
  v("mode", s.mode, FieldRule::kRequired);
  v("change_mode", s.change_mode, FieldRule::kDefaulted);
  v("change", s.change, FieldRule::kOptional);
  v("delay_s", s.delay_s, FieldRule::kOptional);
  v("rise_time_s", s.rise_time_s, FieldRule::kOptional);
  v("upper_limit", s.upper_limit, FieldRule::kOptional);
}

template <class Spec, class Visitor>
requires std::is_same_v<std::remove_const_t<Spec>, ThrottleStepSpec>
void visit_fields(Spec& s, Visitor&& v) {
  v("change_mode", s.change_mode, FieldRule::kRequired);
  v("throttle_change", s.throttle_change, FieldRule::kRequired);
  v("hold_s", s.hold_s, FieldRule::kRequired);
  v("delay_s", s.delay_s, FieldRule::kRequired);
  v("duration_s", s.duration_s, FieldRule::kRequired);
}

template <class Spec, class Visitor>
requires std::is_same_v<std::remove_const_t<Spec>, AccelDecelSpec>
void visit_fields(Spec& s, Visitor&& v) {
  v("profile", s.profile, FieldRule::kRequired);
  v("change_duration_s", s.change_duration_s, FieldRule::kRequired);
  v("speed_change_pct", s.speed_change_pct, FieldRule::kRequired);
  v("delay_s", s.delay_s, FieldRule::kRequired);
  v("duration_s", s.duration_s, FieldRule::kRequired);
}

template <class Spec, class Visitor>
requires std::is_same_v<std::remove_const_t<Spec>, PushOverPullUpSpec> ||
    std::is_same_v<std::remove_const_t<Spec>, PullUpSpec>
void visit_fields(Spec& s, Visitor&& v) {
  v("throttle", s.throttle, FieldRule::kRequired);
  v("specification", s.specification, FieldRule::kRequired);
  v("alpha_change_deg", s.alpha_change_deg, FieldRule::kOptional);
  v("alpha_rate_degps", s.alpha_rate_degps, FieldRule::kOptional);
  v("normal_accel_limit_g", s.normal_accel_limit_g, FieldRule::kOptional);
  v("normal_accel_rate_gps", s.normal_accel_rate_gps, FieldRule::kOptional);
  v("zero_lift_alpha_deg", s.zero_lift_alpha_deg, FieldRule::kDefaulted);
  v("hold_s", s.hold_s, FieldRule::kRequired);
  v("delay_s", s.delay_s, FieldRule::kRequired);
  v("duration_s", s.duration_s, FieldRule::kRequired);
}

template <class Spec, class Visitor>
requires std::is_same_v<std::remove_const_t<Spec>, LevelTurnSpec>
void visit_fields(Spec& s, Visitor&& v) {
  v("direction", s.direction, FieldRule::kRequired);
  v("termination", s.termination, FieldRule::kRequired);
  v("heading_change_deg", s.heading_change_deg, FieldRule::kOptional);
  v("bank_duration_s", s.bank_duration_s, FieldRule::kOptional);
  v("specification", s.specification, FieldRule::kRequired);
  v("bank_deg", s.bank_deg, FieldRule::kOptional);
  v("normal_accel_g", s.normal_accel_g, FieldRule::kOptional);
  v("delay_s", s.delay_s, FieldRule::kRequired);
  v("duration_s", s.duration_s, FieldRule::kRequired);
}

template <class Spec, class Visitor>
requires std::is_same_v<std::remove_const_t<Spec>, AlphaTurnSpec>
void visit_fields(Spec& s, Visitor&& v) {
  v("direction", s.direction, FieldRule::kRequired);
  v("alpha_change_deg", s.alpha_change_deg, FieldRule::kRequired);
  v("rise_time_s", s.rise_time_s, FieldRule::kRequired);
  v("fall_time_s", s.fall_time_s, FieldRule::kRequired);
  v("hold_s", s.hold_s, FieldRule::kRequired);
  v("delay_s", s.delay_s, FieldRule::kRequired);
  v("duration_s", s.duration_s, FieldRule::kRequired);
}

template <class Spec, class Visitor>
requires std::is_same_v<std::remove_const_t<Spec>, AltitudeChangeSpec>
void visit_fields(Spec& s, Visitor&& v) {
  v("altitude_change_ft", s.altitude_change_ft, FieldRule::kRequired);
  v("normal_accel_max_g", s.normal_accel_max_g, FieldRule::kRequired);
  v("normal_accel_min_g", s.normal_accel_min_g, FieldRule::kRequired);
  v("throttle", s.throttle, FieldRule::kRequired);
  v("delay_s", s.delay_s, FieldRule::kRequired);
  v("duration_s", s.duration_s, FieldRule::kRequired);
  v("k_an", s.k_an, FieldRule::kDefaulted);
  v("k_t", s.k_t, FieldRule::kOptional);
}

template <class Spec, class Visitor>
requires std::is_same_v<std::remove_const_t<Spec>, DiveClimbSpec>
void visit_fields(Spec& s, Visitor&& v) {
  v("throttle", s.throttle, FieldRule::kRequired);
  v("sequence", s.sequence, FieldRule::kRequired);
  v("gamma_min_deg", s.gamma_min_deg, FieldRule::kOptional);
  v("gamma_max_deg", s.gamma_max_deg, FieldRule::kOptional);
  v("altitude_min_ft", s.altitude_min_ft, FieldRule::kOptional);
  v("altitude_max_ft", s.altitude_max_ft, FieldRule::kOptional);
  v("normal_accel_max_g", s.normal_accel_max_g, FieldRule::kRequired);
  v("normal_accel_min_g", s.normal_accel_min_g, FieldRule::kRequired);
  v("delay_s", s.delay_s, FieldRule::kRequired);
  v("duration_s", s.duration_s, FieldRule::kRequired);
  v("k_an", s.k_an, FieldRule::kDefaulted);
}

template <class Spec, class Visitor>
requires std::is_same_v<std::remove_const_t<Spec>, AltitudeChangeTurnSpec>
void visit_fields(Spec& s, Visitor&& v) {
  v("altitude_change_ft", s.altitude_change_ft, FieldRule::kRequired);
  v("normal_accel_max_g", s.normal_accel_max_g, FieldRule::kRequired);
  v("normal_accel_min_g", s.normal_accel_min_g, FieldRule::kRequired);
  v("throttle", s.throttle, FieldRule::kRequired);
  v("turn_start_altitude_ft", s.turn_start_altitude_ft, FieldRule::kRequired);
  v("direction", s.direction, FieldRule::kRequired);
  v("termination", s.termination, FieldRule::kRequired);
  v("heading_change_deg", s.heading_change_deg, FieldRule::kOptional);
  v("bank_duration_s", s.bank_duration_s, FieldRule::kOptional);
  v("specification", s.specification, FieldRule::kRequired);
  v("bank_deg", s.bank_deg, FieldRule::kOptional);
  v("normal_accel_g", s.normal_accel_g, FieldRule::kOptional);
  v("delay_s", s.delay_s, FieldRule::kRequired);
  v("duration_s", s.duration_s, FieldRule::kRequired);
  v("k_an", s.k_an, FieldRule::kDefaulted);
  v("k_t", s.k_t, FieldRule::kOptional);
}

template <class Spec, class Visitor>
requires std::is_same_v<std::remove_const_t<Spec>, HookTurnSpec>
void visit_fields(Spec& s, Visitor&& v) {
  v("direction", s.direction, FieldRule::kRequired);
  v("specification", s.specification, FieldRule::kRequired);
  v("bank_deg", s.bank_deg, FieldRule::kOptional);
  v("normal_accel_g", s.normal_accel_g, FieldRule::kOptional);
  v("delay_s", s.delay_s, FieldRule::kRequired);
  v("duration_s", s.duration_s, FieldRule::kRequired);
}

template <class Spec, class Visitor>
requires std::is_same_v<std::remove_const_t<Spec>, GeneralSpec>
void visit_fields(Spec& s, Visitor&& v) {
  v("track_file", s.track_file, FieldRule::kRequired);
  v("kind", s.kind, FieldRule::kRequired);
  v("throttle", s.throttle, FieldRule::kDefaulted);
  v("normal_accel_method", s.normal_accel_method, FieldRule::kDefaulted);
  v("lead_lag_filter", s.lead_lag_filter, FieldRule::kDefaulted);
  v("time_advance_s", s.time_advance_s, FieldRule::kDefaulted);
  v("zero_lift_alpha_deg", s.zero_lift_alpha_deg, FieldRule::kDefaulted);
  v("ground_track_augmentation", s.ground_track_augmentation, FieldRule::kDefaulted);
  v("turn_normal_accel_limit_g", s.turn_normal_accel_limit_g, FieldRule::kOptional);
  v("normal_accel_limit_g", s.normal_accel_limit_g, FieldRule::kOptional);
  v("duration_s", s.duration_s, FieldRule::kOptional);
}

}  // namespace f111
