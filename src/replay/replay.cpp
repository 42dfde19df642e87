#include "replay.hpp"

#include "parallel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <utility>

namespace washout::replay {

FrameClock::Verdict FrameClock::next(double t, double resolution) {
  if (!last_) {
    last_ = t;
    last_resolution_ = resolution;
    steps_ = 0;
    return Verdict::kFirst;
  }
  const double dt = t - *last_;
  if (dt == 0.0) return Verdict::kDuplicate;
  if (dt < 0.0) return Verdict::kLate;
  const double n = std::round(dt / h_);
  const double tolerance = kStepJitterTolerance * h_ + 0.5 * (resolution + last_resolution_);
  last_ = t;
  last_resolution_ = resolution;
  // Clamped before the conversion: a time far beyond the last (a corrupt log) must not
  // overflow it; such a frame is refused or parked by its caller.
  steps_ = static_cast<long>(std::clamp(n, 1.0, 1e15));
  if (n < 1.0 || std::abs(dt - n * h_) > tolerance) return Verdict::kOffStep;
  return steps_ == 1 ? Verdict::kStep : Verdict::kGap;
}

std::optional<JsbsimColumns> JsbsimColumns::find(const std::vector<std::string>& names,
                                                 std::string* missing) {
  auto find_one = [&](const std::string& property) -> std::optional<std::size_t> {
    std::string label = property.substr(property.rfind('/') + 1);
    std::replace(label.begin(), label.end(), '_', ' ');
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string& n = names[i];
      if (n == property || n == "/fdm/jsbsim/" + property || n == label) return i;
    }
    return std::nullopt;
  };
  JsbsimColumns c{};
  const std::pair<std::size_t*, const char*> required[] = {
      {&c.t, "Time"},
      {&c.phi, "attitude/phi-rad"},
      {&c.theta, "attitude/theta-rad"},
      {&c.psi, "attitude/psi-rad"},
      {&c.p, "velocities/p-rad_sec"},
      {&c.q, "velocities/q-rad_sec"},
      {&c.r, "velocities/r-rad_sec"},
      {&c.ax, "accelerations/a-pilot-x-ft_sec2"},
      {&c.ay, "accelerations/a-pilot-y-ft_sec2"},
      {&c.az, "accelerations/a-pilot-z-ft_sec2"}};
  for (const auto& [index, property] : required) {
    const auto i = find_one(property);
    if (!i) {
      if (missing) *missing = property;
      return std::nullopt;
    }
    *index = *i;
  }
  c.g = find_one("accelerations/gravity-ft_sec2");
  return c;
}

std::size_t JsbsimColumns::last() const {
  return std::max({t, phi, theta, psi, p, q, r, ax, ay, az, g.value_or(0)});
}

