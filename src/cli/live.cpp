// washout live --listen HOST:PORT --format jsbsim|flightgear --machine NAME|FILE
//              [--send HOST:PORT | --serial DEV] [--rate HZ] [--log FILE.csv] [...]
//              [the parameter table's options]
// The live bridge (src/live): a host's frames over UDP through the one pipeline, the
// platform's packets out at its own tick.

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "command.hpp"
#include "csv.hpp"
#include "live.hpp"
#include "options.hpp"
#include "platform_output.hpp"

namespace washout::cli {

namespace {

// The live bridge (src/live): the host's frames over UDP through the one pipeline, the
// platform's commands out at its rate; counts and latency printed at the end.
int cmd_live(const washout::live::Options& options, const washout::live::Endpoints& endpoints,
             const washout::live::PlatformOutput& output, const std::string& send,
             const ParameterOptions& po, const std::string& log_path) {
  const std::optional<washout::Machine> machine = po.required_machine("the live bridge drives one");
  const std::string algorithm = po.algorithm();
  // Checked now, at a nominal step, so that a bad option fails before any frame.
  (void)po.resolve(options.h.value_or(1.0 / 120.0));
  auto factory = [&](double h, washout::replay::RowSink* sink) {
    return replay::Session(replay::MotionSystem::of(po.resolve(h), algorithm, machine), sink,
                           "live");
  };
  std::ofstream log_file;
  std::optional<washout::replay::CsvSink> log;
  if (!log_path.empty()) {
    log_file.open(log_path, std::ios::binary | std::ios::trunc);
    if (!log_file) throw std::runtime_error("--log " + log_path + ": cannot open");
    log.emplace(log_file);
  }
  washout::live::Bridge bridge(options, *machine, factory, log ? &*log : nullptr, &std::cerr);
  const std::unique_ptr<washout::live::PlatformEncoder> encoder =
      washout::live::make_encoder(output, *machine);
  std::unique_ptr<washout::live::PlatformSink> sink;
  if (!output.serial.empty() || !send.empty()) sink = washout::live::make_sink(output, send);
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
  std::fprintf(stderr, "washout live: listening on %s (%s), machine %s, %g Hz %s packets to %s\n",
               endpoints.listen.c_str(),
               options.format == washout::live::HostFormat::kJsbsim ? "jsbsim" : "flightgear",
               machine->name.c_str(), options.rate, output.format.c_str(), to.c_str());
  washout::live::run(bridge, options, endpoints, *encoder, sink.get());
  log_file.flush();
  const washout::live::Counts& n = bridge.counts();
  std::printf(
      "datagrams %zu: frames %zu, labels %zu, garbage %zu, truncated %zu, unlabelled %zu, "
      "duplicate %zu, late %zu, paused %zu, ignored %zu (of the frames: off-step %zu, refused "
      "%zu); steps filled %zu, without a frame %zu; time jumps %zu; frame-rate changes %zu; "
      "off real time %zu; watchdog parks %zu; controls %zu; packets sent %zu, limited at the "
      "tick %zu, starved %zu\n",
      n.datagrams, n.frames, n.labels, n.garbage, n.truncated, n.unlabelled, n.duplicate, n.late,
      n.paused, n.ignored, n.off_step, n.refused, n.filled, n.idle_steps, n.jumps, n.rate_changes,
      n.not_real_time, n.watchdog_parks, n.controls, n.commands, n.limited, n.starved);
  const washout::live::Percentiles l = washout::live::percentiles(bridge.latencies());
  std::printf(
      "latency, frame received to the first packet that carries it: p50 %.3f ms, p99 %.3f ms, "
      "max %.3f ms (%zu frames)\n",
      1e3 * l.p50, 1e3 * l.p99, 1e3 * l.max, bridge.latencies().size());
  if (!log_path.empty()) std::printf("wrote %s\n", log_path.c_str());
  return 0;
}

class Live : public Command {
 public:
  CLI::App* add(CLI::App& app) override {
    CLI::App* live = app.add_subcommand(
        "live", "the live bridge: a host's frames over UDP in, the platform's commands out");
    live->add_option("--listen", endpoints_.listen, "HOST:PORT the host's frames arrive at")
        ->required();
    live->add_option("--format", format_,
                     "jsbsim (its socket output, columns by the <LABELS> line) or flightgear (its "
                     "generic protocol with data/flightgear/washout.xml)")
        ->required()
        ->check(CLI::IsMember({"jsbsim", "flightgear"}));
    live->add_option("--send", send_, "HOST:PORT the platform's packets go to (UDP)");
    live->add_option("--rate", live_.rate,
                     "the platform's tick: packets per second, up to 10000 (default 60)")
        ->check(CLI::Range(1e-3, 1e4));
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
                     "MIN_US,MAX_US: the pulse widths of the stroke's ends (default 992,2000)")
        ->expected(2)
        ->delimiter(',');
    live->add_option("--serial", output_.serial,
                     "a serial device for the packets instead of --send (raw, 8N1)");
    live->add_option("--baud", output_.baud, "the serial port's rate (default 115200)");
    live->add_option("--log", log_, "CSV of every frame stepped (the replay's columns)");
    live->add_option("--idle-timeout", live_.idle_timeout,
                     "end the run, parked, after S seconds without a frame")
        ->check(CLI::PositiveNumber);
    live->add_option("--watchdog", live_.watchdog,
                     "park when the host is silent for S seconds (default: the longest wait for a "
                     "frame among the first 9, at least one frame interval, + 0.1 s)")
        ->check(CLI::PositiveNumber);
    live->add_option("--delay", live_.delay,
                     "the platform plays the law's poses back S seconds behind the newest "
                     "(default: that longest wait + one tick + 0.01 s)")
        ->check(CLI::PositiveNumber);
    live->add_option("--on-pause", on_pause_, "what a host's pause does: hold (default) or park")
        ->check(CLI::IsMember({"hold", "park"}));
    live->add_option("--engage", engage_,
                     "auto (default: on the first frame, and after every park) or command (only "
                     "after an engage control)")
        ->check(CLI::IsMember({"auto", "command"}));
    live->add_option("--control", endpoints_.control,
                     "HOST:PORT for control datagrams: engage, park, estop, status (each "
                     "answered with one line)");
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
        "emergency stop (hold within the limits until park).  docs/hosts.md has the packets.");
      options_.add_to(*live);
      return live;
  }

  int run() override {
    live_.format =
        format_ == "jsbsim" ? live::HostFormat::kJsbsim : live::HostFormat::kFlightgear;
    if (!pose_range_.empty()) {
      output_.pose_range.emplace();
      std::copy(pose_range_.begin(), pose_range_.end(), output_.pose_range->begin());
    }
    if (!maestro_pulse_.empty()) {
      output_.maestro_min_us = maestro_pulse_[0];
      output_.maestro_max_us = maestro_pulse_[1];
    }
    live_.h = options_.step();
    live_.on_pause = on_pause_ == "park" ? live::OnPause::kPark : live::OnPause::kHold;
    live_.engage = engage_ == "command" ? live::Engage::kCommand : live::Engage::kAuto;
    return cmd_live(live_, endpoints_, output_, send_, options_, log_);
  }

 private:
  live::Options live_;
  live::Endpoints endpoints_;
  ParameterOptions options_;
  std::string format_, log_, on_pause_ = "hold", engage_ = "auto", send_;
  live::PlatformOutput output_;
  std::vector<double> pose_range_, maestro_pulse_;
};

}  // namespace

std::unique_ptr<Command> live_command() { return std::make_unique<Live>(); }

}  // namespace washout::cli
