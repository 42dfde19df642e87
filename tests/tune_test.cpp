// Tuning against the referee (src/judges/tune): the optimiser against a direct scan of the same
// objective, never worse than its start, and the preset file it writes read back.

#include "tune.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "parallel.hpp"
#include "preset_file.hpp"

namespace washout::tune {
namespace {

std::vector<Flight> task_flights() {
  std::vector<Flight> flights;
  for (const char* task : {"landing", "pullup"}) {
    Flight f{task, {}, 0};
    f.frames = replay::load_frames(std::string(WASHOUT_DATA_DIR) + "/" + task + ".csv",
                                   std::nullopt, &f.h);
    flights.push_back(std::move(f));
  }
  return flights;
}

// The laws the tests tune from: landing-case2-stable's index and the classical's defaults,
// at the tasks' step.
app::Laws task_laws() {
  app::Laws base;
  base.quasi = find_preset("landing-case2-stable")->parameters(0.05);
  base.classical.h = 0.05;
  return base;
}

// One knob, the classical washout's scale: BOBYQA's answer is at least as good as the
// best of a 101-point scan of the same objective, the geometric mean of E/E_fixed times
// the limit stage's cost (tune.hpp), to the scan's resolution.
TEST(Tune, OneKnobMatchesADirectScan) {
  const auto flights = task_flights();
  const Machine m = report_gantry();
  const app::Laws base = task_laws();
  const std::vector<Knob> knobs = {{"classical_scale", 0.1, 1.0, false}};
  Options o;
  o.evaluations = 60;
  const Result r = tune(app::Algorithm::kClassical, base, knobs, flights, m, o);
  // The scan sets the scale directly (not through the table): every axis's; each flight
  // replayed on its own (not through replay_many).
  auto E = [&](double scale) {
    double sum = 0, excess = 0;
    for (const Flight& f : flights) {
      ClassicalParameters c = base.classical;
      c.scale.setConstant(scale);
      c.h = f.h;
      Parameters index = base.quasi;
      index.h = f.h;
      const replay::Summary s = replay::replay(f.frames, app::MotionSystem::classical(c, index, m));
      sum += std::log(s.perceived.total / s.perceived_fixed.total);
      excess += std::max(0.0, s.limited_fraction() - 0.02);
    }
    return std::exp(sum / static_cast<double>(flights.size())) * (1 + 20 * excess);
  };
  auto scale_at = [](std::size_t i) { return 0.1 + 0.9 * static_cast<double>(i) / 100.0; };
  std::vector<double> scan(101);
  app::parallel_for(scan.size(), 0, [&](std::size_t i) { scan[i] = E(scale_at(i)); });
  const auto lowest = std::min_element(scan.begin(), scan.end());
  const double best = *lowest;
  const double best_scale = scale_at(static_cast<std::size_t>(lowest - scan.begin()));
  std::printf("scan: best E %.5f at scale %.3f; BOBYQA: E %.5f at %.4f after %d evaluations\n",
              best, best_scale, r.E_best, r.values[0], r.evaluations);
  EXPECT_LE(r.E_best, best + 1e-3 * best);
  EXPECT_NEAR(E(r.values[0]), r.E_best, 1e-12);  // the value reported is the point's
  EXPECT_LE(r.E_best, r.E_start);
}

TEST(Tune, NeverWorseThanTheStartAndWithinBounds) {
  const auto flights = task_flights();
  const app::Laws base = task_laws();
  const auto knobs = tune::knobs(app::Algorithm::kQuasiOptimum, base);
  // The quasi-optimum's knobs: eps, T, k, k_beta, k_omega, β²_Amax, d, five stabilisers
  // (tilt_gain_fraction, a stability bound, is not tuned), the three extensions of errata
  // item 28 and the four law limits of either law.
  ASSERT_EQ(knobs.size(), 21U);
  EXPECT_EQ(knobs[0].name, "T");
  EXPECT_NEAR(knobs[1].lo, base.quasi.eps / 100, 1e-15);  // eps: around the base, ÷/× 100
  EXPECT_EQ(knobs[6].name, "d_x");
  EXPECT_EQ(knobs[6].hi, base.quasi.d_x * 4);
  Options o;
  o.evaluations = 25;
  int calls = 0;
  o.progress = [&](int n, double, double) { calls = n; };
  const Result r = tune(app::Algorithm::kQuasiOptimum, base, knobs, flights, report_gantry(), o);
  EXPECT_LE(r.E_best, r.E_start);
  EXPECT_EQ(calls, r.evaluations);
  EXPECT_LE(r.evaluations, 25);
  for (std::size_t i = 0; i < knobs.size(); ++i) {
    EXPECT_GE(r.values[i], knobs[i].lo) << knobs[i].name;
    EXPECT_LE(r.values[i], knobs[i].hi) << knobs[i].name;
  }
}

// Several starts: one run each, the best kept, and the value reported is that point's
// objective, recomputed here.
TEST(Tune, SeveralStartsKeepTheBest) {
  const auto flights = task_flights();
  const Machine m = report_gantry();
  const app::Laws base = task_laws();
  const std::vector<Knob> knobs = {{"classical_scale", 0.1, 1.0, false},
                                   {"classical_hp_omega", 0.2, 5.0, true}};
  Options o;
  o.evaluations = 36;
  o.starts = 3;
  const Result r = tune(app::Algorithm::kClassical, base, knobs, flights, m, o);
  ASSERT_EQ(r.start_best.size(), 3U);
  EXPECT_EQ(r.E_best, *std::min_element(r.start_best.begin(), r.start_best.end()));
  EXPECT_EQ(r.E_best, r.start_best[static_cast<std::size_t>(r.start)]);
  EXPECT_LE(r.E_best, r.E_start);
  EXPECT_LE(r.evaluations, 36);
  EXPECT_NEAR(score(app::Algorithm::kClassical, apply(base, knobs, r.values), flights, m, 0),
              r.E_best, 1e-12);
}

TEST(Tune, PresetFileRoundTripsAndRefusesNonsense) {
  const auto dir = std::filesystem::temp_directory_path() / "washout_tune_test";
  std::filesystem::create_directories(dir);
  app::PresetFile f;
  f.preset = "tracking-case4-stable";
  f.parameters.set("eps", 0.002);
  f.parameters.set("d_y", 7.5);
  f.parameters.set("attitude_return", 12.0);
  f.parameters.set_text("heading", "initial");
  f.tuned_json = "{\"machine\": \"report-gantry\"}";
  const std::string path = (dir / "p.json").string();
  {
    std::ofstream os(path);
    app::write_preset_file(os, f);
  }
  const app::PresetFile g = app::read_preset_file(path);
  EXPECT_EQ(g.preset, f.preset);
  EXPECT_EQ(g.algorithm, app::Algorithm::kQuasiOptimum);
  ASSERT_EQ(g.parameters.numbers.size(), 3U);
  ASSERT_EQ(g.parameters.words.size(), 1U);
  // Under the choices: the file's values, except what an option gave.
  app::Choices c;
  c.set("eps", 0.5);  // an explicit --eps wins
  app::fill_choices(g, c);
  const Parameters p = app::resolve(c, 0.05).quasi;
  const Parameters base = find_preset(g.preset)->parameters(0.05);
  EXPECT_EQ(p.heading_reference, HeadingReference::kInitial);
  EXPECT_EQ(p.eps, 0.5);
  EXPECT_EQ(p.d_y, 7.5);
  EXPECT_EQ(p.d_x, base.d_x);
  EXPECT_EQ(p.attitude_return_time, 12.0);
  EXPECT_EQ(p.T, base.T);
  for (const char* bad :
       {"{\"preset\": \"nope\", \"parameters\": {}}",
        "{\"preset\": \"tracking-case4-stable\", \"parameters\": {\"warp\": 1}}",
        "{\"preset\": \"tracking-case4-stable\", \"parameters\": {\"eps\": \"x\"}}",
        "{\"preset\": \"tracking-case4-stable\", \"parameters\": {\"eps\": -1}}",
        "{\"preset\": \"tracking-case4-stable\", \"parameters\": {\"d\": 3}}",
        "{\"preset\": \"tracking-case4-stable\", \"parameters\": {\"classical_scale\": 0.5}}",
        "{\"preset\": \"tracking-case4-stable\", \"parameters\": {\"h\": 0.01}}",
        "{\"preset\": \"tracking-case4-stable\", \"parameters\": {\"heading\": \"north\"}}",
        "{\"preset\": \"tracking-case4-stable\", \"algorithm\": \"magic\", \"parameters\": {}}",
        "not json"}) {
    {
      std::ofstream os(path);
      os << bad;
    }
    EXPECT_THROW((void)app::read_preset_file(path), app::OptionError) << bad;
  }
}

}  // namespace
}  // namespace washout::tune
