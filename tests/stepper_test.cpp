// Tests of stepper.hpp: the GINTR integrator by hand, convergence order, the two modes'
// agreement where the listing's defects play no part, the report's limits (ε = 0,
// k → ∞), residual-tilt direction, bad input, gimbal lock, and zero allocation.

#include "washout/stepper.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "allocation_counter.hpp"  // counts every global allocation
#include "test_utils.hpp"
#include "washout/presets.hpp"

namespace washout {
namespace {

using test::Manoeuvre;

Parameters case_parameters(std::string_view name, Mode mode, double h) {
  Parameters p = find_preset(name).value().parameters(h);
  p.mode = mode;
  return p;
}

// Runs the stepper over [0, duration] at step h on an analytic manoeuvre and returns
// the cab state at the end (t = duration).
CabStated run(const Parameters& p, const Manoeuvre& m, double duration) {
  Stepperd s(p);
  EXPECT_EQ(s.initialize(m.sample(0.0)), Status::kOk);
  const int n = static_cast<int>(std::lround(duration / p.h));
  for (int i = 0; i < n; ++i) {
    const Status st = s.step(m.sample(i * p.h));
    EXPECT_EQ(st, Status::kOk) << to_string(st) << " at step " << i;
    if (st != Status::kOk) break;
  }
  return s.state();
}

Eigen::Matrix<double, 15, 1> flat(const CabStated& c) {
  Eigen::Matrix<double, 15, 1> v;
  v << c.position, c.velocity, c.attitude.vector(), c.gamma, c.tilt_force;
  return v;
}

AircraftSampled level(const Vector3d& accel) {
  return {ConventionalAnglesd{}, accel, Vector3d::Zero()};
}

TEST(Stepper, RefusesToStepBeforeInitialize) {
  Stepperd s(Parameters{});
  EXPECT_EQ(s.step(level(Vector3d(1, 0, 0))), Status::kNotInitialized);
  EXPECT_FALSE(s.initialized());
}

TEST(Stepper, InitializePutsCabAtOriginAtRestWithAircraftGimbalAngles) {
  Stepperd s(Parameters{});
  const AircraftSampled a{ConventionalAnglesd{0.1, -0.2, 0.4}, Vector3d(1, 2, 3),
                          Vector3d(0.1, 0.0, -0.1)};
  ASSERT_EQ(s.apply(Operation::kInitialize, a), Status::kOk);
  EXPECT_EQ(s.state().position, Vector3d::Zero());
  EXPECT_EQ(s.state().velocity, Vector3d::Zero());
  EXPECT_EQ(s.state().gamma, Vector3d::Zero());
  EXPECT_EIGEN_NEAR(C_body_inertial(s.state().attitude), C_body_inertial(a.attitude), 1e-14);
}

// GINTR/DRPRC by hand, h = 0.1, accelerations 2, 4, −3 ft/s² along x on a level aircraft
// with no rotation (so r̈_c = r̈_A when ε = 0).  GINTR's half step uses the previous
// call's YD: x₂ = x₁ + h v₁ + ½h² a₁, not ½h² a₂.
TEST(Stepper, ListingIntegratorMatchesGintrComputedByHand) {
  Parameters p;
  p.eps = 0.0;
  p.h = 0.1;
  p.mode = Mode::kListing;
  Stepperd s(p);
  ASSERT_EQ(s.initialize(level(Vector3d(2, 0, 0))), Status::kOk);
  const double expected_x[] = {0.01, 0.04, 0.12};
  const double expected_v[] = {0.2, 0.6, 0.3};
  const double accel[] = {2.0, 4.0, -3.0};
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(s.step(level(Vector3d(accel[i], 0, 0))), Status::kOk);
    EXPECT_NEAR(s.state().position.x(), expected_x[i], 1e-15) << "step " << i;
    EXPECT_NEAR(s.state().velocity.x(), expected_v[i], 1e-15) << "step " << i;
  }
  // IMODE −1 resets IFRST: the first half step again uses this call's acceleration.
  ASSERT_EQ(s.initialize(level(Vector3d(5, 0, 0))), Status::kOk);
  ASSERT_EQ(s.step(level(Vector3d(5, 0, 0))), Status::kOk);
  EXPECT_NEAR(s.state().position.x(), 0.025, 1e-15);
}

// The corrected integrator on the same data: exact for a held acceleration.
TEST(Stepper, CorrectedIntegratorIsExactForHeldAcceleration) {
  Parameters p;
  p.eps = 0.0;
  p.h = 0.1;
  Stepperd s(p);
  ASSERT_EQ(s.initialize(level(Vector3d(2, 0, 0))), Status::kOk);
  const double expected_x[] = {0.01, 0.05, 0.095};
  const double accel[] = {2.0, 4.0, -3.0};
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(s.step(level(Vector3d(accel[i], 0, 0))), Status::kOk);
    EXPECT_NEAR(s.state().position.x(), expected_x[i], 1e-15) << "step " << i;
  }
}

