#include "f111/environment/dryden.h"

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <numbers>
#include <tuple>
#include <vector>

#include "f111/common/units.h"
#include "f111/environment/environment.h"

namespace f111 {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSpan_m = 19.2;

TurbulenceOptions explicit_turbulence(TurbulenceSpec spec, std::uint64_t seed) {
  TurbulenceOptions t;
  t.spec = spec;
  t.intensity = TurbulenceIntensity::kExplicit;
  t.sigma_u_mps = 2.0;
  t.sigma_v_mps = 1.5;
  t.sigma_w_mps = 1.0;
  // MIL-F-8785C lengths; MIL-HDBK-1797 defines L_v and L_w as half of them.
  const double k = spec == TurbulenceSpec::kMilHdbk1797 ? 0.5 : 1.0;
  t.length_u_m = 100.0;
  t.length_v_m = 80.0 * k;
  t.length_w_m = 60.0 * k;
  t.seed = seed;
  return t;
}

TurbulenceOptions spec_turbulence(TurbulenceSpec spec, TurbulenceIntensity intensity,
                                  std::uint64_t seed) {
  TurbulenceOptions t;
  t.spec = spec;
  t.intensity = intensity;
  t.wind_20ft_mps = nominal_wind_20ft_mps(intensity);
  t.seed = seed;
  return t;
}

// The one-sided spectra of MIL-F-8785C §3.7 (Dryden form) in time
// frequency ω = V Ω, Φ(ω) = Φ(Ω)/V, written here from the spec and not from
// the filters: σ² = ∫₀^∞ Φ dω. `l_v`, `l_w` are MIL-F-8785C's lengths.
struct SpecSpectra {
  DrydenParameters p;
  double l_v, l_w, v, b;
  double u(double w) const {
    const double x = p.length_u_m * w / v;
    return p.sigma_u_mps * p.sigma_u_mps * 2.0 * p.length_u_m / (kPi * v) / (1.0 + x * x);
  }
  static double transverse(double sigma, double l, double v, double w) {
    const double x = l * w / v;
    return sigma * sigma * l / (kPi * v) * (1.0 + 3.0 * x * x) / ((1.0 + x * x) * (1.0 + x * x));
  }
  double vv(double w) const { return transverse(p.sigma_v_mps, l_v, v, w); }
  double ww(double w) const { return transverse(p.sigma_w_mps, l_w, v, w); }
  double pp(double w) const {
    const double x = 4.0 * b * w / (kPi * v);
    return p.sigma_w_mps * p.sigma_w_mps / (v * l_w) * 0.8 * std::cbrt(kPi * l_w / (4.0 * b)) /
           (1.0 + x * x);
  }
  double qq(double w) const {
    const double x = 4.0 * b * w / (kPi * v);
    return (w / v) * (w / v) / (1.0 + x * x) * ww(w);
  }
  double rr(double w) const {
    const double x = 3.0 * b * w / (kPi * v);
    return (w / v) * (w / v) / (1.0 + x * x) * vv(w);
  }
};

// ∫₀^∞ f dω by ω = ω₀ tan θ and composite Simpson over θ ∈ [0, π/2]: the
// spectra fall as ω⁻², so the integrand stays finite at θ = π/2.
double integrate_spectrum(const std::function<double(double)>& f, double omega0) {
  const int n = 20000;
  const double h = 0.5 * kPi / n;
  auto g = [&](double theta) {
    if (theta >= 0.5 * kPi) {
      const double far = 1e9 * omega0;  // the limit f(ω) ω² / ω₀
      return f(far) * far * far / omega0;
    }
    const double c = std::cos(theta);
    return f(omega0 * std::tan(theta)) * omega0 / (c * c);
  };
  double sum = g(0.0) + g(0.5 * kPi);
  for (int i = 1; i < n; ++i) {
    sum += (i % 2 == 1 ? 4.0 : 2.0) * g(i * h);
  }
  return sum * h / 3.0;
}

// P = Σ Φᵏ Q Φᵏᵀ by doubling: the discrete stationary covariance.
Eigen::Matrix3d discrete_stationary_covariance(const DiscreteDrydenFilter& d) {
  Eigen::Matrix3d p = d.noise_covariance;
  Eigen::Matrix3d a = d.phi;
  for (int i = 0; i < 80 && a.norm() > 1e-30; ++i) {
    p = p + a * p * a.transpose();
    a = a * a;
  }
  return p;
}

// A P + P Aᵀ + B Bᵀ = 0 solved as a Kronecker linear system.
Eigen::Matrix3d numeric_lyapunov(const DrydenFilter& f) {
  const Eigen::Index n = f.order;
  const Eigen::MatrixXd a = f.a.topLeftCorner(n, n);
  const Eigen::MatrixXd i = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd k(n * n, n * n);
  for (Eigen::Index r = 0; r < n; ++r) {
    for (Eigen::Index c = 0; c < n; ++c) {
      k.block(r * n, c * n, n, n) = a(r, c) * i + (r == c ? a : Eigen::MatrixXd::Zero(n, n));
    }
  }
  const Eigen::MatrixXd bb = f.b.head(n) * f.b.head(n).transpose();
  const Eigen::VectorXd rhs = -Eigen::Map<const Eigen::VectorXd>(bb.data(), n * n);
  const Eigen::VectorXd x = k.fullPivLu().solve(rhs);
  Eigen::Matrix3d p = Eigen::Matrix3d::Zero();
  p.topLeftCorner(n, n) = Eigen::Map<const Eigen::MatrixXd>(x.data(), n, n);
  return p;
}

double output_variance(const Eigen::RowVector3d& c, const Eigen::Matrix3d& p) {
  return c * p * c.transpose();
}

// The same-time cross-covariances of the gust rates with the velocities
// they derive from, written from the physics and the spec, not the filters:
// in a frozen field flown at V, ∂/∂x = (1/V) d/dt, and Etkin's definitions
// q_g = −∂w_g/∂x, r_g = +∂v_g/∂x, lagged by the spec's (1 + 4b s/πV) and
// (1 + 3b s/πV), give q_g = H_q w_g with H_q(jω) = −(jω/V)/(1 + jωc_q) and
// r_g = H_r v_g with H_r(jω) = +(jω/V)/(1 + jωc_r). For y = H x,
// E[x y] = ∫₀^∞ Φ_x(ω) Re H(jω) dω, and Re(jω/(1 + jωc)) = cω²/(1 + c²ω²):
// w and q correlate negatively, v and r positively.
struct CrossCovariance {
  double wq, vr;
};

CrossCovariance cross_covariance_oracle(const DrydenParameters& p, TurbulenceSpec spec, double v,
                                        double b) {
  const double k = spec == TurbulenceSpec::kMilHdbk1797 ? 2.0 : 1.0;
  const SpecSpectra s{p, k * p.length_v_m, k * p.length_w_m, v, b};
  const double cq = 4.0 * b / (kPi * v);
  const double cr = 3.0 * b / (kPi * v);
  const double w0 = v / 60.0;
  const double wq = integrate_spectrum(
      [&](double w) { return -s.ww(w) * cq * w * w / (v * (1.0 + cq * cq * w * w)); }, w0);
  const double vr = integrate_spectrum(
      [&](double w) { return s.vv(w) * cr * w * w / (v * (1.0 + cr * cr * w * w)); }, w0);
  return {wq, vr};
}

TEST_CASE("Dryden parameters: the low-altitude model below 1000 ft") {
  for (TurbulenceSpec spec : {TurbulenceSpec::kMilF8785c, TurbulenceSpec::kMilHdbk1797}) {
    const TurbulenceOptions t = spec_turbulence(spec, TurbulenceIntensity::kModerate, 1);
    const double h_ft = 500.0;
    const DrydenParameters p = dryden_parameters(t, ft_to_m(h_ft));
    const double base = 0.177 + 0.000823 * h_ft;
    const double sigma_w = 0.1 * kn_to_mps(30.0);
    CHECK(p.sigma_w_mps == Approx(sigma_w).epsilon(1e-14));
    CHECK(p.sigma_u_mps == Approx(sigma_w / std::pow(base, 0.4)).epsilon(1e-14));
    CHECK(p.sigma_v_mps == p.sigma_u_mps);
    const double k = spec == TurbulenceSpec::kMilHdbk1797 ? 2.0 : 1.0;
    CHECK(p.length_u_m == Approx(ft_to_m(h_ft / std::pow(base, 1.2))).epsilon(1e-14));
    CHECK(p.length_v_m == Approx(p.length_u_m / k).epsilon(1e-14));
    CHECK(p.length_w_m == Approx(ft_to_m(h_ft) / k).epsilon(1e-14));
  }
  // Below 10 ft the formulas are held at 10 ft (L_w = h vanishes).
  const TurbulenceOptions t =
      spec_turbulence(TurbulenceSpec::kMilF8785c, TurbulenceIntensity::kLight, 1);
  CHECK(dryden_parameters(t, 0.0).length_w_m == Approx(ft_to_m(10.0)).epsilon(1e-14));
  CHECK(dryden_parameters(t, -3.0).sigma_u_mps == dryden_parameters(t, ft_to_m(10.0)).sigma_u_mps);
}

TEST_CASE("Dryden parameters: Figure 7 and the 1750 ft scale length above 2000 ft") {
  const auto light = spec_turbulence(TurbulenceSpec::kMilF8785c, TurbulenceIntensity::kLight, 1);
  const DrydenParameters p = dryden_parameters(light, ft_to_m(10000.0));
  // 6.7 ft/s at 7500 ft, 4.6 at 15000 ft: 6.0 ft/s at 10000 ft.
  CHECK(p.sigma_u_mps == Approx(ft_to_m(6.0)).epsilon(1e-14));
  CHECK(p.sigma_v_mps == p.sigma_u_mps);
  CHECK(p.sigma_w_mps == p.sigma_u_mps);
  CHECK(p.length_u_m == Approx(ft_to_m(1750.0)).epsilon(1e-15));
  CHECK(p.length_v_m == p.length_u_m);
  CHECK(p.length_w_m == p.length_u_m);
  const auto hdbk = spec_turbulence(TurbulenceSpec::kMilHdbk1797, TurbulenceIntensity::kLight, 1);
  const DrydenParameters q = dryden_parameters(hdbk, ft_to_m(10000.0));
  CHECK(q.sigma_w_mps == p.sigma_w_mps);
  CHECK(q.length_u_m == p.length_u_m);
  CHECK(q.length_v_m == Approx(ft_to_m(875.0)).epsilon(1e-15));
  CHECK(q.length_w_m == Approx(ft_to_m(875.0)).epsilon(1e-15));
  const auto moderate =
      spec_turbulence(TurbulenceSpec::kMilF8785c, TurbulenceIntensity::kModerate, 1);
  CHECK(dryden_parameters(moderate, ft_to_m(25000.0)).sigma_w_mps ==
        Approx(ft_to_m(6.6)).epsilon(1e-14));
  const auto severe = spec_turbulence(TurbulenceSpec::kMilF8785c, TurbulenceIntensity::kSevere, 1);
  CHECK(dryden_parameters(severe, ft_to_m(3750.0)).sigma_w_mps ==
        Approx(ft_to_m(23.0)).epsilon(1e-14));
  CHECK(dryden_parameters(severe, ft_to_m(90000.0)).sigma_w_mps ==
        Approx(ft_to_m(5.1)).epsilon(1e-14));
}

TEST_CASE("σ grows with the intensity at every altitude") {
  // Up to 40000 ft: above it Figure 7's light curve is zero.
  for (double h_ft : {300.0, 1500.0, 2500.0, 10000.0, 30000.0, 40000.0}) {
    double previous = 0.0;
    for (auto intensity : {TurbulenceIntensity::kLight, TurbulenceIntensity::kModerate,
                           TurbulenceIntensity::kSevere}) {
      const auto t = spec_turbulence(TurbulenceSpec::kMilF8785c, intensity, 1);
      const double sigma = dryden_parameters(t, ft_to_m(h_ft)).sigma_w_mps;
      CHECK(sigma > previous);
      previous = sigma;
    }
  }
}

TEST_CASE("Dryden parameters are continuous across the 1000 ft and 2000 ft band edges") {
  for (TurbulenceSpec spec : {TurbulenceSpec::kMilF8785c, TurbulenceSpec::kMilHdbk1797}) {
    for (auto intensity : {TurbulenceIntensity::kLight, TurbulenceIntensity::kModerate,
                           TurbulenceIntensity::kSevere}) {
      const auto t = spec_turbulence(spec, intensity, 1);
      for (double edge_ft : {1000.0, 2000.0}) {
        const DrydenParameters below = dryden_parameters(t, ft_to_m(edge_ft - 1e-6));
        const DrydenParameters above = dryden_parameters(t, ft_to_m(edge_ft + 1e-6));
        CHECK(above.sigma_u_mps == Approx(below.sigma_u_mps).epsilon(1e-8));
        CHECK(above.sigma_v_mps == Approx(below.sigma_v_mps).epsilon(1e-8));
        CHECK(above.sigma_w_mps == Approx(below.sigma_w_mps).epsilon(1e-8));
        CHECK(above.length_u_m == Approx(below.length_u_m).epsilon(1e-8));
        CHECK(above.length_v_m == Approx(below.length_v_m).epsilon(1e-8));
        CHECK(above.length_w_m == Approx(below.length_w_m).epsilon(1e-8));
      }
      // Linear between the models' values at 1000 ft and at 2000 ft.
      const DrydenParameters lo = dryden_parameters(t, ft_to_m(1000.0));
      const DrydenParameters hi = dryden_parameters(t, ft_to_m(2000.0));
      const DrydenParameters mid = dryden_parameters(t, ft_to_m(1250.0));
      CHECK(mid.sigma_u_mps == Approx(0.75 * lo.sigma_u_mps + 0.25 * hi.sigma_u_mps));
      CHECK(mid.length_w_m == Approx(0.75 * lo.length_w_m + 0.25 * hi.length_w_m));
    }
  }
}

TEST_CASE("the closed-form stationary covariance solves the Lyapunov equation") {
  for (TurbulenceSpec spec : {TurbulenceSpec::kMilF8785c, TurbulenceSpec::kMilHdbk1797}) {
    for (double tas : {60.0, 200.0, 400.0}) {
      for (double span : {2.0, kSpan_m, 300.0}) {
        const DrydenParameters p = dryden_parameters(explicit_turbulence(spec, 1), 0.0);
        const DrydenFilterBank bank = dryden_filter_bank(p, spec, tas, span);
        for (const DrydenFilter* f : {&bank.u, &bank.p, &bank.w_q, &bank.v_r}) {
          const Eigen::Matrix3d closed = stationary_covariance(*f);
          const Eigen::Matrix3d numeric = numeric_lyapunov(*f);
          CHECK((closed - numeric).norm() < 1e-13 * closed.norm());
          const Eigen::Matrix3d residual =
              f->a * closed + closed * f->a.transpose() + f->b * f->b.transpose();
          CHECK(residual.norm() < 1e-13 * f->a.norm());
        }
      }
    }
  }
}

TEST_CASE("the rate RMS values are the integrals of the specs' p, q, r spectra") {
  for (double tas : {80.0, 250.0}) {
    for (double span : {5.0, kSpan_m, 60.0}) {
      const DrydenParameters p =
          dryden_parameters(explicit_turbulence(TurbulenceSpec::kMilF8785c, 1), 0.0);
      const SpecSpectra s{p, p.length_v_m, p.length_w_m, tas, span};
      const double w0 = tas / 60.0;
      const DrydenRateRms rms = dryden_rate_rms(p, TurbulenceSpec::kMilF8785c, span);
      CHECK(rms.sigma_p_radps * rms.sigma_p_radps ==
            Approx(integrate_spectrum([&](double w) { return s.pp(w); }, w0)).epsilon(1e-9));
      CHECK(rms.sigma_q_radps * rms.sigma_q_radps ==
            Approx(integrate_spectrum([&](double w) { return s.qq(w); }, w0)).epsilon(1e-9));
      CHECK(rms.sigma_r_radps * rms.sigma_r_radps ==
            Approx(integrate_spectrum([&](double w) { return s.rr(w); }, w0)).epsilon(1e-9));
      // And the velocity spectra integrate to σ² (the one-sided convention).
      CHECK(integrate_spectrum([&](double w) { return s.u(w); }, w0) ==
            Approx(p.sigma_u_mps * p.sigma_u_mps).epsilon(1e-9));
      CHECK(integrate_spectrum([&](double w) { return s.ww(w); }, w0) ==
            Approx(p.sigma_w_mps * p.sigma_w_mps).epsilon(1e-9));
    }
  }
}

TEST_CASE("discrete stationary variance equals σ² to 1e-12, whatever the step") {
  for (TurbulenceSpec spec : {TurbulenceSpec::kMilF8785c, TurbulenceSpec::kMilHdbk1797}) {
    for (double altitude_ft : {300.0, 1500.0, 20000.0}) {
      const auto t = spec_turbulence(spec, TurbulenceIntensity::kSevere, 1);
      const DrydenParameters p = dryden_parameters(t, ft_to_m(altitude_ft));
      const DrydenRateRms rms = dryden_rate_rms(p, spec, kSpan_m);
      for (double tas : {100.0, 250.0}) {
        const DrydenFilterBank bank = dryden_filter_bank(p, spec, tas, kSpan_m);
        for (double dt : {1.0 / 600.0, 1.0 / 60.0, 0.1, 1.0}) {
          INFO("spec " << static_cast<int>(spec) << ", " << altitude_ft << " ft, " << tas
                       << " m/s, dt " << dt);
          auto variance = [dt](const DrydenFilter& f, const Eigen::RowVector3d& c) {
            return output_variance(c, discrete_stationary_covariance(discretise(f, dt)));
          };
          auto sq = [](double x) { return x * x; };
          CHECK(variance(bank.u, bank.u.velocity_output) ==
                Approx(sq(p.sigma_u_mps)).epsilon(1e-12));
          CHECK(variance(bank.v_r, bank.v_r.velocity_output) ==
                Approx(sq(p.sigma_v_mps)).epsilon(1e-12));
          CHECK(variance(bank.w_q, bank.w_q.velocity_output) ==
                Approx(sq(p.sigma_w_mps)).epsilon(1e-12));
          CHECK(variance(bank.p, bank.p.rate_output) ==
                Approx(sq(rms.sigma_p_radps)).epsilon(1e-12));
          CHECK(variance(bank.w_q, bank.w_q.rate_output) ==
                Approx(sq(rms.sigma_q_radps)).epsilon(1e-12));
          CHECK(variance(bank.v_r, bank.v_r.rate_output) ==
                Approx(sq(rms.sigma_r_radps)).epsilon(1e-12));
        }
      }
    }
  }
}

TEST_CASE(
    "w–q and v–r cross-covariances with sign: filters and discretisation against the spectra") {
  for (TurbulenceSpec spec : {TurbulenceSpec::kMilF8785c, TurbulenceSpec::kMilHdbk1797}) {
    for (double altitude_ft : {300.0, 20000.0}) {
      const auto t = spec_turbulence(spec, TurbulenceIntensity::kSevere, 1);
      const DrydenParameters p = dryden_parameters(t, ft_to_m(altitude_ft));
      for (double tas : {100.0, 250.0}) {
        INFO("spec " << static_cast<int>(spec) << ", " << altitude_ft << " ft, " << tas << " m/s");
        const CrossCovariance oracle = cross_covariance_oracle(p, spec, tas, kSpan_m);
        const DrydenRateRms rms = dryden_rate_rms(p, spec, kSpan_m);
        // Not small: a sign slip is a change of order one in the correlation.
        CHECK(oracle.wq / (p.sigma_w_mps * rms.sigma_q_radps) < -0.2);
        CHECK(oracle.vr / (p.sigma_v_mps * rms.sigma_r_radps) > 0.2);
        const DrydenFilterBank bank = dryden_filter_bank(p, spec, tas, kSpan_m);
        auto cross = [](const DrydenFilter& f, const Eigen::Matrix3d& cov) {
          return double(f.velocity_output * cov * f.rate_output.transpose());
        };
        // The continuous filter's covariance (the Kronecker Lyapunov solve
        // above, not the closed form) and the discrete filter's (P = Φ P Φᵀ
        // + Q by doubling): the exact discretisation keeps it at any step.
        CHECK(cross(bank.w_q, numeric_lyapunov(bank.w_q)) == Approx(oracle.wq).epsilon(1e-8));
        CHECK(cross(bank.v_r, numeric_lyapunov(bank.v_r)) == Approx(oracle.vr).epsilon(1e-8));
        for (double dt : {1.0 / 60.0, 0.1}) {
          CHECK(cross(bank.w_q, discrete_stationary_covariance(discretise(bank.w_q, dt))) ==
                Approx(oracle.wq).epsilon(1e-8));
          CHECK(cross(bank.v_r, discrete_stationary_covariance(discretise(bank.v_r, dt))) ==
                Approx(oracle.vr).epsilon(1e-8));
        }
      }
    }
  }
}

// A long series at a fixed condition: every step's start values.
struct Series {
  std::vector<std::array<double, 6>> samples;  // u, v, w, p, q, r
};

Series fly(const TurbulenceOptions& t, double tas, double altitude_m, double dt, int steps) {
  EnvironmentOptions o;
  o.turbulence = t;
  const AirMass air(o, dt, kSpan_m);
  AirMassState s = initial_air_mass_state(air);
  Series series;
  series.samples.reserve(static_cast<std::size_t>(steps));
  for (int k = 0; k < steps; ++k) {
    advance(air, s, k * dt, tas, altitude_m);
    const TurbulenceSample x = turbulence_at(air, s, k * dt);
    series.samples.push_back({x.velocity_mps.x, x.velocity_mps.y, x.velocity_mps.z, x.rates_radps.x,
                              x.rates_radps.y, x.rates_radps.z});
  }
  return series;
}

struct Moments {
  std::array<double, 6> mean{};
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
};

Moments moments(const Series& s) {
  Moments m;
  const double n = static_cast<double>(s.samples.size());
  for (const auto& x : s.samples) {
    for (std::size_t i = 0; i < 6; ++i) {
      m.mean[i] += x[i] / n;
    }
  }
  for (const auto& x : s.samples) {
    for (std::size_t i = 0; i < 6; ++i) {
      for (std::size_t j = 0; j < 6; ++j) {
        m.covariance(static_cast<int>(i), static_cast<int>(j)) +=
            (x[i] - m.mean[i]) * (x[j] - m.mean[j]) / n;
      }
    }
  }
  return m;
}

// The expected RMS of each channel: σ_u, σ_v, σ_w and the rates' closed forms.
std::array<double, 6> expected_rms(const TurbulenceOptions& t, double altitude_m) {
  const DrydenParameters p = dryden_parameters(t, altitude_m);
  const DrydenRateRms r = dryden_rate_rms(p, t.spec, kSpan_m);
  return {p.sigma_u_mps,   p.sigma_v_mps,   p.sigma_w_mps,
          r.sigma_p_radps, r.sigma_q_radps, r.sigma_r_radps};
}

// Sampling error: over a record T of a process with correlation time τ
// (first order: ∫ρ² dτ' = τ; the Dryden v, w forms: 0.625 τ), the relative
// standard error of the sampled σ is √(τ/2T), of the mean σ√(2τ/T), and of a
// correlation coefficient between independent channels about √(τ/T). With
// T = 20000 s and τ ≤ 2.2 s (u at 10000 ft, 1750 ft / 250 m/s) these are
// 0.74 %, 1.5 % of σ and 1.0 %: the 3 % tolerance on σ is four standard
// errors, the 6 % on the mean four, the 0.04 on correlations four. The
// exact discretisation makes the statistics independent of the step, so
// the record is sampled at 0.1 s (200 000 steps).
constexpr double kRecord_s = 20000.0;
constexpr double kSampleStep_s = 0.1;

void check_statistics(const TurbulenceOptions& t, double tas, double altitude_m) {
  const int steps = static_cast<int>(kRecord_s / kSampleStep_s);
  const Moments m = moments(fly(t, tas, altitude_m, kSampleStep_s, steps));
  const std::array<double, 6> rms = expected_rms(t, altitude_m);
  const char* names[] = {"u", "v", "w", "p", "q", "r"};
  for (int i = 0; i < 6; ++i) {
    INFO("channel " << names[i]);
    const double sampled = std::sqrt(m.covariance(i, i));
    CHECK(sampled == Approx(rms[static_cast<std::size_t>(i)]).epsilon(0.03));
    CHECK(std::abs(m.mean[static_cast<std::size_t>(i)]) < 0.06 * rms[static_cast<std::size_t>(i)]);
  }
  // Independent pairs: u, v, w, p with each other, and the rates with the
  // velocities they do not derive from (q is w's, r is v's).
  const std::pair<int, int> pairs[] = {{0, 1}, {0, 2}, {1, 2}, {0, 3}, {1, 3}, {2, 3},
                                       {0, 4}, {1, 4}, {3, 4}, {0, 5}, {2, 5}, {4, 5}};
  for (const auto& [i, j] : pairs) {
    INFO("channels " << names[i] << ", " << names[j]);
    const double rho = m.covariance(i, j) / std::sqrt(m.covariance(i, i) * m.covariance(j, j));
    CHECK(std::abs(rho) < 0.04);
  }
  // The dependent pairs, with their sign: w with q and v with r against the
  // spectra's cross-covariance (same four-standard-error bound).
  const DrydenParameters p = dryden_parameters(t, altitude_m);
  const CrossCovariance oracle = cross_covariance_oracle(p, t.spec, tas, kSpan_m);
  const std::tuple<int, int, double> dependent[] = {{2, 4, oracle.wq}, {1, 5, oracle.vr}};
  for (const auto& [i, j, expected] : dependent) {
    INFO("channels " << names[i] << ", " << names[j]);
    const double rho = m.covariance(i, j) / std::sqrt(m.covariance(i, i) * m.covariance(j, j));
    const double rho_expected =
        expected / (rms[static_cast<std::size_t>(i)] * rms[static_cast<std::size_t>(j)]);
    CHECK(rho == Approx(rho_expected).margin(0.04));
  }
}

TEST_CASE("sampled σ within 3 % of the spec, zero mean, independent channels") {
  SECTION("MIL-F-8785C, explicit, 200 m/s") {
    check_statistics(explicit_turbulence(TurbulenceSpec::kMilF8785c, 11), 200.0, 0.0);
  }
  SECTION("MIL-HDBK-1797, moderate, 10000 ft, 250 m/s") {
    check_statistics(
        spec_turbulence(TurbulenceSpec::kMilHdbk1797, TurbulenceIntensity::kModerate, 12), 250.0,
        ft_to_m(10000.0));
  }
  SECTION("MIL-F-8785C, severe, 300 ft, 150 m/s") {
    check_statistics(spec_turbulence(TurbulenceSpec::kMilF8785c, TurbulenceIntensity::kSevere, 13),
                     150.0, ft_to_m(300.0));
  }
}

TEST_CASE("the filters start stationary: the first sample over many seeds has variance σ²") {
  // 4000 seeds: the relative standard error of a sampled variance is
  // √(2/4000) = 2.2 %, so 10 % is four and a half of them.
  const int seeds = 4000;
  const auto base = spec_turbulence(TurbulenceSpec::kMilF8785c, TurbulenceIntensity::kSevere, 0);
  const double altitude_m = ft_to_m(500.0);
  std::array<double, 6> sum_sq{};
  for (int seed = 0; seed < seeds; ++seed) {
    TurbulenceOptions t = base;
    t.seed = static_cast<std::uint64_t>(seed) + 1000;
    const Series s = fly(t, 180.0, altitude_m, 1.0 / 60.0, 1);
    for (std::size_t i = 0; i < 6; ++i) {
      sum_sq[i] += s.samples[0][i] * s.samples[0][i] / seeds;
    }
  }
  const std::array<double, 6> rms = expected_rms(base, altitude_m);
  for (std::size_t i = 0; i < 6; ++i) {
    INFO("channel " << i);
    CHECK(sum_sq[i] == Approx(rms[i] * rms[i]).epsilon(0.10));
  }
}

TEST_CASE("same seed, same turbulence; another seed, other turbulence") {
  const auto t = spec_turbulence(TurbulenceSpec::kMilF8785c, TurbulenceIntensity::kLight, 42);
  const Series a = fly(t, 200.0, ft_to_m(5000.0), 1.0 / 60.0, 600);
  const Series b = fly(t, 200.0, ft_to_m(5000.0), 1.0 / 60.0, 600);
  CHECK(a.samples == b.samples);
  auto other = t;
  other.seed = 43;
  const Series c = fly(other, 200.0, ft_to_m(5000.0), 1.0 / 60.0, 600);
  int differing = 0;
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    differing += a.samples[k] != c.samples[k] ? 1 : 0;
  }
  CHECK(differing == 600);
}

