#pragma once
/// @file live.hpp
/// The live bridge: a host's frames in over UDP, the one pipeline (replay::Session:
/// washout, heading reference, engage/park fades, the machine's limit stage), the
/// platform's commands out over UDP at the platform's own fixed rate.
///
/// `Bridge` is the whole logic with the clock passed in (wall time in seconds, any
/// origin), so that tests drive it packet by packet; `run` is the socket loop around it.
///
/// Host time and the pipeline's step: the pipeline runs at a fixed step h (the host's
/// frame time: given, or the first two frames' difference).  A frame one step after the
/// last (replay::FrameClock: 0.1 % plus the printed times' rounding) is stepped once and
/// logged, exactly as a file replay steps it, so a loss-free live run logs what
/// `washout replay --format jsbsim` of the same stream writes.  A frame n > 1 steps
/// later (frames lost, or a host slower than h, as FlightGear is: its frames are several
/// of its flight model's steps apart) is stepped n times, the missing frames filled with
/// it; a jump in host time beyond the watchdog time parks the machine (engaged anew on
/// the next frame); a frame not a whole number of steps later is stepped round(dt/h)
/// times (at least once) and counted off-step.  Duplicates (same time) and late frames
/// (earlier) are counted and dropped.  Between host frames the platform is sent the
/// last command; when the host is late (no frame for 1.5 of its frame times), frozen or
/// parking, the pipeline steps on the wall clock without a sample, so that the machine
/// slows within its limits instead of stopping dead on a held pose.
///
/// Machine states (pipeline.hpp): engage on the first frame; freeze when the host
/// pauses (FlightGear: its freeze flag; JSBSim: its time stops, a frame's time repeated
/// twice or more) and resume when its time moves on; park (fade to neutral within
/// the limits) when the host has been silent for the watchdog time, on `interrupt`
/// (SIGINT) or at the idle timeout; after a park that the host outlives, engage anew.

#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "replay.hpp"

namespace washout::live {

/// What the host sends.
enum class HostFormat {
  /// JSBSim's socket output (type SOCKET, protocol UDP): one "<LABELS>" datagram naming
  /// the columns, then one comma-separated datagram per frame, mapped by name
  /// (replay::JsbsimColumns): any order, extra columns ignored.
  kJsbsim,
  /// FlightGear's generic protocol with data/flightgear/washout.xml: one line per frame,
  /// t, φ, θ, ψ (rad), p, q, r (rad/s), specific force at the pilot x, y, z (ft/s², body
  /// axes), gravity (ft/s²), freeze flag (0/1).
  kFlightgear,
};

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

/// One decoded datagram.
struct Decoded {
  enum class Kind { kFrame, kLabels, kGarbage, kTruncated, kUnlabelled } kind = Kind::kGarbage;
  replay::Frame frame;
  double resolution = 0.0;  ///< rounding of the printed time (io::printed_resolution)
  bool paused = false;      ///< FlightGear's freeze flag
};

/// Turns datagrams of one host format into frames.
class Decoder {
 public:
  explicit Decoder(HostFormat format) : format_(format) {}
  [[nodiscard]] Decoded decode(std::string_view datagram);
  /// True once a JSBSim stream's labels had no gravity column (standard gravity used).
  [[nodiscard]] bool standard_gravity_assumed() const { return columns_ && !columns_->g; }
  /// Why the last labels were refused (a required column missing), or empty.
  [[nodiscard]] const std::string& labels_error() const { return labels_error_; }

