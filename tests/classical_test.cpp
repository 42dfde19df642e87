// Tests of classical.hpp: the filters' gains, tilt coordination and its rate limit, the
// translational washout to rest, the rotational high-pass, and bad input.

#include "washout/classical.hpp"

#include <gtest/gtest.h>

#include "test_utils.hpp"

namespace washout {
namespace {

AircraftSampled level(const Vector3d& accel, const Vector3d& omega = Vector3d::Zero()) {
  return {ConventionalAnglesd{}, accel, omega};
}

// Tustin keeps the continuous DC gain exactly; a high-pass of a constant decays to 0, a
// low-pass of a constant settles on it.
TEST(Classical, FiltersHaveTheirContinuousDcGains) {
  auto hp = detail::Biquad3::second_order(1, 0, 0, 2.0, 1.0, 0.05);
  auto lp = detail::Biquad3::second_order(0, 0, 1.0, 2.0, 1.0, 0.05);
  Vector3d y_hp, y_lp;
  for (int i = 0; i < 4000; ++i) {
    y_hp = hp(Vector3d::Ones());
    y_lp = lp(Vector3d::Ones());
  }
  EXPECT_EIGEN_NEAR(y_hp, Vector3d::Zero().eval(), 1e-9);
  EXPECT_EIGEN_NEAR(y_lp, Vector3d::Ones().eval(), 1e-9);
}

// A sustained forward specific force: the cab tilts nose-up toward asin(scale·f/g), never
// faster than the tilt-rate limit, and its translation washes out back toward rest.
TEST(Classical, SustainedForceBecomesRateLimitedTiltAndTheCabComesToRest) {
  ClassicalParameters p;
  ClassicalStepper s(p);
  ASSERT_EQ(s.initialize(level(Vector3d::Zero())), Status::kOk);
  const double f = 6.0;
  double theta_prev = 0.0, max_rate = 0.0;
  for (int i = 0; i < 2400; ++i) {  // 120 s
    ASSERT_EQ(s.step(level(Vector3d(f, 0, 0))), Status::kOk);
    max_rate = std::max(max_rate, std::abs(s.state().attitude.theta - theta_prev) / p.h);
    theta_prev = s.state().attitude.theta;
  }
  EXPECT_NEAR(s.state().attitude.theta, std::asin(p.scale.x() * f / p.g), 1e-3);
  EXPECT_LE(max_rate, p.tilt_rate_limit + 1e-12);
  EXPECT_LT(s.state().velocity.norm(), 0.05);
  // The cab's sensed forward force is then the scaled aircraft's, from gravity.
  EXPECT_NEAR(s.output().cab_sensed.beta.x(), p.scale.x() * f, 0.05);
}

// A roll-rate onset is followed at the rotational scale, then washed out.
TEST(Classical, RollRateOnsetIsScaledThenWashedOut) {
  ClassicalParameters p;
  p.limits = {};                 // the filter's shaping alone; its own limits are tested apart,
  p.attitude_return_rate = 1e9;  // with its high-pass's return unclipped
  ClassicalStepper s(p);
  ASSERT_EQ(s.initialize(level(Vector3d::Zero())), Status::kOk);
  ASSERT_EQ(s.step(level(Vector3d::Zero(), Vector3d(0.2, 0, 0))), Status::kOk);
  EXPECT_NEAR(s.output().cab_rates.x(), p.rotation_scale * 0.2, 0.01);
  for (int i = 0; i < 600; ++i)
    ASSERT_EQ(s.step(level(Vector3d::Zero(), Vector3d(0.2, 0, 0))), Status::kOk);
  EXPECT_LT(std::abs(s.output().cab_rates.x()), 1e-3);
}

// The classical's own limits (law_limits.hpp, default kGantryLawLimits): a 0.2 rad/s
// roll-rate step reaches the rate in steps of h·100 °/s², and a roll held for a minute
// stops short of 25 ° although the high-pass alone would pass ~30 °.
TEST(Classical, OwnLimitsBoundTheOnsetAndTheAngle) {
  ClassicalParameters p;
  ClassicalStepper s(p);
  ASSERT_EQ(s.initialize(level(Vector3d::Zero())), Status::kOk);
  double before = 0, peak = 0;
  for (int i = 0; i < 1200; ++i) {
    ASSERT_EQ(s.step(level(Vector3d::Zero(), Vector3d(0.2, 0, 0))), Status::kOk);
    const double rate = s.output().cab_rates.x();
    EXPECT_LE(std::abs(rate - before), p.h * p.limits.attitude_accel * (1 + 1e-12));
    before = rate;
    peak = std::max(peak, std::abs(s.state().attitude.phi));
  }
  EXPECT_LT(peak, p.limits.attitude);
  EXPECT_GT(peak, 0.5 * p.limits.attitude);
}

TEST(Classical, BadInputIsRefused) {
  ClassicalParameters bad;
  bad.hp_omega = -1;
  EXPECT_THROW(ClassicalStepper{bad}, std::invalid_argument);
  ClassicalStepper s(ClassicalParameters{});
  EXPECT_EQ(s.step(level(Vector3d::Zero())), Status::kNotInitialized);
  ASSERT_EQ(s.initialize(level(Vector3d(1, 0, 0))), Status::kOk);
  ASSERT_EQ(s.step(level(Vector3d(1, 0, 0))), Status::kOk);
  const CabStated before = s.state();
  EXPECT_EQ(s.step(level(Vector3d(std::nan(""), 0, 0))), Status::kNonFiniteSample);
  EXPECT_EQ(s.state().position, before.position);
  // A huge but finite force is limited, not passed on: the output stays finite and bounded.
  ASSERT_EQ(s.step(level(Vector3d(1e308, 1e308, 0))), Status::kOk);
  EXPECT_TRUE(s.output().cab_accel.allFinite());
  EXPECT_LE(s.output().cab_accel.norm(), 2 * ClassicalParameters{}.force_limit);
}

}  // namespace
}  // namespace washout