TEST_CASE("the outputs scale with σ: the low-altitude model is linear in W20") {
  auto t = spec_turbulence(TurbulenceSpec::kMilF8785c, TurbulenceIntensity::kLight, 5);
  const Series one = fly(t, 150.0, ft_to_m(400.0), 1.0 / 60.0, 300);
  t.wind_20ft_mps *= 3.0;
  const Series three = fly(t, 150.0, ft_to_m(400.0), 1.0 / 60.0, 300);
  for (std::size_t k = 0; k < one.samples.size(); ++k) {
    for (std::size_t i = 0; i < 6; ++i) {
      // Rounding only: q and r are differences of O(1) states.
      CHECK(three.samples[k][i] == Approx(3.0 * one.samples[k][i]).epsilon(1e-11));
    }
  }
}

TEST_CASE("MIL-F-8785C and MIL-HDBK-1797 are the same spectra in two length conventions") {
  // With 1797's L_v, L_w half of 8785C's the filters coincide: same seed,
  // the same numbers, at every altitude band.
  for (double h_ft : {200.0, 1400.0, 12000.0}) {
    const Series a =
        fly(spec_turbulence(TurbulenceSpec::kMilF8785c, TurbulenceIntensity::kModerate, 9), 220.0,
            ft_to_m(h_ft), 1.0 / 60.0, 200);
    const Series b =
        fly(spec_turbulence(TurbulenceSpec::kMilHdbk1797, TurbulenceIntensity::kModerate, 9), 220.0,
            ft_to_m(h_ft), 1.0 / 60.0, 200);
    CHECK(a.samples == b.samples);
  }
  const Series a = fly(explicit_turbulence(TurbulenceSpec::kMilF8785c, 3), 220.0, 0.0, 0.02, 200);
  const Series b = fly(explicit_turbulence(TurbulenceSpec::kMilHdbk1797, 3), 220.0, 0.0, 0.02, 200);
  CHECK(a.samples == b.samples);
}

