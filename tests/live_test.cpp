// The live bridge's logic (src/live), driven datagram by datagram with a simulated wall
// clock, on the JSBSim stream recorded from a real run (data/jsbsim/steep-turn.udp.txt).

#include "live.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "live_fixtures.hpp"
#include "machine_checks.hpp"

namespace washout {
namespace {

using test::auto_options;
using test::datagrams;
using test::factory;
using test::kHost;
using test::kStream;
using test::preset;

// What `washout replay STREAM --format jsbsim` writes.
std::string offline_rows(const Machine& m) {
  replay::FrameReader reader(kStream, std::nullopt, replay::InputFormat::kJsbsim);
  std::ostringstream os;
  replay::CsvSink sink(os);
  replay::Session session(app::MotionSystem::quasi_optimum(preset(reader.step()), m), &sink,
                          "offline");
  (void)replay::replay([&](replay::Frame& f) { return reader.next(f); }, session);
  return os.str();
}

// Feeds `lines` a host frame time apart, ticking the platform after each, and records
// the command after every pipeline step.
struct Feed {
  explicit Feed(const Machine& m, live::Options o = auto_options())
      : machine(m), sink(log), bridge(at_120_hz(o), factory(m), &sink) {}
  static live::Options at_120_hz(live::Options o) {
    o.rate = 120.0;
    return o;
  }
  void send(const std::string& d) {
    bridge.receive(d, now, kHost);
    record();
  }
  void frame_time() {  // the platform ticks at the host's 120 Hz
    now += 1.0 / 120.0;
    (void)bridge.tick(now);
    record();
  }
  // The pipeline's pose after each step the bridge took since the last call (one at
  // most, but for the first frames, held until they give the step).
  void record() {
    const live::Counts& c = bridge.counts();
    const std::size_t steps = c.frames + c.filled + c.idle_steps;
    if (steps == steps_seen) return;
    if (steps_seen > 0) {
      EXPECT_EQ(steps, steps_seen + 1) << "more than one step between records";
    }
    steps_seen = steps;
    poses.push_back(bridge.pipeline_command().reference);
  }
  std::size_t steps_seen = 0;
  const Machine& machine;
  std::ostringstream log;
  replay::CsvSink sink;
  live::Bridge bridge;
  double now = 0.0;
  std::vector<Pose> poses;  // the reference pose after every step
};

TEST(Live, LoggedRowsAreTheOfflineReplays) {
  const Machine m = report_gantry();
  Feed f(m);
  for (const std::string& d : datagrams()) {
    f.send(d);
    f.frame_time();
  }
  EXPECT_EQ(f.bridge.counts().frames, test::flown_frames(datagrams()));
  EXPECT_EQ(f.bridge.counts().startup, 15122U - f.bridge.counts().frames);  // 3 s at 120 Hz
  EXPECT_EQ(f.bridge.counts().startup, 360U);
  EXPECT_EQ(f.bridge.counts().labels, 1U);
  EXPECT_TRUE(f.log.str() == offline_rows(m)) << "the log differs from the offline replay";
}

// Random bytes, truncated and corrupted frames, repeats and stale frames in the real
// stream: every one counted where it belongs, and the run is the clean run.
TEST(Live, FuzzedStreamStaysUpWithItsCountsRight) {
  const Machine m = report_gantry();
  Feed f(m);
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> kind(0, 9), byte(0, 255);
  const std::vector<std::string> lines = datagrams();
  std::size_t bad = 0, repeats = 0, stale = 0, repeats_flown = 0, stale_flown = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i > 20) {
      switch (kind(rng)) {
        case 0: {  // random bytes (a comma-free datagram has one cell: truncated)
          std::string r(static_cast<std::size_t>(byte(rng) % 64), '\0');
          for (char& c : r) c = static_cast<char>(byte(rng));
          f.send(r);
          ++bad;
          break;
        }
        case 1: {  // cut in half
          const std::string& l = lines[i];
          f.send(l.substr(0, l.size() / 2));
          ++bad;
          break;
        }
        case 2: {  // its time replaced by text
          std::string l = lines[i];
          l.replace(0, l.find(','), "x!?");
          f.send(l);
          ++bad;
          break;
        }
        case 3:  // the last frame again (one repeat: no pause; in the start-up, not flown)
          f.send(lines[i - 1]);
          ++repeats;
          repeats_flown += test::flown(lines[i - 1]) ? 1 : 0;
          break;
        case 4:  // a frame from 10 frames ago (in the start-up, not flown)
          f.send(lines[i - 10]);
          ++stale;
          stale_flown += test::flown(lines[i - 1]) ? 1 : 0;
          break;
        default: break;
      }
    }
    f.send(lines[i]);
    f.frame_time();
  }
  const live::Counts& n = f.bridge.counts();
  EXPECT_EQ(n.frames, test::flown_frames(lines));
  EXPECT_EQ(n.garbage + n.truncated, bad);
  EXPECT_GT(n.garbage, 0U);
  EXPECT_GT(n.truncated, 0U);
  EXPECT_EQ(n.duplicate, repeats_flown);
  EXPECT_EQ(n.late, stale_flown);
  EXPECT_EQ(n.startup, 360 + (repeats - repeats_flown) + (stale - stale_flown));
  EXPECT_EQ(n.filled + n.jumps + n.off_step + n.refused + n.ignored + n.watchdog_parks, 0U);
  EXPECT_EQ(n.datagrams, lines.size() + bad + repeats + stale);
  EXPECT_TRUE(f.log.str() == offline_rows(m)) << "the log differs from the offline replay";
}

class LiveOnMachine : public ::testing::TestWithParam<Machine> {};

