// washout live --listen HOST:PORT --format jsbsim|flightgear|xplane|dcs|msfs --machine NAME|FILE
//              [--xplane HOST:PORT]
//              [--send HOST:PORT | --serial DEV] [--rate HZ] [--log FILE.csv]
//              [--machine-log FILE.csv] [...]
//              [the parameter table's options]
// The live bridge (src/live): a host's frames over UDP through the one pipeline, the
// platform's packets out at its own tick.

#include "live.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "command.hpp"
#include "csv.hpp"
#include "options.hpp"
#include "platform_output.hpp"

namespace washout::cli {

namespace {

// The logs' files: where they go and how many rows each may hold.
struct LogOptions {
  std::string law, machine;
  std::size_t max_rows = 2000000;
};

// One log's file, at most `max_rows` rows (live::LimitedSink); nothing for an empty path.
class LogFile {
 public:
  LogFile(const std::string& option, const std::string& path, std::size_t max_rows) {
    if (path.empty()) return;
    file_.open(path, std::ios::binary | std::ios::trunc);
    if (!file_) throw std::runtime_error(option + " " + path + ": cannot open");
    csv_.emplace(file_);
    sink_.emplace(*csv_, max_rows);
  }
  [[nodiscard]] washout::live::LimitedSink* sink() { return sink_ ? &*sink_ : nullptr; }
  void flush() { file_.flush(); }
  // Where it was written, and whether it stopped at its bound.
  void report(const char* what, const std::string& path) const {
    if (!sink_) return;
    if (sink_->rows() > sink_->max_rows())
      std::printf("the %s stopped at %zu rows (--log-max-rows): %zu not written\n", what,
                  sink_->max_rows(), sink_->rows() - sink_->max_rows());
    std::printf("wrote %s\n", path.c_str());
  }

