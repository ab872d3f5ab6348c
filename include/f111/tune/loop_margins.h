#pragma once

// Stability margins of the bank, airspeed and altitude loops closed about a
// trimmed steady motion (issue 26; docs/tuning.md, "Margins"). The plant is
// the full model linearised about the trim (FCS and engine states included);
// each loop's PID is the controller's law as written (bank, Fig. 10;
// airspeed, Fig. 11; altitude, Fig. 8 with its 1/cos φ compensation). The
// margins are loop-at-a-time: one loop broken at its control with the other
// two closed, as flight-control margin specifications read them.
//
// The lateral stick's gearing is quadratic (Appendix C, eqs C3-C8): its
// small-signal gain at the trim is the aileron link alone, and grows with
// the stick's amplitude until the detent holds it. So the plant's input
// column of each control is its describing function at a stated amplitude
// A, (1 / πA) ∫ f(x0, u0 + A sin θ) sin θ dθ over a period (equal to the
// linearised column for a linear input). A loop that is stable at small
// amplitudes but not at some larger A has a limit cycle near that A (the
// describing-function condition L(jω, A) = -1): the held bank's limit cycle
// the tuner also flies.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "f111/aircraft/aircraft.h"
#include "f111/control/gain_schedule.h"
#include "f111/trim/trim.h"
#include "f111/tune/tune.h"

namespace f111 {

// The loops analysed: those closed together in level flight and turns.
// The α and γ loops replace the altitude loop in their manoeuvres and are
// not analysed here.
inline constexpr std::array<TunedLoop, 3> kMarginLoops = {TunedLoop::kBank, TunedLoop::kVelocity,
                                                          TunedLoop::kAltitude};

struct MarginOptions {
  // The lateral stick amplitudes the bank loop is analysed at: from a
  // small correction to full stick, past the detent (0.5).
  std::vector<double> stick_lat_amplitudes = {0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.7, 1.0};
  // The amplitudes of the other two controls: a speed change's lever move
  // and a 2 g turn's pull (the reaction curves' steps).
  double throttle_amplitude = 0.5;
  double stick_lon_amplitude = 0.02;
  // The frequency grid, rad/s (log-spaced).
  double min_frequency_radps = 1e-3;
  double max_frequency_radps = 100.0;
  int frequencies = 600;
  bool IsValid(std::string* why) const;
};

// One loop broken at its control, the others closed, at one amplitude of
// the lateral stick. A margin that does not exist (no crossing) is +inf.
struct LoopMargin {
  TunedLoop loop = TunedLoop::kBank;
  double stick_lat_amplitude = 0.0;
  // min over phase crossovers of |20 log10 |L||: how far the loop gain may
  // move up or down (a conditionally stable loop has both) before the
  // closed loop loses stability.
  double gain_margin_db = 0.0;
  double phase_crossover_radps = 0.0;
  // min over gain crossovers of 180° - |∠L|.
  double phase_margin_deg = 0.0;
  double gain_crossover_radps = 0.0;
  // max |1 / (1 + L)| (the modulus margin's inverse).
  double peak_sensitivity = 0.0;
};

struct MarginAnalysis {
  // The closed loop (all three loops, the plant linearised with the
  // lateral stick at each amplitude): the largest real part of its
  // eigenvalues, per amplitude, and whether every one is negative.
  std::vector<double> least_stable_real_per_s;
  bool stable = false;
  // Per loop and amplitude (bank at every amplitude, the others at each
  // too: they see the bank loop closed).
  std::vector<LoopMargin> margins;
  // The smallest of each loop's margins over the amplitudes.
  LoopMargin worst(TunedLoop loop) const;
};

// The plant the three loops see about `trim` (a converged trim: wings level
// or a steady level turn, whose bank sets the altitude loop's 1/cos φ
// compensation): the frequency response from the three controls (lateral
// stick at each amplitude, lever, longitudinal stick) to φ, V and h, and
// the state-space model for the closed-loop eigenvalues. The gains do not
// change it: the tuner builds it once per condition and scores every
// candidate against it.
struct LoopPlant {
  MarginOptions options;
  double bank_rad = 0.0;
  double tas_mps = 0.0;
  std::vector<double> frequencies_radps;
  // [amplitude][frequency]: 3 x 3, rows φ (rad), V (m/s), h (m); columns
  // stick_lat, throttle_lever, stick_lon.
  std::vector<std::vector<Eigen::Matrix3cd>> response;
  Eigen::MatrixXd a;
  std::vector<Eigen::MatrixXd> b;  // [amplitude]: n x 3
  Eigen::MatrixXd c;               // 3 x n: φ, V, h
};

// Throws InputError for invalid options or a trim that did not converge;
// ComputationError if the trim is not an equilibrium of the model.
LoopPlant loop_plant(const AircraftModel& model, const TrimSummary& trim,
                     const MarginOptions& options = {});

// The margins with the fifteen scheduled gains (scheduled_gain_names()
// order; the bank, airspeed and altitude loops' nine are read).
MarginAnalysis loop_margins(const LoopPlant& plant,
                            const std::array<double, kScheduledGainCount>& gains);

// One loop's smallest margins over the amplitudes, without the closed-loop
// eigenvalues (what the tuner scores each candidate by). Throws InputError
// for a loop not in kMarginLoops.
// Only the lateral-stick amplitudes up to `max_stick_lat_amplitude` count.
LoopMargin worst_loop_margin(const LoopPlant& plant,
                             const std::array<double, kScheduledGainCount>& gains, TunedLoop loop,
                             double max_stick_lat_amplitude = 1.0);

}  // namespace f111
