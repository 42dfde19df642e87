// BatchStepper (batch.hpp): each lane against a Stepper<double> of its own parameters on
// its own recorded flight, field by field, for 2, 4 and 8 lanes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>
#include <washout/batch.hpp>
#include <washout/presets.hpp>

#include "flights.hpp"

namespace washout {
namespace {

// Every one of the 48 scalars of two outputs within kTolerance of each other, relative to
// the larger of |stepper| and 1 (the units' scale: ft, ft/s, rad, ft/s²).  Not to the bit:
// Eigen sums the three terms of a dot product as (x0 + x1) + x2 for double (its packet
// path) and as x0 + (x1 + x2) for any other scalar, Lanes included.
constexpr double kTolerance = 1e-9;
double worst_seen = 0.0;
void expect_same(const StepOutputd& batch, const StepOutputd& scalar, int lane, std::size_t k) {
  const auto* a = reinterpret_cast<const double*>(&batch);
  const auto* b = reinterpret_cast<const double*>(&scalar);
  for (std::size_t j = 0; j < sizeof(StepOutputd) / sizeof(double); ++j) {
    const double error = std::abs(a[j] - b[j]) / std::max(1.0, std::abs(b[j]));
    worst_seen = std::max(worst_seen, error);
    if (!(error <= kTolerance)) {
      ADD_FAILURE() << "lane " << lane << ", step " << k << ", scalar " << j << ": batch " << a[j]
                    << ", stepper " << b[j];
      return;
    }
  }
}

template <class Lanes>
class Batch : public ::testing::Test {};
template <int N>
struct Width {
  static constexpr int kLanes = N;
};
using Widths = ::testing::Types<Width<2>, Width<4>, Width<8>>;
TYPED_TEST_SUITE(Batch, Widths, );  // the empty name generator: the default

// Lane i flies recorded flight i (mod the flights) with preset `presets[i mod size]` at the
// flight's own step, so the lanes differ in every value and in their lengths; a lane whose
// flight has ended is left out of `which` and must stay as it was.
template <int N, std::size_t M>
void run_against_steppers(const std::array<Preset, M>& presets, int offset,
                          std::size_t steps = std::numeric_limits<std::size_t>::max(),
                          void (*tweak)(Parameters&, int lane) = nullptr) {
  const std::vector<test::Flight> flights = test::recorded_flights();
  ASSERT_GE(flights.size(), 3U);
  std::array<Parameters, N> params;
  std::vector<const test::Flight*> flight(N);
  std::vector<Stepperd> scalar;
  for (int i = 0; i < N; ++i) {
    flight[i] = &flights[(i + offset) % flights.size()];
    params[i] = presets[(i + offset) % M].parameters(flight[i]->h);
    if (tweak != nullptr) tweak(params[i], i);
    scalar.emplace_back(params[i]);
  }
  BatchStepper<N> batch(params);
  typename BatchStepper<N>::Samples s{};
  LaneMask<N> which = LaneMask<N>::none();
  for (int i = 0; i < N; ++i) {
    s[i] = flight[i]->samples[0];
    which.set(i, true);
    ASSERT_EQ(scalar[i].initialize(s[i]), Status::kOk);
  }
  for (Status st : batch.initialize(s, which)) ASSERT_EQ(st, Status::kOk);
  std::size_t longest = 0;
  for (const auto* f : flight) longest = std::max(longest, f->samples.size());
  longest = std::min(longest, steps);
  for (std::size_t k = 1; k < longest; ++k) {
    for (int i = 0; i < N; ++i) {
      const bool on = k < flight[i]->samples.size();
      which.set(i, on);
      if (on) s[i] = flight[i]->samples[k];
    }
    const auto status = batch.step(s, which);
    for (int i = 0; i < N; ++i) {
      if (which[i]) {
        ASSERT_EQ(status[i], scalar[i].step(s[i]));
      } else {
        ASSERT_EQ(status[i], Status::kOk);
      }
      expect_same(batch.output(i), scalar[i].output(), i, k);
      if (::testing::Test::HasFailure()) return;
    }
  }
}

TYPED_TEST(Batch, EveryLaneIsItsStepperWithTheStabilisedPresets) {
  run_against_steppers<TypeParam::kLanes>(kStablePresets, 0);
  std::printf("largest relative difference: %.3g\n", worst_seen);
}

TYPED_TEST(Batch, EveryLaneIsItsStepperWithItem28sTilt) {
  // docs/errata.md item 28 on every lane, its values differing: the attitude in the index
  // with its tilt coordination, its own horizon, the bound on its rate and the low-pass on
  // its target.
  run_against_steppers<TypeParam::kLanes>(kStablePresets, 0, 3000, [](Parameters& p, int i) {
    p.omega_floor_sq = 0.1;
    p.attitude_weight = 100.0 + 50 * i;
    p.tilt_coordination = 1.0;
    p.attitude_horizon = 0.25 + 0.05 * i;
    p.rotation_scale = 0.3;
    p.attitude_rate_max = (2.0 + i) * M_PI / 180;
    p.tilt_force_time = 0.2 + 0.1 * i;
  });
}

TYPED_TEST(Batch, EveryLaneIsItsStepperWithTheReportsPresets) {
  // From offset 9: K_β = 0 and K_β ≠ 0 side by side (per-lane shrink factors).  The
  // report's law has an unstable residual-tilt loop (docs/errata.md item 24), in which
  // rounding differences grow: compared over its first 1000 steps, not whole flights.
  run_against_steppers<TypeParam::kLanes>(kPresets, 9, 1000);
}

template <int N>
std::array<Parameters, N> every_lane(const Parameters& p) {
  std::array<Parameters, N> a;
  a.fill(p);
  return a;
}

TYPED_TEST(Batch, RefusedLanesAreUnchangedAndTheOthersGoOn) {
  constexpr int N = TypeParam::kLanes;
  const test::Flight f = test::recorded_flight("landing.csv");
  const auto params = every_lane<N>(kStablePresets[7].parameters(f.h));
  BatchStepper<N> batch(params);
  Stepperd scalar(params[0]);
  typename BatchStepper<N>::Samples s{};
  s.fill(f.samples[0]);
  const LaneMask<N> all = LaneMask<N>::all();
  // Lane 1 is not initialised: it refuses to step.
  LaneMask<N> first = all;
  first.set(1, false);
  for (Status st : batch.initialize(s, first)) ASSERT_EQ(st, Status::kOk);
  ASSERT_EQ(scalar.initialize(s[0]), Status::kOk);
  EXPECT_FALSE(batch.initialized(1));
  s.fill(f.samples[1]);
  s[0].omega.y() = std::numeric_limits<double>::quiet_NaN();  // lane 0: a bad sample
  const StepOutputd before = batch.output(0);
  const auto status = batch.step(s, all);
  EXPECT_EQ(status[0], Status::kNonFiniteSample);
  EXPECT_EQ(status[1], Status::kNotInitialized);
  ASSERT_EQ(scalar.step(s[N - 1]), Status::kOk);
  expect_same(batch.output(0), before, 0, 1);
  for (int i = 2; i < N; ++i) {
    EXPECT_EQ(status[i], Status::kOk);
    expect_same(batch.output(i), scalar.output(), i, 1);
  }
  // An overflow is refused in its lane alone (lane 0, which refused its last sample and
  // steps on from where it was).
  s.fill(f.samples[2]);
  s[0].accel.x() = 1e300;
  const auto overflow = batch.step(s, all);
  EXPECT_EQ(overflow[0], Status::kNonFiniteResult);
  expect_same(batch.output(0), before, 0, 2);
  ASSERT_EQ(scalar.step(s[N - 1]), Status::kOk);
  for (int i = 2; i < N; ++i) expect_same(batch.output(i), scalar.output(), i, 2);
}

TYPED_TEST(Batch, ContinueFromIsTheSteppersForItsLaneAlone) {
  constexpr int N = TypeParam::kLanes;
  const test::Flight f = test::recorded_flight("pullup.csv");
  const auto params = every_lane<N>(kStablePresets[8].parameters(f.h));
  BatchStepper<N> batch(params);
  Stepperd moved(params[0]), kept(params[0]);
  typename BatchStepper<N>::Samples s{};
  const LaneMask<N> all = LaneMask<N>::all();
  s.fill(f.samples[0]);
  (void)batch.initialize(s, all);
  ASSERT_EQ(moved.initialize(s[0]), Status::kOk);
  ASSERT_EQ(kept.initialize(s[0]), Status::kOk);
  for (std::size_t k = 1; k < 200; ++k) {
    s.fill(f.samples[k]);
    (void)batch.step(s, all);
    ASSERT_EQ(moved.step(s[0]), Status::kOk);
    ASSERT_EQ(kept.step(s[0]), Status::kOk);
    if (k == 100) {
      const Vector3d r(0.5, -0.25, 0.125), v(0.1, 0.2, -0.3);
      const GimbalAnglesd a{0.01, -0.02, 0.03};
      batch.continue_from(N - 1, r, v, a);
      moved.continue_from(r, v, a);
    }
  }
  expect_same(batch.output(N - 1), moved.output(), N - 1, 199);
  for (int i = 0; i + 1 < N; ++i) expect_same(batch.output(i), kept.output(), i, 199);
}

TEST(BatchRefuses, LanesThatDoNotShareTheLawsTerms) {
  std::array<Parameters, 2> p{kStablePresets[0].parameters(), kStablePresets[1].parameters()};
  EXPECT_NO_THROW(BatchStepper<2>{p});
  p[1].tilt_rate_max = 0.0;
  try {
    BatchStepper<2> b(p);
    ADD_FAILURE() << "mixed terms accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lane 1: tilt_rate_max"), std::string::npos) << e.what();
  }
  p[1] = kStablePresets[1].parameters();
  p[1].mode = Mode::kListing;
  EXPECT_THROW(BatchStepper<2>{p}, std::invalid_argument);
  p[1] = kStablePresets[1].parameters();
  p[1].heading_reference = HeadingReference::kInitial;
  EXPECT_THROW(BatchStepper<2>{p}, std::invalid_argument);
  p[1] = kStablePresets[1].parameters();
  p[1].T = -1.0;  // each lane validated
  EXPECT_THROW(BatchStepper<2>{p}, std::invalid_argument);
}

}  // namespace
}  // namespace washout

