// Who may move the seat (docs/hosts.md, "Threat model"): the live bridge's logic driven
// datagram by datagram on a simulated wall clock, a host playing the recorded steep turn
// (data/jsbsim/steep-turn.udp.txt at 20 Hz) and other sources attacking it.  The same
// attacks over real sockets, with the platform's stream captured: tests/live_attacks.py.

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "live.hpp"
#include "live_fixtures.hpp"

namespace washout {
namespace {

using test::auto_options;
using test::datagrams;
using test::factory;
using test::kHost;

const live::Source kAttacker{0x7f000001U, 6000};
const live::Source kRemote{0xc0000201U, 5600};  // 192.0.2.1: TEST-NET-1, not loopback

// A host at 20 Hz (every 6th frame of the 120-Hz recording) and a platform at 60 Hz; the
// wall clock advances a tick at a time.
struct Rig {
  explicit Rig(live::Options o = {}) : bridge(at_60_hz(o), factory(machine), nullptr, &events) {}
  static live::Options at_60_hz(live::Options o) {
    o.rate = 60.0;
    return o;
  }
  // Runs `seconds` of wall clock: the host's frames on time (from frame `next`), `extra`
  // before each tick.
  template <class Extra>
  void run(double seconds, Extra&& extra, bool host = true) {
    for (const double end = now + seconds; now < end; now += 1.0 / 60.0) {
      while (host && next < lines.size() && 0.05 * double(sent) <= now - start) {
        bridge.receive(lines[next], now, kHost);
        next += next == 0 ? 1 : 6;
        ++sent;
      }
      extra();
      states.push_back(bridge.tick(now).state);
    }
  }
  void run(double seconds, bool host = true) {
    run(
        seconds, [] {}, host);
  }
  [[nodiscard]] bool moved_since(std::size_t from) const {
    for (std::size_t i = from; i < states.size(); ++i)
      if (states[i] == MachineState::kEngaging || states[i] == MachineState::kRunning) return true;
    return false;
  }
  std::string owner(const char* word) {
    return bridge.control(word, live::Authority::kOwner, "test");
  }
  std::string anyone(const char* word) {
    return bridge.control(word, live::Authority::kAllowed, "127.0.0.1:6000");
  }

