// Property tests of the stepper (fixed seeds, bounded time): a million random but finite
// samples across the presets' parameter ranges in both modes never give a non-finite
// output; NaN and Inf inserted at random are refused each time, the state untouched, and
// the run goes on exactly as if they had not come; the same input gives the same bits.

#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "test_utils.hpp"
#include "washout/presets.hpp"

namespace washout {
namespace {

// Parameters drawn across the presets' ranges (log-uniform where they span decades).
Parameters random_parameters(std::mt19937& rng, Mode mode) {
  auto log_uniform = [&](double lo, double hi) {
    return std::exp(std::uniform_real_distribution<double>(std::log(lo), std::log(hi))(rng));
  };
  Parameters p;
  p.T = log_uniform(2.0, 500.0);
  // ε scaled to T as the presets are (their εT² spans about 2e-2 to 1e2).
  p.eps = log_uniform(2e-2, 1e2) / (p.T * p.T);
  p.k = log_uniform(40.0, 1e8);
  p.K_beta = std::bernoulli_distribution(0.5)(rng) ? 1.0 : 0.0;
  p.K_omega = std::bernoulli_distribution(0.5)(rng) ? 10.0 : 0.0;
  p.d_x = std::uniform_real_distribution<double>(10, 16)(rng);
  p.d_y = std::uniform_real_distribution<double>(10, 16)(rng);
  p.d_z = std::uniform_real_distribution<double>(10, 16)(rng);
  p.mode = mode;
  return p;
}

// A random walk of aircraft motion: bounded, finite, sometimes violent.
struct RandomFlight {
  std::mt19937 rng;
  AircraftSampled a{};
  explicit RandomFlight(unsigned seed) : rng(seed) {}
  AircraftSampled next() {
    std::normal_distribution<double> n(0.0, 1.0);
    a.attitude.phi = std::clamp(a.attitude.phi + 0.02 * n(rng), -1.5, 1.5);
    a.attitude.theta = std::clamp(a.attitude.theta + 0.01 * n(rng), -1.2, 1.2);
    a.attitude.psi = std::clamp(a.attitude.psi + 0.01 * n(rng), -1.4, 1.4);
    for (int i = 0; i < 3; ++i) {
      a.accel[i] = std::clamp(0.98 * a.accel[i] + 2.0 * n(rng), -60.0, 60.0);
      a.omega[i] = std::clamp(0.95 * a.omega[i] + 0.05 * n(rng), -1.0, 1.0);
    }
    return a;
  }
};

bool bits_equal(const CabStated& a, const CabStated& b) {
  auto same = [](const Vector3d& x, const Vector3d& y) {
    return std::memcmp(x.data(), y.data(), sizeof(double) * 3) == 0;
  };
  return same(a.position, b.position) && same(a.velocity, b.velocity) &&
         same(a.attitude.vector(), b.attitude.vector()) && same(a.gamma, b.gamma) &&
         same(a.tilt_force, b.tilt_force);
}

TEST(Property, AMillionRandomStepsNeverGiveANonFiniteOutput) {
  std::mt19937 rng(60);
  long steps = 0, accepted = 0, refused = 0;
  for (int run = 0; steps < 1000000; ++run) {
    const Mode mode = run % 2 ? Mode::kListing : Mode::kCorrected;
    Stepperd s(random_parameters(rng, mode));
    RandomFlight flight(static_cast<unsigned>(run));
    ASSERT_EQ(s.initialize(flight.next()), Status::kOk);
    for (int i = 0; i < 5000; ++i, ++steps) {
      const CabStated before = s.state();
      const Status st = s.step(flight.next());
      if (st == Status::kOk) {
        ++accepted;
        const StepOutputd& o = s.output();
        ASSERT_TRUE(o.cab.position.allFinite() && o.cab.velocity.allFinite() &&
                    o.cab.attitude.vector().allFinite() && o.cab.gamma.allFinite() &&
                    o.cab_sensed.beta.allFinite() && o.cab_sensed.omega.allFinite() &&
                    o.u.allFinite());
      } else {
        ++refused;
        ASSERT_TRUE(bits_equal(s.state(), before)) << to_string(st);
        ASSERT_TRUE(st == Status::kNonFiniteResult || st == Status::kDivisionByZero)
            << to_string(st);
        if (st == Status::kNonFiniteResult) break;  // a diverged listing run: start another
      }
    }
  }
  std::printf("%ld step calls: %ld accepted, %ld refused\n", accepted + refused, accepted, refused);
  EXPECT_GT(accepted, 900000);
}

TEST(Property, BadSamplesAreRefusedAndTheRunGoesOnAsIfTheyHadNotCome) {
  const double bad_values[] = {std::numeric_limits<double>::quiet_NaN(), HUGE_VAL, -HUGE_VAL};
  std::mt19937 rng(61);
  long refused = 0;
  for (Mode mode : {Mode::kCorrected, Mode::kListing}) {
    for (int run = 0; run < 20; ++run) {
      const Parameters p = random_parameters(rng, mode);
      RandomFlight flight(1000u + static_cast<unsigned>(run));
      std::vector<AircraftSampled> clean(2000);
      for (auto& a : clean) a = flight.next();
      Stepperd reference(p), tested(p);
      ASSERT_EQ(reference.initialize(clean[0]), Status::kOk);
      ASSERT_EQ(tested.initialize(clean[0]), Status::kOk);
      for (const AircraftSampled& a : clean) {
        // Before each good sample, sometimes a few bad ones: one field non-finite.
        while (std::bernoulli_distribution(0.1)(rng)) {
          AircraftSampled bad = a;
          double* fields[] = {&bad.attitude.phi, &bad.attitude.theta, &bad.attitude.psi,
                              &bad.accel.x(),    &bad.accel.y(),      &bad.accel.z(),
                              &bad.omega.x(),    &bad.omega.y(),      &bad.omega.z()};
          *fields[std::uniform_int_distribution<int>(0, 8)(rng)] =
              bad_values[std::uniform_int_distribution<int>(0, 2)(rng)];
          const CabStated before = tested.state();
          ASSERT_EQ(tested.step(bad), Status::kNonFiniteSample);
          ASSERT_TRUE(bits_equal(tested.state(), before));
          ++refused;
        }
        const Status r = reference.step(a);
        ASSERT_EQ(tested.step(a), r);
        ASSERT_TRUE(bits_equal(tested.state(), reference.state()));
        if (r != Status::kOk) break;
      }
    }
  }
  std::printf("%ld bad samples refused\n", refused);
  EXPECT_GT(refused, 5000);
}

TEST(Property, TheSameInputGivesTheSameBits) {
  std::mt19937 rng(62);
  for (int run = 0; run < 20; ++run) {
    const Parameters p = random_parameters(rng, run % 2 ? Mode::kListing : Mode::kCorrected);
    Stepperd a(p), b(p);
    RandomFlight fa(77u + static_cast<unsigned>(run)), fb(77u + static_cast<unsigned>(run));
    ASSERT_EQ(a.initialize(fa.next()), Status::kOk);
    ASSERT_EQ(b.initialize(fb.next()), Status::kOk);
    for (int i = 0; i < 2000; ++i) {
      ASSERT_EQ(a.step(fa.next()), b.step(fb.next()));
      ASSERT_TRUE(bits_equal(a.state(), b.state()));
    }
  }
}

}  // namespace
}  // namespace washout