// The stream stops 40 s into the turn (cab displaced): the watchdog parks the machine
// within its limits, all the way to neutral; when frames come back it engages anew.
TEST_P(LiveOnMachine, WatchdogParksWhenTheStreamStops) {
  const Machine& m = GetParam();
  live::Options o = auto_options();
  o.watchdog = 0.5;
  Feed f(m, o);
  const std::vector<std::string> lines = datagrams();
  const std::size_t stop = 1 + 40 * 120;
  for (std::size_t i = 0; i < stop; ++i) {
    f.send(lines[i]);
    f.frame_time();
  }
  ASSERT_EQ(f.bridge.pipeline_state(), MachineState::kRunning);
  const double h = *f.bridge.h();
  const double silent_from = f.now;
  double parked_at = -1;
  // Ticks one pipeline step apart, so that every idle step is recorded.
  for (int k = 0; k < static_cast<int>((*o.watchdog + m.park_time + 1.0) / h); ++k) {
    f.now += h;
    (void)f.bridge.tick(f.now);
    f.record();
    if (f.bridge.pipeline_state() == MachineState::kParked && parked_at < 0) parked_at = f.now;
  }
  EXPECT_EQ(f.bridge.counts().watchdog_parks, 1U);
  ASSERT_GT(parked_at, 0) << "not parked";
  EXPECT_LE(parked_at - silent_from, *o.watchdog + m.park_time + 2 * h);
  EXPECT_TRUE(f.bridge.pipeline_command().reference.vector().isZero(0.0));
  // Every step, the engage, the turn and the park, within the machine's limits.
  std::vector<Vector6d> q;
  q.reserve(f.poses.size());
  for (const Pose& p : f.poses) q.push_back(test::actuators_of(m, p));
  const test::MachineLimits l = test::limits_of(m);
  test::expect_within(q, l.lo, l.hi, l.v_max, l.a_max, h);
  // The host comes back: a new engagement from neutral.
  f.send(lines[stop + 600]);
  EXPECT_EQ(f.bridge.pipeline_state(), MachineState::kEngaging);
}

INSTANTIATE_TEST_SUITE_P(Builtin, LiveOnMachine,
                         ::testing::Values(report_gantry(), hexapod_generic()),
                         test::machine_test_name);

// A real FlightGear flight (data/flightgear/c172p-turn.udp.txt): its frames are 7 to 120
// of its flight model's 1/120-s steps apart.  Through the bridge at that step, the log
// is the offline replay of the same file (frames placed on the step grid the same way),
// every step within the machine's limits, and silence parks it to neutral.
TEST_P(LiveOnMachine, FlightgearFlightIsTheOfflineReplay) {
  const Machine& m = GetParam();
  const std::string file = std::string(WASHOUT_DATA_DIR) + "/flightgear/c172p-turn.udp.txt";
  live::Options o = auto_options();
  o.format = "flightgear";
  o.h = 1.0 / 120.0;
  o.watchdog = 1.5;  // FlightGear's first frames are up to 1 s apart
  Feed f(m, o);
  std::ifstream in(file, std::ios::binary);
  std::size_t frames = 0, gaps = 0;  // flown; gaps: the steps between them, filled
  double last_t = 0, last_flown = 0;
  for (std::string l; std::getline(in, l);) {
    if (l[0] == '#') continue;
    const double t = std::stod(l.substr(0, l.find(',')));
    f.now += t - last_t;  // in real time
    last_t = t;
    f.bridge.receive(l + "\n", f.now, kHost);
    (void)f.bridge.tick(f.now);
    if (hosts::in_startup(t)) continue;  // the host's start-up: not flown
    if (frames > 0) gaps += static_cast<std::size_t>(std::lround((t - last_flown) / *o.h)) - 1;
    last_flown = t;
    ++frames;
  }
  EXPECT_EQ(f.bridge.counts().frames, frames);
  EXPECT_EQ(f.bridge.counts().filled, gaps);
  EXPECT_GT(gaps, 5U * frames);
  EXPECT_EQ(f.bridge.counts().jumps + f.bridge.counts().garbage, 0U);
  replay::FrameReader reader(file, o.h, replay::InputFormat::kFlightgear);
  std::ostringstream offline;
  replay::CsvSink sink(offline);
  replay::Session session(app::MotionSystem::quasi_optimum(preset(*o.h), m), &sink, "offline");
  (void)replay::replay([&](replay::Frame& fr) { return reader.next(fr); }, session);
  EXPECT_TRUE(f.log.str() == offline.str()) << "the log differs from the offline replay";
  // Every step: the log's rows (one per step, the filled ones included), then the park.
  std::vector<Vector6d> q;
  std::istringstream rows(f.log.str());
  std::string row;
  std::getline(rows, row);  // the header
  while (std::getline(rows, row)) {
    std::vector<std::string_view> cells;
    io::split_cells(row, cells);
    Vector6d head;
    for (int i = 0; i < 6; ++i) head[i] = std::stod(std::string(cells[std::size_t(i) + 1]));
    q.push_back(test::actuators_of(m, m.reference_from_head(Pose::from_vector(head))));
  }
  EXPECT_EQ(q.size(), f.bridge.counts().frames + f.bridge.counts().filled);
  EXPECT_EQ(f.bridge.counts().idle_steps, 0U);
  f.poses.clear();
  f.steps_seen = q.size();
  for (int k = 0; k < static_cast<int>((*o.watchdog + m.park_time + 1.0) / *o.h); ++k) {
    (void)f.bridge.tick(f.now += *o.h);
    f.record();
  }
  EXPECT_EQ(f.bridge.pipeline_state(), MachineState::kParked);
  EXPECT_TRUE(f.bridge.pipeline_command().reference.vector().isZero(0.0));
  for (const Pose& p : f.poses) q.push_back(test::actuators_of(m, p));
  const test::MachineLimits l = test::limits_of(m);
  test::expect_within(q, l.lo, l.hi, l.v_max, l.a_max, *o.h);
}

// The host's time stops (JSBSim paused): frozen, the pose held; when it moves on the
// run resumes and the log is the clean run's.
TEST(Live, PausedHostFreezesAndResumes) {
  const Machine m = report_gantry();
  Feed f(m);
  const std::vector<std::string> lines = datagrams();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    f.send(lines[i]);
    if (i == 3000) {                   // 25 s into the turn
      for (int r = 0; r < 360; ++r) {  // three seconds of the same frame
        f.frame_time();
        f.send(lines[i]);
      }
      EXPECT_EQ(f.bridge.pipeline_state(), MachineState::kFrozen);
      // Brought to rest within the limits (not stopped dead on the pose it had).
      const std::size_t k = f.poses.size();
      EXPECT_EQ(f.poses[k - 1].vector(), f.poses[k - 2].vector());
    }
    f.frame_time();
  }
  EXPECT_EQ(f.bridge.counts().duplicate, 360U);
  EXPECT_GT(f.bridge.counts().idle_steps, 300U);
  EXPECT_EQ(f.bridge.pipeline_state(), MachineState::kRunning);
  std::vector<Vector6d> q;
  for (const Pose& p : f.poses) q.push_back(test::actuators_of(m, p));
  const test::MachineLimits l = test::limits_of(m);
  test::expect_within(q, l.lo, l.hi, l.v_max, l.a_max, *f.bridge.h());
}

