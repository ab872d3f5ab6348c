// Four F-111Cs flown in lock-step by a host-written pilot: one shared const
// AircraftModel, a caller-owned AircraftState and AircraftScratch per
// aircraft, one thread per aircraft. Each frame every pilot sees the
// formation as it was at the start of the frame (a double-buffered
// snapshot), so the threaded run must be bit-identical to a serial one;
// exit status 1 if it is not. Links f111sim::core only.
//   lockstep_pilots [data_dir]
#include <array>
#include <barrier>
#include <bit>
#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <thread>
#include <vector>

#include "f111/aircraft/aircraft.h"
#include "f111/common/error.h"
#include "f111/database/aircraft_database.h"
#include "f111/trim/trim.h"

namespace {

constexpr int kAircraft = 4;
constexpr double kRate_hz = 60.0;  // the report's simulation rate (§2.2)
constexpr double kStep_s = 1.0 / kRate_hz;
constexpr int kFrames = 20 * 60;  // 20 s
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kFt = 0.3048;

// The leader banks 30 deg right from 3 s to 13 s; the wingmen copy the
// leader's bank as they saw it at the start of the frame.
constexpr double kLeaderBank_rad = 30.0 * kDeg;
constexpr double kTurnStart_s = 3.0;
constexpr double kTurnEnd_s = 13.0;

using Snapshot = std::array<f111::AirframeState, kAircraft>;

struct Aircraft {
  f111::AircraftState state;
  f111::AircraftScratch scratch;
  f111::PilotInputs trim_inputs;
  double altitude_hold_m = 0.0;
  double tas_hold_mps = 0.0;
  double max_bank_rad = 0.0;
  std::uint64_t digest = 1469598103934665603ULL;  // FNV-1a offset basis
};

double clamp(double value, double low, double high) {
  return std::fmin(std::fmax(value, low), high);
}

// The host's pilot: bank by lateral stick (positive stick = left, so the
// sign is reversed), altitude by longitudinal stick about the trim value
// (positive = forward), speed by throttle about the trim lever.
f111::PilotInputs pilot(const Aircraft& own, const f111::AirframeState& me, double bank_cmd_rad) {
  f111::PilotInputs u = own.trim_inputs;
  const double bank_error = bank_cmd_rad - me.phi_rad;
  u.stick_lat = clamp(-(1.5 * bank_error - 0.4 * me.p_radps), -1.0, 1.0);
  const double climb_mps = me.tas_mps * std::sin(me.gammaw_rad);
  const double altitude_error_m = own.altitude_hold_m - me.altitude_m;
  u.stick_lon = clamp(own.trim_inputs.stick_lon - 0.004 * altitude_error_m + 0.02 * climb_mps -
                          0.15 * (1.0 / std::cos(me.phi_rad) - 1.0),
                      -1.0, 0.64);
  u.throttle_lever =
      clamp(own.trim_inputs.throttle_lever + 0.5 * (own.tas_hold_mps - me.tas_mps), 1.0, 15.0);
  return u;
}

double bank_command(int index, const Snapshot& seen, double time_s) {
  if (index != 0) return seen[0].phi_rad;
  return time_s >= kTurnStart_s && time_s < kTurnEnd_s ? kLeaderBank_rad : 0.0;
}

std::uint64_t mix(std::uint64_t digest, double value) {
  digest ^= std::bit_cast<std::uint64_t>(value);
  return digest * 1099511628211ULL;  // FNV-1a prime
}

void record(Aircraft& a) {
  const f111::AirframeState& x = a.state.airframe;
  for (double value :
       {x.alpha_rad, x.beta_rad, x.tas_mps, x.p_radps, x.q_radps, x.r_radps, x.phi_rad, x.theta_rad,
        x.psi_rad, x.xe_m, x.ye_m, x.altitude_m, x.mass_kg}) {
    a.digest = mix(a.digest, value);
  }
  a.max_bank_rad = std::fmax(a.max_bank_rad, std::fabs(x.phi_rad));
}

// One aircraft's frame: its pilot acts on what it saw, then one RK4 step.
void fly_frame(const f111::AircraftModel& model, Aircraft& a, int index, const Snapshot& seen,
               int frame) {
  const f111::PilotInputs u = pilot(a, seen[index], bank_command(index, seen, frame * kStep_s));
  a.state = f111::rk4_step(model, a.state, u, kStep_s, a.scratch);
  record(a);
}

Snapshot snapshot(const std::vector<Aircraft>& fleet) {
  Snapshot s;
  for (int i = 0; i < kAircraft; ++i) s[i] = fleet[i].state.airframe;
  return s;
}

void fly_serial(const f111::AircraftModel& model, std::vector<Aircraft>& fleet) {
  for (int frame = 0; frame < kFrames; ++frame) {
    const Snapshot seen = snapshot(fleet);
    for (int i = 0; i < kAircraft; ++i) fly_frame(model, fleet[i], i, seen, frame);
  }
}

void fly_threaded(const f111::AircraftModel& model, std::vector<Aircraft>& fleet) {
  std::array<Snapshot, 2> seen{snapshot(fleet), Snapshot{}};
  std::barrier frame_end(kAircraft);
  std::vector<std::jthread> pilots;
  for (int i = 0; i < kAircraft; ++i) {
    pilots.emplace_back([&, i] {
      for (int frame = 0; frame < kFrames; ++frame) {
        fly_frame(model, fleet[i], i, seen[frame % 2], frame);
        seen[(frame + 1) % 2][i] = fleet[i].state.airframe;
        frame_end.arrive_and_wait();
      }
    });
  }
}

std::vector<Aircraft> formation(const f111::AircraftModel& model) {
  std::vector<Aircraft> fleet(kAircraft);
  for (int i = 0; i < kAircraft; ++i) {
    f111::TrimCondition condition;
    condition.mass_kg = 30000.0;
    condition.altitude_ft = 2000.0 + 2000.0 * i;  // stacked, 2000 ft apart
    condition.mach = 0.7;
    const f111::TrimSummary trim = f111::trim(model, condition);
    if (!trim.converged()) throw f111::ComputationError("trim failed: " + trim.message);
    fleet[i].state = trim.state;
    fleet[i].state.airframe.ye_m += 300.0 * i;
    fleet[i].state.airframe.yew_m += 300.0 * i;
    fleet[i].trim_inputs = trim.inputs;
    fleet[i].altitude_hold_m = condition.altitude_ft * kFt;
    fleet[i].tas_hold_mps = trim.state.airframe.tas_mps;
  }
  return fleet;
}

bool identical(const std::vector<Aircraft>& serial, const std::vector<Aircraft>& threaded) {
  bool same = true;
  for (int i = 0; i < kAircraft; ++i) same = same && serial[i].digest == threaded[i].digest;
  return same;
}

// The pilots must have flown: finite states, the wingmen followed the turn,
// and every aircraft held its altitude within 300 ft.
bool flown(const std::vector<Aircraft>& fleet) {
  bool ok = true;
  for (const Aircraft& a : fleet) {
    const f111::AirframeState& x = a.state.airframe;
    ok = ok && std::isfinite(x.altitude_m) && std::isfinite(x.tas_mps);
    ok = ok && a.max_bank_rad > 20.0 * kDeg;
    ok = ok && std::fabs(x.altitude_m - a.altitude_hold_m) < 300.0 * kFt;
  }
  return ok;
}

void print(const std::vector<Aircraft>& fleet) {
  std::cout << "aircraft  altitude_ft  tas_mps  bank_deg  max_bank_deg  heading_deg\n";
  for (int i = 0; i < kAircraft; ++i) {
    const f111::AirframeState& x = fleet[i].state.airframe;
    std::cout << i << "  " << x.altitude_m / kFt << "  " << x.tas_mps << "  " << x.phi_rad / kDeg
              << "  " << fleet[i].max_bank_rad / kDeg << "  " << x.psiw_rad / kDeg << '\n';
  }
}

int run(const std::filesystem::path& data_dir) {
  auto database = std::make_shared<const f111::AircraftDatabase>(
      f111::AircraftDatabase::load(data_dir / "database", "windtunnel"));
  const f111::AircraftModel model(database, f111::AircraftConfig{});  // shared, const
  std::vector<Aircraft> serial = formation(model);
  std::vector<Aircraft> threaded = serial;
  fly_serial(model, serial);
  fly_threaded(model, threaded);
  print(threaded);
  const bool same = identical(serial, threaded);
  std::cout << "threaded run bit-identical to serial: " << (same ? "yes" : "NO") << '\n';
  const bool ok = flown(threaded);
  if (!ok) std::cerr << "a pilot lost control (see the table above)\n";
  return same && ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc > 1 ? std::filesystem::path(argv[1]) : std::filesystem::path(F111SIM_DATA_DIR));
  } catch (const f111::InputError& error) {
    std::cerr << "input error: " << error.what() << '\n';
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "error: " << error.what() << '\n';
    return 1;
  }
}