 private:
  std::ofstream file_;
  std::optional<washout::replay::CsvSink> csv_;
  std::optional<washout::live::LimitedSink> sink_;
};

// The live bridge (src/live): the host's frames over UDP through the one pipeline, the
// platform's commands out at its rate; counts and latency printed at the end.
int cmd_live(const washout::live::Options& options, const washout::live::Endpoints& endpoints,
             const std::vector<std::string>& allow_from,
             const washout::live::PlatformOutput& output, const std::string& send,
             const ParameterOptions& po, const LogOptions& logs) {
  washout::live::check_endpoints(options, endpoints);
  const washout::Machine machine = po.required_machine("the live bridge drives one");
  // The bridge makes it at a nominal step first: a bad option fails before any frame.
  auto system = [&](double h) { return po.system(h); };
  LogFile law_log("--log", logs.law, logs.max_rows);
  LogFile machine_log("--machine-log", logs.machine, logs.max_rows);
  washout::live::Bridge bridge(options, system, law_log.sink(), &std::cerr);
  bridge.log_machine(machine_log.sink());
  const std::unique_ptr<washout::live::PlatformEncoder> encoder =
      washout::live::make_encoder(output, machine);
  std::unique_ptr<washout::live::PlatformSink> sink;
  if (!output.serial.empty() || !send.empty())
    sink = washout::live::make_sink(output, send, 1.0 / options.rate);
  if (!output.serial.empty()) {
    // A serial write blocks the tick: the packets must fit the line's rate (10 bits a byte).
    const std::size_t bytes = encoder->encode(0, bridge.command()).size();
    if (double(bytes) * 10.0 * options.rate > double(output.baud))
      throw std::runtime_error("--serial: " + std::to_string(bytes) + "-byte packets at " +
                               washout::io::format_double(options.rate) + " Hz need more than " +
                               std::to_string(output.baud) + " baud");
  }
  const std::string to = !output.serial.empty() ? output.serial + " (serial)"
                         : send.empty()         ? std::string("nowhere (no --send)")
                                                : send;
  std::string allowed = "loopback";
  for (const std::string& a : allow_from) allowed += ", " + a;
  std::fprintf(stderr,
               "washout live: listening on %s (%s), machine %s, %g Hz %s packets to %s; sources "
               "taken: %s; host %s; engage %s; owner %s\n",
               endpoints.listen.c_str(), options.format.c_str(), machine.name.c_str(), options.rate,
               output.format.c_str(), to.c_str(), allowed.c_str(),
               options.host ? options.host->to_string().c_str() : "the first to stream",
               options.engage == washout::live::Engage::kAuto ? "auto" : "by the owner",
               endpoints.owner.empty() ? "by signal (SIGUSR2 engage, SIGUSR1 park)"
                                       : endpoints.owner.c_str());
  washout::live::run(bridge, options, endpoints, *encoder, sink.get());
  law_log.flush();
  machine_log.flush();
  const washout::live::Counts& n = bridge.counts();
  std::printf(
      "datagrams %zu: frames %zu, labels %zu, garbage %zu, truncated %zu, unlabelled %zu, "
      "duplicate %zu, late %zu, paused %zu, start-up %zu, ignored %zu (of the frames: off-step "
      "%zu, refused "
      "%zu); steps filled %zu, without a frame %zu; time jumps %zu; frame-rate changes %zu; "
      "off real time %zu; watchdog parks %zu; controls %zu; packets sent %zu, limited at the "
      "tick %zu, starved %zu, playback skips %zu; foreign %zu, implausible %zu, labels refused "
      "%zu, step refused "
      "%zu, ahead of the wall clock %zu, controls refused %zu, late writes %zu, event lines "
      "dropped %zu\n",
      n.datagrams, n.frames, n.labels, n.garbage, n.truncated, n.unlabelled, n.duplicate, n.late,
      n.paused, n.startup, n.ignored, n.off_step, n.refused, n.filled, n.idle_steps, n.jumps,
      n.rate_changes, n.not_real_time, n.watchdog_parks, n.controls, n.commands, n.limited,
      n.starved, n.skipped, n.foreign, n.implausible, n.labels_refused, n.bad_step, n.ahead,
      n.controls_refused, n.late_writes, n.events_dropped);
  law_log.report("log", logs.law);
  machine_log.report("machine log", logs.machine);
  const washout::live::Percentiles l = washout::live::percentiles(bridge.latencies());
  std::printf(
      "latency, frame received to the first packet that carries it: p50 %.3f ms, p99 %.3f ms, "
      "max %.3f ms (%zu frames)\n",
      1e3 * l.p50, 1e3 * l.p99, 1e3 * l.max, bridge.latencies().size());
  return 0;
}

// --host ADDR[:PORT]: a numeric IPv4 address, and a port (0 or none: any port of it).
live::Source host_source(const std::string& text) {
  const std::size_t colon = text.find(':');
  const live::Network n = live::Network::parse(text.substr(0, colon));
  if (n.mask != 0xffffffffU)
    throw std::invalid_argument("--host " + text + ": one address, not a network");
  live::Source s{n.address, 0};
  if (colon != std::string::npos) {
    const std::string port = text.substr(colon + 1);
    if (port.empty() || port.size() > 5 ||
        port.find_first_not_of("0123456789") != std::string::npos || std::stoi(port) > 65535)
      throw std::invalid_argument("--host " + text + ": the port is not 0-65535");
    s.port = static_cast<std::uint16_t>(std::stoi(port));
  }
  return s;
}

class Live : public Command {
 public:
  CLI::App* add(CLI::App& app) override {
    CLI::App* live = app.add_subcommand(
        "live", "the live bridge: a host's frames over UDP in, the platform's commands out");
    live->add_option("--listen", endpoints_.listen, "HOST:PORT the host's frames arrive at")
        ->required();
    std::string formats;
    for (const live::HostFormat& f : live::host_formats())
      formats += std::string(formats.empty() ? "" : "; ") + f.name + ": " + f.help;
    live->add_option("--format", live_.format, formats)
        ->required()
        ->check(CLI::IsMember(live::host_format_names()));
    live->add_option("--xplane", endpoints_.host_requests,
                     "HOST:PORT X-Plane takes requests at (its UDP port, 49000 by default): the "
                     "bridge subscribes there to the datarefs it reads (RREF), renews the "
                     "subscription every second and ends it at the end; the replies come to "
                     "--listen");
    live->add_option("--send", send_, "HOST:PORT the platform's packets go to (UDP)");
    live->add_option("--rate", live_.rate,
                     "the platform's tick: packets per second, 1 to 10000 (default 60)")
        ->check(CLI::Range(live::kMinRate, live::kMaxRate));
    live->add_option("--platform-format", output_.format,
                     "csv (text), binary (little-endian), template (--template), motion4sim "
                     "(Direct Motion Mode frame) or maestro (Pololu Maestro Set Target); "
                     "docs/hosts.md")
        ->check(CLI::IsMember({"csv", "binary", "template", "motion4sim", "maestro"}));
    live->add_option("--template", output_.templ,
                     "the packet of --platform-format template: text, escapes (\\n, \\xNN, <N>) "
                     "and placeholders <Axis1a>..<Axis6a> (actuators over their stroke), <Surge> "
                     "<Sway> <Heave> <Roll> <Pitch> <Yaw> (the head's pose over its range)");
    live->add_option("--bits", output_.bits, "bits per template value, 8-24 (default 16)")
        ->check(CLI::Range(8, 24));
    live->add_option("--encoding", output_.encoding,
                     "template values as binary (default), decimal or hex")
        ->check(CLI::IsMember({"binary", "decimal", "hex"}));
    live->add_option("--byte-order", output_.byte_order,
                     "binary template values big-endian (default) or little")
        ->check(CLI::IsMember({"big", "little"}));
    live->add_option("--start", output_.start, "sent once before the first packet");
    live->add_option("--stop", output_.stop, "sent once after the last packet (parked)");
    live->add_option("--pose-range", pose_range_,
                     "X,Y,Z,PHI,THETA,PSI: the half ranges of the pose placeholders (ft, rad)")
        ->expected(6)
        ->delimiter(',');
    live->add_option("--maestro-channel", output_.maestro_channel,
                     "the Maestro channel of actuator 1 (default 0)");
    live->add_option("--maestro-device", output_.maestro_device,
                     "-1 (default): the compact protocol; 0-127: the Pololu protocol's device");
    live->add_flag("--maestro-multiple", output_.maestro_multiple,
                   "one Set Multiple Targets command (Mini Maestro 12, 18, 24)");
    live->add_option("--maestro-pulse", maestro_pulse_,
                     "MIN_US,MAX_US: the pulse widths of the stroke's ends (default 1000,2000: "
                     "the middle at 1500)")
        ->expected(2)
        ->delimiter(',');
    live->add_option("--actuator-map", actuator_maps_,
                     "WHICH:ITEM[,ITEM...], repeatable, in order: an actuator's counts (template, "
                     "motion4sim, maestro); WHICH all or 1-6; ITEM invert, offset=K (counts added, "
                     "then clamped to the window) or window=LO-HI (the stroke's ends' counts, e.g. "
                     "SMC3's 100-923; default the format's range)")
        ->take_all();
    live->add_option("--serial", output_.serial,
                     "a serial device for the packets instead of --send (raw, 8N1)");
    live->add_option("--baud", output_.baud, "the serial port's rate (default 115200)");
    live->add_option("--serial-delay", output_.opening.delay,
                     "seconds to wait after the serial port opens, before the start string "
                     "(default 0; an Arduino-class board resets on open: 2)")
        ->check(CLI::Range(0.0, 10.0));
    live->add_option("--dtr", output_.opening.dtr,
                     "the serial port's DTR after the open: on, off or keep (default: as opened)")
        ->check(CLI::IsMember({"keep", "on", "off"}));
    live->add_option("--rts", output_.opening.rts,
                     "the serial port's RTS after the open: on, off or keep (default: as opened)")
        ->check(CLI::IsMember({"keep", "on", "off"}));
    live->add_option("--log", logs_.law,
                     "CSV of every frame stepped: the law's rows, on the host's clock (the "
                     "replay's columns)");
    live->add_option("--machine-log", logs_.machine,
                     "CSV of every packet sent: what the machine did at each tick, parks, holds "
                     "and stops included, on the bridge's clock and the host time it carries "
                     "(wall, t, seq, state, x_c ... psi_c, actuator_1 ... actuator_6, limited)");
    live->add_option("--log-max-rows", logs_.max_rows,
                     "each log stops after N rows (default 2000000: 4.6 h at 120 Hz)")
        ->check(CLI::PositiveNumber);
    live->add_option("--idle-timeout", live_.idle_timeout,
                     "end the run, parked, after S seconds without a frame")
        ->check(CLI::PositiveNumber);
    live->add_option("--watchdog", live_.watchdog,
                     "park when the host is silent for S seconds, at most 2 (default: the longest "
                     "wait for a frame among the first 9, at least one frame interval, + 0.1 s, "
                     "at most 0.5 s)")
        ->check(CLI::Range(1e-3, live::kMaxWatchdog));
    live->add_option("--delay", live_.delay,
                     "the platform plays the law's poses back S seconds behind the newest, at "
                     "most 1 (default: that longest wait, at most 0.25 s, + one tick + 0.01 s)")
        ->check(CLI::Range(1e-3, live::kMaxDelay));
    live->add_option("--max-time-factor", live_.max_time_factor,
                     "park when host time runs more than F times the wall clock since the "
                     "engagement, plus the watchdog and 0.5 s (default 3; 1-10000: a recorded "
                     "stream replayed faster than real time needs more)")
        ->check(CLI::Range(1.0, 1e4));
    live->add_option("--on-pause", on_pause_, "what a host's pause does: hold (default) or park")
        ->check(CLI::IsMember({"hold", "park"}));
    live->add_option("--engage", engage_,
                     "command (default: only after the owner's engage, and again after every "
                     "park) or auto (on the first frame, and after every park)")
        ->check(CLI::IsMember({"auto", "command"}));
    live->add_option("--control", endpoints_.control,
                     "HOST:PORT for control datagrams from allowed sources: estop and status "
                     "(answered with one line); engage and park need the owner");
    live->add_option("--owner", endpoints_.owner,
                     "PATH: the owner's Unix socket (created mode 0600, removed at the end): "
                     "engage, park (releases an estop), estop, status; `washout control PATH "
                     "COMMAND` sends one");
    live->add_option("--allow-from", allow_from_,
                     "ADDR[/BITS],...: sources beyond loopback that may send frames and "
                     "controls; needed to --listen or --control on a non-loopback address")
        ->delimiter(',');
    live->add_option("--host", host_,
                     "ADDR[:PORT]: the one host whose frames are taken (default: the first "
                     "source to stream is pinned)");
    live->add_option("--status", live_.status_interval,
                     "a status line on stderr every S seconds (default 0: none)")
        ->check(CLI::NonNegativeNumber);
    live->footer(
        "The contract: every packet, taken at the platform's tick (1/--rate), keeps every "
        "actuator (gantry axis or hexapod leg) inside its travel, and its differences between "
        "consecutive packets inside its velocity and acceleration limits, whatever the host "
        "does; the stream starts and ends parked.  Host frames are samples for the law, which "
        "steps once per frame at the law's step (--h, or the median of the host's first 8 frame "
        "intervals; parked until known); the platform interpolates the law's poses (a quadratic "
        "B-spline, --delay behind the newest: never extrapolated; held when the host is late). "
        "Host time orders frames and detects pauses, jumps and a host off real time (reported); "
        "it never sets the machine's speed.  Silence beyond --watchdog parks on the next tick. "
        "Signals: SIGINT/SIGTERM park, then exit; SIGUSR1 park; SIGUSR2 engage; SIGQUIT "
        "emergency stop (hold within the limits until the owner's park).  Only the first host "
        "to stream (or --host) moves the seat; estop and status come from any allowed source, "
        "engage and the estop's release only from the owner (--owner socket, signals).  A "
        "software estop is a second line: a hardware normally-closed e-stop within the rider's "
        "reach is required.  docs/hosts.md has the packets and the threat model.");
    options_.add_to(*live);
    return live;
  }