namespace {
// The live bridge's FlightGear protocol, in its order (data/flightgear/washout.xml).
const std::vector<std::string> kFlightgearFields = {"t", "phi", "theta", "psi", "p", "q",
                                                    "r", "fx",  "fy",    "fz",  "g", "frozen"};

io::CsvReader open_csv(const std::string& path, InputFormat format) {
  return format == InputFormat::kFlightgear ? io::CsvReader(path, kFlightgearFields)
                                            : io::CsvReader(path);
}

// The replay format's columns, in JsbsimColumns' places.
JsbsimColumns columns_of(const io::CsvReader& csv, InputFormat format) {
  if (format == InputFormat::kFlightgear) return {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  if (format == InputFormat::kJsbsim) {
    std::string missing;
    const auto c = JsbsimColumns::find(csv.names(), &missing);
    if (!c) (void)csv.column(missing);  // throws, naming the column
    return *c;
  }
  JsbsimColumns c{};
  c.t = csv.column("t");
  c.phi = csv.column("phi");
  c.theta = csv.column("theta");
  c.psi = csv.column("psi");
  c.ax = csv.column("ax");
  c.ay = csv.column("ay");
  c.az = csv.column("az");
  c.p = csv.column("p");
  c.q = csv.column("q");
  c.r = csv.column("r");
  return c;
}
}  // namespace

FrameSource::FrameSource(Read read, std::optional<double> step, Fail fail)
    : read_(std::move(read)), fail_(std::move(fail)), uniform_check_(!step.has_value()) {
  if (step) {
    if (!(std::isfinite(*step) && *step > 0)) fail_(0, false, "step h must be finite and > 0");
    step_ = *step;
    clock_ = FrameClock(step_);
    return;
  }
  // The step is the input's: read the first two frames ahead.
  Frame first, second;
  double first_resolution = 0, second_resolution = 0;
  if (!read_(first, first_resolution)) fail_(0, false, "no data rows");
  if (!read_(second, second_resolution)) fail_(first.line, false, "one data row: give --h to set the step");
  if (!(second.t > first.t)) fail_(second.line, true, "time does not increase strictly");
  step_ = second.t - first.t;
  clock_ = FrameClock(step_);
  (void)clock_.next(first.t, first_resolution);
  (void)clock_.next(second.t, second_resolution);
  last_t_ = second.t;
  pending_ = first;
  second_ = second;
}

bool FrameSource::read(Frame& f) {
  double resolution = 0;
  if (!read_(f, resolution)) return false;
  if (last_t_ && !(f.t > *last_t_)) fail_(f.line, true, "time does not increase strictly");
  if (!uniform_check_) {
    if (last_t_ && f.t - *last_t_ > kLongestFilledGap) {
      fail_(f.line, true,
            "time jumps by " + io::format_double(f.t - *last_t_) + " s after the last row: more than the " +
                io::format_double(kLongestFilledGap) +
                " s a replay fills (a pause or reposition: split the file there)");
    }
    if (clock_.next(f.t, resolution) != FrameClock::Verdict::kFirst) fill_ = clock_.steps() - 1;
  } else if (clock_.next(f.t, resolution) != FrameClock::Verdict::kStep) {
    fail_(f.line, true,
          "time step " + io::format_double(f.t - *last_t_) + " differs from " +
              io::format_double(step_) +
              " by more than 0.1 % and the times' rounding: the step is not uniform (give --h)");
  }
  last_t_ = f.t;
  return true;
}

bool FrameSource::next(Frame& f) {
  if (fill_ > 0) {  // the frame again, one step later
    f = fill_frame_;
    f.t -= double(--fill_) * step_;
    return true;
  }
  if (pending_) {
    f = *pending_;
    pending_ = second_;
    second_.reset();
    return true;
  }
  if (!read(f)) return false;
  if (fill_ > 0) {  // a frame several steps after the last: first the steps before it
    fill_frame_ = f;
    f.t -= double(fill_) * step_;
  }
  return true;
}

FrameReader::FrameReader(const std::string& path, std::optional<double> step, InputFormat format)
    : csv_(open_csv(path, format)),
      format_(format),
      c_(columns_of(csv_, format)),
      c_x_(format == InputFormat::kReplay ? csv_.find_column("x") : std::nullopt),
      c_y_(format == InputFormat::kReplay ? csv_.find_column("y") : std::nullopt),
      c_z_(format == InputFormat::kReplay ? csv_.find_column("z") : std::nullopt),
      source_([this](Frame& f, double& resolution) { return read(f, resolution); }, step,
              [this](std::size_t line, bool at_time, const std::string& what) {
                throw io::CsvError(csv_.path(), line > 0 ? line : csv_.line(),
                                   at_time ? c_.t + 1 : 0, what);
              }) {}

bool FrameReader::read(Frame& f, double& resolution) {
  if (!csv_.next()) return false;
  f.line = csv_.line();
  f.t = csv_.number(c_.t);
  resolution = io::printed_resolution(csv_.cell(c_.t));
  auto number = [this](std::size_t i) { return csv_.number(i); };
  if (format_ != InputFormat::kReplay) {
    f.sample = c_.sample(number);
  } else {
    f.sample.attitude = {number(c_.phi), number(c_.theta), number(c_.psi)};
    f.sample.accel = Vector3d(number(c_.ax), number(c_.ay), number(c_.az));
    f.sample.omega = Vector3d(number(c_.p), number(c_.q), number(c_.r));
  }
  f.position.reset();
  if (c_x_ && c_y_ && c_z_) {
    f.position = Vector3d(csv_.number(*c_x_), csv_.number(*c_y_), csv_.number(*c_z_));
  }
  return true;
}

std::vector<Frame> load_frames(const std::string& path, std::optional<double> step,
                               double* step_out, InputFormat format) {
  FrameReader reader(path, step, format);
  std::vector<Frame> frames;
  Frame f;
  while (reader.next(f)) frames.push_back(f);
  if (step_out) *step_out = reader.step();
  return frames;
}

std::vector<std::string> column_names(bool with_aircraft_position, const Machine* machine) {
  std::vector<std::string> names = {"t",
                                    "x_c",
                                    "y_c",
                                    "z_c",
                                    "phi_c",
                                    "theta_c",
                                    "psi_c",
                                    "vx_c",
                                    "vy_c",
                                    "vz_c",
                                    "beta_cx",
                                    "beta_cy",
                                    "beta_cz",
                                    "beta_Ax",
                                    "beta_Ay",
                                    "beta_Az",
                                    "p_c",
                                    "q_c",
                                    "r_c",
                                    "p_A",
                                    "q_A",
                                    "r_A",
                                    "phi_A",
                                    "theta_A",
                                    "psi_A",
                                    "a_x",
                                    "a_y",
                                    "a_z",
                                    "u_phi",
                                    "u_theta",
                                    "u_psi",
                                    "gamma_x",
                                    "gamma_y",
                                    "gamma_z",
                                    "M_beta",
                                    "M_omega",
                                    "L",
                                    "S_rate",
                                    "false_cues_beta",
                                    "false_cues_omega"};
  if (with_aircraft_position) names.insert(names.end(), {"x_A", "y_A", "z_A"});
  if (machine) {
    names.insert(names.end(),
                 {"x_law", "y_law", "z_law", "phi_law", "theta_law", "psi_law", "limited"});
    if (machine->kind == MachineKind::kHexapod) {
      names.insert(names.end(), {"leg_1", "leg_2", "leg_3", "leg_4", "leg_5", "leg_6"});
    }
  }
  return names;
}

void CsvSink::columns(const std::vector<std::string>& names) {
  n_ = names.size();
  for (std::size_t i = 0; i < n_; ++i) os_ << (i ? "," : "") << names[i];
  os_ << '\n';
}

void CsvSink::row(const double* values) {
  for (std::size_t i = 0; i < n_; ++i) {
    if (i) os_ << ',';
    if (!std::isnan(values[i])) os_ << io::format_double(values[i]);
  }
  os_ << '\n';
}

namespace {

// Running sums for the correlation of a cab cue with the aircraft's, per axis.
struct Correlation {
  Vector3d sa = Vector3d::Zero(), sb = Vector3d::Zero(), saa = Vector3d::Zero(),
           sbb = Vector3d::Zero(), sab = Vector3d::Zero();
  void add(const Vector3d& a, const Vector3d& b) {
    sa += a;
    sb += b;
    saa += a.cwiseAbs2();
    sbb += b.cwiseAbs2();
    sab += a.cwiseProduct(b);
  }
  [[nodiscard]] Vector3d result(double n) const {
    Vector3d r;
    for (int i = 0; i < 3; ++i) {
      const double va = saa[i] - sa[i] * sa[i] / n, vb = sbb[i] - sb[i] * sb[i] / n;
      r[i] = (va > 0 && vb > 0) ? (sab[i] - sa[i] * sb[i] / n) / std::sqrt(va * vb) : 0.0;
    }
    return r;
  }
};

int count_false(const Vector3d& cab, const Vector3d& aircraft, const Vector3d& threshold,
                Eigen::Vector3i& tally) {
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(aircraft[i]) > threshold[i] && cab[i] * aircraft[i] < 0) {
      ++tally[i];
      ++n;
    }
  }
  return n;
}

}  // namespace

