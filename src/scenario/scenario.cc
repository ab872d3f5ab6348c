#include "f111/scenario/scenario.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>

#include "f111/atmosphere/atmosphere.h"
#include "f111/common/input_file.h"
#include "f111/common/utc_time.h"
#include "f111/database/aircraft_database.h"
#include "f111/scenario/gain_schedule_file.h"
#include "f111/scenario/manoeuvre_shapes.h"
#include "f111/scenario/object_shape.h"
#include "f111/trim/trim.h"

namespace f111 {

namespace {

using nlohmann::json;

constexpr const char* kJsonSchemaDialect = "https://json-schema.org/draft/2020-12/schema";

// Output every k-th step: the rates' quotient may differ from a whole
// number by rounding in the file's decimal values only.
constexpr double kDecimationTolerance = 1e-9;
// At most this many simulation steps per output sample (1000 Hz / 1e6 is
// one sample each 1000 s): the step count is an int, and a rate ratio
// computed from input must never overflow it (a 1e-8 Hz output rate did,
// to 0, and the loop divided by it).
constexpr double kMaxStepsPerSample = 1e6;
// How many of the admissible output rates a message lists.
constexpr int kListedOutputRates = 6;

void add_problem(std::vector<ScenarioProblem>& problems, std::string path, std::string message,
                 std::string allowed) {
  problems.push_back({std::move(path), std::move(message), std::move(allowed), 0, 0});
}

std::vector<std::pair<std::string, std::string>> database_names() {
  std::vector<std::pair<std::string, std::string>> names;
  for (const auto variant : kAeroVariants) {
    names.emplace_back(std::string(variant), std::string(variant));
  }
  return names;
}

// The pound limits are the kilogram ones rounded inward by less than 0.1 lb.
constexpr double kMassLimitRounding_lb = 0.1;
static_assert(lb_to_kg(ScenarioLimits::kMinMass_lb) >= TrimLimits::kMinMass_kg &&
              lb_to_kg(ScenarioLimits::kMinMass_lb - kMassLimitRounding_lb) <
                  TrimLimits::kMinMass_kg);
static_assert(lb_to_kg(ScenarioLimits::kMaxMass_lb) <= TrimLimits::kMaxMass_kg &&
              lb_to_kg(ScenarioLimits::kMaxMass_lb + kMassLimitRounding_lb) >
                  TrimLimits::kMaxMass_kg);

ObjectShape<AircraftSpec> aircraft_shape() {
  using L = TrimLimits;
  using S = ScenarioLimits;
  ObjectShape<AircraftSpec> shape(
      "The aircraft configuration (Appendix E's general data); the mass in kg or lb (exactly "
      "one)");
  shape
      .alternative_number("mass_kg", &AircraftSpec::mass_kg,
                          NumberRange::between(L::kMinMass_kg, L::kMaxMass_kg), "kg",
                          "gross mass at trim, kg (or mass_lb)")
      .alternative_number(
          "mass_lb", &AircraftSpec::mass_kg, NumberRange::between(S::kMinMass_lb, S::kMaxMass_lb),
          "lb", "gross mass at trim, lb (§UNITS; 1 lb = 0.45359237 kg; or mass_kg)", lb_to_kg)
      .number("sweep_deg", &AircraftSpec::sweep_deg,
              NumberRange::between(S::kMinSweep_deg, S::kMaxSweep_deg), "deg", Presence::kRequired,
              "wing sweep, deg")
      .choice("database", &AircraftSpec::database, database_names(), Presence::kOptional,
              "aerodynamic database: \"windtunnel\" (General Dynamics wind-tunnel data) or "
              "\"flighttest\" (flight-identified data)")
      .field({"data_dir",
              {ValueKind::kString, {}, {}, {}, {}, {}, 0},
              Presence::kOptional,
              "folder holding database/ (aero_<database>.json, propulsion.json, "
              "mass_properties.json), relative to the scenario file; absent: the shipped data",
              {}},
             [](const json& value, const std::string&, AircraftSpec& out,
                std::vector<ScenarioProblem>&) { out.data_dir = value.get<std::string>(); })
      .number("drag_index", &AircraftSpec::drag_index, NumberRange::at_least(0.0), "",
              Presence::kOptional, "weapons drag index (C_Dw = 1e-4 x index)")
      .exactly_one_of({"mass_kg", "mass_lb"});
  return shape;
}

// A true airspeed above Mach 2.5 at the trim altitude (eq. B7), told in
// the unit of the key the file gave it with.
void check_trim_airspeed(const TrimSpec& trim, const json& object, const std::string& pointer,
                         std::vector<ScenarioProblem>& problems) {
  if (!trim.tas_mps) {
    return;
  }
  const bool in_knots = object.contains("tas_kn");
  const char* key = in_knots ? "tas_kn" : "tas_mps";
  const char* unit = in_knots ? "kn" : "m/s";
  const AtmosphereSample air = standard_atmosphere(trim.altitude_ft);
  const double mach = mach_number(air, *trim.tas_mps);
  if (mach > TrimLimits::kMaxMach) {
    const double limit_mps = true_airspeed_mps(air, TrimLimits::kMaxMach);
    add_problem(problems, json_pointer_child(pointer, key),
                fmt::format("{} {} is Mach {:.3f} at {} ft", object.at(key).get<double>(), unit,
                            mach, trim.altitude_ft),
                fmt::format("a number > 0 and <= {:.1f} {} (Mach {} at {} ft)",
                            in_knots ? mps_to_kn(limit_mps) : limit_mps, unit, TrimLimits::kMaxMach,
                            trim.altitude_ft));
  }
}

ObjectShape<TrimSpec> trim_shape() {
  using L = TrimLimits;
  ObjectShape<TrimSpec> shape(
      "The trim condition: steady wings-level flight at a speed (Mach, or true airspeed in m/s "
      "or kn: exactly one) and altitude");
  shape
      .number("mach", &TrimSpec::mach, NumberRange::above_up_to(0.0, L::kMaxMach), "",
              "trim Mach number")
      .number("tas_mps", &TrimSpec::tas_mps, NumberRange::above(0.0), "m/s",
              "trim true airspeed, m/s (at most Mach 2.5 at the trim altitude)")
      .alternative_number("tas_kn", &TrimSpec::tas_mps, NumberRange::above(0.0), "kn",
                          "trim true airspeed, kn (§UNITS; 1 kn = 1852/3600 m/s; at most Mach "
                          "2.5 at the trim altitude)",
                          kn_to_mps)
      .number("altitude_ft", &TrimSpec::altitude_ft,
              NumberRange::between(L::kMinAltitude_ft, L::kMaxAltitude_ft), "ft",
              Presence::kRequired, "trim altitude, ft")
      .exactly_one_of({"mach", "tas_mps", "tas_kn"})
      .check({"tas_mps", "tas_kn", "altitude_ft"}, check_trim_airspeed);
  return shape;
}

template <class Overrides>
ObjectShape<Overrides> overrides_shape(
    std::string description,
    std::vector<std::pair<std::string, std::optional<double> Overrides::*>> gains,
    std::vector<std::string> gain_descriptions) {
  ObjectShape<Overrides> shape(std::move(description));
  for (std::size_t i = 0; i < gains.size(); ++i) {
    shape.number(gains[i].first, gains[i].second, NumberRange::any(), "", gain_descriptions[i]);
  }
  return shape;
}

ObjectShape<ControllerGainOverrides> gain_overrides_shape() {
  using G = ControllerGainOverrides;
  ObjectShape<G> shape(
      "Controller gains replacing Table 6's schedule for every manoeuvre (§6.4, Appendix E "
      "\"CONTROL CONSTANTS SELECTION\"); a gain left out keeps its scheduled value");
  shape.object("alpha", &G::alpha,
               overrides_shape<AlphaGainOverrides>(
                   "Angle-of-attack controller (Fig. 7)",
                   {{"proportional_per_deg", &AlphaGainOverrides::proportional_per_deg},
                    {"integral_per_deg_s", &AlphaGainOverrides::integral_per_deg_s},
                    {"alpha_rate_per_degps", &AlphaGainOverrides::alpha_rate_per_degps}},
                   {"K_alpha_p, stick per deg of error", "K_alpha_i, stick per deg s",
                    "K_alpha_d, stick per deg/s of alpha rate"}),
               Presence::kOptional, "Angle-of-attack controller (Fig. 7)");
  ObjectShape<AltitudeGainOverrides> altitude = overrides_shape<AltitudeGainOverrides>(
      "Altitude controller (Fig. 8); per metre (docs/controllers.md)",
      {{"proportional_per_m", &AltitudeGainOverrides::proportional_per_m},
       {"derivative_per_mps", &AltitudeGainOverrides::derivative_per_mps},
       {"climb_angle_per_deg", &AltitudeGainOverrides::climb_angle_per_deg}},
      {"K_hp, stick per m of altitude error (per metre, not per foot)",
       "K_hd, stick per m/s of altitude error rate", "K_h_gamma, stick per deg of climb angle"});
  altitude.boolean("turn_stick_feedforward", &AltitudeGainOverrides::turn_stick_feedforward,
                   Presence::kOptional,
                   "Not in the report: add eq. 20's steady turn stick for the reference bank, so "
                   "that a level turn holds altitude without the PD droop (about 52 ft at 60 deg); "
                   "default false, the report's law");
  shape.object("altitude", &G::altitude, std::move(altitude), Presence::kOptional,
               "Altitude controller (Fig. 8); per metre");
  shape.object("climb_angle", &G::climb_angle,
               overrides_shape<ClimbAngleGainOverrides>(
                   "Climb-angle controller (Fig. 9)",
                   {{"proportional_per_deg", &ClimbAngleGainOverrides::proportional_per_deg},
                    {"integral_per_deg_s", &ClimbAngleGainOverrides::integral_per_deg_s},
                    {"climb_rate_per_degps", &ClimbAngleGainOverrides::climb_rate_per_degps}},
                   {"K_gamma_p, stick per deg of error", "K_gamma_i, stick per deg s",
                    "K_gamma_d, stick per deg/s of climb-angle rate"}),
               Presence::kOptional, "Climb-angle controller (Fig. 9)");
  ObjectShape<BankGainOverrides> bank = overrides_shape<BankGainOverrides>(
      "Bank-angle controller (Fig. 10); lateral stick is positive left",
      {{"proportional_per_deg", &BankGainOverrides::proportional_per_deg},
       {"integral_per_deg_s", &BankGainOverrides::integral_per_deg_s},
       {"derivative_per_degps", &BankGainOverrides::derivative_per_degps}},
      {"K_phi_p, stick per deg of error", "K_phi_i, stick per deg s",
       "K_phi_d, stick per deg/s of error rate"});
  bank.boolean("integrate_near_reference_only", &BankGainOverrides::integrate_near_reference_only,
               Presence::kOptional,
               "Not in the report: integrate the bank error only within 2 deg of the reference, "
               "so that the roll-in does not charge the integrator (no overshoot); default false, "
               "the report's PID (docs/controllers.md)");
  shape.object("bank", &G::bank, std::move(bank), Presence::kOptional,
               "Bank-angle controller (Fig. 10)");
  shape.object("velocity", &G::velocity,
               overrides_shape<VelocityGainOverrides>(
                   "True-airspeed controller (Fig. 11), lever positions",
                   {{"proportional_per_mps", &VelocityGainOverrides::proportional_per_mps},
                    {"integral_per_m", &VelocityGainOverrides::integral_per_m},
                    {"derivative_per_mps2", &VelocityGainOverrides::derivative_per_mps2}},
                   {"K_Vp, lever per m/s of error", "K_Vi, lever per m of integrated error",
                    "K_Vd, lever per m/s^2 of error rate"}),
               Presence::kOptional, "True-airspeed controller (Fig. 11)");
  return shape;
}

std::string admissible_output_rates(double simulation_rate_hz) {
  std::string text;
  for (int k = 1; k <= kListedOutputRates; ++k) {
    text += fmt::format("{:.6g}, ", simulation_rate_hz / k);
  }
  return text + "... Hz (simulation_rate_hz divided by a whole number)";
}

void check_rates(const Scenario& s, const json&, const std::string& pointer,
                 std::vector<ScenarioProblem>& problems) {
  const std::string at = json_pointer_child(pointer, "output_rate_hz");
  if (s.output_rate_hz > s.simulation_rate_hz) {
    add_problem(problems, at,
                fmt::format("{} Hz is above simulation_rate_hz ({} Hz)", s.output_rate_hz,
                            s.simulation_rate_hz),
                admissible_output_rates(s.simulation_rate_hz));
  } else if (s.output_rate_hz > 0.0 &&
             s.simulation_rate_hz / s.output_rate_hz > kMaxStepsPerSample + 0.5) {
    add_problem(problems, at,
                fmt::format("{} Hz is more than {:g} simulation steps per output sample",
                            s.output_rate_hz, kMaxStepsPerSample),
                fmt::format("{:g} Hz (simulation_rate_hz / {:g}) or more, "
                            "simulation_rate_hz divided by a whole number",
                            s.simulation_rate_hz / kMaxStepsPerSample, kMaxStepsPerSample));
  } else if (!output_decimation(s.simulation_rate_hz, s.output_rate_hz)) {
    add_problem(problems, at,
                fmt::format("{} Hz is not simulation_rate_hz ({} Hz) divided by a whole number",
                            s.output_rate_hz, s.simulation_rate_hz),
                admissible_output_rates(s.simulation_rate_hz));
  }
}

ObjectShape<GeodeticOrigin> origin_shape() {
  ObjectShape<GeodeticOrigin> shape(
      "Where the flat Earth is on the WGS-84 ellipsoid: Xe = Ye = 0 at this latitude and "
      "longitude, h = 0 (the ground) at this height (docs/visualisation.md)");
  shape
      .number("lat_deg", &GeodeticOrigin::lat_deg, NumberRange::between(-90.0, 90.0), "deg",
              Presence::kRequired, "geodetic latitude, deg (north positive)")
      .number("lon_deg", &GeodeticOrigin::lon_deg, NumberRange::between(-180.0, 180.0), "deg",
              Presence::kRequired, "longitude, deg (east positive)")
      .number("elevation_m", &GeodeticOrigin::elevation_m, NumberRange::between(-500.0, 9000.0),
              "m", Presence::kOptional,
              "height of the flat Earth's ground above the ellipsoid, m (default 0)");
  return shape;
}

template <class Spec>
void check_reference_time(const Spec& spec, const json&, const std::string& pointer,
                          std::vector<ScenarioProblem>& problems) {
  if (!parse_utc_time_s(spec.reference_time)) {
    add_problem(problems, json_pointer_child(pointer, "reference_time"),
                fmt::format("\"{}\" is not a UTC time in ISO 8601", spec.reference_time),
                "\"YYYY-MM-DDTHH:MM:SSZ\" (optionally with a fraction of a second), a real date "
                "from 1970 to 9999, UTC (\"Z\")");
  }
}

// "origin" and "reference_time", on a Scenario and on a ScenarioPlacement.
template <class Spec>
void add_placement_keys(ObjectShape<Spec>& shape) {
  shape
      .object("origin", &Spec::origin, origin_shape(), Presence::kOptional,
              "Where the flat Earth's origin is (default: RAAF Base Amberley, 27.6406 S "
              "152.7119 E, 28 m)")
      .text("reference_time", &Spec::reference_time, Presence::kOptional,
            "UTC instant of t = 0 for viewers (Tacview ReferenceTime, FlightGear's clock), ISO "
            "8601 \"YYYY-MM-DDTHH:MM:SSZ\"")
      .check({"reference_time"}, check_reference_time<Spec>);
}

ObjectShape<ScenarioPlacement> placement_shape() {
  ObjectShape<ScenarioPlacement> shape("Where and when a run is shown");
  add_placement_keys(shape);
  return shape;
}

// A compass direction in degrees read into a radian member.
template <class Spec>
void direction_deg(ObjectShape<Spec>& shape, std::string key, double Spec::*member_rad,
                   std::string description) {
  shape.field({std::move(key),
               {ValueKind::kNumber, NumberRange::between(0.0, 360.0), "deg", {}, {}, {}, 0},
               Presence::kRequired,
               std::move(description),
               {}},
              [member_rad](const json& value, const std::string&, Spec& out,
                           std::vector<ScenarioProblem>&) {
                out.*member_rad = deg_to_rad(value.get<double>());
              });
}

// Bounds of the air's motion, checked when a scenario is validated (issue
// 27): beyond them a run cannot fly, but only fails later (at t = 0, or
// flies "ok" to absurd positions), or the wind's sum overflows. They are
// far outside any wind, shear, gust or turbulence of the specifications
// (MIL-F-8785C severe: W20 = 23 m/s, sigma about 7 m/s; the strongest
// jet-stream winds about 110 m/s) and below the aircraft's own speed.
constexpr double kMaxWindSpeed_mps = 200.0;
constexpr double kMaxVerticalWind_mps = 100.0;
constexpr double kMaxWind20ft_mps = 100.0;
constexpr double kMaxGustAmplitude_mps = 100.0;
constexpr double kMaxTurbulenceSigma_mps = 50.0;
// A scale length L sets the Dryden filters' time constant L/V: it must span
// more than the air a 60 Hz step flies through (250 m/s x 1/60 s ~ 4 m);
// the specifications' lengths are 533 m and more above 1750 ft, and fall
// to h (or h/2) near the ground, clamped at 10 ft.
constexpr double kMinTurbulenceLength_m = 10.0;
constexpr double kMaxTurbulenceLength_m = 1e5;

ObjectShape<SteadyWind> wind_shape() {
  ObjectShape<SteadyWind> shape(
      "A steady, uniform wind (North-East-Down; not in the report, issue 19)");
  shape.number("speed_mps", &SteadyWind::speed_mps, NumberRange::between(0.0, kMaxWindSpeed_mps),
               "m/s", Presence::kRequired, "horizontal wind speed, m/s");
  direction_deg(shape, "from_deg", &SteadyWind::from_rad,
                "where the wind blows FROM, deg clockwise from North (meteorological: 270 is a "
                "westerly, blowing towards the East)");
  shape.number("down_mps", &SteadyWind::down_mps,
               NumberRange::between(-kMaxVerticalWind_mps, kMaxVerticalWind_mps), "m/s",
               Presence::kOptional, "vertical wind, m/s, positive downwards (a downdraft)");
  return shape;
}

ObjectShape<WindShear> shear_shape() {
  ObjectShape<WindShear> shape(
      "The MIL-F-8785C low-altitude wind shear: W20 ln(h/z0)/ln(20/z0), z0 = 0.15 ft, up to "
      "1000 ft and constant above");
  shape.choice("model", &WindShear::model,
               std::vector<std::pair<std::string, ShearModel>>{
                   {"mil_f_8785c_log", ShearModel::kMilF8785cLog}},
               Presence::kRequired, "the shear model: \"mil_f_8785c_log\"");
  shape.number("wind_20ft_mps", &WindShear::wind_20ft_mps,
               NumberRange::between(0.0, kMaxWind20ft_mps), "m/s", Presence::kRequired,
               "the mean wind 20 ft above the ground, m/s");
  direction_deg(shape, "from_deg", &WindShear::from_rad,
                "where the shear wind blows FROM, deg clockwise from North");
  return shape;
}

ObjectShape<DiscreteGust> gust_shape() {
  ObjectShape<DiscreteGust> shape(
      "A discrete 1-cos gust (MIL-F-8785C): (Vm/2)(1 - cos(pi x/dm)) over the air distance x "
      "in [0, 2 dm] flown since start_s, along a body axis");
  shape
      .number("start_s", &DiscreteGust::start_s, NumberRange::at_least(0.0), "s",
              Presence::kRequired, "flight time at which the aircraft enters the gust, s")
      .number("length_m", &DiscreteGust::length_m, NumberRange::above(0.0), "m",
              Presence::kRequired,
              "the gust length dm: the distance from its edge to its peak (the gust spans 2 dm), m")
      .number("amplitude_mps", &DiscreteGust::amplitude_mps,
              NumberRange::between(-kMaxGustAmplitude_mps, kMaxGustAmplitude_mps), "m/s",
              Presence::kRequired,
              "the peak Vm, m/s, along the body axis (a w gust > 0 moves the air down)")
      .choice("axis", &DiscreteGust::axis,
              std::vector<std::pair<std::string, GustAxis>>{
                  {"u", GustAxis::kU}, {"v", GustAxis::kV}, {"w", GustAxis::kW}},
              Presence::kRequired, "the body axis of the gust velocity: \"u\", \"v\" or \"w\"");
  return shape;
}

constexpr std::array<const char*, 6> kExplicitTurbulenceKeys = {
    "sigma_u_mps", "sigma_v_mps", "sigma_w_mps", "length_u_m", "length_v_m", "length_w_m"};

// intensity, or all six explicit σ and scale lengths: not both, not part.
void check_turbulence_intensity(const TurbulenceOptions&, const json& object,
                                const std::string& pointer,
                                std::vector<ScenarioProblem>& problems) {
  std::vector<std::string> given;
  std::vector<std::string> missing;
  for (const char* key : kExplicitTurbulenceKeys) {
    (object.contains(key) ? given : missing).emplace_back(key);
  }
  const std::string allowed =
      "\"intensity\" (light, moderate or severe), or all of sigma_u_mps, sigma_v_mps, "
      "sigma_w_mps, length_u_m, length_v_m and length_w_m (explicit), not both";
  if (object.contains("intensity") && !given.empty()) {
    add_problem(problems, json_pointer_child(pointer, given.front()),
                "an explicit value beside \"intensity\"", allowed);
  } else if (!object.contains("intensity") && !missing.empty()) {
    add_problem(problems, json_pointer_child(pointer, missing.front()),
                given.empty() ? "missing: neither intensity nor explicit values"
                              : "missing: explicit turbulence needs every sigma and scale length",
                allowed);
  }
}

ObjectShape<TurbulenceOptions> turbulence_shape() {
  using T = TurbulenceOptions;
  ObjectShape<T> shape(
      "Dryden turbulence (MIL-F-8785C §3.7 or MIL-HDBK-1797 §B.4) in body axes: an intensity, or "
      "explicit sigma and scale lengths");
  shape.field({"model",
               {ValueKind::kChoice, {}, {}, {"dryden"}, {}, {}, 0},
               Presence::kRequired,
               "the turbulence model: \"dryden\"",
               {}},
              [](const json&, const std::string&, T&, std::vector<ScenarioProblem>&) {});
  shape.choice("spec", &T::spec,
               std::vector<std::pair<std::string, TurbulenceSpec>>{
                   {"mil_f_8785c", TurbulenceSpec::kMilF8785c},
                   {"mil_hdbk_1797", TurbulenceSpec::kMilHdbk1797}},
               Presence::kOptional,
               "the specification of the forming filters and scale lengths: \"mil_f_8785c\" or "
               "\"mil_hdbk_1797\"");
  shape.choice("intensity", &T::intensity,
               std::vector<std::pair<std::string, TurbulenceIntensity>>{
                   {"light", TurbulenceIntensity::kLight},
                   {"moderate", TurbulenceIntensity::kModerate},
                   {"severe", TurbulenceIntensity::kSevere}},
               Presence::kOptional,
               "probability of exceedance 1e-2, 1e-3, 1e-5 above 2000 ft (MIL-F-8785C Fig. 7); "
               "or give the six explicit values instead");
  const std::pair<const char*, double T::*> explicit_values[] = {
      {"sigma_u_mps", &T::sigma_u_mps}, {"sigma_v_mps", &T::sigma_v_mps},
      {"sigma_w_mps", &T::sigma_w_mps}, {"length_u_m", &T::length_u_m},
      {"length_v_m", &T::length_v_m},   {"length_w_m", &T::length_w_m}};
  for (const auto& entry : explicit_values) {
    // A copy, not a structured binding: clang before 16 cannot capture one.
    const char* const key = entry.first;
    double T::*const member = entry.second;
    const bool sigma = std::string_view(key).starts_with("sigma");
    shape.field(
        {key,
         {ValueKind::kNumber,
          sigma ? NumberRange::above_up_to(0.0, kMaxTurbulenceSigma_mps)
                : NumberRange::between(kMinTurbulenceLength_m, kMaxTurbulenceLength_m),
          sigma ? "m/s" : "m",
          {},
          {},
          {},
          0},
         Presence::kOptional,
         sigma ? "explicit RMS intensity at every altitude, m/s (instead of intensity)"
               : "explicit scale length at every altitude, m, as the spec defines it",
         {}},
        [member](const json& value, const std::string&, T& out, std::vector<ScenarioProblem>&) {
          out.*member = value.get<double>();
          out.intensity = TurbulenceIntensity::kExplicit;
        });
  }
  shape.number("wind_20ft_mps", &T::wind_20ft_mps, NumberRange::between(0.0, kMaxWind20ft_mps),
               "m/s", Presence::kOptional,
               "W20 of the low-altitude model (below 1000 ft, sigma_w = 0.1 W20); absent: the "
               "spec's 15, 30, 45 kn for light, moderate, severe");
  shape.field(
      {"seed",
       {ValueKind::kInteger, NumberRange::between(0.0, 9007199254740992.0), "", {}, {}, {}, 0},
       Presence::kOptional,
       "seed of the noise generator (mt19937_64): the same seed flies the same air",
       json(0)},
      [](const json& value, const std::string&, T& out, std::vector<ScenarioProblem>&) {
        out.seed = value.get<std::uint64_t>();
      });
  shape.check({"intensity", "sigma_u_mps", "sigma_v_mps", "sigma_w_mps", "length_u_m", "length_v_m",
               "length_w_m"},
              check_turbulence_intensity);
  return shape;
}

template <class Sub>
FieldShape optional_object_field(std::string key, const ObjectShape<Sub>& shape,
                                 std::string description) {
  return {std::move(key),
          {ValueKind::kObject, {}, {}, {}, shape.schema(), shape.key_list(), 0},
          Presence::kOptional,
          std::move(description),
          {}};
}

FieldShape gusts_field(const ObjectShape<DiscreteGust>& shape) {
  ValueRule rule;
  rule.kind = ValueKind::kArray;
  rule.nested_schema = shape.schema();
  rule.nested_keys = "gust (an object with " + shape.key_list() + ")";
  return {"gusts", rule, Presence::kOptional, "discrete 1-cos gusts, any number", {}};
}

ObjectShape<EnvironmentOptions> environment_shape() {
  using E = EnvironmentOptions;
  ObjectShape<E> shape(
      "The air the aircraft flies through (not in the report, issue 19; docs/environment.md): "
      "any of a steady wind, the low-altitude shear, discrete gusts and Dryden turbulence; "
      "absent or empty: still air");
  auto wind = std::make_shared<const ObjectShape<SteadyWind>>(wind_shape());
  auto shear = std::make_shared<const ObjectShape<WindShear>>(shear_shape());
  auto gust = std::make_shared<const ObjectShape<DiscreteGust>>(gust_shape());
  auto turbulence = std::make_shared<const ObjectShape<TurbulenceOptions>>(turbulence_shape());
  shape.field(optional_object_field("wind", *wind, "A steady wind"),
              [wind](const json& value, const std::string& pointer, E& out,
                     std::vector<ScenarioProblem>& problems) {
                wind->read(value, pointer, out.wind.emplace(), problems);
              });
  shape.field(optional_object_field("shear", *shear, "The low-altitude wind shear"),
              [shear](const json& value, const std::string& pointer, E& out,
                      std::vector<ScenarioProblem>& problems) {
                shear->read(value, pointer, out.shear.emplace(), problems);
              });
  shape.field(gusts_field(*gust), [gust](const json& value, const std::string& pointer, E& out,
                                         std::vector<ScenarioProblem>& problems) {
    for (std::size_t i = 0; i < value.size(); ++i) {
      gust->read(value[i], json_pointer_child(pointer, i), out.gusts.emplace_back(), problems);
    }
  });
  shape.field(optional_object_field("turbulence", *turbulence, "Dryden turbulence"),
              [turbulence](const json& value, const std::string& pointer, E& out,
                           std::vector<ScenarioProblem>& problems) {
                TurbulenceOptions& t = out.turbulence.emplace();
                turbulence->read(value, pointer, t, problems);
                if (value.is_object() && !value.contains("wind_20ft_mps")) {
                  t.wind_20ft_mps = nominal_wind_20ft_mps(t.intensity);
                }
              });
  return shape;
}

// What the schema cannot say about the environment as a whole (the
// environment component's own IsValid).
void check_environment(const Scenario& s, const json&, const std::string& pointer,
                       std::vector<ScenarioProblem>& problems) {
  if (std::string why; !s.environment.IsValid(&why)) {
    add_problem(problems, json_pointer_child(pointer, "environment"), why,
                "an environment as docs/environment.md describes");
  }
}

FieldShape manoeuvres_field() {
  ValueRule rule;
  rule.kind = ValueKind::kArray;
  rule.nested_schema = {{"$ref", "#/$defs/manoeuvre"}};
  rule.nested_keys = "manoeuvre (an object with \"type\" and its parameters)";
  rule.min_items = 1;
  return {"manoeuvres",
          rule,
          Presence::kRequired,
          "the manoeuvres, flown in order; each starts from the state the previous one ended "
          "in (any number, at least one)",
          {}};
}

ObjectShape<Scenario> scenario_shape() {
  using S = ScenarioLimits;
  ObjectShape<Scenario> shape(
      "An f111sim scenario: the aircraft, its trim condition, units, rates, optional gain "
      "overrides and the manoeuvres to fly (DSTO-RR-0129 §4, §6, Appendix E)");
  shape.free_text("$schema", "the schema this file follows; ignored")
      .free_text("description", "a note for the reader; ignored")
      .text("title", &Scenario::title, Presence::kOptional, "a title for reports")
      .object("aircraft", &Scenario::aircraft, aircraft_shape(), Presence::kRequired,
              "The aircraft configuration")
      .object("trim", &Scenario::trim, trim_shape(), Presence::kRequired, "The trim condition")
      .choice("units", &Scenario::units,
              std::vector<std::pair<std::string, UnitSystem>>{{"SI", UnitSystem::kSI},
                                                              {"British", UnitSystem::kBritish}},
              Presence::kOptional,
              "units of the console reports (§UNITS; altitude is always in feet); the file's "
              "values are always in the units their keys name, SI or British (mass_lb, tas_kn) "
              "whatever this says")
      .number("output_rate_hz", &Scenario::output_rate_hz,
              NumberRange::above_up_to(0.0, S::kMaxSimulationRate_hz), "Hz", Presence::kOptional,
              "samples per second in the output files; simulation_rate_hz divided by a whole "
              "number")
      .number("simulation_rate_hz", &Scenario::simulation_rate_hz,
              NumberRange::between(S::kMinSimulationRate_hz, S::kMaxSimulationRate_hz), "Hz",
              Presence::kOptional, "integration steps per second (the report's program: 60)")
      .text("controller_gains", &Scenario::controller_gains, Presence::kOptional,
            "the controller gain schedule (docs/gain_schedules.md): \"report\" (Table 6 as "
            "printed), \"tuned\" (made by f111sim tune for the database) or the path of a "
            "schedule file, relative to the scenario; absent: \"tuned\" where the data folder "
            "has one for the database, else \"report\"")
      .object("gain_overrides", &Scenario::gain_overrides, gain_overrides_shape(),
              Presence::kOptional, "Controller gain overrides, applied over the schedule")
      .object("environment", &Scenario::environment, environment_shape(), Presence::kOptional,
              "The air mass: wind, shear, gusts, turbulence (absent: still air)")
      .field(manoeuvres_field(),
             [](const json& value, const std::string& pointer, Scenario& out,
                std::vector<ScenarioProblem>& problems) {
               read_manoeuvres(value, pointer, out.manoeuvres, problems, &out.manoeuvre_pointers);
             })
      .check({"output_rate_hz", "simulation_rate_hz"}, check_rates)
      .check({"environment"}, check_environment);
  add_placement_keys(shape);
  return shape;
}

std::filesystem::path resolved_data_dir(const std::filesystem::path& data_dir,
                                        const std::filesystem::path& source) {
  if (data_dir.empty() || data_dir.is_absolute()) {
    return data_dir;
  }
  return (source.parent_path() / data_dir).lexically_normal();
}

void check_data_dir(const Scenario& scenario, const std::filesystem::path& source,
                    std::vector<ScenarioProblem>& problems) {
  if (scenario.aircraft.data_dir.empty()) {
    return;
  }
  const std::filesystem::path dir = resolved_data_dir(scenario.aircraft.data_dir, source);
  const DatabaseFiles files = database_files(dir / "database", scenario.aircraft.database);
  std::vector<std::string> missing;
  for (const auto& file : {files.aerodynamics, files.propulsion, files.mass_properties}) {
    if (!std::filesystem::is_regular_file(file)) {
      missing.push_back(file.filename().string());
    }
  }
  if (!missing.empty()) {
    add_problem(problems, "/aircraft/data_dir",
                fmt::format("\"{}\" has no {} in {}", scenario.aircraft.data_dir.string(),
                            join_alternatives(missing), (dir / "database").string()),
                "a folder, relative to the scenario file, holding database/aero_" +
                    scenario.aircraft.database + ".json, propulsion.json and mass_properties.json");
  }
}

// A "controller_gains" that names a file: the file must be a readable
// schedule ("report" and "tuned" are resolved against the data folder when
// the flight is planned, where --data-dir is known).
void check_gain_schedule_file(const Scenario& scenario, const std::filesystem::path& source,
                              std::vector<ScenarioProblem>& problems) {
  const std::string& choice = scenario.controller_gains;
  if (choice.empty() || choice == kReportGainSchedule || choice == kTunedGainSchedule) {
    return;
  }
  std::filesystem::path file(choice);
  if (file.is_relative()) {
    file = (source.parent_path() / file).lexically_normal();
  }
  try {
    (void)load_gain_schedule(file);
  } catch (const InputError& error) {
    add_problem(problems, "/controller_gains", error.what(),
                "\"report\", \"tuned\" or a gain schedule file (docs/gain_schedules.md), "
                "relative to the scenario");
  }
}

bool has_problem_at(const std::vector<ScenarioProblem>& problems, const std::string& prefix) {
  for (const auto& p : problems) {
    if (p.path == prefix || p.path.rfind(prefix + "/", 0) == 0) {
      return true;
    }
  }
  return false;
}

}  // namespace

EnvironmentOptions read_environment(const json& value, const std::string& pointer,
                                    std::vector<ScenarioProblem>& problems) {
  EnvironmentOptions environment;
  const std::size_t before = problems.size();
  environment_shape().read(value, pointer, environment, problems);
  if (problems.size() == before) {
    Scenario holder;
    holder.environment = environment;
    check_environment(holder, value, "", problems);
    for (std::size_t i = before; i < problems.size(); ++i) problems[i].path = pointer;
  }
  return environment;
}

namespace {

// The first manoeuvre starts at the trim altitude: an altitude change
// below the ground from there is refused now, not flown into the ground
// (later manoeuvres start where the flight has taken the aircraft; their
// generator refuses such a change when it starts).
void check_first_altitude_change(const Scenario& scenario, std::vector<ScenarioProblem>& problems) {
  if (scenario.manoeuvres.empty() || scenario.manoeuvre_pointers.empty() ||
      !std::isfinite(scenario.trim.altitude_ft)) {
    return;
  }
  const auto change_ft = std::visit(
      [](const auto& spec) -> std::optional<double> {
        using Spec = std::decay_t<decltype(spec)>;
        if constexpr (std::is_same_v<Spec, AltitudeChangeSpec> ||
                      std::is_same_v<Spec, AltitudeChangeTurnSpec>) {
          return spec.altitude_change_ft;
        } else {
          return std::nullopt;
        }
      },
      scenario.manoeuvres.front());
  if (!change_ft || scenario.trim.altitude_ft + *change_ft >= 0.0) return;
  add_problem(problems, scenario.manoeuvre_pointers.front() + "/altitude_change_ft",
              fmt::format("{:g} ft from the trim altitude {:g} ft is below the ground", *change_ft,
                          scenario.trim.altitude_ft),
              fmt::format("at least {:g} ft (down to the ground)", -scenario.trim.altitude_ft));
}

Scenario read_document(const json& document, const std::filesystem::path* source,
                       std::vector<ScenarioProblem>& problems) {
  Scenario scenario;
  scenario_shape().read(document, "", scenario, problems);
  if (problems.empty()) check_first_altitude_change(scenario, problems);
  if (source != nullptr && document.is_object() && !has_problem_at(problems, "/aircraft")) {
    check_data_dir(scenario, *source, problems);
  }
  if (source != nullptr && !has_problem_at(problems, "/controller_gains")) {
    check_gain_schedule_file(scenario, *source, problems);
  }
  if (source != nullptr) {
    load_general_tracks(scenario.manoeuvres, scenario.manoeuvre_pointers, *source, problems);
  }
  return scenario;
}

// The JSON pointers of keys given twice in one object, from the parser's
// events (nlohmann keeps the last value silently).
class DuplicateKeyFinder {
 public:
  bool on_event(json::parse_event_t event, const json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        frames_.push_back({event == json::parse_event_t::array_start, 0, {}, {}, child_pointer()});
        break;
      case json::parse_event_t::key:
        on_key(parsed.get<std::string>());
        break;
      case json::parse_event_t::value:
        advance_array();
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames_.pop_back();
        break;
    }
    return true;
  }

