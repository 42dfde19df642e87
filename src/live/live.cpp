// The bridge's logic (live.hpp's Bridge): who may move the seat, the host's time held to
// its bounds, the pipeline stepped on the law's grid, the platform's stage at its tick.
#include "live.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace washout::live {

namespace {

// A control word without its trailing blanks and line ends.
std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' '))
    s.remove_suffix(1);
  return s;
}

// Status replies a second on the control socket, at most.
constexpr double kStatusReplies = 50.0;
// The step the motion system is first made at, before the host's is measured: the
// platform's park pose and limits do not depend on it.
constexpr double kNominalStep = 1.0 / 120.0;

PlatformClock platform_clock(const Options& o) {
  PlatformClock c;
  c.tick = 1.0 / o.rate;
  return c;
}

}  // namespace

Bridge::Bridge(const Options& options, SystemFactory system, replay::RowSink* log,
               std::ostream* events)
    : options_((options.validate(), options)),
      system_(std::move(system)),
      log_(log),
      events_(events),
      decoder_(options.format),
      platform_(
          app::platform_stage(system_(options.h.value_or(kNominalStep)), platform_clock(options))),
      event_budget_(options.event_rate, 4.0 * options.event_rate),
      status_budget_(kStatusReplies, kStatusReplies),
      armed_(options.engage == Engage::kAuto) {
  measuring_.reserve(kStepFrames);
  if (options_.watchdog) watchdog_ = *options_.watchdog;
  if (options_.host && options_.host->port != 0) host_ = options_.host;
}

// A line on the events stream, within a budget of event_rate lines a second (a burst of
// four seconds' worth): a host or a sender that makes an event of every datagram cannot
// fill the disk.  `always`: the emergency stop's lines, never dropped.
void Bridge::event(const std::string& line, bool always) {
  if (!events_) return;
  if (!event_budget_.take(now_, always)) {
    ++counts_.events_dropped;
    return;
  }
  *events_ << "washout live: " << line << std::endl;
}

const Command& Bridge::pipeline_command() const {
  static const Command neutral{};
  return session_ ? session_->command() : neutral;
}

MachineState Bridge::pipeline_state() const {
  return session_ ? session_->state() : MachineState::kParked;
}

// The one host: the source named (Options::host), or pinned by the first valid datagram;
// every other source is counted and named in an event the first time (16 at most).
bool Bridge::from_host(const Source& from) const {
  if (host_) return from == *host_;
  return !options_.host || from.address == options_.host->address;
}

void Bridge::receive(std::string_view datagram, double now, const Source& from) {
  now_ = now;
  ++counts_.datagrams;
  if (!options_.allowed(from) || !from_host(from)) {
    ++counts_.foreign;
    if (foreign_said_.size() < 16 &&
        std::find(foreign_said_.begin(), foreign_said_.end(), from) == foreign_said_.end()) {
      foreign_said_.push_back(from);
      const std::string why = !options_.allowed(from)
                                  ? std::string("not an allowed source (--allow-from)")
                              : host_ ? "not the host (" + host_->to_string() + ")"
                                      : "not the host named (" + options_.host->to_string() + ")";
      event("datagram from " + from.to_string() + " ignored: " + why);
    }
    return;
  }
  const Decoded d = decoder_.decode(datagram);
  if (!host_ && (d.kind == Decoded::Kind::kFrame || d.kind == Decoded::Kind::kLabels)) {
    host_ = from;  // what no host sends (garbage, a frame before labels) pins nothing
    event("host " + from.to_string() + " pinned: datagrams from any other source are ignored");
  }
  if (host_) last_heard_ = now;
  switch (d.kind) {
    case Decoded::Kind::kLabels:
      ++counts_.labels;
      if (!decoder_.host().labels_error().empty()) event(decoder_.host().labels_error());
      if (decoder_.host().standard_gravity_assumed() && !gravity_said_) {
        char said[96];
        std::snprintf(said, sizeof said,
                      "no accelerations/gravity-ft_sec2 column: the standard %.3f ft/s^2 is used",
                      kStandardGravity);
        event(said);
        gravity_said_ = true;
      }
      return;
    case Decoded::Kind::kLabelsRefused:
      if (counts_.labels_refused++ == 0) event("labels after the host's first frame refused");
      return;
    case Decoded::Kind::kGarbage: ++counts_.garbage; return;
    case Decoded::Kind::kTruncated: ++counts_.truncated; return;
    case Decoded::Kind::kUnlabelled: ++counts_.unlabelled; return;
    case Decoded::Kind::kImplausible:
      if (counts_.implausible++ == 0) event("a frame outside the plausibility ranges refused");
      return;
    case Decoded::Kind::kFrame:
      decoder_.host().lock_labels();  // the host's stream began: its labels are the ones
      accept(d, now);
      return;
  }
}