// One run of the one pipeline for any law: its measures and rows.
struct Session::Impl {
  virtual ~Impl() = default;
  virtual void frame(const Frame& f) = 0;
  virtual Status freeze() = 0;
  virtual Status resume() = 0;
  virtual Status park() = 0;
  virtual Status idle() = 0;
  [[nodiscard]] virtual const Command& command() const = 0;
  [[nodiscard]] virtual double h() const = 0;
  [[nodiscard]] virtual Summary finish() const = 0;
  Summary s;
};

namespace {

template <class Law>
class Run final : public Session::Impl {
 public:
  Run(Law law, const Parameters& p, RowSink* sink, std::string source,
      const std::optional<Machine>& machine)
      : pipe_(machine ? Pipeline<Law>(std::move(law), *machine)
                      : Pipeline<Law>::unlimited(std::move(law))),
        p_(p),
        d_(p.d_x, p.d_y, p.d_z),
        sink_(sink),
        source_(std::move(source)),
        machine_(machine),
        referee_(VestibularModel::telban_cardullo_2005(), p.h, p.g),
        referee_fixed_(VestibularModel::telban_cardullo_2005(), p.h, p.g) {
    if (machine) {
      s.machine = machine->name;
      s.machine_kind = machine->kind;
      s.hexapod = machine->hexapod;
    }
  }

  // Engaged on the first frame (and on the first after a park), then stepped on every
  // frame, the engaging one included.
  void frame(const Frame& f) override {
    engage_if_parked(f);
    const Status st = pipe_.step(f.sample);
    if (st != Status::kOk) {
      throw ReplayError(source_ + ":" + std::to_string(f.line) + ": step at t = " +
                        io::format_double(f.t) + " refused: " + std::string(to_string(st)));
    }
    record(f);
  }

