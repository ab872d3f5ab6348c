#include "f111/tune/loop_margins.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include "f111/aircraft/linearize.h"
#include "f111/aircraft/state_vector.h"
#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/control/altitude_controller.h"

namespace f111 {

namespace {

using Complex = std::complex<double>;
using Gains = std::array<double, kScheduledGainCount>;

constexpr double kInf = std::numeric_limits<double>::infinity();
// Points per period of the describing-function quadrature: exact for the
// linear part, and the gearing's kinks at the detent cost < 0.1 %.
constexpr int kDescribingFunctionPoints = 64;
// The measured signals, rows of LoopPlant::c, and the controls, columns of
// its b: one per loop, in kMarginLoops order.
constexpr std::array<std::string_view, 3> kMeasuredStates = {"phi_rad", "tas_mps", "altitude_m"};
constexpr std::size_t kBank = 0;
constexpr std::size_t kVelocity = 1;
constexpr std::size_t kAltitude = 2;
static_assert(kMarginLoops[kBank] == TunedLoop::kBank &&
              kMarginLoops[kVelocity] == TunedLoop::kVelocity &&
              kMarginLoops[kAltitude] == TunedLoop::kAltitude);

double& control_of(PilotInputs& u, std::size_t channel) {
  switch (channel) {
    case kVelocity:
      return u.throttle_lever;
    case kAltitude:
      return u.stick_lon;
    default:
      return u.stick_lat;
  }
}

// The packed indices of the states a LinearModel keeps, in its order.
std::vector<std::size_t> packed_indices(const std::vector<std::string>& names) {
  std::vector<std::size_t> out;
  for (const std::string& name : names) {
    for (std::size_t i = 0; i < kAircraftStateCount; ++i) {
      if (state_name(i) == name) {
        out.push_back(i);
        break;
      }
    }
  }
  return out;
}

Eigen::Index row_of(const std::vector<std::string>& names, std::string_view name) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    throw std::logic_error("loop_margins: a measured state is not kept");
  }
  return static_cast<Eigen::Index>(it - names.begin());
}

// The describing function of control `channel`'s input column at amplitude
// `a`: (1 / πA) ∫ f(x0, u0 + A sin θ) sin θ dθ by the midpoint rule.
Eigen::VectorXd describing_column(const AircraftModel& model, const TrimSummary& trim,
                                  const std::vector<std::size_t>& kept, std::size_t channel,
                                  double a) {
  AircraftScratch scratch;
  AircraftDerivative derivative;
  Eigen::VectorXd column = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(kept.size()));
  for (int k = 0; k < kDescribingFunctionPoints; ++k) {
    const double theta = 2.0 * std::numbers::pi * (k + 0.5) / kDescribingFunctionPoints;
    PilotInputs u = trim.inputs;
    control_of(u, channel) += a * std::sin(theta);
    evaluate(model, trim.state, u, scratch, derivative);
    const AircraftStateVector rate = pack(derivative.rates);
    for (std::size_t r = 0; r < kept.size(); ++r) {
      column[static_cast<Eigen::Index>(r)] +=
          rate[static_cast<Eigen::Index>(kept[r])] * std::sin(theta);
    }
  }
  return column * (2.0 / (kDescribingFunctionPoints * a));
}

// The three PIDs in the model's units, u = -(Kp y + Ki ∫y + Kd ẏ) with
// y = (φ rad, V m/s, h m): the bank law reads degrees (Fig. 10); the
// altitude law's Khγ γ is Khγ (180/π) ḣ / V about level flight, and all of
// it is multiplied by 1/cos φ_ref (§3.2.2).
struct Pid {
  Eigen::Vector3d kp, ki, kd;
};

Pid loop_pids(const Gains& g, double bank_rad, double tas_mps) {
  const auto at = [&](TunedLoop loop, std::size_t k) { return g[tuned_gain_indices(loop)[k]]; };
  const double per_rad = rad_to_deg(1.0);
  const double compensation = altitude_bank_compensation(bank_rad);
  Pid pid;
  pid.kp << per_rad * at(TunedLoop::kBank, 0), at(TunedLoop::kVelocity, 0),
      compensation * at(TunedLoop::kAltitude, 0);
  pid.ki << per_rad * at(TunedLoop::kBank, 1), at(TunedLoop::kVelocity, 1), 0.0;
  pid.kd << per_rad * at(TunedLoop::kBank, 2), at(TunedLoop::kVelocity, 2),
      compensation *
          (at(TunedLoop::kAltitude, 1) - at(TunedLoop::kAltitude, 2) * per_rad / tas_mps);
  return pid;
}