  const std::vector<std::string>& duplicates() const { return duplicates_; }

 private:
  struct Frame {
    bool is_array = false;
    std::size_t next_index = 0;
    std::set<std::string> keys;
    std::string current_key;
    std::string pointer;
  };

  // The pointer of the value starting now, in the innermost container.
  std::string child_pointer() {
    if (frames_.empty()) {
      return "";
    }
    Frame& parent = frames_.back();
    if (parent.is_array) {
      return json_pointer_child(parent.pointer, parent.next_index++);
    }
    return json_pointer_child(parent.pointer, parent.current_key);
  }

  void advance_array() {
    if (!frames_.empty() && frames_.back().is_array) {
      ++frames_.back().next_index;
    }
  }

  void on_key(const std::string& key) {
    Frame& object = frames_.back();
    if (!object.keys.insert(key).second) {
      duplicates_.push_back(json_pointer_child(object.pointer, key));
    }
    object.current_key = key;
  }

  std::vector<Frame> frames_;
  std::vector<std::string> duplicates_;
};

// nlohmann's message without its "[json.exception...] parse error at line
// L, column C: " prefix, since the problem carries the position.
std::string syntax_message(const std::string& what) {
  const std::size_t column = what.find("column ");
  const std::size_t colon = column == std::string::npos ? column : what.find(": ", column);
  return colon == std::string::npos ? what : what.substr(colon + 2);
}

std::string read_text(const std::filesystem::path& file) {
  try {
    return read_input_file(file, "a readable JSON scenario file", kMaxScenarioFileBytes);
  } catch (const InputError& error) {
    throw ScenarioError(file, {{"", error.detail().problem, error.detail().allowed, 0, 0}});
  }
}

std::string problems_text(const std::filesystem::path& file,
                          const std::vector<ScenarioProblem>& problems) {
  std::string text;
  for (const auto& problem : problems) {
    if (!text.empty()) {
      text.push_back('\n');
    }
    text += format_scenario_problem(file, problem);
  }
  return text;
}

InputErrorDetail first_problem_detail(const std::filesystem::path& file,
                                      const std::vector<ScenarioProblem>& problems) {
  if (problems.empty()) {
    return {file.string(), "", "", "", "invalid scenario"};
  }
  const ScenarioProblem& first = problems.front();
  std::string problem = first.message;
  if (problems.size() > 1) {
    problem += fmt::format(" (and {} more problems)", problems.size() - 1);
  }
  return {file.string(), first.path, "", first.allowed, problem};
}

// The scenario of a document, or a ScenarioError with every problem (those
// found while parsing the text first).
Scenario checked_scenario(const json& document, const std::filesystem::path& source,
                          std::vector<ScenarioProblem> problems) {
  Scenario scenario = read_document(document, &source, problems);
  if (!problems.empty()) {
    throw ScenarioError(source, std::move(problems));
  }
  scenario.source = source;
  scenario.aircraft.data_dir = resolved_data_dir(scenario.aircraft.data_dir, source);
  scenario.raw = document;
  return scenario;
}

}  // namespace

