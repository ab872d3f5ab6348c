#include "f111/sim/rk4.h"

#include <catch2/catch.hpp>
#include <cmath>

namespace f111 {
namespace {

struct Oscillator {
  double position = 0.0;
  double velocity = 0.0;
};

Oscillator add_scaled(const Oscillator& x, double h, const Oscillator& dx) {
  return {x.position + h * dx.position, x.velocity + h * dx.velocity};
}

TEST_CASE("RK4 is fourth order on an undamped oscillator") {
  constexpr double kOmega = 2.0;
  auto derivative = [](const Oscillator& x) {
    return Oscillator{x.velocity, -kOmega * kOmega * x.position};
  };
  auto error_at = [&](int steps) {
    Oscillator x{1.0, 0.0};
    const double dt = 5.0 / steps;
    for (int i = 0; i < steps; ++i) {
      x = rk4_step(x, dt, derivative, add_scaled);
    }
    return std::abs(x.position - std::cos(kOmega * 5.0));
  };
  const double coarse = error_at(400);
  const double fine = error_at(800);
  // Halving the step divides the global error by 2^4 = 16.
  CHECK(coarse / fine == Approx(16.0).epsilon(0.05));
  CHECK(fine < 1e-8);
}

TEST_CASE("RK4 integrates a quartic exactly") {
  // dx/dt = 4 t^3 written as an autonomous system with t as a state.
  auto derivative = [](const Oscillator& x) {
    return Oscillator{1.0, 4.0 * std::pow(x.position, 3)};
  };
  Oscillator x{0.0, 0.0};
  for (int i = 0; i < 60; ++i) {
    x = rk4_step(x, 1.0 / 60.0, derivative, add_scaled);
  }
  CHECK(x.velocity == Approx(1.0).epsilon(1e-12));
}

}  // namespace
}  // namespace f111