// Until the law's step is known: the first kStepFrames frames in order, their intervals'
// median the host's frame interval and the step (or --h); frames before a pause longer
// than the watchdog are dropped; the rest are stepped as they came, so that the log is the
// offline replay's.  A host that went back in time starts the measurement anew; without
// --h, a median outside [kMinStep, kMaxStep] is refused and measured again (with it, the
// host's interval only sizes the watchdog and the delay, both bounded).
void Bridge::measure(const Decoded& d, double now) {
  if (!measuring_.empty()) {
    const double dt = d.frame.t - measuring_.back().first.frame.t;
    if (dt == 0) {
      ++counts_.duplicate;
      return;
    }
    if (dt < 0) {
      ++counts_.late;
      counts_.ignored += measuring_.size();
      measuring_.clear();
    }
  }
  measuring_.emplace_back(d, now);
  last_stepped_ = now;
  if (measuring_.size() < kStepFrames) return;
  std::vector<double> intervals;
  for (std::size_t i = 1; i < measuring_.size(); ++i)
    intervals.push_back(measuring_[i].first.frame.t - measuring_[i - 1].first.frame.t);
  std::vector<double> sorted = intervals;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  double resolution = measuring_.front().first.resolution;
  for (const auto& m : measuring_) resolution = std::min(resolution, m.first.resolution);
  host_interval_ = hosts::step_of(sorted[sorted.size() / 2], resolution);
  if (!options_.h && !(host_interval_ >= kMinStep && host_interval_ <= kMaxStep)) {
    ++counts_.bad_step;
    event("host frame interval " + io::format_double(host_interval_) + " s outside [" +
          io::format_double(kMinStep) + ", " + io::format_double(kMaxStep) +
          "] s: parked, measuring again");
    counts_.ignored += measuring_.size() - 1;
    measuring_.erase(measuring_.begin(), measuring_.end() - 1);
    return;
  }
  // The longest wait for a frame seen so far, on the wall clock (a host that sends in
  // bursts, or drops frames, waits longer than its frame interval between them).
  double longest_wait = host_interval_;
  for (std::size_t i = 1; i < measuring_.size(); ++i)
    if (intervals[i - 1] <= host_interval_ + 0.1)
      longest_wait = std::max(longest_wait, measuring_[i].second - measuring_[i - 1].second);
  if (!options_.watchdog) watchdog_ = std::min(longest_wait + 0.1, kMaxDefaultWatchdog);
  std::size_t from = 0;
  for (std::size_t i = 0; i < intervals.size(); ++i)
    if (intervals[i] > watchdog_) from = i + 1;
  if (2 * from > intervals.size()) {  // most intervals are pauses: measure again
    counts_.ignored += from;
    measuring_.erase(measuring_.begin(), measuring_.begin() + static_cast<long>(from));
    return;
  }
  if (from > 0) {
    event("the host's first " + std::to_string(from) + " frame(s) dropped: a pause of " +
          io::format_double(intervals[from - 1]) + " s after");
    counts_.ignored += from;
  }
  h_ = options_.h.value_or(host_interval_);
  PlatformClock c = platform_.clock();
  // The longest wait, the tick a frame waits for, and a margin.
  c.delay = options_.delay.value_or(std::min(longest_wait, kMaxDefaultDelay) + c.tick + 0.01);
  c.max_lead = std::max(c.max_lead, 2 * c.delay);
  const app::MotionSystem system = system_(*h_);
  platform_ = app::platform_stage(system, c);
  if (estop_) platform_.stop();  // the latch is the bridge's: no rebuild releases it
  session_.emplace(system, log_, "live");
  clock_ = replay::FrameClock(*h_);
  event("host frame interval " + io::format_double(host_interval_) + " s (median of " +
        std::to_string(kStepFrames - 1) + "), the law's step " + io::format_double(*h_) + " s" +
        (options_.h ? " (--h)" : "") + ", playback delay " + io::format_double(c.delay) +
        " s, watchdog " + io::format_double(watchdog_) + " s");
  const std::vector<std::pair<Decoded, double>> frames(measuring_.begin() + static_cast<long>(from),
                                                       measuring_.end());
  measuring_.clear();
  // Their arrivals are not the latency's: they waited for the step, not for the machine.
  held_for_step_ = true;
  for (const auto& [f, arrival] : frames) accept(f, arrival);
  held_for_step_ = false;
}

