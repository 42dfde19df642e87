// One motion system (src/app/motion_system.hpp): a preset file is the same washout wherever it
// is taken.  The tuned files' recorded E is what their replay gives on the flights they were
// tuned on, the judge scores the file it ships, and every knob the tuner varies reaches the
// law it tunes.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "judge.hpp"
#include "motion_system.hpp"
#include "preset_file.hpp"
#include "tune.hpp"

namespace washout {
namespace {

const std::string kData = WASHOUT_DATA_DIR;

// The judge's flight whose file name is `base` (a tuned file names its flights so).
tune::Flight flight_named(const std::string& base) {
  for (const std::string& f : judge::flights(kData))
    if (std::filesystem::path(f).filename() == base) return judge::load_flight(kData, f);
  throw std::runtime_error("no flight " + base);
}

app::Choices file_choice(const std::string& path) {
  app::Choices c;
  c.set_text("preset_file", path);
  return c;
}

struct TunedCase {
  app::Algorithm algorithm;
  Machine machine;
};

void PrintTo(const TunedCase& c, std::ostream* os) {
  *os << app::name(c.algorithm) << " on " << c.machine.name;
}

class TunedFile : public ::testing::TestWithParam<TunedCase> {};

// The file's own record of its tuning (tuned.E: the mean E over its training flights, as
// `washout tune` printed it) equals the mean E of replaying the file on those flights through
// the one builder, as `washout replay --preset-file` replays it; and the judge's row of the
// file is that replay's E, flight by flight.
TEST_P(TunedFile, ItsRecordedEIsItsReplayAndTheJudgesRow) {
  const auto& [algorithm, machine] = GetParam();
  const std::string path = judge::tuned_preset_file(kData, algorithm, machine);
  std::ifstream in(path);
  const nlohmann::json tuned = nlohmann::json::parse(in).at("tuned");
  ASSERT_EQ(tuned.at("machine").get<std::string>(), machine.name);
  const std::string row =
      algorithm == app::Algorithm::kClassical ? "tuned classical" : "tuned quasi-optimum";
  double sum = 0;
  std::size_t n = 0;
  for (const auto& name : tuned.at("flights")) {
    const tune::Flight f = flight_named(name.get<std::string>());
    const app::MotionSystem system = app::motion_system(file_choice(path), f.h, machine);
    ASSERT_EQ(system.algorithm(), algorithm);
    const double E = replay::replay(f.frames, system).perceived.total;
    sum += E;
    ++n;
    for (const judge::Contestant& c :
         judge::contestants(judge::report_preset_for(f.name), kData, machine)) {
      if (c.name != row) continue;
      replay::Session s = judge::session(c, f.h, machine);
      EXPECT_EQ(judge::play(s, f.frames).perceived.total, E) << f.name;
    }
  }
  // The tuner's replays step the quasi-optimum's laws in SIMD batches, whose sums run in
  // another order (replay_many): equal to rounding, amplified along a flight.
  const double recorded = tuned.at("E").get<double>();
  EXPECT_NEAR(sum / double(n), recorded, 1e-9 * recorded) << path;
}

INSTANTIATE_TEST_SUITE_P(
    BothLawsBothMachines, TunedFile,
    ::testing::Values(TunedCase{app::Algorithm::kQuasiOptimum, report_gantry()},
                      TunedCase{app::Algorithm::kClassical, report_gantry()},
                      TunedCase{app::Algorithm::kQuasiOptimum, hexapod_generic()},
                      TunedCase{app::Algorithm::kClassical, hexapod_generic()}),
    [](const auto& param_info) {
      std::string n =
          std::string(app::name(param_info.param.algorithm)) + "_" + param_info.param.machine.name;
      for (char& c : n)
        if (c == '-') c = '_';
      return n;
    });

// Every knob `washout tune` varies moves E: set to either end of its range, the mean E over the
// flights its tuned file was tuned on differs from the file's, for both laws, at the file's
// point or at the tuner's start (the file's preset; a bound such as tilt_gain_fraction's acts
// only where the law's gain reaches it).  A knob the law never reads, as yaw_washout once was
// for the classical, fails at both.
TEST(TuneKnobs, EveryKnobReachesTheLawItTunes) {
  const Machine m = report_gantry();
  for (const app::Algorithm a : {app::Algorithm::kQuasiOptimum, app::Algorithm::kClassical}) {
    const std::string path = judge::tuned_preset_file(kData, a, m);
    std::ifstream in(path);
    const nlohmann::json file = nlohmann::json::parse(in);
    std::vector<tune::Flight> flights;
    for (const auto& name : file.at("tuned").at("flights"))
      flights.push_back(flight_named(name.get<std::string>()));
    app::Choices start;
    start.set_algorithm(a);
    if (file.contains("preset")) start.set_preset(file.at("preset").get<std::string>());
    const app::Laws tuned = app::resolve(app::expanded(file_choice(path)), flights[0].h);
    const app::Laws points[] = {tuned, app::resolve(start, flights[0].h)};
    for (const tune::Knob& k : tune::knobs(a, tuned)) {
      bool moved = false;
      for (const app::Laws& base : points) {
        const double E0 = tune::mean_error(a, base, flights, m, 0);
        for (const double end : {k.lo, k.hi}) {
          if (end == app::value(base, k.name)) continue;
          app::Laws laws = base;
          app::set_value(laws, k.name, end);
          moved = moved || tune::mean_error(a, laws, flights, m, 0) != E0;
        }
        if (moved) break;
      }
      EXPECT_TRUE(moved) << app::name(a) << ": the knob " << k.name << " does not move E";
    }
  }
}

// The law's step is the host's whole rate however the host's step was computed: a C host's
// dt of 3.008333333 − 3 (a converted log's times) and the CLI's 1/120 make one law.
TEST(OneSystem, TheLawStepIsTheHostsWholeRate) {
  const app::Choices c =
      file_choice(judge::tuned_preset_file(kData, app::Algorithm::kQuasiOptimum, report_gantry()));
  EXPECT_EQ(app::motion_system(c, 3.008333333 - 3, report_gantry()).h(), 1.0 / 120);
  EXPECT_EQ(app::motion_system(c, 1.0 / 120, report_gantry()).h(), 1.0 / 120);
  EXPECT_EQ(app::motion_system(c, 0.0075, report_gantry()).h(), 0.0075);
}

// The summary names the referee that scored it, and its measure: under another referee
// (the judge's W = 0 variant) the JSON says so and its E is that referee's.
TEST(OneSystem, TheSummaryNamesTheRefereeThatRan) {
  const tune::Flight f = flight_named("steep-turn.jsbsim.csv");
  app::MotionSystem system = app::motion_system(
      file_choice(judge::tuned_preset_file(kData, app::Algorithm::kQuasiOptimum, report_gantry())),
      f.h, report_gantry());
  const double E_default = replay::replay(f.frames, system).perceived.total;
  for (const app::RefereeChoice& r : app::referees()) {
    if (r.measure.weber != 0) continue;
    system.referee = r;
    const replay::Summary s = replay::replay(f.frames, system);
    std::ostringstream os;
    replay::write_summary_json(os, s);
    const nlohmann::json j = nlohmann::json::parse(os.str()).at("perceived_error");
    EXPECT_EQ(j.at("model").get<std::string>(), r.name);
    EXPECT_EQ(j.at("measure").at("weber").get<double>(), 0.0);
    EXPECT_EQ(j.at("total").get<double>(), s.perceived.total);
    EXPECT_NE(s.perceived.total, E_default);
  }
}

}  // namespace
}  // namespace washout