// Both integrators are first order (the input is sampled and held over each step, and
// GINTR's velocity update is Euler's): halving h halves the error against a fine run.
void expect_first_order(Mode mode, std::string_view preset) {
  const Manoeuvre m;
  const double duration = 8.0;
  const auto reference = flat(run(case_parameters(preset, mode, 0.05 / 256), m, duration));
  std::vector<double> errors;
  for (double h : {0.05, 0.025, 0.0125, 0.00625}) {
    errors.push_back((flat(run(case_parameters(preset, mode, h), m, duration)) - reference).norm());
  }
  for (size_t i = 1; i < errors.size(); ++i) {
    const double ratio = errors[i - 1] / errors[i];
    EXPECT_GT(ratio, 1.7) << to_string(mode) << " h index " << i;
    EXPECT_LT(ratio, 2.4) << to_string(mode) << " h index " << i;
  }
}

TEST(Stepper, CorrectedConvergesAtFirstOrder) {
  expect_first_order(Mode::kCorrected, "landing-case2-T10");
}
TEST(Stepper, ListingConvergesAtFirstOrder) {
  expect_first_order(Mode::kListing, "landing-case2-T10");
}

// A host whose frame time varies (Stepper::step(sample, h)): steps of random length in
// [0.5h, 1.5h], the last one cut to end at `duration`, against a fine uniform run of the
// same closed-form manoeuvre.  The varying grid is as accurate as the uniform one
// (within 2×) and still converges at first order.
CabStated run_varying(const Parameters& p, const Manoeuvre& m, double duration, unsigned seed) {
  Stepperd s(p);
  EXPECT_EQ(s.initialize(m.sample(0.0)), Status::kOk);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> length(0.5 * p.h, 1.5 * p.h);
  for (double t = 0; t < duration - 1e-12;) {
    const double h = std::min(length(rng), duration - t);
    EXPECT_EQ(s.step(m.sample(t), h), Status::kOk);  // the sample at the step's start
    t += h;
  }
  return s.state();
}

// The corrected integrator with a varying step, eps = 0 (r̈_c = r̈_A): exact for an
// acceleration held over each step of its own length, x₁ = x + h v + ½h² a.
TEST(Stepper, CorrectedIntegratorIsExactForHeldAccelerationOverVaryingSteps) {
  Parameters p;
  p.eps = 0.0;
  p.h = 0.1;
  Stepperd s(p);
  ASSERT_EQ(s.initialize(level(Vector3d(2, 0, 0))), Status::kOk);
  const double h[] = {0.1, 0.03, 0.17}, accel[] = {2.0, 4.0, -3.0};
  const double expected_x[] = {0.01, 0.0178, 0.02885}, expected_v[] = {0.2, 0.32, -0.19};
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(s.step(level(Vector3d(accel[i], 0, 0)), h[i]), Status::kOk);
    EXPECT_NEAR(s.state().position.x(), expected_x[i], 1e-15) << "step " << i;
    EXPECT_NEAR(s.state().velocity.x(), expected_v[i], 1e-15) << "step " << i;
  }
}

TEST(Stepper, CorrectedTakesAVaryingStep) {
  const Manoeuvre m;
  const double duration = 8.0;
  for (const char* preset : {"landing-case2-T10", "tracking-case4-stable"}) {
    const auto reference =
        flat(run(case_parameters(preset, Mode::kCorrected, 0.05 / 256), m, duration));
    double previous = 0;
    for (double h : {0.05, 0.025, 0.0125}) {
      const Parameters p = case_parameters(preset, Mode::kCorrected, h);
      const double uniform = (flat(run(p, m, duration)) - reference).norm();
      const double varying = (flat(run_varying(p, m, duration, 7)) - reference).norm();
      std::printf("%s h %.4f: uniform error %.3e, varying %.3e\n", preset, h, uniform, varying);
      EXPECT_LT(varying, 2.0 * uniform) << preset << " h " << h;
      if (previous > 0) {
        EXPECT_GT(previous / varying, 1.6) << preset << " h " << h;
        EXPECT_LT(previous / varying, 2.6) << preset << " h " << h;
      }
      previous = varying;
    }
  }
}

TEST(Stepper, StepOfTheConfiguredLengthIsTheConfiguredStep) {
  const Manoeuvre m;
  const Parameters p = case_parameters("tracking-case4-stable", Mode::kCorrected, 0.05);
  Stepperd a(p), b(p);
  ASSERT_EQ(a.initialize(m.sample(0)), Status::kOk);
  ASSERT_EQ(b.initialize(m.sample(0)), Status::kOk);
  for (int i = 0; i < 200; ++i) {
    ASSERT_EQ(a.step(m.sample(i * p.h)), Status::kOk);
    ASSERT_EQ(b.step(m.sample(i * p.h), p.h), Status::kOk);
    ASSERT_EQ(flat(a.state()), flat(b.state())) << "step " << i;
  }
}

TEST(Stepper, StepLengthsRefused) {
  const Manoeuvre m;
  for (Mode mode : {Mode::kCorrected, Mode::kListing}) {
    Stepperd s(case_parameters("landing-case2-T10", mode, 0.05));
    ASSERT_EQ(s.initialize(m.sample(0)), Status::kOk);
    ASSERT_EQ(s.step(m.sample(0)), Status::kOk);
    const auto before = flat(s.state());
    for (double h : {0.0, -0.05, std::nan(""), HUGE_VAL}) {
      EXPECT_EQ(s.step(m.sample(0.05), h), Status::kStepLength) << h;
    }
    // Listing mode: WASHFL's one DT only.
    EXPECT_EQ(s.step(m.sample(0.05), 0.04),
              mode == Mode::kListing ? Status::kStepLength : Status::kOk);
    if (mode == Mode::kListing) {
      EXPECT_EQ(flat(s.state()), before);
    }
  }
}