  // frame's first half: what a batch of runs does before it steps their laws together.
  void engage_if_parked(const Frame& f) {
    if (pipe_.state() != MachineState::kParked) return;
    const Status st = pipe_.engage(f.sample);
    if (st != Status::kOk) {
      throw ReplayError(source_ + ":" + std::to_string(f.line) +
                        ": engage refused: " + std::string(to_string(st)));
    }
  }
  [[nodiscard]] bool steps_law() const { return pipe_.steps_law(); }

  Status freeze() override { return pipe_.freeze(); }
  Status resume() override { return pipe_.resume(); }
  Status park() override { return pipe_.park(); }
  Status idle() override { return pipe_.idle(); }
  [[nodiscard]] const Command& command() const override { return pipe_.command(); }
  [[nodiscard]] double h() const override { return pipe_.h(); }

  [[nodiscard]] Summary finish() const override {
    Summary r = s;
    if (r.rows > 0) {
      const double n = static_cast<double>(r.rows);
      r.rms_beta = (sum_beta_ / n).cwiseSqrt();
      r.rms_omega = (sum_omega_ / n).cwiseSqrt();
      r.corr_beta = c_beta_.result(n);
      r.corr_omega = c_omega_.result(n);
    }
    r.perceived = referee_.result();
    r.perceived_fixed = referee_fixed_.result();
    return r;
  }

 private:
  void record(const Frame& f) {
    const StepOutputd& o = pipe_.law().output();
    const Command& c = pipe_.command();
    // Every measure is of the commanded motion (after the limits), at the sample's time.
    const SensedMotion<double>& cab = c.cab_sensed;
    const Vector3d beta_err = cab.beta - o.aircraft.beta;
    const Vector3d omega_err = cab.omega - o.aircraft.omega;
    const PerformanceIntegrand<double> pi =
        performance_integrand(beta_err, o.aircraft.beta, omega_err, o.aircraft.omega,
                              c.head.position, d_, p_.k, p_.eps, p_.K_beta, p_.K_omega);
    ++s.rows;
    s.limited_rows += c.limited != 0 ? 1 : 0;
    s.peak = s.peak.cwiseMax(c.head.position.cwiseAbs());
    if (machine_ && machine_->kind == MachineKind::kHexapod) {
      s.leg_min = std::min(s.leg_min, c.actuators.minCoeff());
      s.leg_max = std::max(s.leg_max, c.actuators.maxCoeff());
    }
    sum_beta_ += beta_err.cwiseAbs2();
    sum_omega_ += omega_err.cwiseAbs2();
    s.peak_beta = s.peak_beta.cwiseMax(beta_err.cwiseAbs());
    s.peak_omega = s.peak_omega.cwiseMax(omega_err.cwiseAbs());
    c_beta_.add(cab.beta, o.aircraft.beta);
    c_omega_.add(cab.omega, o.aircraft.omega);
    const int false_beta =
        count_false(cab.beta, o.aircraft.beta, kSpecificForceThreshold, s.false_beta);
    const int false_omega =
        count_false(cab.omega, o.aircraft.omega, kAngularRateThreshold, s.false_omega);
    s.S += pi.total * p_.h;
    s.S_incomplete += pi.complete ? 0 : 1;
    // The referee: the aircraft's own body motion (not the law's heading-referenced
    // frame), the cab's as sent.
    const SensedMotion<double> aircraft = aircraft_motion(f.sample, p_.g);
    referee_.add(aircraft, cab);
    referee_fixed_.add(aircraft, neutral_cab(p_.g));
    if (!sink_) return;
    if (!header_written_) {
      sink_->columns(column_names(f.position.has_value(), machine_ ? &*machine_ : nullptr));
      header_written_ = true;
    }
    std::size_t k = 0;
    auto put = [&](const Vector3d& v) {
      for (int i = 0; i < 3; ++i) values_[k++] = v[i];
    };
    values_[k++] = f.t;
    put(c.head.position);
    put(c.head.attitude.vector());
    put(c.velocity);
    put(cab.beta);
    put(o.aircraft.beta);
    put(cab.omega);
    put(o.aircraft.omega);
    put(gimbal_from_conventional(f.sample.attitude).vector());  // λ_A, eq. (2.4)
    put(o.a);
    put(o.u);
    put(o.cab.gamma);
    values_[k++] = pi.M_beta ? *pi.M_beta : std::nan("");
    values_[k++] = pi.M_omega ? *pi.M_omega : std::nan("");
    values_[k++] = pi.L;
    values_[k++] = pi.total;
    values_[k++] = false_beta;
    values_[k++] = false_omega;
    if (f.position) put(*f.position);
    if (machine_) {
      put(c.law.position);
      put(c.law.attitude.vector());
      values_[k++] = c.limited != 0 ? 1 : 0;
      if (machine_->kind == MachineKind::kHexapod) {
        for (int i = 0; i < 6; ++i) values_[k++] = c.actuators[i];
      }
    }
    sink_->row(values_.data());
  }