// The closed loop's state matrix: the plant, and an integrator per loop
// with integral action. u = -W ((Kp C + Kd C A) x + Ki z), W = (I + Kd C B)^-1
// (ẏ = C (A x + B u)), ż = y.
Eigen::MatrixXd closed_loop(const LoopPlant& p, const Eigen::MatrixXd& b, const Pid& pid) {
  std::vector<Eigen::Index> integrating;
  for (Eigen::Index k = 0; k < 3; ++k) {
    if (pid.ki[k] != 0.0) {
      integrating.push_back(k);
    }
  }
  const Eigen::Index n = p.a.rows();
  const auto m = static_cast<Eigen::Index>(integrating.size());
  const Eigen::Matrix3d kd = pid.kd.asDiagonal();
  const Eigen::Matrix3d w = (Eigen::Matrix3d::Identity() + kd * p.c * b).inverse();
  const Eigen::MatrixXd feedback = w * (pid.kp.asDiagonal() * p.c + kd * p.c * p.a);
  Eigen::MatrixXd acl = Eigen::MatrixXd::Zero(n + m, n + m);
  acl.topLeftCorner(n, n) = p.a - b * feedback;
  for (Eigen::Index j = 0; j < m; ++j) {
    const Eigen::Index k = integrating[static_cast<std::size_t>(j)];
    acl.block(0, n + j, n, 1) = -b * w.col(k) * pid.ki[k];
    acl.block(n + j, 0, 1, n) = p.c.row(k);
  }
  return acl;
}

// Eigenvalues this close to the origin are neutral, not unstable: the
// kinematic states the linear model keeps that nothing feeds back (as
// least_stable_eigenvalue() treats them).
constexpr double kNeutralTolerance = 1e-6;

double least_stable_real(const Eigen::MatrixXd& acl) {
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(acl, false);
  if (solver.info() != Eigen::Success) {
    return kInf;
  }
  double worst = -kInf;
  for (const Complex& lambda : solver.eigenvalues()) {
    if (std::abs(lambda) > kNeutralTolerance) {
      worst = std::max(worst, lambda.real());
    }
  }
  return worst;
}

// The return ratio of loop i with the other two closed:
// M = K G, L_i = M_ii - M_ir (I + M_rr)^-1 M_ri.
Complex broken_loop(const Eigen::Matrix3cd& g, const Pid& pid, double w_radps, std::size_t i) {
  const Complex s(0.0, w_radps);
  Eigen::Matrix3cd k = Eigen::Matrix3cd::Zero();
  for (Eigen::Index j = 0; j < 3; ++j) {
    k(j, j) = pid.kp[j] + pid.ki[j] / s + pid.kd[j] * s;
  }
  const Eigen::Matrix3cd m = k * g;
  std::array<Eigen::Index, 2> r{};
  Eigen::Index next = 0;
  for (Eigen::Index j = 0; j < 3; ++j) {
    if (j != static_cast<Eigen::Index>(i)) {
      r[static_cast<std::size_t>(next++)] = j;
    }
  }
  const auto ii = static_cast<Eigen::Index>(i);
  Eigen::Matrix2cd mrr;
  Eigen::Vector2cd mri;
  Eigen::RowVector2cd mir;
  for (std::size_t a = 0; a < 2; ++a) {
    const auto ai = static_cast<Eigen::Index>(a);
    mri[ai] = m(r[a], ii);
    mir[ai] = m(ii, r[a]);
    for (std::size_t b = 0; b < 2; ++b) {
      mrr(ai, static_cast<Eigen::Index>(b)) = m(r[a], r[b]);
    }
  }
  const Complex inner = (mir * (Eigen::Matrix2cd::Identity() + mrr).inverse() * mri)(0, 0);
  return m(ii, ii) - inner;
}

// Interpolation fraction at which f crosses `level` between two samples.
double crossing(double f0, double f1, double level) { return (level - f0) / (f1 - f0); }