  int run() override {
    if (!endpoints_.host_requests.empty() && live_.format != "xplane")
      throw CLI::ValidationError("--xplane", "subscribes to X-Plane's datarefs: --format xplane");
    if (!pose_range_.empty()) {
      output_.pose_range.emplace();
      std::copy(pose_range_.begin(), pose_range_.end(), output_.pose_range->begin());
    }
    if (!maestro_pulse_.empty()) {
      output_.maestro_min_us = maestro_pulse_[0];
      output_.maestro_max_us = maestro_pulse_[1];
    }
    for (const std::string& m : actuator_maps_) live::parse_actuator_map(m, output_.actuator_map);
    live_.h = options_.step();
    live_.on_pause = on_pause_ == "park" ? live::OnPause::kPark : live::OnPause::kHold;
    live_.engage = engage_ == "command" ? live::Engage::kCommand : live::Engage::kAuto;
    for (const std::string& a : allow_from_) live_.allow.push_back(live::Network::parse(a));
    if (!host_.empty()) live_.host = host_source(host_);
    return cmd_live(live_, endpoints_, allow_from_, output_, send_, options_, logs_);
  }

 private:
  live::Options live_;
  live::Endpoints endpoints_;
  ParameterOptions options_;
  std::string on_pause_ = "hold", engage_ = "command", send_, host_;
  std::vector<std::string> allow_from_;
  LogOptions logs_;
  live::PlatformOutput output_;
  std::vector<double> pose_range_, maestro_pulse_;
  std::vector<std::string> actuator_maps_;
};

// washout control PATH COMMAND: one control to a bridge's owner socket, its reply printed.
class Control : public Command {
 public:
  CLI::App* add(CLI::App& app) override {
    CLI::App* c = app.add_subcommand(
        "control", "the owner's control of a running `washout live --owner PATH`: one command");
    c->add_option("socket", path_, "the bridge's --owner PATH")->required();
    c->add_option("command", command_, "engage, park (releases an estop), estop or status")
        ->required()
        ->check(CLI::IsMember({"engage", "park", "estop", "status"}));
    c->add_option("--timeout", timeout_, "seconds to wait for the reply (default 2)")
        ->check(CLI::Range(0.01, 60.0));
    return c;
  }
  int run() override {
    const std::string reply = live::owner_control(path_, command_, timeout_);
    std::printf("%s\n", reply.c_str());
    return reply.rfind("ok", 0) == 0 || reply.rfind("washout status", 0) == 0 ? 0 : 1;
  }

 private:
  std::string path_, command_;
  double timeout_ = 2.0;
};

}  // namespace

std::unique_ptr<Command> live_command() {
  return std::make_unique<Live>();
}
std::unique_ptr<Command> control_command() {
  return std::make_unique<Control>();
}

}  // namespace washout::cli