// The host drops to 60 Hz for a while: each frame fills two steps, the change is
// reported, and so is the return.
TEST(Live, FrameRateChangeIsReportedAndFilled) {
  const Machine m = report_gantry();
  std::ostringstream events;
  live::Bridge b(auto_options(), factory(m), nullptr, &events);
  const std::vector<std::string> lines = datagrams();
  double now = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i > 2000 && i < 4000 && i % 2 == 1) continue;  // 60 Hz
    b.receive(lines[i], now += 1.0 / 120, kHost);
    (void)b.tick(now);
  }
  EXPECT_EQ(b.counts().rate_changes, 2U);
  EXPECT_EQ(b.counts().filled, 1000U) << b.counts().off_step << " off-step";
  EXPECT_EQ(b.counts().frames, test::flown_frames(lines) - 1000U);
  EXPECT_NE(events.str().find("frame rate changed: about 60"), std::string::npos) << events.str();
}

// FlightGear's generic protocol (data/flightgear/washout.xml) carries the same signals:
// the same frames decode to the same samples, and its freeze flag freezes.
TEST(Live, FlightgearProtocolDecodesAsTheJsbsimStream) {
  live::Decoder jsb("jsbsim"), fg("flightgear");
  const std::vector<std::string> lines = datagrams();
  (void)jsb.decode(lines[0]);
  const replay::JsbsimColumns c = *replay::JsbsimColumns::find(
      {"Time", "vc-kts", "a-pilot-x-ft sec2", "a-pilot-y-ft sec2", "a-pilot-z-ft sec2", "phi-rad",
       "theta-rad", "psi-rad", "p-rad sec", "q-rad sec", "r-rad sec", "gravity-ft sec2",
       "h-agl-ft"});
  for (std::size_t i = 1; i < lines.size(); i += 97) {
    std::vector<std::string_view> cells;
    const std::string line = lines[i].substr(0, lines[i].size() - 1);
    io::split_cells(line, cells);
    std::string fgline;
    for (std::size_t k : {c.t, c.phi, c.theta, c.psi, c.p, c.q, c.r, c.ax, c.ay, c.az, *c.g})
      fgline += std::string(cells[k]) + ",";
    fgline += "0\n";
    const live::Decoded a = jsb.decode(lines[i]), b = fg.decode(fgline);
    ASSERT_EQ(a.kind, live::Decoded::Kind::kFrame);
    ASSERT_EQ(b.kind, live::Decoded::Kind::kFrame) << fgline;
    EXPECT_EQ(a.frame.t, b.frame.t);
    EXPECT_EQ(a.frame.sample.accel, b.frame.sample.accel);
    EXPECT_EQ(a.frame.sample.omega, b.frame.sample.omega);
    EXPECT_EQ(a.frame.sample.attitude.phi, b.frame.sample.attitude.phi);
    EXPECT_EQ(a.frame.sample.attitude.theta, b.frame.sample.attitude.theta);
    EXPECT_EQ(a.frame.sample.attitude.psi, b.frame.sample.attitude.psi);
    EXPECT_FALSE(b.paused);
    fgline.replace(fgline.size() - 2, 1, "1");
    EXPECT_TRUE(fg.decode(fgline).paused);
  }
  EXPECT_EQ(fg.decode("1,2,3\n").kind, live::Decoded::Kind::kTruncated);
  EXPECT_EQ(fg.decode("1,2,3,4,5,6,7,8,nan,10,11,0\n").kind, live::Decoded::Kind::kGarbage);
  // FlightGear's start-up frames: zeros, gravity included.
  EXPECT_EQ(fg.decode("0,0,0,0,0,0,0,0,0,-32,0,0\n").kind, live::Decoded::Kind::kGarbage);
  EXPECT_EQ(live::Decoder("jsbsim").decode(lines[5]).kind, live::Decoded::Kind::kUnlabelled);
}

// The table of hosts: every name makes its decoder, an unknown one is refused naming them.
TEST(HostFormats, TableNamesEveryHost) {
  const std::vector<std::string> names = live::host_format_names();
  EXPECT_EQ(names, (std::vector<std::string>{"jsbsim", "flightgear", "xplane", "dcs", "msfs"}));
  for (const std::string& n : names) EXPECT_NE(live::host_format(n).make(), nullptr) << n;
  try {
    (void)live::host_format("p3d");
    ADD_FAILURE() << "p3d taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("jsbsim, flightgear, xplane, dcs, msfs"),
              std::string::npos);
  }
  live::Options o;
  o.format = "il2";
  EXPECT_THROW(o.validate(), std::invalid_argument);
}

// X-Plane's packets, built here byte by byte from "Exchanging Data with X-Plane" (little-
// endian int32 and float32, no padding): the bridge's RREF requests are "RREF" NUL, int32
// freq, int32 index, the path in 400 chars; a reply "RREF," and {int32 index, float32
// value} pairs; a DATA packet "DATA" and a byte, {int32 row, 8 float32} rows.
std::string le32(std::uint32_t u) {
  std::string s;
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((u >> (8 * i)) & 0xffU));
  return s;
}
std::string le_float(float f) {
  std::uint32_t u = 0;
  std::memcpy(&u, &f, sizeof u);
  return le32(u);
}