LoopMargin margins_of(const std::vector<double>& w, const std::vector<Complex>& l) {
  LoopMargin m;
  m.gain_margin_db = kInf;
  m.phase_margin_deg = kInf;
  for (std::size_t k = 0; k < l.size(); ++k) {
    m.peak_sensitivity = std::max(m.peak_sensitivity, 1.0 / std::abs(1.0 + l[k]));
    if (k == 0) {
      continue;
    }
    const Complex l0 = l[k - 1];
    const Complex l1 = l[k];
    const double lw = std::log(w[k - 1]);
    const double dlw = std::log(w[k]) - lw;
    const double g0 = std::log(std::abs(l0));
    const double g1 = std::log(std::abs(l1));
    if ((g0 < 0.0) != (g1 < 0.0)) {
      const double f = crossing(g0, g1, 0.0);
      const Complex at = l0 + f * (l1 - l0);
      const double pm = rad_to_deg(std::numbers::pi - std::abs(std::arg(at)));
      if (pm < m.phase_margin_deg) {
        m.phase_margin_deg = pm;
        m.gain_crossover_radps = std::exp(lw + f * dlw);
      }
    }
    if ((l0.imag() < 0.0) != (l1.imag() < 0.0)) {
      const double f = crossing(l0.imag(), l1.imag(), 0.0);
      const double re = l0.real() + f * (l1.real() - l0.real());
      if (re < 0.0) {
        const double gm = std::abs(20.0 * std::log10(-re));
        if (gm < m.gain_margin_db) {
          m.gain_margin_db = gm;
          m.phase_crossover_radps = std::exp(lw + f * dlw);
        }
      }
    }
  }
  return m;
}

LoopMargin loop_margin_at(const LoopPlant& plant, const Pid& pid, std::size_t amplitude,
                          std::size_t loop) {
  std::vector<Complex> l;
  l.reserve(plant.frequencies_radps.size());
  for (std::size_t k = 0; k < plant.frequencies_radps.size(); ++k) {
    l.push_back(broken_loop(plant.response[amplitude][k], pid, plant.frequencies_radps[k], loop));
  }
  LoopMargin m = margins_of(plant.frequencies_radps, l);
  m.loop = kMarginLoops[loop];
  m.stick_lat_amplitude = plant.options.stick_lat_amplitudes[amplitude];
  return m;
}

void require_valid(const MarginOptions& options, const TrimSummary& trim) {
  if (std::string why; !options.IsValid(&why)) {
    throw InputError({"margin options", "MarginOptions", "", "valid margin options", why});
  }
  if (!trim.converged()) {
    throw InputError({"loop_margins", "trim", "not converged", "a converged trim", trim.message});
  }
}

}  // namespace

bool MarginOptions::IsValid(std::string* why) const {
  std::string scratch;
  std::string* out = why != nullptr ? why : &scratch;
  if (stick_lat_amplitudes.empty()) {
    *out = "stick_lat_amplitudes: at least one";
    return false;
  }
  for (const double a : stick_lat_amplitudes) {
    if (!(a > 0.0 && a <= 1.0)) {
      *out = fmt::format("stick_lat_amplitudes: {:g}: each in (0, 1]", a);
      return false;
    }
  }
  if (!(throttle_amplitude > 0.0 && throttle_amplitude <= 14.0) ||
      !(stick_lon_amplitude > 0.0 && stick_lon_amplitude <= 1.0)) {
    *out =
        fmt::format("throttle_amplitude = {:g}, stick_lon_amplitude = {:g}: in (0, 14] and (0, 1]",
                    throttle_amplitude, stick_lon_amplitude);
    return false;
  }
  if (!(min_frequency_radps > 0.0 && max_frequency_radps > min_frequency_radps &&
        std::isfinite(max_frequency_radps)) ||
      frequencies < 10) {
    *out = fmt::format("frequencies {:g} to {:g} rad/s, {} points: 0 < min < max, >= 10 points",
                       min_frequency_radps, max_frequency_radps, frequencies);
    return false;
  }
  return true;
}

LoopMargin MarginAnalysis::worst(TunedLoop loop) const {
  LoopMargin w;
  w.loop = loop;
  w.gain_margin_db = kInf;
  w.phase_margin_deg = kInf;
  for (const LoopMargin& m : margins) {
    if (m.loop != loop) {
      continue;
    }
    if (m.gain_margin_db < w.gain_margin_db) {
      w.gain_margin_db = m.gain_margin_db;
      w.phase_crossover_radps = m.phase_crossover_radps;
      w.stick_lat_amplitude = m.stick_lat_amplitude;
    }
    if (m.phase_margin_deg < w.phase_margin_deg) {
      w.phase_margin_deg = m.phase_margin_deg;
      w.gain_crossover_radps = m.gain_crossover_radps;
    }
    w.peak_sensitivity = std::max(w.peak_sensitivity, m.peak_sensitivity);
  }
  return w;
}

