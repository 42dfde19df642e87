// The C interface (washout/washout.h): what it refuses and why, the host conventions it
// takes (specific force against inertial acceleration), the machine's states through it,
// and its numbers against the C++ pipeline it wraps.

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "washout/hosts.hpp"
#include "washout/pipeline.hpp"
#include "washout/presets.hpp"
#include "washout/washout.h"

namespace {

washout_config config(const char* preset = "landing-case2-stable",
                      const char* machine = "report-gantry", double dt = 0.05) {
  washout_config c;
  std::memset(&c, 0, sizeof c);
  c.struct_size = sizeof c;
  c.preset = preset;
  c.machine = machine;
  c.dt = dt;
  return c;
}

washout_input frame(double t) {
  washout_input in;
  std::memset(&in, 0, sizeof in);
  in.struct_size = sizeof in;
  // A gentle manoeuvre: a roll and a pitch oscillation with a forward acceleration.
  in.attitude[0] = 0.3 * std::sin(0.5 * t);
  in.attitude[1] = 0.05 * std::sin(0.3 * t);
  in.attitude[2] = 0.02 * t;
  in.accel[0] = 3.0 * std::sin(0.7 * t);
  in.accel[1] = 1.0 * std::cos(0.4 * t);
  in.accel[2] = -0.5 * std::sin(1.1 * t);
  in.omega[0] = 0.15 * std::cos(0.5 * t);
  in.omega[1] = 0.015 * std::cos(0.3 * t);
  in.omega[2] = 0.02;
  return in;
}

washout_output output() {
  washout_output o;
  std::memset(&o, 0, sizeof o);
  o.struct_size = sizeof o;
  return o;
}

struct Filter {
  washout_filter* f = nullptr;
  explicit Filter(const washout_config& c) {
    EXPECT_EQ(washout_create(&c, &f), WASHOUT_OK) << washout_last_error();
  }
  ~Filter() { washout_destroy(f); }
};

TEST(CInterface, CreateRefusesWhatItCannotRun) {
  washout_filter* f = reinterpret_cast<washout_filter*>(1);
  washout_config c = config();
  EXPECT_EQ(washout_create(nullptr, &f), WASHOUT_INVALID_ARGUMENT);
  EXPECT_EQ(f, nullptr);
  EXPECT_EQ(washout_create(&c, nullptr), WASHOUT_INVALID_ARGUMENT);
  c.struct_size = 8;
  EXPECT_EQ(washout_create(&c, &f), WASHOUT_INVALID_ARGUMENT);
  c = config("no-such-preset");
  EXPECT_EQ(washout_create(&c, &f), WASHOUT_UNKNOWN_PRESET);
  EXPECT_NE(std::string(washout_last_error()).find("no-such-preset"), std::string::npos);
  c = config("landing-case2-stable", nullptr);
  EXPECT_EQ(washout_create(&c, &f), WASHOUT_UNKNOWN_MACHINE) << "a machine is required";
  c = config("landing-case2-stable", "/no/such/machine.json");
  EXPECT_EQ(washout_create(&c, &f), WASHOUT_UNKNOWN_MACHINE);
  EXPECT_STRNE(washout_last_error(), "");
  for (double dt : {-1.0, 0.0, 5e-5, 0.2, 1e6}) {  // the law's step: 1e-4 to 0.1 s
    c = config("landing-case2-stable", "report-gantry", dt);
    EXPECT_EQ(washout_create(&c, &f), WASHOUT_INVALID_ARGUMENT) << dt;
    EXPECT_NE(std::string(washout_last_error()).find("dt must be within"), std::string::npos);
  }
  c = config();
  c.heading = 7;
  EXPECT_EQ(washout_create(&c, &f), WASHOUT_INVALID_ARGUMENT);
  EXPECT_EQ(f, nullptr);
  for (int s : {0, 1, 2, 3, 4, 5, 6, 7, 100, 101, 102, 103, 199}) {
    EXPECT_STRNE(washout_status_string(s), "unknown status") << s;
  }
  EXPECT_STREQ(washout_status_string(-5), "unknown status");
  washout_destroy(nullptr);  // allowed, as free(NULL)
}

TEST(CInterface, StepsRefuseBadFramesAndChangeNothing) {
  Filter a(config());
  washout_output o = output();
  washout_input in = frame(0);
  EXPECT_EQ(washout_step(a.f, &in, &o), WASHOUT_NOT_ENGAGED);
  ASSERT_EQ(washout_engage(a.f, &in), WASHOUT_OK);
  EXPECT_EQ(washout_engage(a.f, &in), WASHOUT_WRONG_STATE);
  ASSERT_EQ(washout_step(a.f, &in, &o), WASHOUT_OK);
  const washout_output before = o;
  washout_input bad = frame(0.05);
  bad.dt = 0.1;
  EXPECT_EQ(washout_step(a.f, &bad, &o), WASHOUT_FRAME_TIME);
  bad = frame(0.05);
  bad.accel[1] = std::nan("");
  EXPECT_EQ(washout_step(a.f, &bad, &o), WASHOUT_NON_FINITE_SAMPLE);
  bad = frame(0.05);
  bad.accel_kind = 9;
  EXPECT_EQ(washout_step(a.f, &bad, &o), WASHOUT_INVALID_ARGUMENT);
  bad = frame(0.05);
  bad.struct_size = 4;
  EXPECT_EQ(washout_step(a.f, &bad, &o), WASHOUT_INVALID_ARGUMENT);
  for (double g : {-32.174, 1.0, 100.0, 1e300}) {  // the host's g: 0.5 to 2 standard g
    bad = frame(0.05);
    bad.accel_kind = WASHOUT_ACCEL_SPECIFIC_FORCE;
    bad.gravity = g;
    EXPECT_EQ(washout_step(a.f, &bad, &o), WASHOUT_INVALID_ARGUMENT) << g;
  }
  EXPECT_EQ(std::memcmp(&before, &o, sizeof o), 0) << "a refused frame wrote the output";
  in = frame(0.05);
  in.dt = 0.05 * (1 + 5e-4);  // within the replay's 0.1 % jitter
  EXPECT_EQ(washout_step(a.f, &in, &o), WASHOUT_OK);
  EXPECT_EQ(washout_step(nullptr, &in, &o), WASHOUT_INVALID_ARGUMENT);
  EXPECT_EQ(washout_step(a.f, &in, nullptr), WASHOUT_INVALID_ARGUMENT);
}

// The same motion given as the body specific force a host publishes (with its own g)
// commands the same cab as the inertial acceleration it comes from.
TEST(CInterface, SpecificForceInputEqualsInertial) {
  Filter inertial(config()), force(config());
  washout_output oi = output(), of = output();
  const double g_host = 32.09;  // a host's local gravity
  for (int k = 0; k < 600; ++k) {
    washout_input a = frame(0.05 * k);
    washout_input b = a;
    const washout::ConventionalAnglesd att{a.attitude[0], a.attitude[1], a.attitude[2]};
    const washout::Vector3d f =
        washout::C_body_inertial(att) *
        (washout::Vector3d(a.accel[0], a.accel[1], a.accel[2]) - washout::Vector3d(0, 0, g_host));
    b.accel_kind = WASHOUT_ACCEL_SPECIFIC_FORCE;
    b.gravity = g_host;
    for (int i = 0; i < 3; ++i) b.accel[i] = f[i];
    if (k == 0) {
      ASSERT_EQ(washout_engage(inertial.f, &a), WASHOUT_OK);
      ASSERT_EQ(washout_engage(force.f, &b), WASHOUT_OK);
    }
    ASSERT_EQ(washout_step(inertial.f, &a, &oi), WASHOUT_OK);
    ASSERT_EQ(washout_step(force.f, &b, &of), WASHOUT_OK);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(oi.position[i], of.position[i], 1e-9);
      EXPECT_NEAR(oi.gimbal_angles[i], of.gimbal_angles[i], 1e-11);
    }
  }
}