TEST(HostFormats, XplaneRrefRequestsAndReplies) {
  live::Decoder x("xplane");
  const std::vector<std::string> sub = x.host().subscribe(), unsub = x.host().unsubscribe();
  const char* paths[] = {"sim/time/total_flight_time_sec", "sim/flightmodel/position/phi",
                         "sim/flightmodel/position/theta", "sim/flightmodel/position/psi",
                         "sim/flightmodel/position/P",     "sim/flightmodel/position/Q",
                         "sim/flightmodel/position/R",     "sim/flightmodel/forces/g_axil",
                         "sim/flightmodel/forces/g_side",  "sim/flightmodel/forces/g_nrml"};
  ASSERT_EQ(sub.size(), 10U);
  ASSERT_EQ(unsub.size(), 10U);
  for (std::uint32_t i = 0; i < 10; ++i) {
    std::string want = std::string("RREF", 5) + le32(60) + le32(i) + paths[i];
    want.resize(413, '\0');
    EXPECT_EQ(sub[i], want) << i;
    want.replace(5, 4, le32(0));
    EXPECT_EQ(unsub[i], want) << i;
  }
  // Level flight at 2 deg of pitch, heading 90, rolling at 3 deg/s; the time 12.5 s.
  const float v[10] = {12.5F, 0.0F, 2.0F, 90.0F, 3.0F, 0.0F, 0.0F, -0.0348995F, 0.0F, 0.9993908F};
  std::string reply = "RREF,";
  for (std::uint32_t i : {9U, 3U, 0U, 1U, 2U, 4U, 5U, 6U, 7U, 8U})
    reply += le32(i) + le_float(v[i]);
  const live::Decoded d = x.decode(reply);
  ASSERT_EQ(d.kind, live::Decoded::Kind::kFrame);
  EXPECT_EQ(d.frame.t, 12.5);
  EXPECT_EQ(d.resolution, std::ldexp(1.0, -20));  // a float's ulp at 8 <= t < 16
  EXPECT_NEAR(d.frame.sample.attitude.theta, 2 * M_PI / 180, 1e-8);
  EXPECT_NEAR(d.frame.sample.attitude.psi, M_PI / 2, 1e-7);
  EXPECT_NEAR(d.frame.sample.omega.x(), 3 * M_PI / 180, 1e-8);
  EXPECT_LT(d.frame.sample.accel.norm(), 1e-4);
  // X-Plane 12 may end the tag with NUL: the fifth byte is not read.
  std::string nul = reply;
  nul[4] = '\0';
  EXPECT_EQ(x.decode(nul).kind, live::Decoded::Kind::kFrame);
  EXPECT_EQ(x.decode(reply.substr(0, reply.size() - 8)).kind, live::Decoded::Kind::kTruncated);
  EXPECT_EQ(x.decode(reply.substr(0, reply.size() - 3)).kind, live::Decoded::Kind::kTruncated);
  EXPECT_EQ(x.decode("RPOS,xxxx").kind, live::Decoded::Kind::kGarbage);
  std::string nan = reply;
  nan.replace(nan.size() - 4, 4, le_float(std::numeric_limits<float>::quiet_NaN()));
  EXPECT_EQ(x.decode(nan).kind, live::Decoded::Kind::kGarbage);
  // Rolled over: |phi| beyond 2 pi is no attitude.
  std::string wild = "RREF,";
  for (std::uint32_t i = 0; i < 10; ++i) wild += le32(i) + le_float(i == 1 ? 1000.0F : v[i]);
  EXPECT_EQ(x.decode(wild).kind, live::Decoded::Kind::kImplausible);
}

TEST(HostFormats, XplaneDataRows) {
  live::Decoder x("xplane");
  auto row = [](std::uint32_t index, std::vector<float> values) {
    values.resize(8, -999.0F);
    std::string s = le32(index);
    for (float f : values) s += le_float(f);
    return s;
  };
  // Level flight at 2 deg of pitch: normal 0.99939, axial +0.0349 (forward, row 4's sign).
  const std::string rows =
      row(1, {-999, -999, 40.0F}) + row(4, {-999, -999, -999, -999, 0.9993908F, 0.0348995F, 0.0F}) +
      row(16, {0.0F, 0.05F, 0.0F}) + row(17, {2.0F, 0.0F, 180.0F}) + row(3, {100, 100, 100});
  const live::Decoded d = x.decode("DATA*" + rows);
  ASSERT_EQ(d.kind, live::Decoded::Kind::kFrame);
  EXPECT_EQ(d.frame.t, 40.0);
  EXPECT_NEAR(d.frame.sample.attitude.theta, 2 * M_PI / 180, 1e-8);
  EXPECT_NEAR(d.frame.sample.omega.x(), 0.05, 1e-8);  // P, rad/s
  EXPECT_LT(d.frame.sample.accel.norm(), 1e-4);
  EXPECT_EQ(x.decode("DATA*" + rows.substr(36)).kind, live::Decoded::Kind::kTruncated);  // no times
  EXPECT_EQ(x.decode("DATA*" + rows.substr(1)).kind, live::Decoded::Kind::kTruncated);
}

TEST(HostFormats, DcsLines) {
  live::Decoder dcs("dcs");
  const live::Decoded d = dcs.decode("washout-dcs,1,3.25,0.02,0.5,1.5,0.1,-0.2,0.3,0,1,0\n");
  ASSERT_EQ(d.kind, live::Decoded::Kind::kFrame);
  EXPECT_EQ(d.frame.t, 3.25);
  EXPECT_EQ(d.frame.sample.attitude.phi, 0.5);
  EXPECT_EQ(d.frame.sample.attitude.theta, 0.02);
  EXPECT_EQ(d.frame.sample.omega, Vector3d(0.1, 0.3, 0.2));
  EXPECT_EQ(dcs.decode("washout-dcs,1,3.25,0.02\n").kind, live::Decoded::Kind::kTruncated);
  EXPECT_EQ(dcs.decode("washout-dcs,2,3.25,0.02,0.5,1.5,0.1,-0.2,0.3,0,1,0\n").kind,
            live::Decoded::Kind::kGarbage);
  EXPECT_EQ(dcs.decode("3.25,0.02,0.5,1.5,0.1,-0.2,0.3,0,1,0,1,1\n").kind,
            live::Decoded::Kind::kGarbage);
  EXPECT_EQ(dcs.decode("washout-dcs,1,3.25,0.02,0.5,1.5,0.1,-0.2,0.3,0,nan,0\n").kind,
            live::Decoded::Kind::kGarbage);
}

