// The seat movers of 2 and 3 actuators on real flights (issue 40's "done when"): each flies
// the held-out JSBSim flights (tools/held_out_ratios.sh's: the approach to touchdown, the
// holding pattern, the stall) with its recommended preset (`washout presets --recommended`:
// data/presets/tuned-quasi-optimum-<rig>.json) through the one motion system, and its motion
// is better than none (E/E_fixed < 1, the default referee).  That they stay inside, from and
// back to the park pose, is recommended_flights_test's, for every built-in machine.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "motion_system.hpp"
#include "replay.hpp"
#include "washout/machine.hpp"

namespace washout {
namespace {

const char* const kHeldOut[] = {"approach-touchdown", "holding", "stall"};

std::string recommended(const Machine& m) {
  return std::string(WASHOUT_DATA_DIR) + "/presets/tuned-quasi-optimum-" + m.name + ".json";
}

class SeatOnFlights : public ::testing::TestWithParam<Machine> {};

TEST_P(SeatOnFlights, BetterThanNoMotionOnTwoAndThreeActuators) {
  const Machine m = GetParam();
  for (const char* name : kHeldOut) {
    const std::string path = std::string(WASHOUT_DATA_DIR) + "/jsbsim/" + name + ".jsbsim.csv";
    double h = 0;
    const std::vector<replay::Frame> frames =
        replay::load_frames(path, std::nullopt, &h, replay::InputFormat::kJsbsim);
    app::Choices c;
    c.set_text("preset_file", recommended(m));
    const replay::Summary sum = replay::replay(frames, app::motion_system(c, h, m));
    const double ratio = sum.perceived.total / sum.perceived_fixed.total;
    // Issue 40 asks < 1 on every held-out flight: flown from the end of the host's start-up
    // (hosts::in_startup), the approach is too (0.966 and 0.965 measured).
    EXPECT_LT(ratio, 1.0) << m.name << " " << name;
    ASSERT_TRUE(sum.dropped.has_value());
    std::printf("%s %s: E/E_fixed %.3f, tilt up to %.2f deg\n", m.name.c_str(), name, ratio,
                sum.dropped->tilt_max * 180 / M_PI);
  }
}

INSTANTIATE_TEST_SUITE_P(Builtin, SeatOnFlights,
                         ::testing::Values(seat_2dof_diy(), seat_3dof_diy()),
                         [](const ::testing::TestParamInfo<Machine>& p) {
                           std::string n = p.param.name;
                           for (char& ch : n) ch = ch == '-' ? '_' : ch;
                           return n;
                         });

}  // namespace
}  // namespace washout