LoopPlant loop_plant(const AircraftModel& model, const TrimSummary& trim,
                     const MarginOptions& options) {
  require_valid(options, trim);
  LoopPlant p;
  p.options = options;
  p.bank_rad = trim.state.airframe.phi_rad;
  p.tas_mps = trim.state.airframe.tas_mps;
  const LinearModel linear =
      linearize(model, trim.state, trim.inputs, LinearizeOptions{}, steady_rates(trim));
  p.a = linear.a;
  const Eigen::Index n = p.a.rows();
  p.c = Eigen::MatrixXd::Zero(3, n);
  for (std::size_t k = 0; k < kMeasuredStates.size(); ++k) {
    p.c(static_cast<Eigen::Index>(k), row_of(linear.state_names, kMeasuredStates[k])) = 1.0;
  }
  const std::vector<std::size_t> kept = packed_indices(linear.state_names);
  const Eigen::VectorXd throttle =
      describing_column(model, trim, kept, kVelocity, options.throttle_amplitude);
  const Eigen::VectorXd stick_lon =
      describing_column(model, trim, kept, kAltitude, options.stick_lon_amplitude);
  for (const double a : options.stick_lat_amplitudes) {
    Eigen::MatrixXd b(n, 3);
    b.col(kBank) = describing_column(model, trim, kept, kBank, a);
    b.col(kVelocity) = throttle;
    b.col(kAltitude) = stick_lon;
    p.b.push_back(std::move(b));
  }
  const double ratio = std::log(options.max_frequency_radps / options.min_frequency_radps);
  p.response.resize(p.b.size());
  for (int k = 0; k < options.frequencies; ++k) {
    const double w = options.min_frequency_radps * std::exp(ratio * k / (options.frequencies - 1));
    p.frequencies_radps.push_back(w);
    const Eigen::MatrixXcd resolvent_c =
        (Complex(0.0, w) * Eigen::MatrixXcd::Identity(n, n) - p.a.cast<Complex>())
            .transpose()
            .partialPivLu()
            .solve(p.c.transpose().cast<Complex>())
            .transpose();  // C (jωI - A)^-1
    for (std::size_t j = 0; j < p.b.size(); ++j) {
      p.response[j].push_back(resolvent_c * p.b[j].cast<Complex>());
    }
  }
  return p;
}

LoopMargin worst_loop_margin(const LoopPlant& plant, const Gains& gains, TunedLoop loop,
                             double max_stick_lat_amplitude) {
  const Pid pid = loop_pids(gains, plant.bank_rad, plant.tas_mps);
  const auto found = std::find(kMarginLoops.begin(), kMarginLoops.end(), loop);
  if (found == kMarginLoops.end()) {
    throw InputError({"worst_loop_margin", "loop", to_string(loop), "bank, velocity or altitude",
                      "the α and γ loops are not analysed"});
  }
  const auto i = static_cast<std::size_t>(found - kMarginLoops.begin());
  MarginAnalysis all;
  for (std::size_t j = 0; j < plant.b.size(); ++j) {
    if (plant.options.stick_lat_amplitudes[j] <= max_stick_lat_amplitude) {
      all.margins.push_back(loop_margin_at(plant, pid, j, i));
    }
  }
  return all.worst(loop);
}

MarginAnalysis loop_margins(const LoopPlant& plant, const Gains& gains) {
  const Pid pid = loop_pids(gains, plant.bank_rad, plant.tas_mps);
  MarginAnalysis out;
  out.stable = true;
  for (std::size_t j = 0; j < plant.b.size(); ++j) {
    const double real = least_stable_real(closed_loop(plant, plant.b[j], pid));
    out.least_stable_real_per_s.push_back(real);
    out.stable = out.stable && real < 0.0;
    for (std::size_t i = 0; i < kMarginLoops.size(); ++i) {
      out.margins.push_back(loop_margin_at(plant, pid, j, i));
    }
  }
  return out;
}

}  // namespace f111
