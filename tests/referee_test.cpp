// The referee (referee.hpp): the cab's motion from poses against closed forms, a perfect
// cue scores zero, differences under the thresholds are not felt, the error of a scaled
// flight against a still cab scales (the model is linear); the error measure's difference
// threshold, false cues and split of E.

#include "washout/referee.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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
  Referee r(VestibularModel::young_meiry(), h, g);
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
// peak stays under the threshold; above it, felt as a false cue (the aircraft has none) by
// its JNDs beyond the first.
TEST(Referee, DifferencesUnderTheThresholdAreNotFelt) {
  const double h = 0.05, g = 32.2;
  const VestibularModel model = VestibularModel::young_meiry();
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
    // A cab cue where the aircraft has none (a false cue): w_f times its JNDs from rest
    // beyond the first, ln(1 + W·scale)/W − 1 (Fechner, referee.hpp).
    const ErrorMeasure m;
    EXPECT_NEAR(e.channels[3].peak,
                m.false_weight * std::max(std::log1p(m.weber * scale) / m.weber - 1, 0.0), 1e-12);
    EXPECT_EQ(e.channels[4].peak, 0.0);
    if (scale < 1) {
      EXPECT_EQ(e.total, 0.0);
    }
  }
}

// The engage window: a referee that leaves out the first W seconds counts exactly the
// samples at t_k ≥ W, each ẽ the one the vestibular filters (run from the start) and
// cue_error give, summed here by hand; the rows and the window are reported.
TEST(Referee, TheEngageWindowLeavesOutItsSamplesOnly) {
  const double h = 0.05, g = 32.2, window = 3.0;
  const VestibularModel model = VestibularModel::young_meiry();
  Referee r(model, h, g, ErrorMeasure{}, window);
  Vestibular aircraft(model, h, g), cab(model, h, g);
  test::Manoeuvre m;
  double sum = 0;
  long counted = 0;
  for (int k = 0; k < 400; ++k) {
    const SensedMotion<double> a = aircraft_motion(m.sample(k * h), g), c = neutral_cab(g);
    r.add(a, c);
    const Perceived ya = aircraft.step(a.omega, a.alpha), yc = cab.step(c.omega, c.alpha);
    if (k * h < window - 1e-9) continue;
    ++counted;
    for (int i = 0; i < 3; ++i) {
      const CueError eo = cue_error(yc.omega[i], ya.omega[i], model.omega_threshold[i], {});
      const CueError ef = cue_error(yc.force[i], ya.force[i], model.force_threshold[i], {});
      sum += eo.e * eo.e + ef.e * ef.e;
    }
  }
  const PerceivedError e = r.result();
  EXPECT_EQ(e.rows, counted);
  EXPECT_EQ(counted, 400 - 60);
  EXPECT_EQ(e.window, window);
  ASSERT_GT(sum, 0);
  EXPECT_NEAR(e.total, std::sqrt(sum / static_cast<double>(counted)), 1e-12 * e.total);
  // The one definition: the machine's engage fade (a host's start-up is not flown).
  Machine slow = report_gantry();
  slow.engage_time = 5.0;
  EXPECT_EQ(engage_window(slow), 5.0);
  slow.engage_time = 1.0;
  EXPECT_EQ(engage_window(slow), 1.0);
}