// The MSFS program's line (docs/hosts.md, "MSFS"): SimConnect's own numbers, degrees and
// feet, through hosts::sample_from_msfs; bank left and pitch down positive there.
TEST(HostFormats, MsfsLines) {
  live::Decoder msfs("msfs");
  const live::Decoded d =
      msfs.decode("washout-msfs,1,12.5,-30,-5,90,1,2,3,0.5,-0.25,4\n");  // bank right 30, nose up 5
  ASSERT_EQ(d.kind, live::Decoded::Kind::kFrame);
  EXPECT_EQ(d.frame.t, 12.5);
  EXPECT_NEAR(d.frame.sample.attitude.phi, 30.0 * M_PI / 180, 1e-15);
  EXPECT_NEAR(d.frame.sample.attitude.theta, 5.0 * M_PI / 180, 1e-15);
  EXPECT_NEAR(d.frame.sample.attitude.psi, 90.0 * M_PI / 180, 1e-15);
  const AircraftSampled s =
      hosts::sample_from_msfs(-30, -5, 90, Vector3d(1, 2, 3), Vector3d(0.5, -0.25, 4));
  EXPECT_EQ(d.frame.sample.omega, s.omega);
  EXPECT_EQ(d.frame.sample.accel, s.accel);
  EXPECT_EQ(msfs.decode("washout-msfs,1,12.5,-30\n").kind, live::Decoded::Kind::kTruncated);
  EXPECT_EQ(msfs.decode("washout-dcs,1,12.5,-30,-5,90,1,2,3,0.5,-0.25,4\n").kind,
            live::Decoded::Kind::kGarbage);
}

// Random values in each host's own layout (fixed seed): X-Plane's RREF replies with the ten
// indices in any order and DATA rows 1, 4, 16, 17, their floats any bit pattern or a number
// of any size; DCS's lines with numbers of any size.  Whatever comes out as a frame is
// finite and inside the plausibility ranges; the rest is refused, none read past its end.
TEST(HostFormats, RandomValuesGiveOnlyPlausibleFrames) {
  std::mt19937 rng(41);
  auto value = [&]() {
    if (rng() % 16 == 0) {  // any bit pattern: NaN, infinities, denormals
      const auto u = static_cast<std::uint32_t>(rng());
      float f = 0;
      std::memcpy(&f, &u, sizeof f);
      return f;
    }
    return static_cast<float>(std::ldexp(double(rng() % 2001) - 1000.0, int(rng() % 16) - 10));
  };
  std::size_t frames = 0, refused = 0;
  live::Decoder x("xplane"), dcs("dcs");
  for (int k = 0; k < 30000; ++k) {
    std::string datagram;
    live::Decoder* d = &x;
    if (k % 3 == 0) {
      std::vector<std::uint32_t> order = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
      std::shuffle(order.begin(), order.end(), rng);
      datagram = "RREF,";
      for (std::uint32_t i : order) datagram += le32(i) + le_float(value());
    } else if (k % 3 == 1) {
      datagram = "DATA*";
      for (std::uint32_t row : {1U, 4U, 16U, 17U}) {
        datagram += le32(row);
        for (int i = 0; i < 8; ++i) datagram += le_float(value());
      }
    } else {
      d = &dcs;
      datagram = "washout-dcs,1";
      for (int i = 0; i < 10; ++i) datagram += "," + io::format_double(double(value()));
      datagram += "\n";
    }
    if (rng() % 8 == 0) datagram.resize(rng() % datagram.size());  // cut short
    const live::Decoded out = d->decode(datagram);
    if (out.kind != live::Decoded::Kind::kFrame) {
      ++refused;
      continue;
    }
    ++frames;
    ASSERT_TRUE(std::isfinite(out.frame.t));
    ASSERT_FALSE(hosts::implausible(out.frame.t, out.frame.sample, kStandardGravity));
  }
  std::printf("%zu random datagrams taken as frames, all plausible; %zu refused\n", frames,
              refused);
  EXPECT_GT(frames, 100U);
  EXPECT_GT(refused, 1000U);
}

// FlightGear's /accelerations/pilot/* against the recorded flight: the c172p holds its
// height in a turn that steepens to 47 deg of bank, where the specific force reaches
// -1.4 g in z.  Converted with JSBSim's signs, the inertial vertical acceleration stays
// near zero (with the opposite sign it would be near 2 g), and the horizontal one is the
// turn's centripetal acceleration, g tan(phi), to within what the climb and the
// sideslip leave.
TEST(Live, FlightgearSpecificForceHasJsbsimSigns) {
  std::ifstream in(std::string(WASHOUT_DATA_DIR) + "/flightgear/c172p-turn.udp.txt");
  live::Decoder fg("flightgear");
  double sum_z = 0, worst_horizontal = 0;
  int n = 0;
  for (std::string l; std::getline(in, l);) {
    if (l[0] == '#') continue;
    const live::Decoded d = fg.decode(l);
    ASSERT_EQ(d.kind, live::Decoded::Kind::kFrame);
    if (d.frame.t < 20) continue;  // settled
    const AircraftSampled& a = d.frame.sample;
    sum_z += a.accel.z();
    const double centripetal = 32.2 * std::tan(a.attitude.phi);
    worst_horizontal =
        std::max(worst_horizontal, std::abs(a.accel.head<2>().norm() - std::abs(centripetal)));
    ++n;
  }
  ASSERT_GT(n, 500);
  std::printf(
      "%d settled frames: mean vertical inertial acceleration %.3f ft/s^2, horizontal "
      "within %.3f ft/s^2 of g tan(phi)\n",
      n, sum_z / n, worst_horizontal);
  EXPECT_LT(std::abs(sum_z / n), 2.0);
  EXPECT_LT(worst_horizontal, 4.0);
}