// Case 1 rows (K_β = K_ω = 0, k → ∞, β_A away from 0): the modes differ only in their
// integrators, so their difference falls with h at the integrators' order.
TEST(Stepper, ModesAgreeOnCase1RowsToIntegratorAccuracy) {
  const Manoeuvre m;
  for (std::string_view preset : {"tracking-case1-T40", "landing-case1-T10", "pullup-case1-T10"}) {
    double previous = 0.0;
    for (double h : {0.05, 0.025, 0.0125}) {
      const CabStated c = run(case_parameters(preset, Mode::kCorrected, h), m, 10.0);
      CabStated l = run(case_parameters(preset, Mode::kListing, h), m, 10.0);
      // γ is accumulated with opposite signs (the defect); with k → ∞ it has no effect.
      EXPECT_EIGEN_NEAR(c.gamma, (-l.gamma).eval(), 0.05 * c.gamma.norm());
      l.gamma = c.gamma;
      const double diff = (flat(c) - flat(l)).norm();
      EXPECT_LT(diff, 0.2 * std::max(1.0, flat(c).norm())) << preset << " h = " << h;
      if (previous > 0.0) {
        EXPECT_GT(previous / diff, 1.7) << preset << " h = " << h;
      }
      previous = diff;
    }
  }
}

// ε = 0 (Section 2.5.3, eqs. 2.84–2.86): the cab's sensed β and ω equal the aircraft's.
TEST(Stepper, ZeroEpsilonGivesZeroSensedErrors) {
  const Manoeuvre m;
  for (Mode mode : {Mode::kCorrected, Mode::kListing}) {
    Parameters p;
    p.eps = 0.0;
    p.k = 0.5;
    // With K_β ≠ 0 the listing divides by XXX − K_β = 0 whenever p_v = 0.
    p.K_beta = mode == Mode::kListing ? 0.0 : 1.0;
    p.mode = mode;
    Stepperd s(p);
    ASSERT_EQ(s.initialize(m.sample(0)), Status::kOk);
    for (int i = 0; i < 400; ++i) {
      ASSERT_EQ(s.step(m.sample(i * p.h)), Status::kOk) << to_string(mode);
      const StepOutputd& o = s.output();
      EXPECT_EIGEN_NEAR(o.cab_sensed.beta, o.aircraft.beta, 1e-11) << to_string(mode);
      EXPECT_EIGEN_NEAR(o.cab_sensed.omega, o.aircraft.omega, 1e-15) << to_string(mode);
    }
  }
}

// k → ∞ (eq. 2.78): λ_c follows λ_A, to the integrator's first-order accuracy.
TEST(Stepper, InfiniteKGivesCabAttitudeEqualToAircraft) {
  const Manoeuvre m;
  std::vector<double> errors;
  for (double h : {0.05, 0.025, 0.0125}) {
    Parameters p = case_parameters("tracking-case1-T40", Mode::kCorrected, h);
    p.k = 1e12;
    Stepperd s(p);
    ASSERT_EQ(s.initialize(m.sample(0)), Status::kOk);
    double worst = 0.0;
    const int n = static_cast<int>(std::lround(10.0 / h));
    for (int i = 0; i < n; ++i) {
      ASSERT_EQ(s.step(m.sample(i * h)), Status::kOk);
      const Matrix3d C_A = C_body_inertial(m.angles((i + 1) * h));
      worst = std::max(worst, (C_body_inertial(s.state().attitude) - C_A).norm());
    }
    errors.push_back(worst);
  }
  EXPECT_LT(errors[0], 0.05);
  EXPECT_GT(errors[0] / errors[1], 1.7);
  EXPECT_GT(errors[1] / errors[2], 1.7);
}

// A sustained forward acceleration must pitch the cab nose-up so that g sin θ_c supplies
// forward specific force (residual tilt, Fig. 2-8).  The aircraft rolls, because the
// law's angular gain ω_A²/k vanishes for a non-rotating aircraft.  Corrected mode
// oscillates about the tilt asin(ẍ/g) (the law has no damping on it); the listing's
// forward accumulation of eq. (2.68) pitches the cab nose-down and then tumbles it.
TEST(Stepper, SustainedForwardAccelerationPitchesTheCabNoseUp) {
  const double accel_x = 3.0;
  const double tilt = std::asin(accel_x / 32.2);
  auto sample = [&](double t) {
    return AircraftSampled{ConventionalAnglesd{0.15 * std::sin(2.0 * t), 0.0, 0.0},
                           Vector3d(accel_x, 0, 0), Vector3d(0.3 * std::cos(2.0 * t), 0, 0)};
  };
  for (Mode mode : {Mode::kCorrected, Mode::kListing}) {
    const Parameters p = case_parameters("landing-case2-T10", mode, 0.05);
    Stepperd s(p);
    ASSERT_EQ(s.initialize(sample(0)), Status::kOk);
    double mean_pitch = 0.0, peak_pitch = 0.0;
    const int n = 1200;  // 60 s
    for (int i = 0; i < n; ++i) {
      ASSERT_EQ(s.step(sample(i * p.h)), Status::kOk);
      mean_pitch += s.state().attitude.theta / n;
      peak_pitch = std::max(peak_pitch, std::abs(s.state().attitude.theta));
    }
    if (mode == Mode::kCorrected) {
      EXPECT_GT(mean_pitch, 0.25 * tilt);
      EXPECT_LT(mean_pitch, 1.75 * tilt);
      EXPECT_LT(peak_pitch, 2.5 * tilt);
    } else {
      EXPECT_LT(mean_pitch, -tilt) << "the listing's sign pitches nose-down";
      EXPECT_GT(peak_pitch, 1.0) << "and diverges";
    }
  }
}

