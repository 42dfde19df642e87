#pragma once
/// @file replay.hpp
/// Replaying an aircraft trajectory through the washout: reading frames from CSV,
/// stepping a `washout::Stepper` once per frame with WASHFL's semantics, writing one
/// output row per frame, and summarising the run (peaks, RMS errors, the index S).

#include <cmath>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>
#include <washout/washout.hpp>

#include "csv.hpp"
#include "motion_system.hpp"
#include "parameter_table.hpp"

namespace washout::replay {

/// The motion system a session runs: the application layer's (motion_system.hpp).
using app::MotionSystem;

/// One input row: the columns the washout reads, and the aircraft's position if given.
struct Frame {
  double t = 0.0;
  AircraftSampled sample;
  std::optional<Vector3d> position;  ///< columns x, y, z when the file has them
  std::size_t line = 0;              ///< line in the input file
};

/// What an input file is: the replay format (t, phi, theta, psi, ax, ay, az, p, q, r;
/// inertial acceleration) or a host's log, converted on reading (washout/hosts.hpp).
enum class InputFormat {
  kReplay,
  /// JSBSim's CSV output: Time, attitude/{phi,theta,psi}-rad, velocities/{p,q,r}-rad_sec,
  /// accelerations/a-pilot-{x,y,z}-ft_sec2 and accelerations/gravity-ft_sec2 (absent:
  /// the standard 32.174 ft/s²), by name, with or without the /fdm/jsbsim/ prefix, in
  /// any order among other columns.
  kJsbsim,
  /// A recorded stream of the live bridge's FlightGear protocol (data/flightgear/
  /// washout.xml), no header: t, φ, θ, ψ (rad), p, q, r (rad/s), the specific force at
  /// the pilot x, y, z (ft/s², body axes), gravity, the freeze flag (ignored).
  kFlightgear,
};

/// How far a frame time may stray from the step, relative, beyond the rounding of the
/// printed times: real logs print their time rounded (JSBSim's CSV file at 120 Hz reads
/// 0.0083333329 and 0.0083333334; its socket stream prints 7 digits, 100.0083).
inline constexpr double kStepJitterTolerance = 1e-3;

/// The longest gap between two frames a replay with a given step fills, s.  Lost frames and
/// a host slower than the step leave gaps up to a second (FlightGear's frames are up to 120
/// of its 1/120-s steps apart); a longer one is a pause or a reposition in the log, which
/// the live bridge does not fill either (it parks), so a replay refuses it rather than hold
/// one frame for minutes (or, for a corrupt time, allocate without bound).
inline constexpr double kLongestFilledGap = 10.0;

/// The frame-time rule every front end applies (file replays, the C interface, the live
/// bridge): a frame is one step after the previous one if its time differs from the
/// previous frame's plus h by at most kStepJitterTolerance·h plus the rounding of both
/// printed times (half a unit in the last digit of each).
class FrameClock {
 public:
  enum class Verdict {
    kFirst,      ///< the first frame
    kStep,       ///< one step after the last frame
    kDuplicate,  ///< the same time as the last frame
    kLate,       ///< earlier than the last frame
    kGap,        ///< later by `steps()` ≥ 2 steps (frames were lost)
    kOffStep,    ///< later, but not by a whole number of steps (steps(): round(dt/h), ≥ 1)
  };
  explicit FrameClock(double h) : h_(h) {}
  /// Classifies a frame at time t, printed with `resolution` (io::printed_resolution; 0
  /// for a binary time), and, unless kDuplicate or kLate, takes it as the last.
  Verdict next(double t, double resolution = 0.0);
  /// The number of steps the last frame taken (but the first) is after the one before:
  /// the frame is stepped that many times, the steps before it filled with it.
  [[nodiscard]] long steps() const { return steps_; }
  [[nodiscard]] double h() const { return h_; }
  /// The time of the last frame taken.
  [[nodiscard]] std::optional<double> last() const { return last_; }
  /// Forgets the last frame (the next is kFirst): a host that repositioned.
  void reset() { last_.reset(); }