  Pipeline<Law> pipe_;
  Parameters p_;
  Vector3d d_;
  RowSink* sink_;
  std::string source_;
  std::optional<Machine> machine_;
  Vector3d sum_beta_ = Vector3d::Zero(), sum_omega_ = Vector3d::Zero();
  Correlation c_beta_, c_omega_;
  Referee referee_, referee_fixed_;
  bool header_written_ = false;
  std::array<double, 64> values_{};  // one output row (column_names has at most 59)
};

// Up to N jobs of `lanes` (indices into jobs) replayed with their laws in one BatchStepper.
template <int N>
void replay_batch(const std::vector<ReplayJob>& jobs, const std::vector<std::size_t>& lanes,
                  const std::optional<Machine>& machine, std::vector<ReplayOutcome>& out) {
  const std::size_t used = lanes.size();
  std::array<Parameters, N> params;
  for (std::size_t i = 0; i < params.size(); ++i) params[i] = jobs[lanes[std::min(i, used - 1)]].p;
  BatchStepper<N> batch(params);
  std::vector<std::unique_ptr<Run<BatchLane<N>>>> runs;
  std::vector<std::size_t> next(used, 0);
  std::vector<bool> live(used, true);
  auto finish = [&](std::size_t i, const std::string& error) {
    live[i] = false;
    ReplayOutcome& o = out[lanes[i]];
    o.error = error;
    if (error.empty()) o.summary = runs[i]->finish();
  };
  for (std::size_t i = 0; i < used; ++i) {
    runs.push_back(std::make_unique<Run<BatchLane<N>>>(BatchLane<N>(batch, i), params[i],
                                                        nullptr, "input", machine));
    if (jobs[lanes[i]].frames->empty()) finish(i, "");
  }
  auto guarded = [&](std::size_t i, auto&& what) {
    try {
      what();
    } catch (const std::exception& e) {
      finish(i, e.what());
    }
  };
  while (std::find(live.begin(), live.end(), true) != live.end()) {
    typename BatchStepper<N>::Samples samples{};
    LaneMask<N> which = LaneMask<N>::none();
    for (std::size_t i = 0; i < used; ++i) {
      if (!live[i]) continue;
      const Frame& f = (*jobs[lanes[i]].frames)[next[i]];
      guarded(i, [&] { runs[i]->engage_if_parked(f); });
      if (live[i] && runs[i]->steps_law()) {
        samples[i] = f.sample;
        which.set(i, true);
      }
    }
    batch.step_ahead(samples, which);
    for (std::size_t i = 0; i < used; ++i) {
      if (!live[i]) continue;
      const std::vector<Frame>& frames = *jobs[lanes[i]].frames;
      guarded(i, [&] { runs[i]->frame(frames[next[i]]); });
      if (live[i] && ++next[i] == frames.size()) finish(i, "");
    }
  }
}

bool valid(const Parameters& p) {
  try {
    p.validate();
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

}  // namespace

std::vector<ReplayOutcome> replay_many(const std::vector<ReplayJob>& jobs,
                                       const std::optional<Machine>& machine, unsigned threads,
                                       int lanes) {
  if (!(lanes == 0 || lanes == 1 || lanes == 2 || lanes == 4 || lanes == 8))
    throw std::invalid_argument("replay_many: lanes must be 0, 1, 2, 4 or 8");
  const int width = lanes == 0 ? fastest_batch_width() : lanes;
  // Work items: batches of up to `width` jobs of one batch_key, and lone jobs (listing
  // mode, width 1, or parameters that do not validate: their replay throws, alone).
  struct Item {
    std::vector<std::size_t> jobs;
    bool batched;
  };
  std::vector<Item> items;
  std::map<std::string, std::vector<std::size_t>> open;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const std::string key = batch_key(jobs[j].p);
    if (key.empty() || width == 1 || !valid(jobs[j].p)) {
      items.push_back({{j}, false});
      continue;
    }
    std::vector<std::size_t>& b = open[key];
    b.push_back(j);
    if (static_cast<int>(b.size()) == width) items.push_back({std::exchange(b, {}), true});
  }
  for (auto& [key, b] : open) {
    if (!b.empty()) items.push_back({std::move(b), true});
  }
  std::vector<ReplayOutcome> out(jobs.size());
  app::parallel_for(items.size(), threads, [&](std::size_t k) {
    const Item& item = items[k];
    try {
      if (!item.batched) {
        const ReplayJob& job = jobs[item.jobs[0]];
        out[item.jobs[0]].summary =
            replay(*job.frames, MotionSystem::quasi_optimum(job.p, machine));
      } else if (width == 8) {
        replay_batch<8>(jobs, item.jobs, machine, out);
      } else if (width == 4) {
        replay_batch<4>(jobs, item.jobs, machine, out);
      } else {
        replay_batch<2>(jobs, item.jobs, machine, out);
      }
    } catch (const std::exception& e) {  // a lone job's error
      for (std::size_t j : item.jobs) out[j].error = e.what();
    }
  });
  return out;
}

MotionSystem MotionSystem::quasi_optimum(const Parameters& p, std::optional<Machine> machine) {
  return {p, p, std::move(machine)};
}

MotionSystem MotionSystem::classical(const ClassicalParameters& c, Parameters index,
                                     std::optional<Machine> machine) {
  index.h = c.h;  // S integrates over the law's step
  return {c, index, std::move(machine)};
}

MotionSystem MotionSystem::playback(PlaybackLaw law, Parameters index,
                                    std::optional<Machine> machine) {
  index.h = law.parameters().h;
  index.g = law.parameters().g;
  return {std::move(law), index, std::move(machine)};
}

MotionSystem MotionSystem::of(const app::Laws& laws, const std::string& algorithm,
                              std::optional<Machine> machine) {
  if (algorithm == "classical") return classical(laws.classical, laws.quasi, std::move(machine));
  return quasi_optimum(laws.quasi, std::move(machine));
}

Session::Session(const MotionSystem& system, RowSink* sink, std::string source) {
  std::visit(
      [&](const auto& law) {
        using Law = std::decay_t<decltype(law)>;
        if constexpr (std::is_same_v<Law, Parameters>) {
          impl_ = std::make_unique<Run<Stepperd>>(Stepperd(law), system.index, sink,
                                                  std::move(source), system.machine);
        } else if constexpr (std::is_same_v<Law, ClassicalParameters>) {
          impl_ = std::make_unique<Run<ClassicalStepper>>(ClassicalStepper(law), system.index,
                                                          sink, std::move(source), system.machine);
        } else {
          impl_ = std::make_unique<Run<PlaybackLaw>>(law, system.index, sink, std::move(source),
                                                     system.machine);
        }
      },
      system.law);
}

Session::~Session() = default;
Session::Session(Session&&) noexcept = default;
Session& Session::operator=(Session&&) noexcept = default;

void Session::frame(const Frame& f) {
  impl_->frame(f);
}
Status Session::freeze() {
  return impl_->freeze();
}
Status Session::resume() {
  return impl_->resume();
}
Status Session::park() {
  return impl_->park();
}
Status Session::idle() {
  return impl_->idle();
}
MachineState Session::state() const {
  return impl_->command().state;
}
const Command& Session::command() const {
  return impl_->command();
}
double Session::h() const {
  return impl_->h();
}
Summary Session::summary() const {
  return impl_->finish();
}

Summary replay(const std::function<bool(Frame&)>& next, Session& session) {
  Frame f;
  while (next(f)) session.frame(f);
  return session.summary();
}

Summary replay(const std::vector<Frame>& frames, const MotionSystem& system, RowSink* sink) {
  Session session(system, sink);
  for (const Frame& f : frames) session.frame(f);
  return session.summary();
}

namespace {
nlohmann::json perceived_json(const PerceivedError& e, const PerceivedError& fixed) {
  using nlohmann::json;
  json channels = json::object();
  for (std::size_t i = 0; i < 6; ++i) {
    const ChannelError& c = e.channels[i];
    channels[PerceivedError::kChannels[i]] = {
        {"rms", c.rms}, {"peak", c.peak}, {"rms_raw", c.rms_raw}};
  }
  return {{"model", "Telban and Cardullo 2005"},
          {"unit", "perception thresholds"},
          {"total", e.total},
          {"fixed", fixed.total},
          {"channels", channels}};
}
// normalised_score and, when known, the optimum's E (perceived_error.optimum).
void put_normalised(nlohmann::json& j, const PerceivedError& e, const PerceivedError& fixed,
                    std::optional<double> optimum) {
  const std::optional<double> n = normalised_score(e.total, fixed.total, optimum);
  j["normalised_score"] = n ? nlohmann::json(*n) : nlohmann::json(nullptr);
  j["perceived_error"]["optimum"] = optimum ? nlohmann::json(*optimum) : nlohmann::json(nullptr);
}
}  // namespace

std::optional<double> normalised_score(double E, double E_fixed, std::optional<double> E_opt) {
  if (!E_opt || !(E_fixed > *E_opt)) return std::nullopt;
  return (E - *E_opt) / (E_fixed - *E_opt);
}

double read_optimum_total(const std::string& summary_json, const std::string& machine,
                          std::size_t rows) {
  std::ifstream in(summary_json);
  if (!in) throw ReplayError(summary_json + ": cannot be read");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
    if (!j.contains("optimum"))
      throw ReplayError(summary_json + ": not a summary of washout optimum (no \"optimum\")");
    const std::string m = j.at("machine").get<std::string>();
    const auto n = j.at("rows").get<std::size_t>();
    if (m != machine)
      throw ReplayError(summary_json + ": the optimum is for machine " + m + ", not " + machine);
    if (n != rows) {
      throw ReplayError(summary_json + ": the optimum has " + std::to_string(n) +
                        " rows, this run " + std::to_string(rows) + " (another flight or step)");
    }
    return j.at("perceived_error").at("total").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw ReplayError(summary_json + ": " + e.what());
  }
}

