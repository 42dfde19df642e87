#pragma once
/// @file live.hpp
/// The live bridge: a host's frames in over UDP, the one pipeline (replay::Session:
/// washout, heading reference, engage/park fades, the machine's limit stage on the law's
/// grid), and the machine on its own clock (washout/platform.hpp: the pipeline's poses
/// played back at the platform's tick, through the machine's limit stage at that tick),
/// the platform's packets out at its own fixed rate.
///
/// `Bridge` is the whole logic with the clock passed in (wall time in seconds, any
/// origin), so that tests drive it packet by packet; `run` is the socket loop around it.
///
/// The contract (docs/hosts.md, "The live bridge"):
/// - Every packet, taken at the platform's tick Δ = 1/rate, is inside the machine:
///   actuators (gantry axes or hexapod legs) inside their travel, and their differences
///   between consecutive packets inside velocity·Δ and acceleration·Δ², whatever the host's
///   frames do.  The first packets and the last are parked at the park pose.
/// - Host time is never trusted for safety.  It orders frames (late ones and duplicates
///   are dropped), detects pauses (its time standing still) and jumps (beyond the
///   watchdog: park), and, against the wall clock, a host faster or slower than real time
///   (reported).  The law's step h is `--h`, or the median of the host's first
///   kStepFrames − 1 frame intervals (frames before a pause longer than the watchdog
///   dropped), never the first interval alone; the machine stays parked until it is known.
/// - The pipeline steps once per host frame on the law's grid (replay::FrameClock: frames
///   lost are filled with the next), exactly as `washout replay` steps a file, so the log
///   of a loss-free run is the offline replay's.  The platform plays its poses back by
///   a quadratic B-spline about `delay` behind the newest (default: the longest wait for
///   a frame among the first kStepFrames, at least one host frame interval, + one tick
///   + 10 ms):
///   frames are interpolated, never extrapolated; a host that is late leaves the target
///   held at the newest pose.
/// - Silence for the watchdog time (default: that longest wait + 0.1 s) parks the
///   machine on the next tick; so do SIGINT/SIGTERM (then the run ends), a `park`
///   control, and, with on_pause = kPark, a host's pause.  An `estop` control (or
///   SIGQUIT) stops the machine where it is, braking within its limits, until the
///   owner's `park`.
///
/// Who may move the seat (docs/hosts.md, "Threat model"):
/// - One host: the first source to send a valid datagram (or Options::host) is pinned;
///   every datagram from another source is counted (`foreign`) and never decoded.  The
///   host's labels are taken only before its first frame.  A frame outside the host
///   conventions' plausibility ranges (hosts::implausible) is refused and counted.
/// - Controls carry an Authority: an `estop` and a `status` are taken from anyone the
///   socket loop allows; `engage`, and `park` (which releases an estop), only from the
///   owner (the owner's local socket, a signal).  The estop latch is the bridge's own and
///   holds across the step's measurement and every rebuild of the platform stage.
/// - Host time is bounded: the law's step within [kMinStep, kMaxStep], the watchdog and
///   the delay within their maxima, at most kMaxStepsPerFrame steps a frame (a longer
///   gap is a jump), and a host whose time runs ahead of the wall clock by more than
///   max_time_factor parks.  Only frames that are stepped feed the watchdog.
#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>
#include <washout/platform.hpp>

#include "host_format.hpp"
#include "replay.hpp"