// Its numbers are the C++ pipeline's, bit for bit, and its states are the machine's.
TEST(CInterface, IsThePipelineAndRunsTheMachineStates) {
  Filter c(config("tracking-case2-stable", "hexapod-generic"));
  washout::Parameters p = washout::find_preset("tracking-case2-stable")->parameters(0.05);
  p.heading_reference = washout::HeadingReference::kWashout;
  washout::Pipeline<washout::Stepperd> pipe(washout::Stepperd(p), washout::hexapod_generic());
  washout_output o = output();
  for (int k = 0; k < 400; ++k) {
    const washout_input in = frame(0.05 * k);
    washout::AircraftSampled s;
    s.attitude = {in.attitude[0], in.attitude[1], in.attitude[2]};
    s.accel = washout::Vector3d(in.accel[0], in.accel[1], in.accel[2]);
    s.omega = washout::Vector3d(in.omega[0], in.omega[1], in.omega[2]);
    if (k == 0) {
      ASSERT_EQ(washout_engage(c.f, &in), WASHOUT_OK);
      ASSERT_EQ(pipe.engage(s), washout::Status::kOk);
    }
    ASSERT_EQ(washout_step(c.f, &in, &o), WASHOUT_OK);
    ASSERT_EQ(pipe.step(s), washout::Status::kOk);
    const washout::Command& cmd = pipe.command();
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(o.position[i], cmd.head.position[i]);
      ASSERT_EQ(o.gimbal_angles[i], cmd.head.attitude.vector()[i]);
    }
    for (int i = 0; i < 6; ++i) ASSERT_EQ(o.legs[i], cmd.actuators[i]);
    EXPECT_EQ(o.state, k * 0.05 < 2.9 ? WASHOUT_STATE_ENGAGING : o.state);
  }
  EXPECT_EQ(o.state, WASHOUT_STATE_RUNNING);
  ASSERT_EQ(washout_freeze(c.f), WASHOUT_OK);
  washout_input in = frame(20);
  ASSERT_EQ(washout_step(c.f, &in, &o), WASHOUT_OK);
  EXPECT_EQ(o.state, WASHOUT_STATE_FROZEN);
  EXPECT_EQ(washout_park(c.f), WASHOUT_OK);
  int n = 0;
  while (o.state != WASHOUT_STATE_PARKED && n < 10000) {
    ASSERT_EQ(washout_idle(c.f, &o), WASHOUT_OK);
    ++n;
  }
  EXPECT_EQ(o.state, WASHOUT_STATE_PARKED);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(o.position[i], 0.0);
  EXPECT_EQ(washout_step(c.f, &in, &o), WASHOUT_NOT_ENGAGED);
}