void write_summary_json(std::ostream& os, const Summary& s) {
  using nlohmann::json;
  auto v3 = [](const auto& v) { return json::array({v.x(), v.y(), v.z()}); };
  json j;
  j["rows"] = s.rows;
  j["peak_excursion"] = v3(s.peak);
  j["rms_beta_error"] = v3(s.rms_beta);
  j["rms_omega_error"] = v3(s.rms_omega);
  j["peak_beta_error"] = v3(s.peak_beta);
  j["peak_omega_error"] = v3(s.peak_omega);
  j["beta_correlation"] = v3(s.corr_beta);
  j["omega_correlation"] = v3(s.corr_omega);
  j["false_cues_beta"] = v3(s.false_beta);
  j["false_cues_omega"] = v3(s.false_omega);
  j["S"] = s.S;
  j["S_incomplete"] = s.S_incomplete;
  j["machine"] = s.machine.empty() ? json(nullptr) : json(s.machine);
  j["limited_rows"] = s.limited_rows;
  j["limited_fraction"] = s.limited_fraction();
  j["perceived_error"] = perceived_json(s.perceived, s.perceived_fixed);
  put_normalised(j, s.perceived, s.perceived_fixed, s.optimum_total);
  if (!s.machine.empty() && s.machine_kind == MachineKind::kHexapod) {
    j["leg_min"] = s.hexapod.leg_min;
    j["leg_max"] = s.hexapod.leg_max;
    j["leg_velocity_max"] = s.hexapod.leg_velocity;
    j["leg_accel_max"] = s.hexapod.leg_acceleration;
    j["leg_commanded_min"] = s.leg_min;
    j["leg_commanded_max"] = s.leg_max;
  }
  os << j.dump(2) << '\n';
}