std::vector<ScenarioProblem> validate_scenario(const json& document) {
  std::vector<ScenarioProblem> problems;
  read_document(document, nullptr, problems);
  return problems;
}

std::vector<ScenarioProblem> validate_scenario(const json& document,
                                               const std::filesystem::path& source) {
  std::vector<ScenarioProblem> problems;
  read_document(document, &source, problems);
  return problems;
}

std::optional<int> output_decimation(double simulation_rate_hz, double output_rate_hz) {
  if (!(output_rate_hz > 0.0) || !(simulation_rate_hz >= output_rate_hz) ||
      !std::isfinite(simulation_rate_hz)) {
    return std::nullopt;
  }
  const double steps = simulation_rate_hz / output_rate_hz;
  const double whole = std::round(steps);
  if (!(whole >= 1.0 && whole <= kMaxStepsPerSample) ||
      std::abs(steps - whole) > kDecimationTolerance * steps) {
    return std::nullopt;
  }
  return static_cast<int>(whole);
}

json scenario_json_schema() {
  json schema = scenario_shape().schema();
  schema["$schema"] = kJsonSchemaDialect;
  schema["title"] = "f111sim scenario";
  schema["$defs"] = manoeuvre_schema_definitions();
  return schema;
}

json parse_scenario_text(const std::string& text, const std::filesystem::path& file,
                         std::vector<ScenarioProblem>& problems) {
  if (const std::optional<TextProblem> problem = check_json_text(text)) {
    const std::string at = problem->pointer.empty() ? "" : " (at " + problem->pointer + ")";
    throw ScenarioError(file, {{problem->pointer, problem->message + at, problem->allowed,
                                problem->line, problem->column}});
  }
  DuplicateKeyFinder finder;
  json document;
  try {
    document = json::parse(text, [&finder](int, json::parse_event_t event, json& parsed) {
      return finder.on_event(event, parsed);
    });
  } catch (const json::parse_error& e) {
    // The parser reports the byte after the last one read.
    const auto [line, column] = line_and_column(text, e.byte > 0 ? e.byte - 1 : 0);
    throw ScenarioError(
        file, {{"", "JSON syntax error: " + syntax_message(e.what()), "valid JSON", line, column}});
  } catch (const json::exception& e) {
    throw ScenarioError(file, {{"", std::string("JSON error: ") + e.what(), "valid JSON", 0, 0}});
  }
  for (const auto& pointer : finder.duplicates()) {
    problems.push_back({pointer, "key given more than once (only the last value would be used)",
                        "each key once per object", 0, 0});
  }
  return document;
}