// The position and gimbal angles of `steps` frames through a filter made from `c`.
std::vector<double> run(const washout_config& c, int steps) {
  Filter a(c);
  std::vector<double> r;
  washout_output o = output();
  for (int k = 0; k < steps; ++k) {
    const washout_input in = frame(0.05 * k);
    if (k == 0) {
      EXPECT_EQ(washout_engage(a.f, &in), WASHOUT_OK);
    }
    EXPECT_EQ(washout_step(a.f, &in, &o), WASHOUT_OK);
    r.insert(r.end(), o.position, o.position + 3);
    r.insert(r.end(), o.gimbal_angles, o.gimbal_angles + 3);
  }
  return r;
}

// washout_config.algorithm chooses the law; a caller built before the field (its
// struct_size ends before it) gets the quasi-optimum, as NULL and "quasi-optimum" do.
TEST(CInterface, AlgorithmFieldChoosesTheLaw) {
  washout_config c = config();
  const std::vector<double> quasi = run(c, 300);
  c.algorithm = "quasi-optimum";
  EXPECT_EQ(run(c, 300), quasi);
  washout_config older = config();
  older.algorithm = "classical";  // beyond its struct_size: never read
  older.struct_size = offsetof(washout_config, algorithm);
  EXPECT_EQ(run(older, 300), quasi);
  older.struct_size = offsetof(washout_config, algorithm) - 1;
  washout_filter* f = nullptr;
  EXPECT_EQ(washout_create(&older, &f), WASHOUT_INVALID_ARGUMENT);

  c.algorithm = "classical";
  const std::vector<double> classical = run(c, 300);
  EXPECT_NE(classical, quasi);
  c.preset = nullptr;  // the classical takes a preset's index weights and limits, or none
  EXPECT_EQ(run(c, 300).size(), quasi.size());
  c.algorithm = nullptr;
  EXPECT_EQ(washout_create(&c, &f), WASHOUT_UNKNOWN_PRESET) << "the quasi-optimum needs a preset";
  c = config();
  c.algorithm = "washout-of-the-week";
  EXPECT_EQ(washout_create(&c, &f), WASHOUT_INVALID_ARGUMENT);
  EXPECT_NE(std::string(washout_last_error()).find("washout-of-the-week"), std::string::npos);
  EXPECT_EQ(f, nullptr);
}

// A preset file through washout_config.preset_file: the same filter as its preset and
// values given one by one (here: a file written with the base preset alone, and one that
// changes T); its algorithm must agree with the field; an older struct_size ignores it.
TEST(CInterface, PresetFileFieldTakesTheFile) {
  const std::string plain = testing::TempDir() + "c_api_plain.json";
  const std::string with_t = testing::TempDir() + "c_api_T.json";
  std::ofstream(plain)
      << R"({"algorithm": "quasi-optimum", "preset": "landing-case2-stable", "parameters": {}})";
  std::ofstream(with_t)
      << R"({"algorithm": "quasi-optimum", "preset": "landing-case2-stable", "parameters": {"T": 3}})";
  washout_config c = config();
  const std::vector<double> base = run(c, 300);
  washout_config f = config(nullptr);
  f.preset_file = plain.c_str();
  EXPECT_EQ(run(f, 300), base);
  f.preset_file = with_t.c_str();
  EXPECT_NE(run(f, 300), base);
  washout_config older = f;
  older.struct_size = offsetof(washout_config, preset_file);  // ends before it: never read
  older.preset = "landing-case2-stable";
  EXPECT_EQ(run(older, 300), base);
  washout_filter* filter = nullptr;
  f.algorithm = "classical";
  EXPECT_EQ(washout_create(&f, &filter), WASHOUT_UNKNOWN_PRESET);
  EXPECT_NE(std::string(washout_last_error()).find("not the classical"), std::string::npos);
  f = config(nullptr);
  f.preset_file = "/no/such/preset.json";
  EXPECT_EQ(washout_create(&f, &filter), WASHOUT_UNKNOWN_PRESET);
  EXPECT_NE(std::string(washout_last_error()).find("/no/such/preset.json"), std::string::npos);
  EXPECT_EQ(filter, nullptr);
}

}  // namespace