  const Machine machine = report_gantry();
  std::ostringstream events;
  live::Bridge bridge;
  std::vector<std::string> lines = datagrams();
  std::size_t next = 0, sent = 0;
  double now = 0.0, start = 0.0;
  std::vector<MachineState> states;
};

// The default engages only on the owner's word; an estop from anyone holds, and only the
// owner's park releases it.
TEST(LiveSecurity, OnlyTheOwnerEngagesAndReleases) {
  Rig r;
  r.run(2.0);
  EXPECT_FALSE(r.moved_since(0)) << "engaged without the owner";
  EXPECT_EQ(r.anyone("engage").rfind("refused: engage needs the owner", 0), 0U);
  r.run(1.0);
  EXPECT_FALSE(r.moved_since(0));
  EXPECT_EQ(r.owner("engage"), "ok engage: on the next frame");
  r.run(5.0);
  ASSERT_TRUE(r.moved_since(0));
  EXPECT_EQ(r.anyone("estop"), "ok estop");
  const std::size_t stopped_at = r.states.size();
  r.run(1.0);
  EXPECT_EQ(r.bridge.state(), MachineState::kStopped);
  for (const char* word : {"park", "engage"})
    EXPECT_EQ(r.anyone(word).rfind("refused", 0), 0U) << word;
  EXPECT_EQ(r.owner("engage").rfind("refused: stopped", 0), 0U);
  r.run(2.0);
  EXPECT_FALSE(r.moved_since(stopped_at + 1));
  EXPECT_EQ(r.bridge.state(), MachineState::kStopped);
  EXPECT_TRUE(r.bridge.estopped());
  EXPECT_EQ(r.owner("park"), "ok park");
  EXPECT_FALSE(r.bridge.estopped());
  r.run(r.machine.park_time + 1.0);
  EXPECT_EQ(r.bridge.state(), MachineState::kParked);
  EXPECT_FALSE(r.moved_since(stopped_at + 1)) << "released and engaged without the owner's engage";
  EXPECT_EQ(r.owner("engage"), "ok engage: on the next frame");
  r.run(2.0);
  EXPECT_TRUE(r.moved_since(stopped_at + 1));
  EXPECT_EQ(r.anyone("warp\n"), "refused: unknown command (engage, park, estop, status)");
  EXPECT_EQ(r.events.str().find("warp"), std::string::npos) << "an unknown command was echoed";
}

// An estop sent before the law's step is measured holds through the platform stage's
// rebuild.
TEST(LiveSecurity, EstopBeforeTheStepIsMeasuredHolds) {
  Rig r(auto_options());
  r.run(0.2);
  ASSERT_FALSE(r.bridge.h());
  EXPECT_EQ(r.anyone("estop"), "ok estop");
  r.run(5.0);
  ASSERT_TRUE(r.bridge.h()) << "the step was never measured";
  EXPECT_FALSE(r.moved_since(0));
  EXPECT_EQ(r.bridge.state(), MachineState::kStopped);
  EXPECT_EQ(r.anyone("engage").rfind("refused", 0), 0U);
  EXPECT_EQ(r.owner("engage").rfind("refused: stopped", 0), 0U);
  r.run(1.0);
  EXPECT_FALSE(r.moved_since(0));
}

// A second sender ahead in host time, with its own labels, drives none of the law's
// steps: the pipeline's poses are those of the host alone, its datagrams counted foreign.
TEST(LiveSecurity, SecondSenderDrivesNothing) {
  Rig alone(auto_options()), attacked(auto_options());
  std::vector<Pose> a, b;
  alone.run(10.0, [&] { a.push_back(alone.bridge.pipeline_command().reference); });
  std::size_t k = 0;
  std::vector<std::string> names = {
      "<LABELS>",          "Time",      "a-pilot-z-ft sec2", "a-pilot-y-ft sec2",
      "a-pilot-x-ft sec2", "phi-rad",   "theta-rad",         "psi-rad",
      "p-rad sec",         "q-rad sec", "r-rad sec"};
  std::string permuted;
  for (const std::string& n : names) permuted += (permuted.empty() ? "" : ",") + n;
  attacked.run(10.0, [&] {
    const double t = attacked.now + 0.12;
    const double ay = (k++ % 2) ? 25.0 : -25.0;
    attacked.bridge.receive(permuted + "\n", attacked.now, kAttacker);
    attacked.bridge.receive(std::to_string(t) + ",-30," + std::to_string(ay) + ",0,0,0,0,0,0,0\n",
                            attacked.now, kAttacker);
    b.push_back(attacked.bridge.pipeline_command().reference);
  });
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    ASSERT_EQ(a[i].vector(), b[i].vector()) << "step " << i << " differs";
  EXPECT_EQ(attacked.bridge.counts().foreign, 2 * k);
  EXPECT_EQ(attacked.bridge.counts().frames, alone.bridge.counts().frames);
  ASSERT_TRUE(attacked.bridge.host());
  EXPECT_EQ(*attacked.bridge.host(), kHost);
}

// The host named (Options::host) is the only one: the first to stream from elsewhere
// pins nothing.
TEST(LiveSecurity, NamedHostIsTheOnlyOne) {
  live::Options o = auto_options();
  o.host = live::Source{kHost.address, 0};  // the address, any port
  Rig r(o);
  r.run(0.0);
  r.bridge.receive(r.lines[0], 0.0, live::Source{0x7f000002U, 5600});  // 127.0.0.2
  r.run(4.0);
  EXPECT_TRUE(r.moved_since(0));
  EXPECT_EQ(*r.bridge.host(), kHost);
  EXPECT_EQ(r.bridge.counts().foreign, 1U);
  // Sources beyond loopback are foreign unless allowed.
  Rig remote(auto_options());
  remote.bridge.receive(remote.lines[0], 0.0, kRemote);
  EXPECT_FALSE(remote.bridge.host());
  EXPECT_EQ(remote.bridge.counts().foreign, 1U);
  EXPECT_FALSE(remote.bridge.control_datagram("estop", kRemote)) << "answered a source not allowed";
  live::Options allowing = auto_options();
  allowing.allow.push_back(live::Network::parse("192.0.2.0/24"));
  Rig allowed(allowing);
  allowed.bridge.receive(allowed.lines[0], 0.0, kRemote);
  EXPECT_EQ(*allowed.bridge.host(), kRemote);
  EXPECT_THROW((void)live::Network::parse("0.0.0.0/0"), std::invalid_argument);
  EXPECT_THROW((void)live::Network::parse("300.1.1.1"), std::invalid_argument);
}

// Labels are taken before the host's first frame only: a permuted line later swaps no
// columns, and `<LABELS>,Time` parks nothing.
TEST(LiveSecurity, LabelsAfterTheStreamAreRefused) {
  Rig r(auto_options());
  r.run(7.0);  // past the settle and the engage fade: running
  ASSERT_TRUE(r.moved_since(0));
  r.bridge.receive("<LABELS>,Time\n", r.now, kHost);
  const std::size_t from = r.states.size();
  r.run(2.0);
  EXPECT_EQ(r.bridge.counts().labels_refused, 1U);
  EXPECT_EQ(r.bridge.counts().unlabelled, 0U);
  EXPECT_EQ(r.states.back(), MachineState::kRunning);
  EXPECT_TRUE(r.moved_since(from));
}

// Values no flight gives are refused and counted; the machine runs on as before.
TEST(LiveSecurity, ImplausibleFramesAreRefused) {
  Rig r(auto_options());
  r.run(7.0);  // running
  // The recorded labels: Time, vc-kts, a-pilot-x, a-pilot-y, a-pilot-z, phi, theta, psi, p,
  // q, r, gravity, h-agl.
  const double t = 0.05 * double(r.sent) + 100.0;
  auto frame = [&](double tt, double ay, double phi, double p, double g) {
    return std::to_string(tt) + ",100,0," + std::to_string(ay) + ",-32," + std::to_string(phi) +
           ",0,0," + std::to_string(p) + ",0,0," + std::to_string(g) + ",100\n";
  };
  const live::Counts before = r.bridge.counts();
  for (const std::string& d :
       {frame(t, 1e4, 0, 0, 32.17), frame(t, 0, 1e300, 0, 32.17), frame(t, 0, 0, 1e6, 32.17),
        frame(t, 0, 0, 0, 1e6), frame(1e300, 0, 0, 0, 32.17)})
    r.bridge.receive(d, r.now, kHost);
  EXPECT_EQ(r.bridge.counts().implausible - before.implausible, 5U);
  EXPECT_EQ(r.bridge.counts().frames, before.frames);
  r.run(1.0);
  EXPECT_EQ(r.states.back(), MachineState::kRunning);
  EXPECT_EQ(hosts::implausible(0.0, AircraftSampled{}, kStandardGravity), nullptr);
}

// Host time bounded: frames 1e-300 s apart give no step (parked, measured again), and a
// regular host after them engages.
TEST(LiveSecurity, StepOutsideItsRangeIsRefused) {
  Rig r(auto_options());
  const std::string tail = r.lines[1].substr(r.lines[1].find(','));
  r.bridge.receive(r.lines[0], 0.0, kHost);
  for (int k = 0; k < 9; ++k) {
    r.bridge.receive(std::to_string(k) + "e-300" + tail, r.now, kHost);
    r.run(0.05, false);
  }
  EXPECT_FALSE(r.bridge.h());
  EXPECT_GE(r.bridge.counts().bad_step, 1U);
  EXPECT_FALSE(r.moved_since(0));
  r.next = 7;  // the recording from its second 20-Hz frame: host time moves on
  r.start = r.now;
  r.run(5.0);
  ASSERT_TRUE(r.bridge.h());
  EXPECT_DOUBLE_EQ(*r.bridge.h(), 0.05);
  EXPECT_TRUE(r.moved_since(0));
}

// The watchdog is fed by stepped frames only: a host that sends nothing but stale frames
// parks, as a silent one does, within the watchdog and a tick.
TEST(LiveSecurity, StaleFramesDoNotFeedTheWatchdog) {
  Rig r(auto_options());
  r.run(7.0);  // past the settle and the engage fade
  ASSERT_EQ(r.states.back(), MachineState::kRunning);
  const double silent_from = r.now;
  double parked_at = -1;
  r.run(
      2.0,
      [&] {
        r.bridge.receive(r.lines[1], r.now, kHost);      // t = 0: late
        r.bridge.receive(r.lines[1], r.now, kAttacker);  // and from elsewhere
        if (parked_at < 0 && r.bridge.pipeline_state() == MachineState::kParking) parked_at = r.now;
      },
      false);
  ASSERT_GE(parked_at, 0) << "stale frames kept the machine running";
  EXPECT_LE(parked_at - silent_from, r.bridge.watchdog() + 2.0 / 60.0);
  EXPECT_EQ(r.bridge.counts().watchdog_parks, 1U);
}

// With the owner's engage (the default), a park of any cause waits for the owner again:
// a host that falls silent and comes back does not re-engage the machine by itself.
TEST(LiveSecurity, AfterAParkOnlyTheOwnerEngagesAgain) {
  Rig r;
  EXPECT_EQ(r.owner("engage"), "ok engage: on the next frame");
  r.run(5.0);
  ASSERT_TRUE(r.moved_since(0));
  r.run(r.machine.park_time + 1.0, false);  // silent: the watchdog parks
  ASSERT_EQ(r.bridge.state(), MachineState::kParked);
  const std::size_t parked_at = r.states.size();
  r.start = r.now - 0.05 * double(r.sent);  // the host comes back on its own clock
  r.run(3.0);
  EXPECT_FALSE(r.moved_since(parked_at)) << "re-engaged without the owner";
  EXPECT_EQ(r.owner("engage"), "ok engage: on the next frame");
  r.run(2.0);
  EXPECT_TRUE(r.moved_since(parked_at));
}

// A host whose time runs far ahead of the wall clock parks.
TEST(LiveSecurity, HostFarAheadOfTheWallClockParks) {
  Rig r(auto_options());
  r.run(4.0);  // engaged after the host's start-up
  ASSERT_TRUE(r.moved_since(0));
  // Ten frames a tick: 10x real time.
  r.run(
      3.0,
      [&] {
        for (int k = 0; k < 10 && r.next < r.lines.size(); ++k, r.next += 6)
          r.bridge.receive(r.lines[r.next], r.now, kHost);
      },
      false);
  EXPECT_GE(r.bridge.counts().ahead, 1U);
  EXPECT_NE(r.bridge.pipeline_state(), MachineState::kRunning);
}

// Slow first frames do not raise the watchdog or the delay past their bounds, and frames
// far apart fill no more than kMaxStepsPerFrame steps (a jump).
TEST(LiveSecurity, WatchdogDelayAndFillAreBounded) {
  Rig r(auto_options());
  r.bridge.receive(r.lines[0], 0.0, kHost);
  for (int k = 0; k < 9; ++k) r.bridge.receive(r.lines[1 + 6 * k], 2.0 * k, kHost);  // 2 s apart
  ASSERT_TRUE(r.bridge.h());
  EXPECT_LE(r.bridge.watchdog(), live::kMaxDefaultWatchdog);
  live::Options o = auto_options();
  o.watchdog = 1.0;
  o.h = 1e-4;
  Rig fine(o);
  fine.run(4.0);
  EXPECT_EQ(fine.bridge.counts().jumps, 0U) << "a 0.05-s frame interval at h = 1e-4: 500 steps";
  EXPECT_GT(fine.bridge.counts().filled, 400 * fine.bridge.counts().frames);
  fine.next += 12;  // two frames lost: 0.15 s, 1500 steps, more than a frame may fill
  fine.run(0.2);
  EXPECT_EQ(fine.bridge.counts().jumps, 1U);
  for (double bad : {1e-300, 1e-5, 0.5}) {
    live::Options b;
    b.h = bad;
    EXPECT_THROW(b.validate(), std::invalid_argument) << bad;
  }
  live::Options slow;
  slow.rate = 0.001;
  EXPECT_THROW(slow.validate(), std::invalid_argument);
  slow.rate = 60;
  slow.watchdog = 5.0;
  EXPECT_THROW(slow.validate(), std::invalid_argument);
}

// The events stream is bounded: a flood of refused controls writes at most the budget.
TEST(LiveSecurity, EventsAreBounded) {
  Rig r(auto_options());
  for (int k = 0; k < 100000; ++k) (void)r.anyone("engage");
  r.run(1.0);
  std::size_t lines = 0;
  for (char c : r.events.str()) lines += c == '\n';
  EXPECT_LE(lines, std::size_t(5 * 20) + 5);
  EXPECT_GE(r.bridge.counts().events_dropped, 99000U);
  EXPECT_EQ(r.bridge.counts().controls_refused, 100000U);
}

// The log stops at its bound, counting what it did not write.
TEST(LiveSecurity, LogIsBounded) {
  std::ostringstream os;
  replay::CsvSink csv(os);
  live::LimitedSink log(csv, 3);
  log.columns({"a", "b"});
  const double row[2] = {1.0, 2.0};
  for (int k = 0; k < 10; ++k) log.row(row);
  EXPECT_EQ(os.str(), "a,b\n1,2\n1,2\n1,2\n");
  EXPECT_EQ(log.rows(), 10U);
}

}  // namespace
}  // namespace washout