// The explicit scheme diverges once h·εT³β_A²/(3d²) > 2; corrected mode stays bounded
// for every preset at the report's H = 0.05 s under a manoeuvre with |β_A| near 30 ft/s².
TEST(Stepper, CorrectedModeIsStableAtReportStepForEveryPreset) {
  Manoeuvre m;
  m.amplitude = 3.0;
  for (const Preset& preset : kPresets) {
    Stepperd s(preset.parameters(0.05));
    ASSERT_EQ(s.initialize(m.sample(0)), Status::kOk);
    double peak = 0.0;
    for (int i = 0; i < 1200; ++i) {
      ASSERT_EQ(s.step(m.sample(i * 0.05)), Status::kOk) << preset.name();
      peak = std::max(peak, s.state().position.cwiseAbs().maxCoeff());
    }
    EXPECT_LT(peak, 1e4) << preset.name();
  }
}

// The excursion feedback with the shrinkage acting (K_β > 0, 0 < factor < 1) is stiff along
// ξ, where the shrinkage passes a change at gain 1: taken with the factor frozen, its explicit
// remainder made the cab's acceleration alternate from step to step at the dead zone's edge
// (up to 1.2 ft/s² on JSBSim's holding pattern).  Solved through the shrinkage (errata item
// 28(g)) the washout of a sustained acceleration is smooth: its velocity increments change
// sign on a few steps, not on every other one, for h up to the report's 0.05 s.
TEST(Stepper, ExcursionFeedbackDoesNotAlternateAtTheDeadZoneEdge) {
  for (const double K_beta : {0.3, 1.0, 3.0}) {
    for (const double h : {0.05, 0.02}) {
      Parameters p = case_parameters("tracking-case3-T40", Mode::kCorrected, h);
      p.K_beta = K_beta;
      Stepperd s(p);
      const AircraftSampled steady = level(Vector3d(20.0, 0, 0));
      ASSERT_EQ(s.initialize(steady), Status::kOk);
      const auto steps = static_cast<int>(std::lround(20.0 / h));
      double v_before = 0.0, dv_before = 0.0;
      int reversals = 0;
      for (int i = 0; i < steps; ++i) {
        ASSERT_EQ(s.step(steady), Status::kOk);
        const double v = s.state().velocity.x(), dv = v - v_before;
        reversals += dv * dv_before < 0.0;
        v_before = v;
        dv_before = dv;
      }
      EXPECT_LT(reversals, 0.05 * steps) << "K_beta " << K_beta << ", h " << h;
      EXPECT_LT(s.state().position.norm(), 50.0);
    }
  }
}

TEST(Stepper, ListingDivergesWhereTheExplicitSchemeIsUnstable) {
  // tracking-case3-T40: h·εT³/(3d²) = 0.0107, so |β_A| = 20 ft/s² gives 4.3 > 2.
  const AircraftSampled steady = level(Vector3d(20.0, 0, 0));
  Stepperd listing(case_parameters("tracking-case3-T40", Mode::kListing, 0.05));
  Stepperd corrected(case_parameters("tracking-case3-T40", Mode::kCorrected, 0.05));
  ASSERT_EQ(listing.initialize(steady), Status::kOk);
  ASSERT_EQ(corrected.initialize(steady), Status::kOk);
  bool refused = false;
  for (int i = 0; i < 400 && !refused; ++i) {
    refused = listing.step(steady) != Status::kOk;
    ASSERT_EQ(corrected.step(steady), Status::kOk);
  }
  EXPECT_TRUE(refused || listing.state().velocity.norm() > 1e6);
  EXPECT_LT(corrected.state().position.norm(), 50.0);
}

TEST(Stepper, NonFiniteSampleIsRefusedAndStateUnchanged) {
  const Manoeuvre m;
  for (Mode mode : {Mode::kCorrected, Mode::kListing}) {
    Parameters p;
    p.mode = mode;
    Stepperd s(p);
    ASSERT_EQ(s.initialize(m.sample(0)), Status::kOk);
    for (int i = 0; i < 20; ++i) ASSERT_EQ(s.step(m.sample(i * p.h)), Status::kOk);
    const auto before = flat(s.state());
    for (double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
      for (int field = 0; field < 9; ++field) {
        AircraftSampled a = m.sample(1.0);
        double* slots[] = {&a.attitude.phi, &a.attitude.theta, &a.attitude.psi,
                           &a.accel.x(),    &a.accel.y(),      &a.accel.z(),
                           &a.omega.x(),    &a.omega.y(),      &a.omega.z()};
        *slots[field] = bad;
        EXPECT_EQ(s.step(a), Status::kNonFiniteSample);
        EXPECT_EQ(s.initialize(a), Status::kNonFiniteSample);
        EXPECT_EQ(flat(s.state()), before);
      }
    }
  }
}