 private:
  double h_;
  std::optional<double> last_;
  double last_resolution_ = 0.0;
  long steps_ = 0;
};

/// Where the signals a JSBSim frame needs are among a header's names, each found as its
/// property name (attitude/phi-rad), under /fdm/jsbsim/ (JSBSim's CSV file) or as its
/// socket label (the last component, '_' written ' ': phi-rad, p-rad sec): Time,
/// attitude/{phi,theta,psi}-rad, velocities/{p,q,r}-rad_sec,
/// accelerations/a-pilot-{x,y,z}-ft_sec2 and, if present, accelerations/gravity-ft_sec2.
struct JsbsimColumns {
  std::size_t t, phi, theta, psi, p, q, r, ax, ay, az;
  std::optional<std::size_t> g;  ///< absent: the standard gravity (hosts::kStandardGravity)
  /// The columns in `names`; std::nullopt with the first property missing in `missing`.
  [[nodiscard]] static std::optional<JsbsimColumns> find(const std::vector<std::string>& names,
                                                         std::string* missing = nullptr);
  /// The sample of a row whose cell `i` is `number(i)` (hosts::sample_from_jsbsim).
  template <class Number>
  [[nodiscard]] AircraftSampled sample(Number&& number) const {
    const double gravity = g ? number(*g) : hosts::kStandardGravity;
    return hosts::sample_from_jsbsim(Vector3d(number(phi), number(theta), number(psi)),
                                     Vector3d(number(p), number(q), number(r)),
                                     Vector3d(number(ax), number(ay), number(az)), gravity);
  }
  /// The largest index used, so a row must have more cells than this.
  [[nodiscard]] std::size_t last() const;
};

/// The rule that fills a gap, for the frame source and the live bridge alike: a frame
/// `steps` steps after the last stands for that many steps, the steps - 1 before it at its
/// time minus whole steps h (held: the frame that ended the gap), then itself.
[[nodiscard]] inline Frame filled_step(const Frame& f, long steps_before, double h) {
  Frame g = f;
  g.t -= double(steps_before) * h;
  return g;
}

/// The gap rule's loop, the one every front end runs: the `steps` steps a frame stands for
/// (FrameClock::steps(); 1 for a frame one step after the last), in order, the steps − 1
/// filled before it first (filled_step), then the frame itself.  Pulled a step at a time
/// (`next`: the frame source) or pushed through all of them (`each`: the live bridge).
class GapFill {
 public:
  GapFill() = default;
  GapFill(const Frame& f, long steps) : frame_(f), left_(steps) {}
  /// The next step into g (`filled`: one before the frame's own); false once all are given.
  bool next(Frame& g, double h, bool* filled = nullptr) {
    if (left_ <= 0) return false;
    g = filled_step(frame_, --left_, h);
    if (filled) *filled = left_ > 0;
    return true;
  }
  /// Every step left, `step(g, filled)` for each.
  template <class Step>
  void each(double h, Step&& step) {
    Frame g;
    bool filled = false;
    while (next(g, h, &filled)) step(g, filled);
  }

 private:
  Frame frame_;
  long left_ = 0;
};

/// The one frame source: an input's frames in order, checked and placed on the step's grid
/// by the FrameClock rule, whatever they are read from (a file: FrameReader; the Python
/// module's array).  Time must increase strictly.  Without a step given, the step is the
/// first two frames' interval and every frame must be one step after the last; with one,
/// the frames are placed on its grid by their times, as the live bridge places them: a
/// frame n steps after the last (FrameClock's steps()) comes n times, the n − 1 before it
/// at its time minus whole steps (a host slower than the step, as FlightGear is), up to
/// kLongestFilledGap.  A host's input (`host_time`: a host's log or recording) is flown from
/// the first frame after the host's start-up (hosts::in_startup), as the live bridge engages:
/// its step is measured on its first frames, as the bridge measures it, and the first frame
/// flown starts the grid afresh.
class FrameSource {
 public:
  /// The next frame read, and the resolution its time was printed with (0: exact); false
  /// at the end.
  using Read = std::function<bool(Frame& f, double& resolution)>;
  /// Throws the front end's error for the frame at `line` (0: none read), `at_time` when it
  /// is the frame's time that is wrong.  Must not return.
  using Fail = std::function<void(std::size_t line, bool at_time, const std::string& what)>;
  FrameSource(Read read, std::optional<double> step, Fail fail, bool host_time = false);
  /// The step: the one given, or the input's (from its first two frames).
  [[nodiscard]] double step() const { return step_; }
  /// Next frame on the grid; false at the end.
  bool next(Frame& f);

