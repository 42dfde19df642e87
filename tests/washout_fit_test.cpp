// A washout fit for the machine (issue 11): the stabilised presets and the classical
// washout, with the yaw washout, on report-gantry, keep the cab inside by themselves (the
// limit stage acting on under 5 % of the steps) on the report's tasks and on the real
// JSBSim flights, and come home after a manoeuvre: within 1 ° and 1 ft of neutral after
// 40 s of level flight, with no tilt rate above 3 °/s on the way.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "flights.hpp"
#include "washout/classical.hpp"
#include "washout/pipeline.hpp"
#include "washout/presets.hpp"

namespace washout {
namespace {

using test::Flight;

constexpr double kDeg = M_PI / 180.0;

struct Flown {
  long rows = 0, limited = 0;
  double peak_position = 0, peak_angle = 0;  // of the pose sent, ft and rad
  double tilt_rate_after = 0;                // max |φ̇|, |θ̇| sent after `settle_from`, rad/s
  Pose end;                                  // the last pose sent
};

template <class Law>
Flown fly(Law law, const Flight& f, double settle_from = 1e300) {
  Pipeline<Law> pipe(std::move(law), report_gantry());
  Flown r;
  EXPECT_EQ(pipe.engage(f.samples.front()), Status::kOk);
  for (std::size_t k = 0; k < f.samples.size(); ++k) {
    if (pipe.step(f.samples[k]) != Status::kOk) {
      ADD_FAILURE() << f.name << ": step " << k << " refused";
      break;
    }
    const Command& c = pipe.command();
    ++r.rows;
    r.limited += c.limited != 0 ? 1 : 0;
    r.peak_position = std::max(r.peak_position, c.head.position.cwiseAbs().maxCoeff());
    r.peak_angle = std::max(r.peak_angle, c.head.attitude.vector().cwiseAbs().maxCoeff());
    if (static_cast<double>(k) * f.h >= settle_from) {
      r.tilt_rate_after =
          std::max(r.tilt_rate_after, c.gimbal_rates.head<2>().cwiseAbs().maxCoeff());
    }
    r.end = c.head;
  }
  return r;
}

Stepperd stable_law(const Preset& p, double h) {
  return Stepperd(p.parameters(h));
}

ClassicalStepper classical_law(double h) {
  ClassicalParameters c;
  c.h = h;
  c.heading_reference = HeadingReference::kWashout;
  return ClassicalStepper(c);
}

// Every law of issue 11 on every flight of data/: under 5 % limited, and the cab moves.
TEST(WashoutFit, EveryStablePresetAndTheClassicalStayInsideOnEveryFlight) {
  const std::vector<Flight> flights = test::recorded_flights();
  ASSERT_EQ(flights.size(), 8u) << "3 tasks and 5 JSBSim flights";
  for (const Flight& f : flights) {
    for (const Preset& p : kStablePresets) {
      const Flown r = fly(stable_law(p, f.h), f);
      const double fraction = static_cast<double>(r.limited) / static_cast<double>(r.rows);
      EXPECT_LT(fraction, 0.05) << p.name() << " on " << f.name << ": " << r.limited << " of "
                                << r.rows;
      EXPECT_GT(r.peak_position + 10 * r.peak_angle, 0.3)
          << p.name() << " on " << f.name << ": the cab hardly moves";
    }
    const Flown r = fly(classical_law(f.h), f);
    EXPECT_LT(static_cast<double>(r.limited) / static_cast<double>(r.rows), 0.05)
        << "classical on " << f.name << ": " << r.limited << " of " << r.rows;
  }
}

void expect_home(const Flown& r, const std::string& what) {
  EXPECT_LT(r.end.position.cwiseAbs().maxCoeff(), 1.0)
      << what << ": " << r.end.position.transpose();
  EXPECT_LT(r.end.attitude.vector().cwiseAbs().maxCoeff(), 1.0 * kDeg)
      << what << ": " << r.end.attitude.vector().transpose() / kDeg << " deg";
  EXPECT_LE(r.tilt_rate_after, 3.0 * kDeg) << what << ": " << r.tilt_rate_after / kDeg << " deg/s";
}

// A coordinated 45° turn held 20 s and rolled out, then 40 s of level flight; the
// synthetic holding pattern (torture.hpp; ends with a 58-s straight leg).
TEST(WashoutFit, HomeAfterATurnAndAHoldingPattern) {
  const Flight turn = test::turn_45_and_level();
  const Flight hold = test::holding_pattern();
  for (const Flight* f : {&turn, &hold}) {
    // Each ends with its roll-out and then 40 s (the turn) or 58 s (the holding) level.
    const double end = static_cast<double>(f->samples.size()) * f->h;
    const double level_from = end - (f == &turn ? 40.0 : 58.0);
    for (const Preset& p : kStablePresets) {
      expect_home(fly(stable_law(p, f->h), *f, level_from), p.name() + " after " + f->name);
    }
    expect_home(fly(classical_law(f->h), *f, level_from), "classical after " + f->name);
  }
}

// The JSBSim flights that end with over 40 s of level flight: the stall (recovered) and
// the steep turn (rolled out); their last 40 s are level within 3° and 1 °/s.
TEST(WashoutFit, HomeAtTheEndOfTheJsbsimFlightsThatEndLevel) {
  for (const char* name : {"stall.replay.csv", "steep-turn.replay.csv"}) {
    const Flight f = test::recorded_flight(name);
    const double level_from = static_cast<double>(f.samples.size()) * f.h - 40.0;
    for (const Preset& p : kStablePresets) {
      expect_home(fly(stable_law(p, f.h), f, level_from), p.name() + " on " + name);
    }
    expect_home(fly(classical_law(f.h), f, level_from), std::string("classical on ") + name);
  }
}

}  // namespace
}  // namespace washout