Scenario parse_scenario(const json& document, const std::filesystem::path& source) {
  return checked_scenario(document, source, {});
}

ScenarioPlacement read_scenario_placement(const json& document,
                                          const std::filesystem::path& source) {
  json keys = json::object();
  for (const char* key : {"origin", "reference_time"}) {
    if (document.is_object() && document.contains(key)) {
      keys[key] = document.at(key);
    }
  }
  std::vector<ScenarioProblem> problems;
  ScenarioPlacement placement;
  placement_shape().read(keys, "", placement, problems);
  if (!problems.empty()) {
    throw ScenarioError(source, std::move(problems));
  }
  return placement;
}

ManoeuvreSpec read_manoeuvre_command(const json& entry, const std::filesystem::path& source) {
  std::vector<ScenarioProblem> problems;
  std::optional<ManoeuvreSpec> read = read_manoeuvre(entry, "", problems);
  if (read) {
    for (ScenarioProblem& p : spec_problems_at(*read, "")) problems.push_back(std::move(p));
  }
  if (read && problems.empty()) {
    std::vector<ManoeuvreSpec> specs{*read};
    load_general_tracks(specs, {""}, source, problems);
    read = specs.front();
  }
  if (!problems.empty()) throw ScenarioError(source, std::move(problems));
  return *read;
}

Scenario load_scenario(const std::filesystem::path& file) {
  std::vector<ScenarioProblem> problems;
  const json document = parse_scenario_text(read_text(file), file, problems);
  return checked_scenario(document, file, std::move(problems));
}

std::string format_scenario_problem(const std::filesystem::path& file,
                                    const ScenarioProblem& problem) {
  std::string line = file.string();
  if (problem.line > 0) {
    line += fmt::format(":{}:{}: ", problem.line, problem.column);
  } else {
    line += ": " + (problem.path.empty() ? std::string("(document)") : problem.path) + ": ";
  }
  line += problem.message;
  if (!problem.allowed.empty()) {
    line += "; allowed: " + problem.allowed;
  }
  return line;
}

ScenarioError::ScenarioError(std::filesystem::path file, std::vector<ScenarioProblem> problems)
    : InputError(first_problem_detail(file, problems)),
      file_(std::move(file)),
      problems_(std::move(problems)),
      message_(problems_text(file_, problems_)) {}

}  // namespace f111
