// Tests of linear.hpp: eq. (2.102) against the law it is derived from, and the
// frequency response against a time-domain simulation.

#include "washout/linear.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "test_utils.hpp"
#include "washout/presets.hpp"
#include "washout/sensed.hpp"

namespace washout {
namespace {

Parameters sample_parameters() {
  Parameters p;
  p.T = 10.0;
  p.eps = 0.085;
  p.d_x = 15.0;
  p.d_y = 10.0;
  p.d_z = 15.0;
  return p;
}

// r̈_c from the law (2.93) + (2.97) with K_β = 0 equals the left side of eq. (2.102)
// moved over, with A1 = εT³β_A²/(3d²), A2 = εT²β_A²/(2d²), A3 = εT⁴β_A²/(8d²β²_Amax);
// the printed 1/6, 1/4, 1/16 would not satisfy it.
TEST(Linear, Eq2102FollowsFromTheLaw) {
  std::mt19937 rng(40);
  const Parameters p = sample_parameters();
  const PvCoefficients<double> pc(p);
  for (int i = 0; i < 100; ++i) {
    const Matrix3d C_A = C_body_inertial(test::random_gimbal(rng));
    const Matrix3d C_c = C_body_inertial(test::random_gimbal(rng));
    const Vector3d acc_A = test::random_vector(rng, 15.0), r = test::random_vector(rng, 8.0),
                   v = test::random_vector(rng, 3.0);
    const SensedMotion<double> A = sense(C_A, acc_A, Vector3d::Zero().eval(), p.g);
    const Vector3d a_A = specific_force(acc_A, p.g);
    const Vector3d cab_accel =
        acc_A +
        translational_washout(washout::p_v(pc, r, v, acc_A), C_c, A.alpha, A.beta, a_A, 0.0).a;
    const LinearCoefficients c = linear_coefficients(p, A.beta.squaredNorm());
    const Vector3d rhs = (Vector3d::Ones() - c.A3).cwiseProduct(acc_A) +
                         (C_c.transpose() * C_A - Matrix3d::Identity()) * a_A;
    EXPECT_EIGEN_NEAR(cab_accel + c.A1.cwiseProduct(v) + c.A2.cwiseProduct(r), rhs, 1e-10);
    // Direct check of one coefficient against the definitions.
    const double bA2 = A.beta.squaredNorm();
    EXPECT_NEAR(c.A1.x(), p.eps * std::pow(p.T, 3) * bA2 / (3 * p.d_x * p.d_x), 1e-12 * c.A1.x());
    EXPECT_NEAR(c.A2.y(), p.eps * p.T * p.T * bA2 / (2 * p.d_y * p.d_y), 1e-12 * c.A2.y());
    const double printed_A1 = p.eps * std::pow(p.T, 3) * bA2 / (6 * p.d_x * p.d_x);
    EXPECT_NEAR(c.A1.x() / printed_A1, 2.0, 1e-12);
  }
}

// The response of r̈ + A1 ṙ + A2 r = (1 − A3) r̈_A to r_A = sin wt, integrated with RK4,
// has the amplitude and phase of `translational_response` once transients decay.
TEST(Linear, FrequencyResponseMatchesTimeDomainSimulation) {
  const LinearCoefficients c = linear_coefficients(sample_parameters(), 9.0);
  const int axis = 0;
  const double A1 = c.A1[axis], A2 = c.A2[axis], A3 = c.A3[axis];
  for (double w : {0.05, 0.3, 1.0, 4.0}) {
    auto f = [&](double t, const Eigen::Vector2d& y) {
      return Eigen::Vector2d(y[1], -A1 * y[1] - A2 * y[0] - (1 - A3) * w * w * std::sin(w * t));
    };
    Eigen::Vector2d y(0, 0);
    const double dt = 0.002;
    double t = 0;
    const double settle = 40.0 / std::min(A1, A2 / A1) + 20.0 * M_PI / w;
    double peak = 0;
    while (t < settle + 4 * M_PI / w) {
      const Eigen::Vector2d k1 = f(t, y), k2 = f(t + dt / 2, y + dt / 2 * k1),
                            k3 = f(t + dt / 2, y + dt / 2 * k2), k4 = f(t + dt, y + dt * k3);
      y += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      t += dt;
      if (t > settle) peak = std::max(peak, std::abs(y[0]));
    }
    EXPECT_NEAR(peak, std::abs(translational_response(c, axis, w)), 2e-3 * (1 + peak)) << w;
  }
}

TEST(Linear, ResponseIsSecondOrderHighPass) {
  const LinearCoefficients c = linear_coefficients(sample_parameters(), 9.0);
  const double low = std::abs(translational_response(c, 2, 1e-4));
  const double lower = std::abs(translational_response(c, 2, 0.5e-4));
  EXPECT_NEAR(low / lower, 4.0, 1e-3);  // 40 dB per decade below the break
  EXPECT_NEAR(std::abs(translational_response(c, 2, 1e5)), std::abs(1 - c.A3[2]), 1e-6);
}

// Each returned root solves the quartic; the listing's sign has a real positive root,
// the corrected sign none faster than a slow oscillation about the tilt.
TEST(Linear, TiltLoopRootsCorrectedOscillatesListingDiverges) {
  Parameters p = sample_parameters();
  p.k = 130.0;
  const double bA2 = 9.0, wA2 = 0.04;
  const double c = p.eps * bA2 / (p.d_x * p.d_x);
  for (Mode mode : {Mode::kCorrected, Mode::kListing}) {
    const double sigma = mode == Mode::kCorrected ? 1.0 : -1.0;
    const double g_kappa = sigma * p.g * p.g * wA2 * p.eps / (p.k * p.d_x * p.d_x);
    double fastest_growth = -1e9;
    for (const std::complex<double>& s : tilt_loop_roots(p, bA2, wA2, 0, mode)) {
      const std::complex<double> poly =
          s * s * s * s + (p.T * p.T / 2) * (1.0 + 2.0 * p.T * s / 3.0) * (c * s * s + g_kappa);
      EXPECT_LT(std::abs(poly), 1e-10);
      fastest_growth = std::max(fastest_growth, s.real());
      if (mode == Mode::kListing && s.real() > 0) {
        EXPECT_NEAR(s.imag(), 0.0, 1e-12);
      }
    }
    if (mode == Mode::kListing) {
      EXPECT_GT(fastest_growth, 0.1);
    } else {
      EXPECT_LT(fastest_growth, 0.02);
    }
  }
}

}  // namespace
}  // namespace washout