namespace washout::live {

/// What the platform is sent, each datagram one command (docs/hosts.md "The platform's
/// packet").
enum class PlatformFormat {
  /// Text: "washout,SEQ,T,STATE,LIMITED,x,y,z,phi,theta,psi,a1,a2,a3,a4,a5,a6\n".
  kCsv,
  /// kPlatformPacketSize bytes, little-endian: "WSHT", u16 version 1, u16 state, u32 seq,
  /// u32 limit flags, f64 t, f64 x, y, z (ft), φ, θ, ψ (rad, gimbal angles at the head),
  /// f64 actuators 1–6 (gantry axes, ft and rad, or hexapod legs, ft).
  kBinary,
};
inline constexpr std::size_t kPlatformPacketSize = 4 + 2 + 2 + 4 + 4 + 8 * 13;

/// The platform's packet `seq` for the tick's command c.
[[nodiscard]] std::string encode(PlatformFormat format, std::uint32_t seq,
                                 const PlatformCommand& c);

/// What happened to the datagrams, and what the bridge did.
struct Counts {
  std::size_t datagrams = 0;         ///< received
  std::size_t frames = 0;            ///< accepted and stepped (logged)
  std::size_t labels = 0;            ///< JSBSim <LABELS> datagrams
  std::size_t garbage = 0;           ///< a needed field not a finite number, or gravity <= 0
  std::size_t truncated = 0;         ///< fewer fields than the format or the labels name
  std::size_t unlabelled = 0;        ///< JSBSim frames before any <LABELS>
  std::size_t duplicate = 0;         ///< the same time as the last frame
  std::size_t late = 0;              ///< earlier than the last frame
  std::size_t filled = 0;            ///< steps filled between frames n > 1 steps apart
  std::size_t jumps = 0;             ///< frames after a host-time jump beyond the watchdog (parks)
  std::size_t off_step = 0;          ///< not a whole number of steps after the last
  std::size_t refused = 0;           ///< the pipeline refused the step
  std::size_t ignored = 0;           ///< arrived while parking, parked by command, or interrupted
  std::size_t paused = 0;            ///< FlightGear frames with its freeze flag set
  std::size_t startup = 0;           ///< frames of the host's start-up not engaged on (hosts.hpp)
  std::size_t rate_changes = 0;      ///< times the host's frame rate was seen to change
  std::size_t not_real_time = 0;     ///< times the host was seen off real time (× 0.8 … 1.25)
  std::size_t watchdog_parks = 0;    ///< parks because the host fell silent
  std::size_t idle_steps = 0;        ///< pipeline steps without a frame (frozen, parking)
  std::size_t starved = 0;           ///< ticks whose playback had caught up (host late)
  std::size_t skipped = 0;           ///< times the playback skipped a lead over max_lead
  std::size_t commands = 0;          ///< platform packets
  std::size_t limited = 0;           ///< packets the tick's limit stage changed
  std::size_t controls = 0;          ///< control commands taken (engage, park, estop, status)
  std::size_t foreign = 0;           ///< datagrams from a source other than the pinned host
  std::size_t implausible = 0;       ///< frames outside the plausibility ranges (hosts.hpp)
  std::size_t labels_refused = 0;    ///< labels after the host's stream began
  std::size_t bad_step = 0;          ///< measurements of the step outside [kMinStep, kMaxStep]
  std::size_t ahead = 0;             ///< parks because host time ran ahead of the wall clock
  std::size_t controls_refused = 0;  ///< controls refused (unknown, or not the owner's)
  std::size_t events_dropped = 0;    ///< event lines over the budget, not written
  std::size_t late_writes = 0;       ///< packets the platform's wire took past their deadline
};

/// Who sent a datagram: an IPv4 address and port, both in host byte order.
struct Source {
  std::uint32_t address = 0;
  std::uint16_t port = 0;
  [[nodiscard]] bool operator==(const Source& o) const {
    return address == o.address && port == o.port;
  }
  [[nodiscard]] bool operator!=(const Source& o) const { return !(*this == o); }
  /// "a.b.c.d:port".
  [[nodiscard]] std::string to_string() const;
};

/// An IPv4 network, "a.b.c.d" or "a.b.c.d/bits".
struct Network {
  std::uint32_t address = 0, mask = 0xffffffffU;  ///< host byte order
  [[nodiscard]] bool contains(std::uint32_t a) const { return (a & mask) == (address & mask); }
  /// Throws std::invalid_argument naming `text` if it is not an address or a network.
  [[nodiscard]] static Network parse(const std::string& text);
};
/// True for 127.0.0.0/8, the loopback network.
[[nodiscard]] inline bool is_loopback(std::uint32_t address) {
  return (address >> 24) == 127U;
}

/// Who a control comes from.
enum class Authority {
  kAllowed,  ///< a source the control socket allows: estop and status only
  kOwner,    ///< the owner (the owner's local socket, a signal): every control
};

/// The bounds host time is held to (docs/hosts.md, "Threat model"), s.
inline constexpr double kMinStep = hosts::Plausible::kStepMin;  ///< the law's step, at least
inline constexpr double kMaxStep = hosts::Plausible::kStepMax;  ///< the law's step, at most
inline constexpr double kMaxWatchdog = 2.0;                     ///< --watchdog, at most
inline constexpr double kMaxDefaultWatchdog = 0.5;              ///< the measured watchdog, at most
inline constexpr double kMaxDelay = 1.0;                        ///< --delay, at most
inline constexpr double kMaxDefaultDelay = 0.25;  ///< the measured delay, at most (+ a tick)
inline constexpr long kMaxStepsPerFrame = 1000;   ///< a longer gap is a jump
/// The platform's tick rate, Hz.
inline constexpr double kMinRate = 1.0, kMaxRate = 10000.0;

/// What a host's pause does.
enum class OnPause {
  kHold,  ///< freeze: hold the pose (the law held), resume when the host's time moves on
  kPark,  ///< park, and engage anew when the host's time moves on
};

/// When the machine engages.
enum class Engage {
  kAuto,     ///< on the first frame once the step is known, and after every park
  kCommand,  ///< only after an `engage` control (and again after each park)
};

/// The bridge's settings.
struct Options {
  std::string format = "jsbsim";   ///< a host_formats() name
  std::optional<double> h;         ///< the law's step; default: the host's median frame interval
  double rate = 60.0;              ///< platform packets per second (the machine's tick)
  std::optional<double> delay;     ///< the playback's delay, s (file comment)
  std::optional<double> watchdog;  ///< silence that parks the machine, s (file comment)
  std::optional<double> idle_timeout;  ///< silence that ends the run (parked), s
  OnPause on_pause = OnPause::kHold;
  Engage engage = Engage::kCommand;
  double status_interval = 0.0;  ///< a status line on the events stream every S s (0: none)
  /// The one host whose frames are taken; default: the first source that sends a valid
  /// datagram.  A port of 0 takes the address's first port.
  std::optional<Source> host;
  /// Host time over wall time since the engagement, at most (plus the watchdog and
  /// 0.5 s of slack): beyond it the machine parks.  Replays faster than real time raise it.
  double max_time_factor = 3.0;
  /// Event lines a second, at most, after a burst of 4 s's worth (the rest counted).
  double event_rate = 20.0;
  /// Sources beyond the loopback network that may send frames and controls (nothing but
  /// loopback by default).  The socket loop refuses a non-loopback bind without them.
  std::vector<Network> allow;
  /// True if `from` is on loopback or in `allow`.
  [[nodiscard]] bool allowed(const Source& from) const;
  /// Validates (std::invalid_argument naming the field).
  void validate() const;
};

/// Frames whose intervals give the law's step (their median) when none is given.
inline constexpr std::size_t kStepFrames = 9;

/// A log that stops after `max_rows` rows (the rest counted, not written): no host can
/// fill the disk through the bridge's log.
class LimitedSink : public replay::RowSink {
 public:
  LimitedSink(replay::RowSink& inner, std::size_t max_rows) : inner_(inner), max_rows_(max_rows) {}
  void columns(const std::vector<std::string>& names) override { inner_.columns(names); }
  void row(const double* values) override {
    if (rows_ < max_rows_) inner_.row(values);
    ++rows_;
  }
  /// Rows offered; min(rows(), max_rows) were written.
  [[nodiscard]] std::size_t rows() const { return rows_; }
  [[nodiscard]] std::size_t max_rows() const { return max_rows_; }