// Against a still cab, the raw perceived error of a flight is linear in the flight.
TEST(Referee, RawErrorAgainstAStillCabIsLinear) {
  const double h = 0.05, g = 32.2;
  const VestibularModel model = VestibularModel::young_meiry();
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

// The earlier form (Form::kThresholdUnits): the difference threshold grows with the
// aircraft's cue: a cab cue c = a + δ is not felt while |δ| ≤ θ + W|a|, then felt by the
// excess in units of that threshold; without the Weber term and the false-cue weight it is
// the constant-threshold measure.
TEST(ErrorMeasure, TheEarlierFormCountsTheExcessOverTheDifferenceThreshold) {
  const double theta = 0.05;
  ErrorMeasure m;
  m.form = ErrorMeasure::Form::kThresholdUnits;
  for (double a : {0.0, 0.3, -2.0, 10.0}) {
    const double theta_d = theta + m.weber * std::abs(a);
    for (double over : {0.5, 0.999, 1.5, 4.0}) {
      const double c = a + over * theta_d;  // same sign, above: never a false cue
      const CueError e = cue_error(c, a, theta, m);
      EXPECT_NEAR(e.e, std::max(over - 1, 0.0), 1e-12) << a << " " << over;
    }
  }
  ErrorMeasure constant = m;
  constant.weber = 0;
  constant.false_weight = 1;
  for (double c : {-1.0, -0.04, 0.0, 0.2, 3.0})
    for (double a : {-2.0, 0.0, 0.1, 1.0})
      EXPECT_DOUBLE_EQ(cue_error(c, a, theta, constant).e,
                       std::max(std::abs(c - a) - theta, 0.0) / theta);
  // Its defect, the reason for the default's form: a miss saturates at (1 − W)/W.
  EXPECT_LT(cue_error(0, 1e6 * theta, theta, m).e, (1 - m.weber) / m.weber);
}

// The default scale N is Fechner's integral of 1/θ_d(x) = 1/(θ + W|x|) from rest, computed
// here by Simpson's rule; its derivative is 1/θ_d; with W = 0 it is x/θ.
TEST(ErrorMeasure, TheScaleCountsJustNoticeableDifferences) {
  const double theta = 0.07;
  for (double W : {0.0, 0.1, 0.3}) {
    for (double x : {0.01, 0.07, 0.5, 3.0, 40.0}) {
      const int n = 200000;
      const double dx = x / n;
      double simpson = 0;
      for (int i = 0; i <= n; ++i) {
        const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        simpson += w / (theta + W * i * dx);
      }
      simpson *= dx / 3;
      EXPECT_NEAR(jnd_scale(x, theta, W).n, simpson, 1e-8 * simpson) << W << " " << x;
      EXPECT_NEAR(jnd_scale(-x, theta, W).n, -simpson, 1e-8 * simpson);
      EXPECT_DOUBLE_EQ(jnd_scale(x, theta, W).dn_dx, 1 / (theta + W * x));
    }
  }
}

// The dead zone the optimum's objective skips (jnd_dead_zone) is cue_error's own: every cab
// cue inside costs exactly nothing, and one a relative 1e-6 of the interval beyond either
// edge costs something (a cab cue of either sign, aircraft cues felt and not, W = 0 too).
TEST(ErrorMeasure, TheDeadZoneIsWhereTheCueCostsNothing) {
  const double theta = 0.05;
  ErrorMeasure constant;
  constant.weber = 0;
  for (const ErrorMeasure& m : {ErrorMeasure{}, constant}) {
    for (double a : {0.0, 0.02, -0.049, 0.05, 0.051, -0.3, 2.0, -40.0}) {
      const double n_a = jnd_scale(a, theta, m.weber).n;
      const DeadZone z = jnd_dead_zone(a, n_a, theta, m);
      ASSERT_LT(z.lo, z.hi) << a;
      for (int i = 0; i <= 1000; ++i) {
        const double c = z.lo + (z.hi - z.lo) * i / 1000.0;
        EXPECT_EQ(cue_error(c, a, n_a, theta, m).e, 0.0) << a << " " << c;
      }
      const double beyond = 1e-6 * (z.hi - z.lo);
      EXPECT_GT(cue_error(z.lo - beyond, a, n_a, theta, m).e, 0.0) << a;
      EXPECT_GT(cue_error(z.hi + beyond, a, n_a, theta, m).e, 0.0) << a;
    }
  }
  ErrorMeasure legacy;
  legacy.form = ErrorMeasure::Form::kThresholdUnits;
  const DeadZone none = jnd_dead_zone(0.0, 0.0, theta, legacy);
  EXPECT_GT(none.lo, none.hi);  // the earlier form: nothing skipped
}

// Issue 38's criterion, in closed form: against a still aircraft, a cab cue of n
// thresholds costs what a miss of the same cue costs (w_f = 1), w_f times it by default
// (within 0.7–3 of each other); a miss keeps growing (100 thresholds at least 1.45× 30);
// and of a cab that gives s·a of the aircraft's a, every step of s toward 1 costs less.
TEST(ErrorMeasure, AMissedCueCostsWhatASpuriousOneDoesAndNeitherSaturates) {
  const double theta = 0.05;
  const ErrorMeasure m;
  ErrorMeasure equal = m;
  equal.false_weight = 1;
  double previous = 0;
  for (double n : {10.0, 30.0, 100.0, 1000.0}) {
    const double missed = cue_error(0, n * theta, theta, m).e;
    EXPECT_EQ(cue_error(0, n * theta, theta, m).kind, CueKind::kMissing);
    EXPECT_EQ(cue_error(n * theta, 0, theta, m).kind, CueKind::kFalse);
    EXPECT_NEAR(cue_error(n * theta, 0, theta, equal).e, missed, 1e-12 * missed);
    const double ratio = cue_error(n * theta, 0, theta, m).e / missed;
    EXPECT_NEAR(ratio, m.false_weight, 1e-12);
    EXPECT_GT(missed, previous);
    // ln(1 + Wn)/W − 1: Fechner's count of the JNDs between rest and the cue, less one.
    EXPECT_NEAR(missed, std::log(1 + m.weber * n) / m.weber - 1, 1e-12);
    previous = missed;
  }
  EXPECT_GE(cue_error(0, 100 * theta, theta, m).e / cue_error(0, 30 * theta, theta, m).e, 1.45);
  for (double a : {3 * theta, 30 * theta, -300 * theta}) {
    double last = std::numeric_limits<double>::infinity();
    for (double s = 0; s <= 1.0001; s += 0.05) {
      const double e = cue_error(s * a, a, theta, m).e;
      EXPECT_LE(e, last) << a << " " << s;
      last = e;
    }
    EXPECT_EQ(last, 0.0);
  }
}

// A cab cue of the wrong sign against a felt aircraft cue costs its JNDs from rest w_f − 1
// times more than an equally distant miss; ẽ is continuous in c (no step between
// neighbouring samples of a fine scan, in both forms), its derivative is the central
// difference away from the kinks, and the kinds are where they should be.
TEST(ErrorMeasure, FalseCuesCostMoreAndTheMeasureIsContinuous) {
  const double theta = 0.1, a = 1.0;
  const ErrorMeasure m;
  for (double x : {0.5, 1.0, 2.0}) {
    const double wrong = cue_error(-x, a, theta, m).e;
    const double distance = jnd_scale(a, theta, m.weber).n + jnd_scale(x, theta, m.weber).n;
    EXPECT_NEAR(wrong, distance - 1 + (m.false_weight - 1) * (jnd_scale(x, theta, m.weber).n - 1),
                1e-12);
    EXPECT_EQ(cue_error(-x, a, theta, m).kind, CueKind::kFalse);
  }
  EXPECT_EQ(cue_error(0.05, a, theta, m).kind, CueKind::kMissing);   // nothing felt
  EXPECT_EQ(cue_error(-0.05, a, theta, m).kind, CueKind::kMissing);  // under θ: not false
  EXPECT_EQ(cue_error(-0.5, 0.05, theta, m).kind, CueKind::kFalse);  // the aircraft's unfelt
  EXPECT_EQ(cue_error(2.5, a, theta, m).kind, CueKind::kScaled);     // too much, right way
  ErrorMeasure legacy = m;
  legacy.form = ErrorMeasure::Form::kThresholdUnits;
  for (const ErrorMeasure& mm : {m, legacy}) {
    const double dc = 1e-5, slope = 2 * mm.false_weight / theta;  // the steepest ẽ can be
    double previous = cue_error(-3.0, a, theta, mm).e;
    for (double c = -3.0 + dc; c < 3.0; c += dc) {
      const CueError e = cue_error(c, a, theta, mm);
      EXPECT_LE(std::abs(e.e - previous), slope * dc) << c;
      previous = e.e;
    }
    for (double c : {-2.0, -0.5, 0.5, 0.75, 1.5, 2.5}) {
      const double fd =
          (cue_error(c + 1e-6, a, theta, mm).e - cue_error(c - 1e-6, a, theta, mm).e) / 2e-6;
      EXPECT_NEAR(cue_error(c, a, theta, mm).de_dc, fd, 1e-6) << c;
    }
  }
}

// The referee's parts of E: false² + missing² + scaled² = E², per channel and in total, on
// a manoeuvre against a still cab (missing cues), a cab following at half scale (scaled),
// and one following with its rates' signs flipped (false); each kind dominates where it
// should.
TEST(ErrorMeasure, ThePartsOfESumToE) {
  const double h = 0.05, g = 32.2;
  const VestibularModel model = VestibularModel::young_meiry();
  Referee still(model, h, g), half(model, h, g), flipped(model, h, g);
  test::Manoeuvre m;
  for (int k = 0; k < 400; ++k) {
    const SensedMotion<double> a = aircraft_motion(m.sample(k * h), g);
    SensedMotion<double> c_half = neutral_cab(g), c_flip = neutral_cab(g);
    c_half.omega = 0.5 * a.omega;
    c_flip.omega = -a.omega;
    still.add(a, neutral_cab(g));
    half.add(a, c_half);
    flipped.add(a, c_flip);
  }
  for (const Referee* r : {&still, &half, &flipped}) {
    const PerceivedError e = r->result();
    EXPECT_NEAR(e.false_cues * e.false_cues + e.missing_cues * e.missing_cues +
                    e.scaled_cues * e.scaled_cues,
                e.total * e.total, 1e-12 * e.total * e.total);
    for (const ChannelError& c : e.channels)
      EXPECT_NEAR(
          c.rms_false * c.rms_false + c.rms_missing * c.rms_missing + c.rms_scaled * c.rms_scaled,
          c.rms * c.rms, 1e-12 * (c.rms * c.rms + 1e-300));
  }
  auto rotational = [](const PerceivedError& e, double ChannelError::*part) {
    return std::sqrt(e.channels[0].*part * (e.channels[0].*part) +
                     e.channels[1].*part * (e.channels[1].*part) +
                     e.channels[2].*part * (e.channels[2].*part));
  };
  const PerceivedError s = still.result(), hf = half.result(), f = flipped.result();
  EXPECT_GT(rotational(s, &ChannelError::rms_missing), 0.0);
  EXPECT_EQ(rotational(s, &ChannelError::rms_false), 0.0);
  EXPECT_EQ(rotational(hf, &ChannelError::rms_false), 0.0);
  EXPECT_GT(rotational(hf, &ChannelError::rms_scaled), rotational(hf, &ChannelError::rms_missing));
  EXPECT_GT(rotational(f, &ChannelError::rms_false), rotational(f, &ChannelError::rms_scaled));
  // The wrong sign is worse than nothing, which is worse than half.
  EXPECT_GT(rotational(f, &ChannelError::rms), rotational(s, &ChannelError::rms));
  EXPECT_GT(rotational(s, &ChannelError::rms), rotational(hf, &ChannelError::rms));
}

}  // namespace
}  // namespace washout