namespace washout {
namespace {

double max_real(const std::array<std::complex<double>, 4>& r) {
  double m = -1e300;
  for (const auto& z : r) m = std::max(m, z.real());
  return m;
}

// The quartic's coefficients against its factored form, evaluated at its own roots:
// (s² + (ℓ + ρ)s + ℓρ)(s² + c q(s)) + σgκ q(s) = 0 with q = T²/2 + T³s/3.
TEST(Linear, TiltLoopWithLeakAndReturnSolvesItsFactoredForm) {
  Parameters p = find_preset("landing-case2-T10")->parameters(0.05);
  p.gamma_leak_time = p.T;
  p.attitude_return_time = 4.0;
  const double beta_sq = 9.0, omega_sq = 0.04, d = p.d_x;
  const double c = p.eps * beta_sq / (d * d), gk = p.g * omega_sq * p.g * p.eps / (p.k * d * d);
  const double l = 1 / p.gamma_leak_time, rho = 1 / p.attitude_return_time;
  for (const std::complex<double> s : tilt_loop_roots(p, beta_sq, omega_sq, 0, Mode::kCorrected)) {
    const std::complex<double> q = p.T * p.T / 2.0 + p.T * p.T * p.T / 3.0 * s;
    const std::complex<double> value = (s * s + (l + rho) * s + l * rho) * (s * s + c * q) + gk * q;
    EXPECT_LT(std::abs(value), 1e-9 * (1 + std::norm(s) * std::norm(s)));
  }
}

// The leak (τ_γ = T) makes landing-case2-T10's tilt loop asymptotically stable where the
// report's grows (|β_A| = 3 and 10 ft/s², |ω_A| = 0.2 rad/s); at |β_A| = 1 ft/s² it only slows
// the growth (docs/errata.md item 24).
TEST(Linear, LeakStabilisesTheTiltLoopAtModerateBeta) {
  Parameters p = find_preset("landing-case2-T10")->parameters(0.05);
  Parameters leaky = p;
  leaky.gamma_leak_time = p.T;
  for (double beta_sq : {9.0, 100.0}) {
    EXPECT_GT(max_real(tilt_loop_roots(p, beta_sq, 0.04, 0, Mode::kCorrected)), 0.0);
    EXPECT_LT(max_real(tilt_loop_roots(leaky, beta_sq, 0.04, 0, Mode::kCorrected)), -0.03);
  }
  const double report = max_real(tilt_loop_roots(p, 1.0, 0.04, 0, Mode::kCorrected));
  const double leak = max_real(tilt_loop_roots(leaky, 1.0, 0.04, 0, Mode::kCorrected));
  EXPECT_GT(leak, 0.0);
  EXPECT_LT(leak, report);
}

}  // namespace
}  // namespace washout

