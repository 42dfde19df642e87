// The offline optimum (src/judges/optimum): its gradient against finite differences, its
// trajectory played through the pipeline (inside the machine's limits from the poses
// alone, scored as the optimiser scored it), and no washout beating it on the first
// seconds of the tasks and the real flights (the whole flights: optimum_long_test.cpp).

#include "optimum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "judge.hpp"
#include "machine_checks.hpp"
#include "parallel.hpp"

namespace washout::optimum {
namespace {

std::vector<replay::Frame> flight(const std::string& name, double* h) {
  return replay::load_frames(std::string(WASHOUT_DATA_DIR) + "/" + name, std::nullopt, h);
}

class OptimumOn : public ::testing::TestWithParam<Machine> {};

// J(z) = E² + ρ·penalty against central differences, at a point that violates every
// kind of limit (and, on the hexapod, comes near the singular poses).
TEST_P(OptimumOn, GradientIsTheFiniteDifference) {
  double h = 0;
  std::vector<replay::Frame> frames = flight("pullup.csv", &h);
  frames.resize(200);
  Problem p(frames, h, 32.174, GetParam(), 0.1, 0.02);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  std::vector<double> z(p.variables());
  for (double& x : z) x = u(rng);
  std::vector<double> grad(z.size());
  const double J = p.evaluate(z.data(), grad.data(), 10.0);
  ASSERT_GT(p.violation(), 0.1);  // the penalty acts
  const double scale = *std::max_element(
      grad.begin(), grad.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  std::uniform_int_distribution<std::size_t> pick(0, z.size() - 1);
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t i = pick(rng);
    const double step = 1e-6;
    std::vector<double> up = z, down = z;
    up[i] += step;
    down[i] -= step;
    const double fd =
        (p.evaluate(up.data(), nullptr, 10.0) - p.evaluate(down.data(), nullptr, 10.0)) /
        (2 * step);
    EXPECT_NEAR(grad[i], fd, 1e-5 * std::abs(scale) + 1e-6 * std::abs(J)) << "variable " << i;
  }
}

// The trajectory solve returns, played through the pipeline with the machine: the limit
// stage never acts, every actuator is inside its travel, velocity and acceleration by
// the poses alone, the replay's referee gives the optimiser's E, and it beats no motion.
TEST_P(OptimumOn, TrajectoryIsInsideAndScoredAsTheReplay) {
  const Machine& m = GetParam();
  double h = 0;
  const std::vector<replay::Frame> frames = flight("tracking.csv", &h);
  Options o;
  o.max_evaluations = 1500;
  const Result r = solve(frames, h, 32.174, m, o);
  EXPECT_LE(r.violation, 0.0);
  replay::Session session(
      app::MotionSystem::playback(PlaybackLaw(r.law, h, 32.174), Parameters{}, m));
  std::vector<Vector6d> actuators;
  for (const replay::Frame& f : frames) {
    session.frame(f);
    actuators.push_back(test::actuators_of(m, session.command().reference));
  }
  const replay::Summary s = session.summary();
  EXPECT_EQ(s.limited_rows, 0u);
  EXPECT_NEAR(s.perceived.total, r.total, 1e-9 * r.total);
  EXPECT_NEAR(s.perceived_fixed.total, r.fixed, 1e-12 * r.fixed);
  EXPECT_LT(r.total, 0.7 * r.fixed);
  const test::MachineLimits l = test::limits_of(m);
  actuators.insert(actuators.begin(), test::actuators_of(m, Pose{}));  // from neutral
  test::expect_within(actuators, l.lo, l.hi, l.v_max, l.a_max, h);
}

// A warm start fitted to a washout's poses sent, with a knot at every row, sends those
// poses again: the problem's E there is, under every referee of the family, the washout's
// E by its own session replayed under that referee (referee.hpp's cue_error, sample by
// sample, against the objective's vectorised form).  Every contestant, on the first 20 s
// of the pull-up.
TEST_P(OptimumOn, WarmStartSendsTheWashoutsPoses) {
  const Machine& m = GetParam();
  double h = 0;
  std::vector<replay::Frame> frames = flight("pullup.csv", &h);
  frames.resize(std::min(frames.size(), static_cast<std::size_t>(std::lround(20.0 / h))));
  Problem p(frames, h, Parameters{}.g, m, h, 0.02);  // the judge's g, the contestants'
  for (const judge::Contestant& c :
       judge::contestants(judge::report_preset_for("pullup.csv"), WASHOUT_DATA_DIR, m)) {
    replay::Session s = judge::session(c, h, m);
    std::vector<Pose> sent;
    const replay::Summary sum = judge::play(s, frames, nullptr, &sent);
    const std::vector<double> z = p.warm_start(sent);
    (void)p.evaluate(z.data(), nullptr, 1.0);
    EXPECT_NEAR(p.total(), sum.perceived.total, 1e-6 * sum.perceived.total)
        << c.name << " on " << m.name;
    const std::vector<RefereeTotal> totals = p.referee_totals();
    ASSERT_EQ(totals.size(), app::referees().size());
    for (const RefereeTotal& t : totals) {
      app::MotionSystem system = judge::motion_system(c, h, m);
      system.referee = app::find_referee(t.name);
      replay::Session again(system);
      const replay::Summary under = judge::play(again, frames);
      EXPECT_NEAR(t.total, under.perceived.total, 1e-6 * under.perceived.total)
          << c.name << " on " << m.name << " under " << t.name;
      EXPECT_NEAR(t.fixed, under.perceived_fixed.total, 1e-12 * under.perceived_fixed.total)
          << t.name;
    }
  }
  EXPECT_THROW((void)p.warm_start({}), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Machines, OptimumOn, ::testing::Values(report_gantry(), hexapod_generic()),
                         test::machine_test_name);

TEST(Optimum, RefusesWhatItCannotSolve) {
  double h = 0;
  std::vector<replay::Frame> frames = flight("tracking.csv", &h);
  EXPECT_THROW(Problem(frames, h, 32.174, report_gantry(), h / 2, 0.02), std::invalid_argument);
  EXPECT_THROW(Problem(frames, h, 32.174, report_gantry(), 0.1, 0.6), std::invalid_argument);
  frames.resize(1);
  EXPECT_THROW(Problem(frames, h, 32.174, report_gantry(), 0.1, 0.02), std::invalid_argument);
}

// The long sweep's sibling (optimum_long_test.cpp: the whole of every flight): the same
// on the first 9 s of every flight of data/ (3 s after the engage window), on either
// machine, from neutral.
TEST(Optimum, NoWashoutBeatsItOnTheFirstSecondsOfEveryFlight) {
  const std::vector<std::string> files = judge::flights(WASHOUT_DATA_DIR);
  ASSERT_EQ(files.size(), 9u);  // three tasks, five JSBSim flights, one FlightGear flight
  struct Case {
    tune::Flight f;
    Machine m;
  };
  std::vector<Case> cases;
  for (const std::string& file : files) {
    tune::Flight f = judge::load_flight(WASHOUT_DATA_DIR, file);
    f.frames.resize(std::min(f.frames.size(), static_cast<std::size_t>(std::lround(9.0 / f.h))));
    for (const Machine& m : {report_gantry(), hexapod_generic()}) cases.push_back({f, m});
  }
  std::vector<judge::Verdict> verdicts(cases.size());
  app::parallel_for(cases.size(), 0, [&](std::size_t i) {
    verdicts[i] = judge::judge(cases[i].f, cases[i].m, WASHOUT_DATA_DIR);
  });
  for (const judge::Verdict& v : verdicts) {
    EXPECT_LE(v.optimum.violation, 0.0) << v.flight << " on " << v.machine;
    EXPECT_EQ(v.optimum_limited_rows, 0u) << v.flight << " on " << v.machine;
    // Better than a still cab where it feels anything (JSBSim's level flights from 6 to 9 s
    // are below every threshold: both 0).
    if (v.E_fixed > 0) {
      EXPECT_LT(v.E_opt, v.E_fixed) << v.flight << " on " << v.machine;
    } else {
      EXPECT_EQ(v.E_opt, 0.0) << v.flight << " on " << v.machine;
    }
    // Scouted from neutral and from every contestant's poses sent.
    EXPECT_EQ(v.optimum.scouted.size(), v.scores.size() + 1) << v.flight << " on " << v.machine;
    // Where a washout is perfect (E = 0), the optimiser stops within its tolerance of 0.
    for (const judge::Score& s : v.scores)
      EXPECT_GE(s.E, v.E_opt - 1e-6)
          << s.name << " beats the optimum on " << v.flight << ", " << v.machine;
    // Under every referee of the family (it minimises their worst): no washout and not
    // the still cab (ratio 1) is better.
    for (std::size_t r = 0; r < v.referees.size(); ++r) {
      EXPECT_LE(v.ratios[r][0], 1.0) << v.referees[r] << ": " << v.flight << ", " << v.machine;
      for (std::size_t i = 1; i < v.ratios[r].size(); ++i)
        EXPECT_GE(v.ratios[r][i], v.ratios[r][0] - 1e-6)
            << v.scores[i - 1].name << " beats the optimum under " << v.referees[r] << " on "
            << v.flight << ", " << v.machine;
    }
  }
}

}  // namespace
}  // namespace washout::optimum

namespace washout::judge {
namespace {

// Kendall's τ against hand-counted cases.
TEST(Judge, KendallTauCountsPairs) {
  EXPECT_EQ(kendall_tau({1, 2, 3}, {10, 20, 30}), 1.0);
  EXPECT_EQ(kendall_tau({1, 2, 3}, {3, 2, 1}), -1.0);
  EXPECT_DOUBLE_EQ(kendall_tau({1, 2, 3, 4}, {1, 3, 2, 4}), 4.0 / 6.0);  // one pair of six swapped
  EXPECT_THROW((void)kendall_tau({1, 2}, {1, 2, 3}), std::invalid_argument);
  EXPECT_THROW((void)kendall_tau({1}, {1}), std::invalid_argument);
}

// A verdict's E/E_fixed under every referee of the family (the sensitivity table's) is
// exactly each contestant's own session, and the optimum's playback, played over the flight
// under that referee; the Benson member's thresholds are theirs and its ratios differ.  The
// turbulence's first 6 s: felt from its first second, after the engage window too.
TEST(Judge, RatiosUnderEveryRefereeAreTheSessions) {
  tune::Flight f = load_flight(WASHOUT_DATA_DIR, "jsbsim/turbulence.jsbsim.csv");
  f.frames.resize(std::min(f.frames.size(), static_cast<std::size_t>(std::lround(6.0 / f.h))));
  const Machine m = hexapod_generic();
  optimum::Options o;
  o.max_evaluations = 60;
  o.scout_evaluations = 10;
  const Verdict v = judge(f, m, WASHOUT_DATA_DIR, o);
  const std::vector<Contestant> cs = contestants(report_preset_for(f.name), WASHOUT_DATA_DIR, m);
  ASSERT_EQ(v.referees.size(), app::referees().size());
  const double g = Parameters{}.g;
  for (std::size_t r = 0; r < v.referees.size(); ++r) {
    const app::RefereeChoice& referee = app::find_referee(v.referees[r]);
    ASSERT_EQ(v.ratios[r].size(), cs.size() + 1);
    for (std::size_t i = 0; i <= cs.size(); ++i) {
      app::MotionSystem system =
          i == 0 ? app::MotionSystem::playback(PlaybackLaw(v.optimum.law, f.h, g), Parameters{}, m)
                 : motion_system(cs[i - 1], f.h, m);
      system.referee = referee;
      const replay::Summary sum = replay::replay(f.frames, system);
      ASSERT_GT(sum.perceived_fixed.total, optimum::PerceptualObjective::kImperceptible);
      EXPECT_EQ(v.ratios[r][i], sum.perceived.total / sum.perceived_fixed.total)
          << v.referees[r] << ", column " << i;
    }
  }
  EXPECT_EQ(app::find_referee("jnd-benson").model.force_threshold, kBensonSpecificForceThreshold);
  EXPECT_NE(v.ratios[3], v.ratios[0]);
  // The gain curve at s = 1 is the contestant's own E/E_fixed: the poses it sent, scored as
  // `washout score` scores poses, against its session's referee (two constructions).
  ASSERT_EQ(v.gain.size(), v.referees.size());
  ASSERT_EQ(kGainScales.back(), 1.0);
  for (std::size_t r = 0; r < v.referees.size(); ++r) {
    ASSERT_EQ(v.gain[r].size(), cs.size());
    for (std::size_t c = 0; c < cs.size(); ++c)
      EXPECT_NEAR(v.gain[r][c].back(), v.ratios[r][c + 1], 1e-9 * v.ratios[r][c + 1])
          << v.referees[r] << ", " << cs[c].name;
  }
}

// The tuned preset files (tuned_preset_file: the README's recommended quasi-optimum and the
// tuned classical), each on its machine, on every committed flight through the front
// ends' Session (contestants 2 and 4): every actuator inside the machine's travel, rates
// and accelerations; the limit stage acting on fewer than 5 % of the rows; and, the
// aircraft then held level and at rest for 60 s (at the flight's last heading), the cab
// home by the law alone: within 5 % of each axis's half travel (a leg's half stroke) of
// neutral; and no actuator's acceleration reversing on half the steps or more: a limit
// cycle at the step frequency reverses on all of them (the explicit rate term of errata
// item 28(a) did, inside the limits), a white-noise rate on two thirds, and the aircraft's
// own body rates in the turbulence flight on 5-24 %.  (A leaking γ loop with the trim
// return can come to rest a little off neutral, at a fixed point of the two: hence 5 %.)
TEST(Judge, TunedPresetsStayInsideAndComeHome) {
  for (const Machine& m : {report_gantry(), hexapod_generic()}) {
    const test::MachineLimits l = test::limits_of(m);
    for (const std::string& file : flights(WASHOUT_DATA_DIR)) {
      const tune::Flight f = load_flight(WASHOUT_DATA_DIR, file);
      const std::vector<Contestant> cs = contestants(report_preset_for(file), WASHOUT_DATA_DIR, m);
      for (const std::size_t k : {std::size_t{2}, std::size_t{4}}) {
        SCOPED_TRACE(cs[k].name + " on " + file + ", " + m.name);
        replay::Session s = session(cs[k], f.h, m);
        std::vector<Vector6d> actuators = {test::actuators_of(m, Pose{})};
        for (const replay::Frame& fr : f.frames) {
          s.frame(fr);
          actuators.push_back(test::actuators_of(m, s.command().reference));
        }
        const replay::Summary sum = s.summary();
        EXPECT_LT(sum.limited_fraction(), 0.05);
        replay::Frame rest = f.frames.back();
        rest.sample = AircraftSampled{};
        rest.sample.attitude.psi = f.frames.back().sample.attitude.psi;
        const auto steps = static_cast<long>(std::lround(60.0 / f.h));
        for (long i = 0; i < steps; ++i) {
          rest.t += f.h;
          s.frame(rest);
          actuators.push_back(test::actuators_of(m, s.command().reference));
        }
        test::expect_within(actuators, l.lo, l.hi, l.v_max, l.a_max, f.h);
        for (int i = 0; i < 6; ++i)
          EXPECT_LT(test::acceleration_reversals(actuators, i, l.a_max[i], f.h), 0.5)
              << "actuator " << i;
        const Vector6d off = actuators.back() - actuators.front();
        for (int i = 0; i < 6; ++i)
          EXPECT_LE(std::abs(off[i]), 0.05 * (l.hi[i] - l.lo[i]) / 2) << "actuator " << i;
      }
    }
  }
}

}  // namespace
}  // namespace washout::judge