// The binary packet, read back byte by byte as a platform would.
TEST(Live, PlatformPacketsCarryTheCommand) {
  PlatformCommand c;
  c.t = 12.5;
  c.head = Pose{Vector3d(0.5, -1.25, 2.0), GimbalAnglesd{0.1, -0.2, 0.3}};
  c.actuators << 1, 2, 3, 4, 5, 6;
  c.state = MachineState::kFrozen;
  c.limited = 5;
  const std::string b = live::encode(live::PlatformFormat::kBinary, 77, c);
  ASSERT_EQ(b.size(), live::kPlatformPacketSize);
  EXPECT_EQ(b.substr(0, 4), "WSHT");
  auto u = [&b](std::size_t at, int n) {
    std::uint64_t v = 0;
    for (int i = n - 1; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
    return v;
  };
  auto d = [&u](std::size_t at) {
    const std::uint64_t bits = u(at, 8);
    double v;
    std::memcpy(&v, &bits, 8);
    return v;
  };
  EXPECT_EQ(u(4, 2), 1U);
  EXPECT_EQ(u(6, 2), static_cast<std::uint64_t>(MachineState::kFrozen));
  EXPECT_EQ(u(8, 4), 77U);
  EXPECT_EQ(u(12, 4), 5U);
  EXPECT_EQ(d(16), 12.5);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(d(24 + 8 * i), c.head.vector()[i]);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(d(72 + 8 * i), c.actuators[i]);
  EXPECT_EQ(live::encode(live::PlatformFormat::kCsv, 77, c),
            "washout,77,12.5,frozen,5,0.5,-1.25,2,0.1,-0.2,0.3,1,2,3,4,5,6\n");
}

// A jump in host time beyond the watchdog (a reposition) is never filled step by step:
// the machine parks and engages anew on the host's frames after it.
TEST(Live, HostTimeJumpParksAndEngagesAnew) {
  const Machine m = report_gantry();
  std::ostringstream events;
  live::Bridge b(auto_options(), factory(m), nullptr, &events);
  const std::vector<std::string> lines = datagrams();
  double now = 0;
  for (std::size_t i = 0; i < 3000; ++i) {
    b.receive(lines[i], now += 1.0 / 120, kHost);
    (void)b.tick(now);
  }
  b.receive(lines[9000], now += 1.0 / 120, kHost);  // 50 s later in host time
  EXPECT_EQ(b.counts().jumps, 1U);
  EXPECT_EQ(b.counts().filled, 0U);
  EXPECT_EQ(b.pipeline_state(), MachineState::kParking);
  for (std::size_t i = 9001; b.pipeline_state() != MachineState::kEngaging && i < 10000; ++i) {
    b.receive(lines[i], now += 1.0 / 120, kHost);
    (void)b.tick(now);
  }
  EXPECT_EQ(b.pipeline_state(), MachineState::kEngaging) << events.str();
}

// Rows kept as numbers (a log's rows, to read back).
struct Rows : replay::RowSink {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  void columns(const std::vector<std::string>& n) override { names = n; }
  void row(const double* v) override { rows.emplace_back(v, v + names.size()); }
};

// The machine's log says what the machine did, tick by tick, where the law's log cannot: a
// jump in host time parks the pipeline at once (its log goes from the turn to the next
// engagement), while the machine, by its log, drives back to its park pose over its park
// time, every tick inside its limits, on a clock that advances a tick a row.
TEST_P(LiveOnMachine, MachineLogSaysWhatTheMachineDid) {
  const Machine& m = GetParam();
  live::Options o = auto_options();
  o.rate = 120.0;
  Rows log;
  live::Bridge b(o, factory(m), nullptr, nullptr);
  b.log_machine(&log);
  const std::vector<std::string> lines = datagrams();
  double now = 0;
  auto feed = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i) {
      b.receive(lines[i], now += 1.0 / 120, kHost);
      (void)b.tick(now);
    }
  };
  feed(0, 4800);  // 40 s into the turn, the cab displaced
  const std::size_t before_jump = log.rows.size();
  feed(9000, 9001);  // 50 s later in host time; then the host waits for the machine
  for (int k = 0; k < static_cast<int>(120 * (m.park_time + 2)); ++k)
    (void)b.tick(now += 1.0 / 120);
  ASSERT_EQ(b.counts().jumps, 1U);
  ASSERT_EQ(log.names, live::machine_log_columns());
  ASSERT_EQ(log.rows.size(), b.counts().commands);
  const auto col = [&](const char* name) {
    return static_cast<std::size_t>(std::find(log.names.begin(), log.names.end(), name) -
                                    log.names.begin());
  };
  std::vector<Vector6d> actuators;
  std::size_t parking = 0, parked = 0;
  for (std::size_t k = 0; k < log.rows.size(); ++k) {
    const std::vector<double>& r = log.rows[k];
    if (k > 0) {
      EXPECT_NEAR(r[col("wall")] - log.rows[k - 1][col("wall")], 1.0 / 120, 1e-9);
      EXPECT_EQ(r[col("seq")], log.rows[k - 1][col("seq")] + 1);
    }
    Vector6d a;
    for (int i = 0; i < 6; ++i) a[i] = r[col("actuator_1") + static_cast<std::size_t>(i)];
    actuators.push_back(a);
    const auto state = static_cast<MachineState>(static_cast<int>(r[col("state")]));
    if (k >= before_jump && parking == 0 && state == MachineState::kParking) parking = k;
    if (parking > 0 && parked == 0 && state == MachineState::kParked) parked = k;
  }
  // Displaced before the jump; then parking, tick by tick, to the park pose.
  const std::vector<double>& last_run = log.rows[before_jump - 1];
  EXPECT_EQ(last_run[col("state")], static_cast<double>(MachineState::kRunning));
  EXPECT_GT(std::abs(last_run[col("x_c")]) + std::abs(last_run[col("phi_c")]), 1e-3);
  ASSERT_GT(parking, 0U) << "the machine's log shows no park";
  EXPECT_LE(parking - before_jump, 60U) << "parking more than half a second after the jump";
  ASSERT_GT(parked, parking) << "the machine's log never reaches the park pose";
  EXPECT_GE(double(parked - parking) / 120, 0.5 * m.park_time);
  EXPECT_TRUE(test::actuators_of(m, m.park_pose).isApprox(actuators[parked], 1e-9));
  const test::MachineLimits l = test::limits_of(m);
  test::expect_within(actuators, l.lo, l.hi, l.v_max, l.a_max, 1.0 / 120);
}

TEST(Live, InterruptParksThenEnds) {
  const Machine m = hexapod_generic();
  Feed f(m);
  const std::vector<std::string> lines = datagrams();
  for (std::size_t i = 0; i < 2000; ++i) {
    f.send(lines[i]);
    f.frame_time();
  }
  f.bridge.interrupt();
  EXPECT_EQ(f.bridge.pipeline_state(), MachineState::kParking);
  f.send(lines[2000]);
  EXPECT_EQ(f.bridge.counts().ignored, 1U);
  for (int k = 0; k < 500 && !f.bridge.done(); ++k) (void)f.bridge.tick(f.now += 1.0 / 60);
  EXPECT_TRUE(f.bridge.done());
  EXPECT_TRUE(f.bridge.command().reference.vector().isZero(0.0));
}

TEST(Live, OptionsAreValidated) {
  live::Options o = auto_options();
  o.rate = 0;
  EXPECT_THROW(live::Bridge(o, factory(report_gantry())), std::invalid_argument);
  o = {};
  o.h = -1;
  EXPECT_THROW(live::Bridge(o, factory(report_gantry())), std::invalid_argument);
}