 private:
  replay::RowSink& inner_;
  std::size_t max_rows_, rows_ = 0;
};

/// The columns of the machine's log (Bridge::log_machine), one row a platform tick: `wall`,
/// the bridge's clock (s since its first tick: the caller's monotonic clock), `t`, the host
/// time of the motion the packet carries (PlatformCommand::t), `seq`, the packet's sequence
/// number, `state` (0 parked, 1 engaging, 2 running, 3 frozen, 4 parking, 5 stopped), the head
/// pose sent x_c … psi_c (ft, rad), the actuators actuator_1 … actuator_6 (gantry axes, ft and
/// rad; hexapod legs, ft) and `limited` (the limit stage's flags at the tick, limiter.hpp).
[[nodiscard]] std::vector<std::string> machine_log_columns();

/// The motion system the bridge runs at the law's step h (app::motion_system): its law
/// and its machine, which the platform side drives.
using SystemFactory = std::function<app::MotionSystem(double h)>;

/// The bridge's logic, clocked by its caller.
class Bridge {
 public:
  /// `system`: the motion system at a step (made once at the nominal step, options.h or
  /// 1/120 s, for the platform's park before the first frame, then at the step measured);
  /// it must have a machine.  `log`: the rows of every frame stepped (the replay's
  /// columns), or null.  `events`: a line per state change and per anomaly first seen, and
  /// the status lines, or null.
  Bridge(const Options& options, SystemFactory system, replay::RowSink* log = nullptr,
         std::ostream* events = nullptr);