namespace washout {
namespace {

double fastest_root(double b, double P0, double P1, double e1, double e0, double x) {
  // (s² + e1 s + e0)(s² + b(P1 s + P0)) + x(P1 s + P0), expanded, as a companion matrix.
  Eigen::Matrix4d c = Eigen::Matrix4d::Zero();
  c.row(0) << -(b * P1 + e1), -(b * P0 + e1 * b * P1 + e0), -(e1 * b * P0 + e0 * b * P1 + x * P1),
      -(e0 * b * P0 + x * P0);
  c(1, 0) = c(2, 1) = c(3, 2) = 1.0;
  return Eigen::EigenSolver<Eigen::Matrix4d>(c).eigenvalues().real().maxCoeff();
}

// The closed-form Routh–Hurwitz gain limit against the roots themselves: just below it
// every root is in the left half-plane, just above it one is not (random loops, with
// the leak and the return of every size the presets give).
TEST(Linear, TiltGainLimitIsTheStabilityBoundary) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> lg(-3.0, 3.0);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const double b = std::pow(10.0, lg(rng)), P0 = std::pow(10.0, lg(rng)),
                 P1 = std::pow(10.0, lg(rng)), l = std::pow(10.0, lg(rng) / 2),
                 rho = std::pow(10.0, lg(rng) / 2);
    const double x = tilt_loop_gain_limit(b, P0, P1, l + rho, l * rho);
    ASSERT_GT(x, 0.0);
    EXPECT_LT(fastest_root(b, P0, P1, l + rho, l * rho, 0.99 * x), 0.0) << i;
    EXPECT_GT(fastest_root(b, P0, P1, l + rho, l * rho, 1.01 * x), 0.0) << i;
    ++checked;
  }
  EXPECT_EQ(checked, 2000);
  // The report's law (no leak, no return) and a loop without excursion feedback: none.
  EXPECT_EQ(tilt_loop_gain_limit(1.0, 0.5, 0.3, 0.0, 0.0), 0.0);
  EXPECT_EQ(tilt_loop_gain_limit(0.0, 0.5, 0.3, 0.7, 0.1), 0.0);
}

// With the stabilising options every preset's tilt loop is asymptotically stable on the
// census grid (docs/errata.md item 25): the 26 rows with the leak τ_γ = T, the 4-s
// return and the gain within half its limit, and the stabilised family as it is.
TEST(Linear, StabilisedTiltLoopIsStableForEveryPreset) {
  std::vector<Parameters> all;
  for (const Preset& pr : kPresets) {
    Parameters p = pr.parameters();
    p.gamma_leak_time = p.T;
    p.attitude_return_time = 4.0;
    p.tilt_gain_fraction = 0.5;
    all.push_back(p);
  }
  for (const Preset& pr : kStablePresets) all.push_back(pr.parameters());
  double worst = -1e300;
  for (const Parameters& p : all) {
    for (double beta_sq : {0.01, 1.0, 9.0, 100.0, 900.0}) {
      for (double omega_sq : {1e-4, 0.01, 0.04, 0.25, 1.0}) {
        for (int axis : {0, 1}) {
          worst = std::max(worst,
                           max_real(tilt_loop_roots(p, beta_sq, omega_sq, axis, Mode::kCorrected)));
        }
      }
    }
  }
  EXPECT_LT(worst, 0.0);
}

}  // namespace
}  // namespace washout