// The platform's side, on a simulated wall clock: a 20-Hz host (the stream's every sixth
// frame) made adversarial, the platform ticking at `rate`.  Every packet is taken as the
// platform takes it, at its tick: actuators inside their travel, their first and second
// differences over the tick inside the velocity and acceleration limits; the stream starts
// and ends parked at exact neutral, with no gap in its sequence.
struct Adversary {
  double speed = 1.0;      // host time over wall time
  double first_gap = 0.0;  // the first frame this much before the second (host and wall)
  int burst = 1;           // frames arriving together
  double jitter = 0.0;     // each arrival up to this late, s (order kept)
  double drop = 0.0;       // fraction of frames lost
  bool garbage = false;    // random datagrams among the frames
  double pause_at = -1.0;  // host time at which the host pauses for 2 s (its time stands)
};

struct PlatformRun {
  std::vector<PlatformCommand> packets;
  live::Counts counts;
  std::optional<double> h;
  std::string events;
  double real_time_factor = NAN;
  std::size_t starved_while_streaming = 0;  // starved ticks up to the last frame's arrival
};

PlatformRun run_platform(const Machine& m, const Adversary& a, double rate, double seconds,
                         live::Options o = auto_options()) {
  o.rate = rate;
  std::ostringstream events;
  live::Bridge b(o, factory(m), nullptr, &events);
  const std::vector<std::string> lines = datagrams();
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  struct Arrival {
    double wall;
    std::string datagram;
  };
  std::vector<Arrival> arrivals{{0.0, lines[0]}};
  const auto time_of = [](const std::string& l) { return std::stod(l.substr(0, l.find(','))); };
  const double t0 = time_of(lines[1]);
  double pause_wall = 0.0;
  for (std::size_t i = 1; i < lines.size() && time_of(lines[i]) - t0 <= seconds; i += 6) {
    const double t = time_of(lines[i]) - t0;
    if (i > 1 && unit(rng) < a.drop) continue;
    double wall = 0.2 + a.first_gap + t / a.speed + pause_wall;
    if (a.pause_at >= 0 && t >= a.pause_at && pause_wall == 0.0) {
      for (double w = 0; w < 2.0; w += 0.05) arrivals.push_back({wall + w, lines[i]});
      pause_wall = 2.0;
      wall += 2.0;
    }
    arrivals.push_back({wall, lines[i]});
    if (a.garbage && unit(rng) < 0.2) arrivals.push_back({wall, "x,1,,nan\n"});
    if (a.garbage && unit(rng) < 0.1) arrivals.push_back({wall, std::string(30, '\xff')});
  }
  if (a.first_gap > 0) {  // the first frame, a_first_gap earlier in both clocks
    std::string first = lines[1];
    first.replace(0, first.find(','), io::format_double(t0 - a.first_gap));
    arrivals.insert(arrivals.begin() + 1, {0.2, first});
  }
  for (std::size_t i = 1; i < arrivals.size(); ++i) {
    if (a.burst > 1)
      arrivals[i].wall = arrivals[std::min(arrivals.size() - 1, (i / a.burst + 1) * a.burst)].wall;
    if (a.jitter > 0) arrivals[i].wall += a.jitter * unit(rng);
    arrivals[i].wall = std::max(arrivals[i].wall, arrivals[i - 1].wall);
  }
  PlatformRun run;
  const double tick = 1.0 / rate;
  std::size_t next = 0;
  bool parked_after_end = false;
  for (long k = 0; !parked_after_end && k < static_cast<long>((arrivals.back().wall + 15) * rate);
       ++k) {
    const double now = double(k) * tick;
    while (next < arrivals.size() && arrivals[next].wall <= now)
      b.receive(arrivals[next++].datagram, now, kHost);
    (void)b.tick(now);
    if (next < arrivals.size()) run.starved_while_streaming = b.counts().starved;
    run.packets.push_back(b.command());
    // Two seconds parked after the last frame: the end of the stream.
    parked_after_end = next == arrivals.size() && b.state() == MachineState::kParked &&
                       b.pipeline_state() == MachineState::kParked &&
                       now > arrivals.back().wall + 2.0 + m.park_time;
  }
  EXPECT_TRUE(parked_after_end) << "not parked at the end";
  run.counts = b.counts();
  run.h = b.h();
  run.events = events.str();
  run.real_time_factor = b.real_time_factor();
  return run;
}

void expect_inside_at_the_tick(const Machine& m, const PlatformRun& run, double rate) {
  ASSERT_FALSE(run.packets.empty());
  std::vector<Vector6d> q;
  q.reserve(run.packets.size());
  bool engaged = false;
  for (const PlatformCommand& c : run.packets) {
    q.push_back(c.actuators);
    engaged |= c.state == MachineState::kRunning;
    // The actuators are the pose's (independently: from the head pose sent).
    const Vector6d from_pose = test::actuators_of(m, m.reference_from_head(c.head));
    ASSERT_LE((from_pose - c.actuators).cwiseAbs().maxCoeff(), 1e-9);
  }
  EXPECT_TRUE(engaged) << run.events;
  const test::MachineLimits l = test::limits_of(m);
  test::expect_within(q, l.lo, l.hi, l.v_max, l.a_max, 1.0 / rate);
  const Vector6d neutral = test::actuators_of(m, Pose{});
  for (const PlatformCommand* c : {&run.packets.front(), &run.packets.back()}) {
    EXPECT_EQ(c->state, MachineState::kParked);
    EXPECT_TRUE(c->head.vector().isZero(0.0));
    EXPECT_EQ(c->actuators, neutral);
  }
}

TEST_P(LiveOnMachine, PacketsAreInsideAtTheTickWhateverTheHostDoes) {
  const Machine& m = GetParam();
  const std::pair<const char*, Adversary> cases[] = {
      {"nominal", {}},
      {"first frames 1 s apart", {1.0, 1.0}},
      {"bursts of 5", {1.0, 0.0, 5}},
      {"jitter 30 ms", {1.0, 0.0, 1, 0.03}},
      {"2x real time", {2.0}},
      {"0.5x real time", {0.5}},
      {"20 % dropped", {1.0, 0.0, 1, 0.0, 0.2}},
      {"garbage", {1.0, 0.0, 1, 0.0, 0.0, true}},
      {"paused 2 s", {1.0, 0.0, 1, 0.0, 0.0, false, 10.0}},
  };
  for (double rate : {60.0, 1000.0}) {
    for (const auto& [name, a] : cases) {
      if (rate > 100 && std::string(name) != "nominal" && std::string(name) != "bursts of 5")
        continue;
      SCOPED_TRACE(std::string(name) + " at " + std::to_string(rate) + " Hz");
      const PlatformRun run = run_platform(m, a, rate, 25.0);
      expect_inside_at_the_tick(m, run, rate);
      // The law's step is the host's frame interval, never its first interval.
      ASSERT_TRUE(run.h);
      EXPECT_NEAR(*run.h, 0.05, 1e-6) << run.events;
    }
  }
}