TEST_CASE("turbulence is continuous in time and across the altitude bands") {
  EnvironmentOptions o;
  o.turbulence = spec_turbulence(TurbulenceSpec::kMilF8785c, TurbulenceIntensity::kSevere, 77);
  const double dt = 1.0 / 60.0;
  const AirMass air(o, dt, kSpan_m);
  AirMassState s = initial_air_mass_state(air);
  // Climb through 1000 ft and 2000 ft at 50 m/s: each step starts where the
  // previous one ended, bit for bit.
  double h = ft_to_m(900.0);
  TurbulenceSample previous_end;
  for (int k = 0; k < 600; ++k) {
    const double t = k * dt;
    advance(air, s, t, 200.0, h);
    const AirMassMotion start = motion_at(air, s, t, h);
    if (k > 0) {
      CHECK(start.gust_body_mps.x == previous_end.velocity_mps.x);
      CHECK(start.gust_body_mps.z == previous_end.velocity_mps.z);
      CHECK(start.gust_rates_radps.y == previous_end.rates_radps.y);
    }
    previous_end = s.turbulence_end;
    CHECK(turbulence_at(air, s, t + dt).velocity_mps.x ==
          Approx(previous_end.velocity_mps.x).epsilon(1e-12));
    h += 50.0 * dt;
  }
  CHECK(m_to_ft(h) > 2000.0);
}

TEST_CASE("Box–Muller pairs are standard normal") {
  std::mt19937_64 g(2024);
  double sum = 0.0;
  double sum_sq = 0.0;
  double sum_4 = 0.0;
  const int n = 200000;
  for (int i = 0; i < n / 2; ++i) {
    for (double x : standard_normal_pair(g)) {
      sum += x;
      sum_sq += x * x;
      sum_4 += x * x * x * x;
    }
  }
  // Standard errors: mean 1/√n = 0.0022, variance √(2/n) = 0.0032,
  // fourth moment √(96/n) = 0.022.
  CHECK(std::abs(sum / n) < 0.01);
  CHECK(sum_sq / n == Approx(1.0).epsilon(0.015));
  CHECK(sum_4 / n == Approx(3.0).epsilon(0.035));
}

}  // namespace
}  // namespace f111