  /// Where every tick's command goes, as sent (machine_log_columns), from the next tick on:
  /// what the machine did, parks, holds and stops included; null: nowhere.
  void log_machine(replay::RowSink* sink) { machine_log_ = sink; }
  /// A datagram from `from` that arrived at wall time `now`, s.
  void receive(std::string_view datagram, double now, const Source& from);
  /// The platform's tick at `now`: runs the watchdog, the park, the machine's own stage,
  /// and returns the command of the packet to send (the `seq()`-th).
  const PlatformCommand& tick(double now);
  /// The sequence number of the last tick's packet (0 for the first).
  [[nodiscard]] std::uint32_t seq() const { return seq_; }
  /// A control command from `who` (`from` names it in the events): `engage`, `park`,
  /// `estop` or `status`, trailing blanks and line ends trimmed.  Returns the reply (one line: "ok
  /// …", "refused …" or the status line); an unknown command is not echoed.
  std::string control(std::string_view command, Authority who, const std::string& from);
  /// A datagram on the control socket from `from`: the reply, or std::nullopt (none is
  /// sent: the source is not allowed, or status replies are over their budget of 50 a
  /// second); the authority is kAllowed.
  std::optional<std::string> control_datagram(std::string_view datagram, const Source& from);
  /// The machine cannot be commanded as it should (a platform write missed its deadline):
  /// counted, and the machine parks.
  void fault(const char* why);
  /// The host's decoder (what it asks the host for: HostDecoder::subscribe).
  [[nodiscard]] const HostDecoder& decoder() const { return decoder_.host(); }
  /// The host pinned, once known.
  [[nodiscard]] const std::optional<Source>& host() const { return host_; }
  /// True while the emergency stop holds (set by `estop`, cleared only by the owner's
  /// `park`).
  [[nodiscard]] bool estopped() const { return estop_; }
  /// The watchdog in force, s.
  [[nodiscard]] double watchdog() const { return watchdog_; }
  /// SIGINT: park now, then `done`.
  void interrupt();
  /// Parked after `interrupt` or the idle timeout.
  [[nodiscard]] bool done() const { return done_; }

  [[nodiscard]] const Counts& counts() const { return counts_; }
  /// The state sent on the last tick.
  [[nodiscard]] MachineState state() const { return platform_.command().state; }
  /// The pipeline's state (the law's side; kParked before the first frame).
  [[nodiscard]] MachineState pipeline_state() const;
  /// The pipeline's last command (on the law's grid; neutral before the first frame).
  [[nodiscard]] const Command& pipeline_command() const;
  /// The packet's command of the last tick.
  [[nodiscard]] const PlatformCommand& command() const { return platform_.command(); }
  [[nodiscard]] std::optional<double> h() const { return h_; }
  /// The host's time over the wall clock's, last measured (1: real time), or NaN.
  [[nodiscard]] double real_time_factor() const { return real_time_factor_; }
  /// Frame received to the first packet that carries it, s (PlatformStage); the first
  /// frames, held while the step was measured, left out.
  [[nodiscard]] const std::vector<double>& latencies() const { return latencies_; }
  /// The status line (key=value pairs).
  [[nodiscard]] std::string status() const;

 private:
  void accept(const Decoded& d, double now);
  void measure(const Decoded& d, double now);
  void step(const replay::Frame& f, double now);
  void push(double t, double arrival);
  void event(const std::string& line, bool always = false);
  [[nodiscard]] bool from_host(const Source& from) const;
  void pause();  // on a host's pause: freeze or park
  void park(const char* why);
  void watch_real_time(double t, double now);