TEST(Stepper, OverflowIsRefusedNotReturned) {
  Stepperd s(Parameters{});
  ASSERT_EQ(s.initialize(level(Vector3d(1, 0, 0))), Status::kOk);
  const auto before = flat(s.state());
  EXPECT_EQ(s.step(level(Vector3d(1e300, 1e300, 0))), Status::kNonFiniteResult);
  EXPECT_EQ(flat(s.state()), before);
}

// Level 1-g flight has β_A = 0: the listing's η divides by β_A² there; corrected mode
// needs no division and keeps the cab where it is (a = 0 for a cab at rest).
TEST(Stepper, LevelOneGFlightDividesByZeroInListingOnly) {
  const AircraftSampled trim = level(Vector3d::Zero());
  Parameters p;
  p.mode = Mode::kListing;
  Stepperd listing(p);
  ASSERT_EQ(listing.initialize(trim), Status::kOk);
  EXPECT_EQ(listing.step(trim), Status::kDivisionByZero);
  EXPECT_EQ(flat(listing.state()), flat(CabStated{}));
  Stepperd corrected(Parameters{});
  ASSERT_EQ(corrected.initialize(trim), Status::kOk);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(corrected.step(trim), Status::kOk);
  EXPECT_EIGEN_NEAR(flat(corrected.state()), flat(CabStated{}), 1e-14);
}

// K_β ≠ 0 and p_v = 0 (cab at the origin, at rest, r̈_A = 0) gives XXX = K_β: the
// listing's η divides by XXX − K_β.  Corrected mode uses eq. (2.68), which needs none.
TEST(Stepper, ZeroPvWithPhaseWeightDividesByZeroInListingOnly) {
  const AircraftSampled pitched{ConventionalAnglesd{0.0, 0.1, 0.0}, Vector3d::Zero(),
                                Vector3d::Zero()};
  Parameters p;
  p.K_beta = 1.0;
  p.mode = Mode::kListing;
  Stepperd listing(p);
  ASSERT_EQ(listing.initialize(pitched), Status::kOk);
  EXPECT_EQ(listing.step(pitched), Status::kDivisionByZero);
  p.mode = Mode::kCorrected;
  Stepperd corrected(p);
  ASSERT_EQ(corrected.initialize(pitched), Status::kOk);
  EXPECT_EQ(corrected.step(pitched), Status::kOk);
}

// Gimbal lock: an aircraft heading 90° puts the cab's middle gimbal at ψ_c = 90°.
// Corrected mode keeps the rates within |ω_c|(1 + 1/(2δ)) and everything finite.
TEST(Stepper, CabGimbalLockGivesBoundedRatesInCorrectedMode) {
  Parameters p;
  Stepperd s(p);
  auto sample = [](double t) {
    return AircraftSampled{ConventionalAnglesd{0.0, 0.0, M_PI / 2 + 0.01 * std::sin(t)},
                           Vector3d(1.0, 0.5, -0.5), Vector3d(0.2, 0.3, 0.01 * std::cos(t))};
  };
  ASSERT_EQ(s.initialize(sample(0)), Status::kOk);
  EXPECT_NEAR(s.state().attitude.psi, M_PI / 2, 1e-12);
  for (int i = 0; i < 200; ++i) {
    ASSERT_EQ(s.step(sample(i * p.h)), Status::kOk);
    const StepOutputd& o = s.output();
    const double bound = o.cab_sensed.omega.norm() * (1.0 + 1.0 / (2.0 * p.gimbal_damping));
    EXPECT_LE(o.cab_rates.cwiseAbs().maxCoeff(), bound);
    EXPECT_TRUE(o.u.allFinite());
  }
}

TEST(Stepper, BypassChangesNothing) {
  const Manoeuvre m;
  Stepperd s(Parameters{});
  ASSERT_EQ(s.initialize(m.sample(0)), Status::kOk);
  ASSERT_EQ(s.step(m.sample(0)), Status::kOk);
  const auto before = flat(s.state());
  EXPECT_EQ(s.apply(Operation::kBypass, m.sample(5.0)), Status::kOk);
  EXPECT_EQ(flat(s.state()), before);
}

TEST(Stepper, SameInputTwiceGivesBitIdenticalOutput) {
  const Manoeuvre m;
  for (Mode mode : {Mode::kCorrected, Mode::kListing}) {
    const Parameters p = case_parameters("landing-case4-T10", mode, 0.05);
    EXPECT_EQ(flat(run(p, m, 20.0)), flat(run(p, m, 20.0)));
  }
}

// Listing mode in single precision (WASHFL's REAL) agrees with double precision to
// single-precision accuracy on a 10-s manoeuvre.
TEST(Stepper, SinglePrecisionListingAgreesWithDouble) {
  const Manoeuvre m;
  const Parameters p = case_parameters("landing-case2-T10", Mode::kListing, 0.05);
  Stepper<float> sf(p);
  Stepperd sd(p);
  auto to_float = [](const AircraftSampled& a) {
    return AircraftSample<float>{ConventionalAngles<float>{static_cast<float>(a.attitude.phi),
                                                           static_cast<float>(a.attitude.theta),
                                                           static_cast<float>(a.attitude.psi)},
                                 a.accel.cast<float>(), a.omega.cast<float>()};
  };
  ASSERT_EQ(sf.initialize(to_float(m.sample(0))), Status::kOk);
  ASSERT_EQ(sd.initialize(m.sample(0)), Status::kOk);
  for (int i = 0; i < 200; ++i) {
    ASSERT_EQ(sf.step(to_float(m.sample(i * p.h))), Status::kOk);
    ASSERT_EQ(sd.step(m.sample(i * p.h)), Status::kOk);
  }
  EXPECT_EIGEN_NEAR(sf.state().position.cast<double>(), sd.state().position, 1e-4);
  EXPECT_EIGEN_NEAR(sf.state().attitude.vector().cast<double>(), sd.state().attitude.vector(),
                    1e-5);
}