void Bridge::watch_real_time(double t, double now) {
  if (!rt_anchor_) {
    rt_anchor_.emplace(now, t);
    return;
  }
  const double wall = now - rt_anchor_->first;
  if (wall < 2.0) return;
  real_time_factor_ = (t - rt_anchor_->second) / wall;
  rt_anchor_.emplace(now, t);
  const bool off = !(real_time_factor_ >= 0.8 && real_time_factor_ <= 1.25);
  if (off != off_real_time_) {
    off_real_time_ = off;
    if (off) ++counts_.not_real_time;
    event(off ? "host runs at " + io::format_double(std::round(real_time_factor_ * 100) / 100) +
                    "x real time (the machine's limits hold at any rate)"
              : std::string("host back to real time"));
  }
}

void Bridge::accept(const Decoded& d, double now) {
  if (interrupted_) {
    ++counts_.ignored;
    return;
  }
  if (!h_) {
    measure(d, now);
    return;
  }
  const MachineState st = session_->state();
  if (st == MachineState::kParking || estop_ || platform_.stopped() ||
      (st == MachineState::kParked && !armed_)) {
    ++counts_.ignored;
    return;
  }
  if (st == MachineState::kParked && hosts::in_startup(d.frame.t)) {
    ++counts_.startup;  // the host's start-up: no engagement begins on it (hosts.hpp)
    return;
  }
  if (st == MachineState::kParked) {  // a new engagement
    clock_.reset();
    rt_anchor_.reset();
    ahead_anchor_.reset();
  }
  using V = replay::FrameClock::Verdict;
  const std::optional<double> before = clock_.last();
  if (before &&
      (d.frame.t - *before > watchdog_ || d.frame.t - *before > double(kMaxStepsPerFrame) * *h_)) {
    // A jump in host time (a reposition, a restart, a stall longer than the watchdog, or
    // more steps than a frame may fill): never filled step by step; the machine parks and
    // engages anew.
    ++counts_.jumps;
    event("host time jumped by " + io::format_double(d.frame.t - *before) + " s");
    park("host time jumped");
    clock_.reset();
    return;
  }
  long n = 1;
  switch (clock_.next(d.frame.t, d.resolution)) {
    case V::kFirst: break;
    case V::kStep:
    case V::kGap: n = clock_.steps(); break;
    case V::kDuplicate:
      ++counts_.duplicate;
      // The host's time stopped: two repeats or more, or FlightGear's flag, is a pause.
      // The watchdog is fed (the host is there, paused), the frame is not stepped.
      last_stepped_ = now;
      if (++duplicates_in_a_row_ >= 2 || d.paused) pause();
      return;
    case V::kLate: ++counts_.late; return;
    case V::kOffStep:
      ++counts_.off_step;
      n = clock_.steps();
      break;
  }
  n = std::clamp(n, 1L, kMaxStepsPerFrame);
  duplicates_in_a_row_ = 0;
  last_stepped_ = now;
  if (d.paused) {
    ++counts_.paused;
    pause();
    return;
  }
  // Host time far ahead of the wall clock since the engagement: a host that runs away
  // (or lies) parks; the bound leaves a frame's slack and bursts.
  if (!ahead_anchor_) ahead_anchor_.emplace(now, d.frame.t);
  const double host_elapsed = d.frame.t - ahead_anchor_->second;
  const double wall_elapsed = now - ahead_anchor_->first;
  if (!held_for_step_ && host_elapsed > options_.max_time_factor * wall_elapsed + watchdog_ + 0.5) {
    ++counts_.ahead;
    event("host time ran " + io::format_double(host_elapsed) + " s in " +
          io::format_double(wall_elapsed) + " s of wall clock (over " +
          io::format_double(options_.max_time_factor) + "x)");
    park("host time ahead of the wall clock");
    clock_.reset();
    return;
  }
  watch_real_time(d.frame.t, now);
  if (session_->state() == MachineState::kFrozen && session_->resume() == Status::kOk) {
    event("host resumed");
  }
  counts_.filled += static_cast<std::size_t>(n - 1);
  // A frame rate below the pipeline's (frames several steps apart) is reported once it
  // holds for five frames, and so is the return to one step a frame.
  if ((n > 1) != slow_) {
    if (++against_ == 5) {
      slow_ = !slow_;
      against_ = 0;
      ++counts_.rate_changes;
      event(slow_ ? "host frame rate changed: about " + io::format_double(1.0 / (*h_ * double(n))) +
                        " Hz, each frame fills " + std::to_string(n) + " steps of the pipeline"
                  : std::string("host frame rate back to the pipeline's step"));
    }
  } else {
    against_ = 0;
  }
  // Frames missing in a gap: the pipeline steps on, the frame that ended it held (the gap
  // rule's one loop, replay::GapFill); only the frame's own step has its arrival.
  replay::GapFill(d.frame, n).each(*h_, [&](const replay::Frame& g, bool filled) {
    step(g, filled ? NAN : now);
  });
  ++counts_.frames;
}