namespace {
// The machine's static limits at a head pose: gantry travel, hexapod stroke.
bool inside(const Machine& m, const Pose& head) {
  const Pose ref = m.reference_from_head(head);
  constexpr double tol = 1e-9;  // ft, rad: the printed poses' round-off
  if (m.kind == MachineKind::kGantry) {
    const Vector6d q = ref.vector();
    for (int i = 0; i < 6; ++i)
      if (std::abs(q[i]) > m.gantry.axes[static_cast<std::size_t>(i)].position + tol) return false;
    return true;
  }
  const Vector6d L = m.hexapod.legs(ref);
  return (L.array() >= m.hexapod.leg_min - tol).all() &&
         (L.array() <= m.hexapod.leg_max + tol).all();
}
}  // namespace

Score score(const std::vector<Frame>& frames, double h, double g, const std::string& commands_csv,
            const Machine& machine) {
  io::CsvReader csv(commands_csv);
  const char* names[] = {"x_c", "y_c", "z_c", "phi_c", "theta_c", "psi_c"};
  std::array<std::size_t, 6> col{};
  for (std::size_t i = 0; i < 6; ++i) col[i] = csv.column(names[i]);
  const std::size_t ct = csv.column("t");
  const VestibularModel model = VestibularModel::telban_cardullo_2005();
  Referee referee(model, h, g), fixed(model, h, g);
  CabMotion cab(h, g);
  Score out;
  out.machine = machine.name;
  for (const Frame& f : frames) {
    if (!csv.next()) {
      throw ReplayError(commands_csv + ": " + std::to_string(out.rows) + " rows for " +
                        std::to_string(frames.size()) + " frames of the input");
    }
    const double t = csv.number(ct);
    if (std::abs(t - f.t) > 1e-9 * std::max(1.0, std::abs(f.t))) {
      throw ReplayError(commands_csv + ":" + std::to_string(csv.line()) +
                        ": t = " + io::format_double(t) + ", the input's frame is at " +
                        io::format_double(f.t));
    }
    Vector6d q;
    for (int i = 0; i < 6; ++i) q[i] = csv.number(col[static_cast<std::size_t>(i)]);
    const Pose pose = Pose::from_vector(q);  // for t_k + h
    out.outside_limits += inside(machine, pose) ? 0 : 1;
    const SensedMotion<double> aircraft = aircraft_motion(f.sample, g);
    referee.add(aircraft, cab.next(pose));
    fixed.add(aircraft, neutral_cab(g));
    ++out.rows;
  }
  if (csv.next()) {
    throw ReplayError(commands_csv + ":" + std::to_string(csv.line()) + ": more rows than the " +
                      std::to_string(frames.size()) + " frames of the input");
  }
  out.perceived = referee.result();
  out.perceived_fixed = fixed.result();
  return out;
}