namespace washout::replay {
namespace {

// Frames of a recorded flight in the replay format (the first `n` rows).
std::vector<Frame> frames_of(const std::string& name, std::size_t n) {
  std::vector<Frame> f = load_frames(std::string(WASHOUT_DATA_DIR) + "/" + name, std::nullopt);
  if (f.size() > n) f.resize(n);
  return f;
}

void expect_near(double batch, double scalar, const std::string& what) {
  if (batch == scalar) return;  // ±inf: a gantry's leg extremes
  EXPECT_LE(std::abs(batch - scalar), 1e-9 * std::max(1.0, std::abs(scalar)))
      << what << ": replay_many " << batch << ", replay " << scalar;
}

// replay_many against replay, job by job: the stabilised presets on the three tasks (in
// batches, of different lengths), one of them on the other machine (its own limit stage in
// a batch), a listing-mode job and a classical one (alone), a job whose frames hold a NaN
// (refused mid-flight: the same error), on the gantry and the hexapod.
TEST(ReplayMany, EachJobIsItsReplay) {
  const std::vector<std::vector<Frame>> flights = {frames_of("tracking.csv", 1500),
                                                   frames_of("landing.csv", 2000),
                                                   frames_of("pullup.csv", 900)};
  std::vector<Frame> broken = flights[1];
  broken[700].sample.accel.y() = std::numeric_limits<double>::quiet_NaN();
  for (const Machine& machine : {report_gantry(), hexapod_generic()}) {
    const Machine other =
        machine.kind == MachineKind::kGantry ? hexapod_generic() : report_gantry();
    auto on = [&](const Parameters& p) { return MotionSystem::quasi_optimum(p, machine); };
    std::vector<ReplayJob> jobs;
    for (std::size_t k = 0; k < kStablePresets.size(); ++k)
      jobs.push_back({&flights[k % 3], on(kStablePresets[k].parameters(0.05))});
    jobs[3].system.machine = other;
    Parameters listing = kPresets[16].parameters(0.05);
    listing.mode = Mode::kListing;
    jobs.push_back({&flights[1], on(listing)});
    ClassicalParameters classical;
    classical.h = 0.05;
    jobs.push_back({&flights[2], MotionSystem::classical(classical, listing, machine)});
    jobs.push_back({&broken, on(kStablePresets[5].parameters(0.05))});
    Parameters invalid = kStablePresets[2].parameters(0.05);
    invalid.T = -1.0;  // refused alone: the batch it would have joined steps on
    jobs.insert(jobs.begin() + 1, {&flights[0], on(invalid)});
    const std::vector<ReplayOutcome> many = replay_many(jobs, 2);
    ASSERT_EQ(many.size(), jobs.size());
    for (std::size_t j = 0; j < jobs.size(); ++j) {
      SCOPED_TRACE(machine.name + ", job " + std::to_string(j));
      std::string error;
      Summary one;
      try {
        one = replay(*jobs[j].frames, jobs[j].system);
      } catch (const std::exception& e) {
        error = e.what();
      }
      EXPECT_EQ(many[j].error, error);
      if (!error.empty()) continue;
      const Summary& s = many[j].summary;
      EXPECT_EQ(s.rows, one.rows);
      EXPECT_EQ(s.limited_rows, one.limited_rows);
      // A false cue is a sign: a cab cue at zero may flip it by rounding.
      EXPECT_LE((s.false_beta - one.false_beta).cwiseAbs().maxCoeff(), 1);
      EXPECT_LE((s.false_omega - one.false_omega).cwiseAbs().maxCoeff(), 1);
      expect_near(s.S, one.S, "S");
      expect_near(s.perceived.total, one.perceived.total, "E");
      expect_near(s.perceived_fixed.total, one.perceived_fixed.total, "E_fixed");
      for (int i = 0; i < 3; ++i) {
        expect_near(s.peak[i], one.peak[i], "peak");
        expect_near(s.rms_beta[i], one.rms_beta[i], "rms_beta");
        expect_near(s.rms_omega[i], one.rms_omega[i], "rms_omega");
      }
      expect_near(s.leg_min, one.leg_min, "leg_min");
      expect_near(s.leg_max, one.leg_max, "leg_max");
    }
    EXPECT_FALSE(many.back().error.empty());  // the NaN was refused
    // Every width gives the same results, to the bit (the same operations in every lane),
    // and one at a time (lanes = 1) is replay itself.
    for (int lanes : {2, 4, 8}) {
      const std::vector<ReplayOutcome> again = replay_many(jobs, 1, lanes);
      for (std::size_t j = 0; j < jobs.size(); ++j) {
        EXPECT_EQ(again[j].error, many[j].error);
        EXPECT_EQ(again[j].summary.perceived.total, many[j].summary.perceived.total)
            << lanes << " lanes, job " << j;
        EXPECT_EQ(again[j].summary.S, many[j].summary.S) << lanes << " lanes, job " << j;
        EXPECT_EQ(again[j].summary.peak, many[j].summary.peak) << lanes << " lanes, job " << j;
      }
    }
    const std::vector<ReplayOutcome> alone = replay_many(jobs, 2, 1);
    for (std::size_t j = 0; j < jobs.size(); ++j) {
      EXPECT_EQ(alone[j].error, many[j].error) << "job " << j;
      if (!alone[j].error.empty()) continue;
      const Summary one = replay(*jobs[j].frames, jobs[j].system);
      EXPECT_EQ(alone[j].summary.perceived.total, one.perceived.total) << "job " << j;
      EXPECT_EQ(alone[j].summary.S, one.S) << "job " << j;
    }
  }
}

}  // namespace
}  // namespace washout::replay