void Bridge::step(const replay::Frame& f, double arrival) {
  const bool engaging = session_->state() == MachineState::kParked;
  try {
    session_->frame(f);
  } catch (const replay::ReplayError& e) {
    if (counts_.refused++ == 0) event(e.what());
    return;
  }
  if (engaging) event("engaged at host time " + io::format_double(f.t) + " s");
  last_frame_time_ = f.t;
  idling_ = false;
  push(f.t, held_for_step_ ? NAN : arrival);
}

// The pipeline's pose after a step at host time t goes to the machine's own stage.
void Bridge::push(double t, double arrival) {
  platform_.push(session_->command(), t + *h_, arrival);
}

void Bridge::pause() {
  const MachineState st = session_->state();
  if (st != MachineState::kRunning && st != MachineState::kEngaging) return;
  if (options_.on_pause == OnPause::kPark) {
    park("host paused");
  } else if (session_->freeze() == Status::kOk) {
    event("host paused: frozen");
  }
}

// Every park, whatever its cause; with --engage command the machine then waits for the
// owner's engage.
void Bridge::park(const char* why) {
  if (options_.engage == Engage::kCommand) armed_ = false;
  if (!session_) return;
  const MachineState st = session_->state();
  if (st == MachineState::kParked || st == MachineState::kParking) return;
  if (session_->park() == Status::kOk) event(std::string("parking: ") + why);
}

std::optional<std::string> Bridge::control_datagram(std::string_view datagram, const Source& from) {
  if (!options_.allowed(from)) {
    ++counts_.controls_refused;
    event("control datagram from " + from.to_string() + " dropped: not an allowed source");
    return std::nullopt;
  }
  // Status answers within a budget (kStatusReplies a second): a flood of them costs a
  // comparison each, so that the socket drains and no estop behind them is lost.
  const std::string_view word = trimmed(datagram);
  if (word == "status") {
    if (!status_budget_.take(now_)) {
      ++counts_.controls_refused;
      return std::nullopt;
    }
  }
  return control(word, Authority::kAllowed, from.to_string());
}

void Bridge::fault(const char* why) {
  ++counts_.late_writes;
  if (counts_.late_writes == 1) event(std::string("fault: ") + why, true);
  park(why);
}

void Bridge::interrupt() {
  interrupted_ = true;
  park("interrupted");
  if (platform_.stopped()) platform_.park();
}

std::string Bridge::control(std::string_view command, Authority who, const std::string& from) {
  command = trimmed(command);
  const bool owner = who == Authority::kOwner;
  const std::string by = " (" + from + ")";
  auto refuse = [&](const std::string& why) {
    ++counts_.controls_refused;
    event("control refused" + by + ": " + why);
    return "refused: " + why;
  };
  if (command == "estop") {
    ++counts_.controls;
    armed_ = false;
    estop_ = true;
    platform_.stop();
    park("emergency stop");
    event("emergency stop" + by + ": holding within the limits (the owner's park releases it)",
          true);
    return "ok estop";
  }
  if (command == "status") {
    ++counts_.controls;
    event("status" + by);
    return status();
  }
  if (command != "engage" && command != "park")
    return refuse("unknown command (engage, park, estop, status)");
  if (!owner)
    return refuse(std::string(command) + " needs the owner (the --owner socket or a signal)");
  ++counts_.controls;
  if (command == "engage") {
    if (estop_) return refuse("stopped (the owner's park first)");
    if (interrupted_) return refuse("ending");
    armed_ = true;
    event("engage commanded" + by);
    return "ok engage: on the next frame";
  }
  armed_ = false;
  park("commanded");
  if (estop_) {
    estop_ = false;
    if (platform_.park()) event("stopped: parking" + by + " (the emergency stop released)", true);
  }
  return "ok park";
}