void write_score_json(std::ostream& os, const Score& s) {
  using nlohmann::json;
  json j;
  j["perceived_error"] = perceived_json(s.perceived, s.perceived_fixed);
  j["rows"] = s.rows;
  j["outside_limits"] = s.outside_limits;
  j["machine"] = s.machine;
  put_normalised(j, s.perceived, s.perceived_fixed, s.optimum_total);
  os << j.dump(2) << '\n';
}

ScaleFit fit_classical_scale(const std::vector<Frame>& frames, ClassicalParameters c,
                             const Parameters& index, double limit) {
  // Bisection on x in [lo, hi] for the largest x whose peak stays within the limit, the
  // peak growing with x; `set` puts x into c; geometric midpoints if `log_scale`.
  auto bisect = [&](double lo, double hi, const std::function<void(double)>& set, bool log_scale) {
    set(lo);
    Summary best = replay(frames, MotionSystem::classical(c, index));
    double x_best = lo;
    for (int i = 0; i < 40; ++i) {
      const double mid = log_scale ? std::sqrt(lo * hi) : 0.5 * (lo + hi);
      set(mid);
      const Summary m = replay(frames, MotionSystem::classical(c, index));
      if (m.peak_excursion() > limit) {
        hi = mid;
      } else {
        lo = mid;
        best = m;
        x_best = mid;
      }
    }
    set(x_best);
    return std::pair{x_best, best};
  };
  c.scale.setConstant(1.0);
  if (replay(frames, MotionSystem::classical(c, index)).peak_excursion() > limit) {
    const auto [k, s] = bisect(
        1e-6, 1.0, [&](double v) { c.scale.setConstant(v); }, false);
    return {k, c.hp_omega, s};
  }
  // Full scale stays within: lower ω_n (less washout) until the peak reaches the limit;
  // the peak grows with 1/ω_n.
  const double w0 = c.hp_omega;
  const auto [inv_w, s] = bisect(
      1.0 / w0, 1000.0 / w0, [&](double v) { c.hp_omega = 1.0 / v; }, true);
  return {1.0, 1.0 / inv_w, s};
}

std::optional<EpsFit> fit_eps(const std::vector<Frame>& frames, Parameters p, double limit) {
  auto peak_at = [&](double eps) {
    p.eps = eps;
    return replay(frames, MotionSystem::quasi_optimum(p));
  };
  double hi = p.eps > 0 ? p.eps : 1e-9;  // within the limit
  Summary s_hi = peak_at(hi);
  const double cap = p.eps > 0 ? 1e6 * p.eps : 1e3;
  while (s_hi.peak_excursion() > limit) {
    if (hi >= cap) return std::nullopt;
    hi *= 4;
    s_hi = peak_at(hi);
  }
  double lo = hi;  // beyond the limit, or tiny
  while (lo > 1e-14) {
    lo /= 4;
    if (peak_at(lo).peak_excursion() > limit) break;
    hi = lo;
  }
  s_hi = peak_at(hi);
  while (hi / lo > 1.0 + 1e-4) {
    const double mid = std::sqrt(lo * hi);
    const Summary s_mid = peak_at(mid);
    if (s_mid.peak_excursion() > limit) {
      lo = mid;
    } else {
      hi = mid;
      s_hi = s_mid;
    }
  }
  return EpsFit{hi, s_hi};
}

}  // namespace washout::replay
