// The referee (referee.hpp): the cab's motion from poses against closed forms, a perfect
// cue scores zero, differences under the thresholds are not felt, and the error of a
// scaled flight against a still cab scales (the model is linear).

#include "washout/referee.hpp"

#include <gtest/gtest.h>

#include "test_utils.hpp"

namespace washout {
namespace {

// A pose moving on a parabola in position and linearly in attitude: the second
// difference is exact for the first, the first difference for the second.
TEST(Referee, CabMotionFromPosesIsTheClosedForm) {
  const double h = 0.05, g = 32.2;
  const Vector3d a(1.5, -0.5, 2.0), rate(0.02, -0.03, 0.01);
  CabMotion cab(h, g);
  auto pose_at = [&](double t) {
    return Pose{0.5 * a * t * t, GimbalAnglesd::from_vector(rate * t)};
  };
  // Poses are fed for t_{k+1}; the motion comes out at t_k.  The cab starts at neutral
  // at rest (q_{−1} = q_0 = 0), which the parabola is too at t = 0.
  for (int k = 0; k < 50; ++k) {
    const double t = k * h;
    const SensedMotion<double> s = cab.next(pose_at(t + h));
    if (k == 0) continue;  // q_{−1} = 0 is not on the parabola's left branch
    const GimbalAnglesd lambda = GimbalAnglesd::from_vector(rate * t);
    const AngleTrig<double> trig(lambda);
    const Vector3d alpha = C_body_inertial(trig) * (a - Vector3d(0, 0, g));
    EXPECT_EIGEN_NEAR(s.alpha, alpha, 1e-9) << "t " << t;
    EXPECT_EIGEN_NEAR(s.omega, Vector3d(F_rates(trig) * rate), 1e-12) << "t " << t;
  }
}

TEST(Referee, APerfectCueScoresZero) {
  const double h = 0.05, g = 32.2;
  Referee r(VestibularModel::telban_cardullo_2005(), h, g);
  test::Manoeuvre m;
  for (int k = 0; k < 400; ++k) {
    const AircraftSampled s = m.sample(k * h);
    const SensedMotion<double> a = aircraft_motion(s, g);
    r.add(a, a);
  }
  const PerceivedError e = r.result();
  EXPECT_EQ(e.total, 0.0);
  EXPECT_EQ(e.rows, 400);
  for (const ChannelError& c : e.channels) EXPECT_EQ(c.rms_raw, 0.0);
}

// A step difference in specific force, perceived as the otolith's step response times
// it (which overshoots toward K·τ_a/τ_L before settling at K): not felt while its
// peak stays under the threshold, felt by the excess above it.
TEST(Referee, DifferencesUnderTheThresholdAreNotFelt) {
  const double h = 0.05, g = 32.2;
  const VestibularModel model = VestibularModel::telban_cardullo_2005();
  const double threshold = model.force_threshold.x();
  ModalFilter<2> otolith = otolith_filter(model.otoliths[0], h);
  double step_peak = 0;
  for (int k = 0; k < 2000; ++k) step_peak = std::max(step_peak, otolith.step(1.0));
  EXPECT_GT(step_peak, 2 * model.otoliths[0].K);  // the overshoot (0.81 here)
  for (double scale : {0.9, 3.0}) {
    Referee r(model, h, g);
    const double d = scale * threshold / step_peak;
    SensedMotion<double> a, c;
    a.alpha = Vector3d(0, 0, -g);
    c.alpha = Vector3d(d, 0, -g);
    for (int k = 0; k < 2000; ++k) r.add(a, c);
    const PerceivedError e = r.result();
    EXPECT_NEAR(e.channels[3].peak, std::max(scale - 1, 0.0), 1e-12);  // in thresholds
    EXPECT_EQ(e.channels[4].peak, 0.0);
    if (scale < 1) {
      EXPECT_EQ(e.total, 0.0);
    }
  }
}

// Against a still cab, the raw perceived error of a flight is linear in the flight.
TEST(Referee, RawErrorAgainstAStillCabIsLinear) {
  const double h = 0.05, g = 32.2;
  const VestibularModel model = VestibularModel::telban_cardullo_2005();
  Referee once(model, h, g), twice(model, h, g);
  test::Manoeuvre m;
  for (int k = 0; k < 400; ++k) {
    const AircraftSampled s = m.sample(k * h);
    // Rates and the specific force's deviation from 1 g, doubled.
    SensedMotion<double> a = aircraft_motion(s, g), a2 = a;
    a2.omega *= 2;
    a2.alpha = 2 * (a.alpha + Vector3d(0, 0, g)) - Vector3d(0, 0, g);
    once.add(a, neutral_cab(g));
    twice.add(a2, neutral_cab(g));
  }
  const PerceivedError e1 = once.result(), e2 = twice.result();
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(e2.channels[i].rms_raw, 2 * e1.channels[i].rms_raw,
                1e-12 * (1 + e1.channels[i].rms_raw))
        << PerceivedError::kChannels[i];
  }
  EXPECT_GT(e1.total, 0.0);
}

}  // namespace
}  // namespace washout