// Near trim (Parameters::beta_floor_sq): after a manoeuvre the aircraft flies 60 s of exact
// level 1-g trim (β_A = 0).  The report's law stops washing out, so the cab coasts; a floor on
// |β_A|² brings it back toward the origin.  (examples/near_trim prints the numbers.)
TEST(Stepper, NearTrimTheCabCoastsUnlessTheBetaFloorIsSet) {
  auto aircraft = [](double t) {
    if (t >= 20.0) return AircraftSampled{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    const double e = std::sin(M_PI * t / 20.0);
    return AircraftSampled{
        {0, 0, 0}, {2.0 * e * std::sin(0.5 * t), 3.0 * e * std::sin(0.3 * t), 0}, {0, 0, 0}};
  };
  auto run_with = [&](double floor, Vector3d& at_trim, Vector3d& v_trim) {
    Parameters p = case_parameters("landing-case1-T10", Mode::kCorrected, 0.05);
    p.beta_floor_sq = floor;
    Stepperd s(p);
    EXPECT_EQ(s.initialize(aircraft(0)), Status::kOk);
    for (int i = 0; i < 1600; ++i) {
      EXPECT_EQ(s.step(aircraft(i * p.h)), Status::kOk);
      if (i == 400) {
        at_trim = s.state().position;
        v_trim = s.state().velocity;
      }
    }
    return s.state();
  };
  Vector3d at_trim, v_trim;
  const CabStated coast = run_with(0.0, at_trim, v_trim);
  // β_A = 0 and a level cab: a = 0, so the velocity is held and the drift is linear.
  EXPECT_EIGEN_NEAR(coast.velocity, v_trim, 1e-12);
  EXPECT_EIGEN_NEAR(coast.position, (at_trim + (1600 - 401) * 0.05 * v_trim).eval(), 1e-9);
  EXPECT_GT(v_trim.norm(), 0.1);
  const CabStated floored = run_with(1.0, at_trim, v_trim);
  EXPECT_LT(floored.position.norm(), 0.5 * at_trim.norm());
}

// HeadingReference::kInitial: the same manoeuvre flown on a heading of 90° (where the
// gimbal yaw would sit at the lock) gives the same cab commands as on heading 0.
TEST(Stepper, HeadingReferenceMakesEveryHeadingFlyLikeNorth) {
  const Manoeuvre m;
  const double turn = M_PI / 2;
  auto turned = [&](double t) {
    AircraftSampled a = m.sample(t);
    a.attitude.psi += turn;
    a.accel = Eigen::AngleAxisd(turn, Vector3d::UnitZ()) * a.accel;
    return a;
  };
  Parameters p = case_parameters("landing-case4-T10", Mode::kCorrected, 0.05);
  p.heading_reference = HeadingReference::kInitial;
  Stepperd north(p), east(p);
  ASSERT_EQ(north.initialize(m.sample(0)), Status::kOk);
  ASSERT_EQ(east.initialize(turned(0)), Status::kOk);
  for (int i = 0; i < 400; ++i) {
    ASSERT_EQ(north.step(m.sample(i * p.h)), Status::kOk);
    ASSERT_EQ(east.step(turned(i * p.h)), Status::kOk);
    ASSERT_EIGEN_NEAR(flat(east.state()), flat(north.state()), 1e-9);
  }
  // Without it the cab's gimbal yaw starts near the lock.
  p.heading_reference = HeadingReference::kNone;
  Stepperd raw(p);
  ASSERT_EQ(raw.initialize(turned(0)), Status::kOk);
  EXPECT_GT(std::abs(raw.state().attitude.psi), 1.2);
}

TEST(Stepper, StepAllocatesNothing) {
  const Manoeuvre m;
  for (Mode mode : {Mode::kCorrected, Mode::kListing}) {
    const Parameters p = case_parameters("tracking-case4-T40", mode, 0.05);
    Stepperd s(p);
    ASSERT_EQ(s.initialize(m.sample(0)), Status::kOk);
    std::vector<AircraftSampled> samples;
    for (int i = 0; i < 100; ++i) samples.push_back(m.sample(i * p.h));
    const long before = test::allocations();
    Eigen::internal::set_is_malloc_allowed(false);
    for (const AircraftSampled& a : samples) ASSERT_EQ(s.step(a), Status::kOk);
    Eigen::internal::set_is_malloc_allowed(true);
    EXPECT_EQ(test::allocations(), before) << to_string(mode);
  }
}

// After a manoeuvre, at rest in level flight, the stabilised law's leaks and returns take
// γ and the horizontal excursion to zero: through exactly zero below kFlushBelow, never
// through the subnormal numbers (without the flush, the state is subnormal for most of
// this decay).  The vertical and yaw channels settle at a rounding-level offset instead.
TEST(Stepper, DecayToRestIsNeverSubnormal) {
  const Manoeuvre m;
  Stepperd s(find_preset("landing-case2-stable")->parameters(0.05));
  ASSERT_EQ(s.initialize(m.sample(0)), Status::kOk);
  for (int i = 1; i < 400; ++i) ASSERT_EQ(s.step(m.sample(i * 0.05)), Status::kOk);
  ASSERT_TRUE((s.state().gamma.array() != 0).all());
  ASSERT_TRUE((s.state().position.head<2>().array() != 0).all());
  const AircraftSampled rest{{0.0, 0.0, 0.3}, Vector3d::Zero(), Vector3d::Zero()};
  long subnormal = 0;
  for (long i = 0; i < 100000; ++i) {
    ASSERT_EQ(s.step(rest), Status::kOk);
    const auto& c = s.state();
    for (const Vector3d& v : {c.position, c.velocity, c.attitude.vector(), c.gamma})
      for (double x : v) subnormal += std::fpclassify(x) == FP_SUBNORMAL;
  }
  EXPECT_EQ(subnormal, 0);
  EXPECT_TRUE(s.state().gamma.isZero(0.0)) << s.state().gamma.transpose();
  EXPECT_TRUE(s.state().position.head<2>().isZero(0.0)) << s.state().position.transpose();
  EXPECT_TRUE(s.state().velocity.head<2>().isZero(0.0)) << s.state().velocity.transpose();
}

}  // namespace
}  // namespace washout