// A host off real time is seen and said; its motion cannot leave the limits (above).
TEST(Live, HostOffRealTimeIsReported) {
  const Machine m = report_gantry();
  for (double speed : {2.0, 0.5}) {
    const PlatformRun run = run_platform(m, {speed}, 60.0, 12.0);
    EXPECT_GE(run.counts.not_real_time, 1U) << run.events;
    EXPECT_NE(run.events.find("x real time"), std::string::npos) << run.events;
  }
  const PlatformRun run = run_platform(m, {}, 60.0, 12.0);
  EXPECT_EQ(run.counts.not_real_time, 0U) << run.events;
  EXPECT_NEAR(run.real_time_factor, 1.0, 0.05);
}

// The staircase of a held command is gone: at 60 Hz from a 20-Hz host, the packets'
// velocity on the gantry's x axis changes smoothly (the B-spline's slope is a blend of
// the law's first differences): no tick-to-tick velocity step beyond what a_max allows,
// and the limit stage at the tick rarely has to act.
TEST(Live, TwentyHertzHostIsPlayedSmoothlyAtSixty) {
  const Machine m = report_gantry();
  const PlatformRun run = run_platform(m, {}, 60.0, 25.0);
  EXPECT_LT(double(run.counts.limited), 0.01 * double(run.counts.commands))
      << run.counts.limited << " of " << run.counts.commands << " packets limited";
  EXPECT_EQ(run.starved_while_streaming, 0U);
}

// Silence parks on the next tick after the watchdog: within 100 ms of the frame that did
// not come (the watchdog's default is one frame interval + 0.1 s).
TEST(Live, SilenceParksWithinATenthOfASecond) {
  const Machine m = report_gantry();
  live::Options o = auto_options();
  o.rate = 60.0;
  live::Bridge b(o, factory(m), nullptr, nullptr);
  const std::vector<std::string> lines = datagrams();
  double now = 0, last_frame = 0;
  std::size_t i = 1;
  b.receive(lines[0], now, kHost);
  for (long k = 0; k < 60 * 30; ++k) {
    now = double(k) / 60.0;
    while (i < 6 * 20 * 20 && 0.05 * double(i / 6) <= now) {  // 20 s at 20 Hz
      b.receive(lines[i], now, kHost);
      last_frame = now;
      i += 6;
    }
    (void)b.tick(now);
    if (b.pipeline_state() == MachineState::kParking) break;
  }
  ASSERT_EQ(b.pipeline_state(), MachineState::kParking);
  EXPECT_LE(now - (last_frame + 0.05), 0.1 + 1.0 / 60.0 + 1e-9);
  EXPECT_EQ(b.counts().watchdog_parks, 1U);
}

// The controls: an emergency stop holds the machine within its limits wherever it was and
// ignores the host; engage is refused until park; park takes it home; engage engages.
TEST_P(LiveOnMachine, EmergencyStopHoldsThenParkParks) {
  const Machine& m = GetParam();
  live::Options o = auto_options();
  o.rate = 100.0;
  live::Bridge b(o, factory(m), nullptr, nullptr);
  const std::vector<std::string> lines = datagrams();
  std::vector<Vector6d> q;
  std::size_t i = 0;
  double now = 0;
  auto run_for = [&](double seconds) {
    for (double end = now + seconds; now < end; now += 0.01) {
      for (int k = 0; k < 1 + (i == 0); ++k) b.receive(lines[i++ % lines.size()], now, kHost);
      (void)b.tick(now);
      q.push_back(b.command().actuators);
    }
  };
  run_for(20.0);
  ASSERT_EQ(b.state(), MachineState::kRunning);
  EXPECT_EQ(b.control("estop", live::Authority::kOwner, "test"), "ok estop");
  run_for(3.0);
  EXPECT_EQ(b.state(), MachineState::kStopped);
  const Vector6d held = b.command().actuators;
  run_for(1.0);
  EXPECT_EQ(b.command().actuators, held) << "not at rest while stopped";
  EXPECT_EQ(b.control("engage", live::Authority::kOwner, "test").rfind("refused", 0), 0U);
  EXPECT_EQ(b.control("park", live::Authority::kOwner, "test"), "ok park");
  run_for(m.park_time + 1.0);
  EXPECT_EQ(b.state(), MachineState::kParked);
  EXPECT_EQ(b.command().actuators, test::actuators_of(m, Pose{}));
  EXPECT_EQ(b.control("engage", live::Authority::kOwner, "test"), "ok engage: on the next frame");
  run_for(1.0);
  EXPECT_EQ(b.pipeline_state(), MachineState::kEngaging);
  EXPECT_EQ(b.control("warp", live::Authority::kOwner, "test").rfind("refused", 0), 0U);
  EXPECT_NE(b.control("status", live::Authority::kOwner, "test").find("state="), std::string::npos);
  const test::MachineLimits l = test::limits_of(m);
  test::expect_within(q, l.lo, l.hi, l.v_max, l.a_max, 0.01);
}

// --on-pause park: the host's pause parks; its time moving on engages anew.
TEST(Live, PauseParksWhenAsked) {
  const Machine m = report_gantry();
  live::Options o = auto_options();
  o.on_pause = live::OnPause::kPark;
  const PlatformRun run = run_platform(m, {1.0, 0.0, 1, 0.0, 0.0, false, 10.0}, 60.0, 20.0, o);
  EXPECT_NE(run.events.find("parking: host paused"), std::string::npos) << run.events;
  std::size_t engagements = 0;
  for (std::size_t at = run.events.find("engaged at"); at != std::string::npos;
       at = run.events.find("engaged at", at + 1))
    ++engagements;
  EXPECT_EQ(engagements, 2U) << run.events;
  expect_inside_at_the_tick(m, run, 60.0);
}

}  // namespace
}  // namespace washout