std::string Bridge::status() const {
  const PlatformCommand& c = platform_.command();
  const double limited =
      counts_.commands ? 100.0 * double(counts_.limited) / double(counts_.commands) : 0.0;
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "washout status: state=%s pipeline=%s armed=%d estop=%d host_interval_s=%.6g "
                "real_time=%.3g frames=%zu late=%zu lost_steps=%zu jumps=%zu garbage=%zu "
                "foreign=%zu implausible=%zu packets=%zu limited_pct=%.3g starved=%zu lead_s=%.4g "
                "t=%.6g",
                std::string(to_string(c.state)).c_str(),
                std::string(to_string(pipeline_state())).c_str(), armed_ ? 1 : 0, estop_ ? 1 : 0,
                host_interval_, real_time_factor_, counts_.frames, counts_.late, counts_.filled,
                counts_.jumps, counts_.garbage + counts_.truncated, counts_.foreign,
                counts_.implausible, counts_.commands, limited, platform_.starved(),
                platform_.lead(), c.t);
  return buf;
}

const PlatformCommand& Bridge::tick(double now) {
  now_ = now;
  if (!start_) start_ = now;
  const double heard = now - last_heard_.value_or(*start_);
  if (options_.idle_timeout && heard > *options_.idle_timeout && !interrupted_) {
    event("no frame for " + io::format_double(*options_.idle_timeout) + " s: ending");
    interrupt();
  }
  if (session_) {
    const MachineState st = session_->state();
    const double silent = now - last_stepped_.value_or(*start_);
    if ((st == MachineState::kRunning || st == MachineState::kEngaging ||
         st == MachineState::kFrozen) &&
        silent > watchdog_) {
      ++counts_.watchdog_parks;
      park("host silent (watchdog)");
    }
    // Frozen or parking, the pipeline steps on the wall clock without a sample (the law
    // held), its poses played as any others.
    const MachineState now_st = session_->state();
    if (now_st == MachineState::kFrozen || now_st == MachineState::kParking) {
      // Half a step back, so that a platform ticking at 1/h gets one step a tick.
      if (!idling_) idle_clock_ = now - 0.5 * *h_;
      idling_ = true;
      // At most a second's worth of steps a tick (a clock that jumped is not caught up).
      long budget = std::max(1L, static_cast<long>(1.0 / *h_));
      while (idle_clock_ + *h_ <= now && budget-- > 0 && session_->idle() == Status::kOk) {
        idle_clock_ += *h_;
        ++counts_.idle_steps;
        push(last_frame_time_, NAN);  // the host's time stands: the last frame's
        if (session_->state() == MachineState::kParked) {
          event("parked");
          break;
        }
      }
      if (idle_clock_ + *h_ <= now) idle_clock_ = now - 0.5 * *h_;
    } else {
      idling_ = false;
    }
  }
  const MachineState was = platform_.command().state;
  const PlatformCommand& c = platform_.tick();
  if (c.state != was && c.state == MachineState::kParked && was == MachineState::kParking)
    event("machine at its park pose");
  platform_.each_new_latency(now, [this](double l) { latencies_.push_back(l); });
  counts_.starved = platform_.starved();
  counts_.skipped = platform_.skips();
  if (c.limited != 0) ++counts_.limited;
  if (interrupted_ && c.state == MachineState::kParked && pipeline_state() == MachineState::kParked)
    done_ = true;
  if (options_.status_interval > 0 &&
      (!last_status_ || now - *last_status_ >= options_.status_interval)) {
    last_status_ = now;
    if (events_) *events_ << status() << std::endl;
  }
  seq_ = static_cast<std::uint32_t>(counts_.commands++);
  if (machine_log_ != nullptr) {
    if (!machine_log_started_) machine_log_->columns(machine_log_columns());
    machine_log_started_ = true;
    std::array<double, 17> row{now - *start_, c.t, double(seq_), double(static_cast<int>(c.state))};
    const Vector6d head = c.head.vector();
    for (int i = 0; i < 6; ++i) {
      row[static_cast<std::size_t>(4 + i)] = head[i];
      row[static_cast<std::size_t>(10 + i)] = c.actuators[i];
    }
    row[16] = double(c.limited);
    machine_log_->row(row.data());
  }
  return c;
}

std::vector<std::string> machine_log_columns() {
  std::vector<std::string> names = {"wall", "t",   "seq",   "state",   "x_c",
                                    "y_c",  "z_c", "phi_c", "theta_c", "psi_c"};
  for (int i = 1; i <= 6; ++i) names.push_back("actuator_" + std::to_string(i));
  names.emplace_back("limited");
  return names;
}

Percentiles percentiles(std::vector<double> v) {
  Percentiles p;
  if (v.empty()) return p;
  std::sort(v.begin(), v.end());
  auto at = [&v](double q) {
    return v[static_cast<std::size_t>(std::ceil(q * double(v.size()))) - 1];
  };
  p.p50 = at(0.5);
  p.p99 = at(0.99);
  p.max = v.back();
  return p;
}

}  // namespace washout::live