 private:
  bool read(Frame& f);
  Read read_;
  Fail fail_;
  bool uniform_check_;
  bool host_time_;
  double step_ = 0.0;
  std::optional<Frame> pending_, second_;
  std::optional<double> last_t_;
  long steps_ = 1;  // how many steps the frame last read stands for (FrameClock::steps())
  GapFill gap_;     // its steps not given yet
  FrameClock clock_{0.0};
};

/// Streams frames from a CSV file (extra columns ignored) through a FrameSource.  Every
/// error names file, line and column (io::CsvError).
class FrameReader {
 public:
  FrameReader(const std::string& path, std::optional<double> step,
              InputFormat format = InputFormat::kReplay);
  FrameReader(const FrameReader&) = delete;
  FrameReader& operator=(const FrameReader&) = delete;
  /// The step: the one given, or the input's (from its first two rows).
  [[nodiscard]] double step() const { return source_.step(); }
  /// True if a JSBSim log had no gravity column (the standard gravity was used).
  [[nodiscard]] bool standard_gravity_assumed() const {
    return !c_.g && format_ == InputFormat::kJsbsim;
  }
  /// Next frame; false at the end of the file.  Throws io::CsvError.
  bool next(Frame& f) { return source_.next(f); }

 private:
  bool read(Frame& f, double& resolution);
  io::CsvReader csv_;
  InputFormat format_;
  JsbsimColumns c_;  // the replay format's columns in the same places
  std::optional<std::size_t> c_x_, c_y_, c_z_;
  FrameSource source_;
};

/// Every frame of a file, for replays that run many times (report, fit, sweep).
[[nodiscard]] std::vector<Frame> load_frames(const std::string& path, std::optional<double> step,
                                             double* step_out = nullptr,
                                             InputFormat format = InputFormat::kReplay);

/// What a replay measures: per axis peaks, errors, correlations, false cues, and S.
struct Summary {
  std::size_t rows = 0;
  Vector3d peak = Vector3d::Zero();        ///< max |r_c| per axis, ft
  Vector3d rms_beta = Vector3d::Zero();    ///< RMS of β_c − β_A per axis, ft/s²
  Vector3d rms_omega = Vector3d::Zero();   ///< RMS of ω_c − ω_A per axis, rad/s
  Vector3d peak_beta = Vector3d::Zero();   ///< max |β_c − β_A| per axis, ft/s²
  Vector3d peak_omega = Vector3d::Zero();  ///< max |ω_c − ω_A| per axis, rad/s
  Vector3d corr_beta = Vector3d::Zero();   ///< correlation of β_c with β_A per axis
  Vector3d corr_omega = Vector3d::Zero();  ///< correlation of ω_c with ω_A per axis
  /// Samples where the cab's cue has the opposite sign to the aircraft's while the
  /// aircraft's exceeds its perception threshold, per axis.
  Eigen::Vector3i false_beta = Eigen::Vector3i::Zero();
  Eigen::Vector3i false_omega = Eigen::Vector3i::Zero();
  double S = 0.0;                ///< Σ (M_β + k M_ω + ε L) h, eq. (2.14)
  std::size_t S_incomplete = 0;  ///< samples where M_β or M_ω was undefined
  std::size_t limited_rows = 0;  ///< rows where the limit stage changed the command
  std::string machine;           ///< the machine's name; empty for an unlimited replay
  MachineKind machine_kind = MachineKind::kGantry;
  Hexapod hexapod;       ///< its legs' limits, when a hexapod
  RotaryHexapod rotary;  ///< its cranks' limits, when a rotary hexapod
  SeatMover seat;        ///< its actuators' limits, when a seat mover
  /// What the projection onto a seat mover's freedoms dropped (projection.hpp).
  std::optional<Projection::Dropped> dropped;
  double leg_min = INFINITY;   ///< shortest leg (ft) or lowest crank (rad) commanded
  double leg_max = -INFINITY;  ///< longest leg (ft) or highest crank (rad) commanded
  /// The referee (referee.hpp): the perceived error of the motion sent, and of the cab
  /// held at neutral on the same flight (E_fixed), and the referee that measured them.
  PerceivedError perceived, perceived_fixed;
  app::RefereeChoice referee;
  /// E_opt, the offline optimum's E on the same flight and machine, when known
  /// (`washout optimum`): then the summary carries the normalised score.
  std::optional<double> optimum_total;
  [[nodiscard]] double peak_excursion() const { return peak.maxCoeff(); }
  [[nodiscard]] double limited_fraction() const {
    return rows > 0 ? static_cast<double>(limited_rows) / static_cast<double>(rows) : 0.0;
  }
};

/// The summary as JSON: the measures above, `limited_fraction`, the machine's name and,
/// for a hexapod, its `leg_min`, `leg_max` (the stroke), `leg_velocity_max`,
/// `leg_accel_max` and the extremes commanded (a rotary hexapod: `crank_min`, `crank_max`,
/// `crank_velocity_max`, `crank_accel_max`, `crank_commanded_min`, `crank_commanded_max`,
/// rad and rad/s, rad/s²; a seat mover: `actuator_min`, `actuator_max`,
/// `actuator_velocity_max`, `actuator_accel_max`, `actuator_commanded_min`,
/// `actuator_commanded_max`, and `projection`: the freedoms `dropped`, the largest and RMS
/// value of each dropped (`dropped_max`, `dropped_rms`, ft and rad), the largest coordinated
/// `tilt_max`, rad); the referee's `perceived_error` (object
/// with `total`, `fixed`, `channels`); `normalised_score` (null without E_opt).
void write_summary_json(std::ostream& os, const Summary& s);

/// The referee's verdict on a command file (`washout score`).
struct Score {
  PerceivedError perceived;        ///< of the commanded motion
  PerceivedError perceived_fixed;  ///< of the cab held at neutral (E_fixed)
  app::RefereeChoice referee;      ///< who judged
  std::size_t rows = 0;
  std::size_t outside_limits = 0;  ///< rows whose pose the machine cannot take
  std::string machine;
  std::optional<double> optimum_total;  ///< E_opt, when known (as Summary's)
};

/// The normalised score (E − E_opt)/(E_fixed − E_opt): 0 for the offline optimum, 1 for
/// the cab held at neutral, above 1 for a washout worse than no motion.  nullopt without
/// E_opt, or if E_fixed ≤ E_opt (a flight with nothing to cue).
[[nodiscard]] std::optional<double> normalised_score(double E, double E_fixed,
                                                     std::optional<double> E_opt);

/// E_opt from the summary `washout optimum --summary` wrote, checked to be of `machine`
/// and of `rows` rows (the same flight at the same step).  Throws ReplayError.
[[nodiscard]] double read_optimum_total(const std::string& summary_json, const std::string& machine,
                                        std::size_t rows);

/// Scores the commands of `commands_csv` (columns t, x_c … psi_c, the head poses, as
/// replay writes them: row k's pose is for t_k + h) against the aircraft's `frames` at
/// step h, with gravity g, by `referee`: the cab's motion is reconstructed from the poses
/// alone (referee.hpp), starting from neutral.  Every row's t must be the frame's.  Throws
/// ReplayError (file and line) on a mismatch, io::CsvError on a bad cell.
[[nodiscard]] Score score(const std::vector<Frame>& frames, double h, double g,
                          const std::string& commands_csv, const Machine& machine,
                          const app::RefereeChoice& referee = {});

/// The same of head poses in memory, one per frame (row k's pose for t_k + h).  Throws
/// ReplayError unless one per frame.
[[nodiscard]] Score score(const std::vector<Frame>& frames, double h, double g,
                          const std::vector<Pose>& poses, const Machine& machine,
                          const app::RefereeChoice& referee = {});

/// The score as JSON: `perceived_error` {model, unit, total, fixed, channels {p, q, r, f_x,
/// f_y, f_z: {rms, peak, rms_raw}}}, `rows`, `outside_limits`, `machine`, and
/// `normalised_score` (null without E_opt).
void write_score_json(std::ostream& os, const Score& s);

/// A refused step, with where it happened.
class ReplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Columns of the replay output, the first seven t, x_c, y_c, z_c, phi_c, theta_c, psi_c;
/// x_A, y_A, z_A when the input has the aircraft's position; with a machine also
/// x_law … psi_law, limited, and for a hexapod leg_1 … leg_6 (ft), for a rotary hexapod
/// crank_1 … crank_6 (rad).
[[nodiscard]] std::vector<std::string> column_names(bool with_aircraft_position,
                                                    const Machine* machine);

/// Where a replay's rows go: the CLI's CSV (`CsvSink`) or arrays (the Python module).
class RowSink {
 public:
  virtual ~RowSink() = default;
  /// Once, before the first row: the names of `column_names`.
  virtual void columns(const std::vector<std::string>& names) = 0;
  /// One row, in the order of the names; NaN where a value is undefined (M_beta and
  /// M_omega where β_A or ω_A is zero).
  virtual void row(const double* values) = 0;
};

/// Rows as CSV, each value in its shortest exact form, undefined values as empty fields.
class CsvSink : public RowSink {
 public:
  explicit CsvSink(std::ostream& os) : os_(os) {}
  void columns(const std::vector<std::string>& names) override;
  void row(const double* values) override;