namespace washout {
namespace {

// The law of the two closed forms below: a translation at next to no cost (ε = 10⁻⁹, K_β
// = K_ω = 0, so p_v and γ stay ≈ 0), the γ gain at its floor G = w/k = 0.1, T = 2 s, h = 0.01 s,
// no gimbal damping.
Parameters attitude_washout_law() {
  Parameters p = find_preset("landing-case1-T10")->parameters(0.01);
  p.eps = 1e-9;
  p.T = 2.0;
  p.k = 1.0;
  p.K_beta = p.K_omega = 0.0;
  p.omega_floor_sq = 0.1;
  p.gimbal_damping = 0.0;
  return p;
}

// The attitude's excursion in the index (docs/errata.md item 28) against its closed form.
// The aircraft held banked at φ₀ and at rest, the cab starting at its attitude, the law
// above (ω_A = 0: the gain on γ is its floor G): the law's roll rate is
// φ̇ = G p_φ = −G ε_λ (T_λ φ + (T_λ²/2) φ̇), so φ̇ = −φ/τ, τ = (1 + aT_λ²/2)/(aT_λ),
// a = G ε_λ: 3.5 s with the index's horizon (T_λ = T), 5.5 s with half of it.  With the
// rate term implicit (item 28(a)) the step's Euler update is that rate exactly, so
// φₙ = φ₀ (1 − h/τ)ⁿ; at ε_λ = 20 (aT²/2 = 4, where the explicit recursion would diverge)
// as well.  Without the term (ε_λ = 0, the report's index) the cab stays banked: the
// report's law has no reason to leave the aircraft's attitude.
TEST(Stepper, AttitudeWeightWashesTheAttitudeOutAsItsClosedForm) {
  Parameters p = attitude_washout_law();
  const double phi0 = 0.3;
  AircraftSampled banked{};
  banked.attitude.phi = phi0;
  for (const auto& [weight, horizon] : {std::pair{2.0, 1.0}, {2.0, 0.5}, {20.0, 1.0}, {0.0, 1.0}}) {
    p.attitude_weight = weight;
    p.attitude_horizon = horizon;
    const double a = p.omega_floor_sq / p.k * weight, T = horizon * p.T;
    const double tau = (1 + a * T * T / 2) / (a * T);
    Stepperd s(p);
    ASSERT_EQ(s.initialize(banked), Status::kOk);
    for (int i = 1; i <= 1000; ++i) {
      ASSERT_EQ(s.step(banked), Status::kOk);
      const double expected = weight > 0 ? phi0 * std::pow(1 - p.h / tau, i) : phi0;
      ASSERT_NEAR(s.state().attitude.phi, expected, 1e-6)
          << "step " << i << ", ε_λ " << weight << ", T_λ/T " << horizon;
    }
  }
}

// The rotation's scale (docs/errata.md item 28) against its closed form: with no angular
// washout to speak of (k = 10⁸, K_ω = 0) an aircraft rolling at a steady p from level
// rolls the cab at s_ω p, φ_c(t) = s_ω p t (pure roll: F = I).  (s_ω = 1 is the report's
// law to the bit: the oracle and replay tests run with it.)
TEST(Stepper, RotationScaleScalesTheCabsRate) {
  Parameters p = find_preset("landing-case1-T10")->parameters(0.01);
  p.K_omega = 0.0;
  p.gimbal_damping = 0.0;
  const double rate = 0.2;
  auto run = [&](double scale) {
    p.rotation_scale = scale;
    Stepperd s(p);
    AircraftSampled a{};
    a.omega.x() = rate;
    EXPECT_EQ(s.initialize(a), Status::kOk);
    for (int i = 1; i <= 200; ++i) {
      a.attitude.phi = rate * i * p.h;
      EXPECT_EQ(s.step(a), Status::kOk);
    }
    return s.state().attitude.phi;
  };
  EXPECT_NEAR(run(0.4), 0.4 * rate * 2.0, 1e-9);
  EXPECT_NEAR(run(1.0), rate * 2.0, 1e-9);
}

// The tilt coordination of item 28 against its closed form: a level aircraft with a
// sustained forward acceleration a (α_A = (a, 0, −g)), the cab starting level, the law
// above with ε_λ = 2 and κ = 0.8: the cab's pitch settles at the tilt where
// gravity gives κ·a, θ_tc = asin(κa/g), as θ_tc (1 − e^{−t/τ}) with the same τ (3.5 s).
TEST(Stepper, TiltCoordinationSettlesAtTheTiltOfTheSpecificForce) {
  Parameters p = attitude_washout_law();
  p.attitude_weight = 2.0;
  p.tilt_coordination = 0.8;
  const double accel = 5.0, a = p.omega_floor_sq / p.k * p.attitude_weight;
  const double tau = (1 + a * p.T * p.T / 2) / (a * p.T);
  const double theta_tc = std::asin(p.tilt_coordination * accel / p.g);
  AircraftSampled pushed{};
  pushed.accel.x() = accel;
  Stepperd s(p);
  ASSERT_EQ(s.initialize(pushed), Status::kOk);
  for (int i = 1; i <= 1500; ++i) {
    ASSERT_EQ(s.step(pushed), Status::kOk);
    if (i % 150 != 0) continue;
    const double t = i * p.h, expected = theta_tc * (1 - std::exp(-t / tau));
    EXPECT_NEAR(s.state().attitude.theta, expected, 0.01 * theta_tc) << "t " << t;
    EXPECT_NEAR(s.state().attitude.phi, 0.0, 1e-12) << "t " << t;
  }
}

// The tilt coordination's low-pass (docs/errata.md item 28(f)) against its closed form: the
// aircraft of the test above at rest until t = 0 and then pushed, so the target's specific
// force rises as 1 − e^{−t/τ_f}, τ_f = tilt_force_time = 1 s, and the pitch, the lag τ of
// that, as θ_tc (1 − (τ e^{−t/τ} − τ_f e^{−t/τ_f})/(τ − τ_f)) (1 % of θ_tc over 15 s; asin
// is linear to 0.3 % here).  Unfiltered it would be θ_tc (1 − e^{−t/τ}): 0.25 θ_tc at 1 s
// against 0.10 θ_tc, and the cab's rate would jump at t = 0.
TEST(Stepper, TiltCoordinationLowPassesItsTarget) {
  Parameters p = attitude_washout_law();
  p.attitude_weight = 2.0;
  p.tilt_coordination = 0.8;
  p.tilt_force_time = p.T / 2;
  const double accel = 5.0, a = p.omega_floor_sq / p.k * p.attitude_weight;
  const double tau = (1 + a * p.T * p.T / 2) / (a * p.T), tau_f = p.T / 2;
  const double theta_tc = std::asin(p.tilt_coordination * accel / p.g);
  AircraftSampled pushed{};
  Stepperd s(p);
  ASSERT_EQ(s.initialize(pushed), Status::kOk);
  pushed.accel.x() = accel;
  for (int i = 1; i <= 1500; ++i) {
    ASSERT_EQ(s.step(pushed), Status::kOk);
    if (i % 50 != 0) continue;
    const double t = i * p.h;
    const double expected =
        theta_tc * (1 - (tau * std::exp(-t / tau) - tau_f * std::exp(-t / tau_f)) / (tau - tau_f));
    EXPECT_NEAR(s.state().attitude.theta, expected, 0.01 * theta_tc) << "t " << t;
    EXPECT_NEAR(s.state().tilt_force.x(), accel * (1 - std::exp(-t / tau_f)), 0.01 * accel)
        << "t " << t;
  }
}

// The bound on the attitude excursion's rate (docs/errata.md item 28(e)) against its
// closed form: the tilt coordination's level aircraft of the test above, the weight 4
// (a = 0.4) and the rate bounded to r = 0.5 °/s.  The free law's rate at the rate r,
// a(T(θ_tc − θ) − (T²/2)r), is above r while θ < 0.105 rad, so for these 5 s the cab's pitch rises
// as the ramp r·t and its roll stays 0 (10⁻⁷: γ's term, of order ε, is not bounded).  Without the
// bound it is past twice the ramp's end by then (its τ is 2.25 s).
TEST(Stepper, AttitudeRateMaxRampsTheTiltAtItsBound) {
  Parameters p = attitude_washout_law();
  p.attitude_weight = 4.0;
  p.tilt_coordination = 0.8;
  const double accel = 5.0, r = 0.5 * M_PI / 180, duration = 5.0;
  AircraftSampled pushed{};
  pushed.accel.x() = accel;
  for (const double bound : {r, 0.0}) {
    p.attitude_rate_max = bound;
    Stepperd s(p);
    ASSERT_EQ(s.initialize(pushed), Status::kOk);
    for (int i = 1; i * p.h <= duration + 1e-9; ++i) {
      ASSERT_EQ(s.step(pushed), Status::kOk);
      if (bound > 0) {
        EXPECT_NEAR(s.state().attitude.theta, r * i * p.h, 1e-7) << "t " << i * p.h;
        EXPECT_NEAR(s.state().attitude.phi, 0.0, 1e-12) << "t " << i * p.h;
      }
    }
    if (bound == 0) {
      EXPECT_GT(s.state().attitude.theta, 2 * r * duration);
    }
  }
}

}  // namespace
}  // namespace washout