  Options options_;
  SystemFactory system_;
  replay::RowSink* log_;
  replay::RowSink* machine_log_ = nullptr;
  bool machine_log_started_ = false;
  std::ostream* events_;
  Decoder decoder_;
  PlatformStage platform_;
  std::optional<double> h_;
  double watchdog_ = 0.5, host_interval_ = 0.0;
  std::vector<std::pair<Decoded, double>> measuring_;  // frames (and arrivals) until h is known
  std::optional<replay::Session> session_;
  replay::FrameClock clock_{0.0};
  double last_frame_time_ = 0.0;        // host time of the last pipeline step
  std::optional<double> start_;         // wall time of the first tick
  std::optional<double> last_stepped_;  // wall time of the last frame taken (the watchdog)
  std::optional<double> last_heard_;    // wall time of the host's last datagram (idle)
  std::optional<Source> host_;
  std::vector<Source> foreign_said_;  // foreign sources already named in an event
  std::optional<std::pair<double, double>> ahead_anchor_;  // (wall, host) at the engagement
  bool estop_ = false;                                     // the emergency stop's latch
  double now_ = 0.0;                                       // the wall clock, as last told
  // A token bucket: `rate` a second, at most `burst` at once, full at the start.
  struct Budget {
    double rate, burst, level;
    std::optional<double> clock;
    Budget(double r, double b) : rate(r), burst(b), level(b) {}
    // Refills to `now`; takes one if there is one (or `force`: the level may go below 0).
    bool take(double now, bool force = false) {
      level = std::min(burst, level + (now - clock.value_or(now)) * rate);
      clock = now;
      if (level < 1.0 && !force) return false;
      level -= 1.0;
      return true;
    }
  };
  Budget event_budget_;   // event lines
  Budget status_budget_;  // status replies (control_datagram)
  std::optional<double> last_status_;
  double idle_clock_ = 0.0;  // wall time the idle steps have reached
  bool slow_ = false;        // frames several steps apart
  int against_ = 0;          // frames in a row that say otherwise
  int duplicates_in_a_row_ = 0;
  bool interrupted_ = false, done_ = false, gravity_said_ = false, idling_ = false;
  bool armed_ = true;           // a frame may engage the machine
  bool held_for_step_ = false;  // stepping the frames held while the step was measured
  std::optional<std::pair<double, double>> rt_anchor_;  // (wall, host) the factor is taken from
  double real_time_factor_ = NAN;
  bool off_real_time_ = false;
  std::uint32_t seq_ = 0;
  Counts counts_;
  std::vector<double> latencies_;
};

class PlatformEncoder;
class PlatformSink;

/// Where the bridge listens and sends.
struct Endpoints {
  std::string listen;
  std::string control;  ///< empty: no control socket
  std::string owner;    ///< the owner's local socket (a path); empty: none (signals only)
  /// HOST:PORT the host takes requests at (X-Plane's), sent the decoder's subscriptions
  /// from the listening socket (so that the replies come to it), renewed every
  /// HostDecoder::renew_period() s and ended at the end; empty: none sent.
  std::string host_requests;
};
/// Datagrams taken from a socket between two looks at the clock: a flood cannot hold
/// the tick back by more than these take to decode.
inline constexpr int kMaxDatagramsPerPoll = 64;
/// The longest wait in poll, s: signals and the idle timeout act within it.
inline constexpr double kMaxPollWait = 0.1;
/// The socket loop: binds `listen` (HOST:PORT) and, if given, `control` (HOST:PORT: one
/// command a datagram, the reply sent back to an allowed source) and `owner` (a Unix
/// datagram socket created mode 0600, removed at the end: the owner's controls; `washout
/// control PATH COMMAND`), sends to `send` (HOST:PORT, or none), ticks at options.rate
/// until the bridge is done (SIGINT and SIGTERM park first; SIGUSR1 parks, SIGUSR2
/// engages, SIGQUIT stops: the owner's, as only the same user or root can signal); a tick
/// that falls behind is sent late, never twice.  A non-loopback `listen` or `control` is
/// refused unless options.allow names the sources beyond loopback.  A sink's send that
/// misses its deadline is a fault (Bridge::fault: the machine parks).
/// The bridge keeps the counts.  Throws std::runtime_error on a socket error at start.
/// Each tick's command is encoded by `encoder` (platform_output.hpp) and sent to `sink`
/// (null: none), the encoder's start bytes before the first packet and its stop bytes
/// after the last.
void run(Bridge& bridge, const Options& options, const Endpoints& endpoints,
         const PlatformEncoder& encoder, PlatformSink* sink);

/// Throws std::runtime_error, as `run` would, if `listen` or `control` is not HOST:PORT or
/// is not loopback while options.allow is empty: a front end checks before it says more.
void check_endpoints(const Options& options, const Endpoints& endpoints);

/// Sends `command` to the owner's socket at `path` (a bridge's Endpoints::owner) from a
/// socket of its own (Linux's autobind), and returns the reply line, without its newline.
/// Throws std::runtime_error naming `path` if it cannot be sent or no reply comes within
/// `timeout` s.
[[nodiscard]] std::string owner_control(const std::string& path, const std::string& command,
                                        double timeout = 2.0);

/// p50, p99 and max of latencies, s (0 when empty).
struct Percentiles {
  double p50 = 0, p99 = 0, max = 0;
};
[[nodiscard]] Percentiles percentiles(std::vector<double> v);

}  // namespace washout::live