 private:
  std::ostream& os_;
  std::size_t n_ = 0;
};

/// One replay pushed a frame at a time: the loop `replay` runs, and the live bridge's.
/// The pipeline is engaged on the first frame (and on the first after it parked) and
/// stepped on every frame, the engaging one included; each frame's row goes to the sink.
class Session {
 public:
  /// The running pipeline of `system`: every front end's one builder.
  explicit Session(const MotionSystem& system, RowSink* sink = nullptr,
                   std::string source = "input");
  ~Session();
  Session(Session&&) noexcept;
  Session& operator=(Session&&) noexcept;

  /// Engages if parked, steps on f and records its row.  Throws ReplayError if refused.
  void frame(const Frame& f);
  /// The pipeline's transitions (pipeline.hpp): a host's pause, its end, its silence.
  Status freeze();
  Status resume();
  Status park();
  Status idle();
  [[nodiscard]] MachineState state() const;
  [[nodiscard]] const Command& command() const;
  [[nodiscard]] double h() const;
  /// The measures of every frame so far.
  [[nodiscard]] Summary summary() const;
  /// The referee of the motion sent (its last_aircraft(), last_cab(): what the pilot
  /// perceives at the last frame).
  [[nodiscard]] const Referee& referee() const;

 private:
  struct Impl;  // the run of the system's law (session.cpp)
  std::unique_ptr<Impl> impl_;
};

/// Every frame `next` gives (false at the end) through `session`; its summary.
[[nodiscard]] Summary replay(const std::function<bool(Frame&)>& next, Session& session);
/// Every frame of `frames` through `system`, the rows to `sink` if given; its summary.
[[nodiscard]] Summary replay(const std::vector<Frame>& frames, const MotionSystem& system,
                             RowSink* sink = nullptr);

/// One of many replays: frames (not owned) and the motion system to replay them through.
struct ReplayJob {
  const std::vector<Frame>* frames = nullptr;
  MotionSystem system;
};
/// What a job of replay_many gave: its summary, or the message of the error that ended it.
struct ReplayOutcome {
  Summary summary;
  std::string error;  ///< empty if the replay ran to the end
};
/// Many replays without rows (sweeps, tuning): each the summary replay(*job.frames,
/// job.system) gives, to rounding (batch.hpp: each lane's dot products are summed in
/// another order).  Quasi-optimum jobs in corrected mode whose laws share their terms
/// (BatchStepper) step together, `lanes` at a time (2, 4 or 8; 0: fastest_batch_width(),
/// 8 where the processor has AVX-512, 4 with AVX2, else 2); each still has its own
/// pipeline, machine, limit stage and referee.  The rest (the classical, playback, listing
/// mode), and every job for lanes = 1, run one at a time (a sanitizer build: every batch two
/// lanes wide).  The batches and lone jobs share
/// `threads` threads (0: one per core).  Every lane's arithmetic is the same whatever the
/// width, so the results do not depend on the processor.
[[nodiscard]] std::vector<ReplayOutcome> replay_many(const std::vector<ReplayJob>& jobs,
                                                     unsigned threads = 0, int lanes = 0);

/// The one classical parameter that makes the peak excursion equal `limit` on the
/// most-used axis: the scale (the same on every axis) where full scale leaves the limit,
/// otherwise, at full scale, the translational high-pass ω_n (less washout), by bisection.
struct ScaleFit {
  double scale;     ///< the fitted scale (1 when ω_n was fitted)
  double hp_omega;  ///< the high-pass ω_n used, rad/s
  Summary summary;
};
[[nodiscard]] ScaleFit fit_classical_scale(const std::vector<Frame>& frames, ClassicalParameters c,
                                           const Parameters& index, double limit);

/// The smallest ε for which the peak excursion stays within `limit` (bisection in log ε,
/// relative tolerance 1e-4), starting from p.eps.  std::nullopt if even ε = 1e6·p.eps
/// (or 1e3 for p.eps = 0) does not keep it within.
struct EpsFit {
  double eps;
  Summary summary;
};
[[nodiscard]] std::optional<EpsFit> fit_eps(const std::vector<Frame>& frames, Parameters p,
                                            double limit);

}  // namespace washout::replay