 private:
  HostFormat format_;
  std::optional<replay::JsbsimColumns> columns_;
  std::vector<std::string_view> cells_;
  std::string labels_error_;
};

/// The platform's packet for command c at host time t.
[[nodiscard]] std::string encode(PlatformFormat format, std::uint32_t seq, double t,
                                 const Command& c);

/// What happened to the datagrams, and what the bridge did.
struct Counts {
  std::size_t datagrams = 0;       ///< received
  std::size_t frames = 0;          ///< accepted and stepped (logged)
  std::size_t labels = 0;          ///< JSBSim <LABELS> datagrams
  std::size_t garbage = 0;         ///< a needed field not a finite number, or gravity <= 0
  std::size_t truncated = 0;       ///< fewer fields than the format or the labels name
  std::size_t unlabelled = 0;      ///< JSBSim frames before any <LABELS>
  std::size_t duplicate = 0;       ///< the same time as the last frame
  std::size_t late = 0;            ///< earlier than the last frame
  std::size_t filled = 0;          ///< steps filled between frames n > 1 steps apart
  std::size_t jumps = 0;           ///< frames after a host-time jump beyond the watchdog (parks)
  std::size_t off_step = 0;        ///< not a whole number of steps after the last
  std::size_t refused = 0;         ///< the pipeline refused the step
  std::size_t ignored = 0;         ///< arrived while parking or after an interrupt
  std::size_t paused = 0;          ///< FlightGear frames with its freeze flag set
  std::size_t rate_changes = 0;    ///< times the host's frame rate was seen to change
  std::size_t watchdog_parks = 0;  ///< parks because the host fell silent
  std::size_t idle_steps = 0;      ///< steps without a frame (host late, frozen, parking)
  std::size_t commands = 0;        ///< platform packets
};

/// The bridge's settings.
struct Options {
  HostFormat format = HostFormat::kJsbsim;
  std::optional<double> h;  ///< the host's frame time; default: from its first two frames
  double rate = 60.0;       ///< platform packets per second
  double watchdog = 0.5;    ///< silence that parks the machine, s
  std::optional<double> idle_timeout;  ///< silence that ends the run (parked), s
  /// Silence after which, running, the machine is stepped without a sample, s (default
  /// 1.5 host frame times).  A host that is not real time (JSBSim in batch) needs more.
  std::optional<double> late;
  PlatformFormat platform = PlatformFormat::kCsv;
  /// Validates (std::invalid_argument naming the field).
  void validate() const;
};

/// Makes the run's session for step h, rows to `sink` (null: no log).
using SessionFactory = std::function<replay::Session(double h, replay::RowSink* sink)>;

/// The bridge's logic, clocked by its caller.
class Bridge {
 public:
  /// `log`: the rows of every frame stepped (the replay's columns), or null.  `events`:
  /// a line per state change and per anomaly first seen, or null.
  Bridge(const Options& options, SessionFactory factory, replay::RowSink* log = nullptr,
         std::ostream* events = nullptr);

  /// A datagram that arrived at wall time `now`, s.
  void receive(std::string_view datagram, double now);
  /// The platform's tick at `now`: runs the watchdog and the park and returns the
  /// packet to send.
  [[nodiscard]] std::string tick(double now);
  /// SIGINT: park now, then `done`.
  void interrupt();
  /// Parked after `interrupt` or the idle timeout.
  [[nodiscard]] bool done() const { return done_; }

  [[nodiscard]] const Counts& counts() const { return counts_; }
  [[nodiscard]] MachineState state() const;
  /// The pipeline's last command (neutral before the first frame).
  [[nodiscard]] const Command& command() const;
  [[nodiscard]] std::optional<double> h() const { return h_; }
  /// Frame received to the command that carries it, s: per command sent after a step,
  /// from the arrival of the newest frame stepped (older ones' poses were superseded).
  [[nodiscard]] const std::vector<double>& latencies() const { return latencies_; }
  [[nodiscard]] const Decoder& decoder() const { return decoder_; }

 private:
  void accept(const Decoded& d, double now);
  void step(const replay::Frame& f, double now);
  void event(const std::string& line);
  void pause();  // freeze, if running or engaging
  void park(const char* why);

  Options options_;
  SessionFactory factory_;
  replay::RowSink* log_;
  std::ostream* events_;
  Decoder decoder_;
  std::optional<double> h_;
  std::optional<Decoded> first_;  // held until the second frame gives h
  std::optional<replay::Session> session_;
  replay::FrameClock clock_{0.0};
  double last_frame_time_ = 0.0;  // host time of the last frame stepped
  std::optional<double> start_;   // wall time of the first tick
  std::optional<double> last_arrival_;
  std::optional<double> unsent_since_;  // arrival of the newest frame not yet sent
  double idle_clock_ = 0.0;             // wall time the idle steps have reached
  bool slow_ = false;                   // frames several steps apart
  int against_ = 0;                     // frames in a row that say otherwise
  int duplicates_in_a_row_ = 0;
  bool interrupted_ = false, done_ = false, gravity_said_ = false, idling_ = false;
  double host_dt_ = 0.0;  // the host's last frame interval, s
  std::uint32_t seq_ = 0;
  Counts counts_;
  std::vector<double> latencies_;
};

/// Where the bridge listens and sends.
struct Endpoints {
  std::string listen;
  std::string send;  ///< empty: compute and log only
};
/// The socket loop: binds `listen` (HOST:PORT), sends to `send` (HOST:PORT, or none),
/// ticks at options.rate until the bridge is done (SIGINT and SIGTERM park first); the
/// bridge keeps the counts.  Throws std::runtime_error on a socket error at start.
void run(Bridge& bridge, const Options& options, const Endpoints& endpoints);

/// p50, p99 and max of latencies, s (0 when empty).
struct Percentiles {
  double p50 = 0, p99 = 0, max = 0;
};
[[nodiscard]] Percentiles percentiles(std::vector<double> v);

}  // namespace washout::live
