// One motion system run frame by frame: the output columns, the session every front end
// steps (Run over the one pipeline, its measures and rows), many replays in SIMD batches.
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <ostream>
#include <utility>
#include <variant>

#include "parallel.hpp"
#include "replay.hpp"

namespace washout::replay {

namespace {

// What one output row is made of.
struct RowValues {
  const Frame& f;
  const Command& c;
  const StepOutputd& o;
  const PerformanceIntegrand<double>& pi;
  int false_beta, false_omega;
};

// Which replays have a group of columns.
enum class Having {
  kAll,
  kAircraftPosition,
  kMachine,
  kHexapod,
  kRotaryHexapod,
  kSeat2,
  kSeat3,
  kSeat4,
  kYawAxis
};

// The output columns, the one list the writer (Run::record) and the names (column_names)
// are made from: each group's names, which replays have it, and its values.
struct ColumnGroup {
  Having having;
  std::vector<const char*> names;
  void (*values)(const RowValues& r, double* out);
};

void put3(const Vector3d& v, double* out) {
  for (int i = 0; i < 3; ++i) out[i] = v[i];
}

const ColumnGroup kColumns[] = {
    {Having::kAll, {"t"}, [](const RowValues& r, double* v) { v[0] = r.f.t; }},
    {Having::kAll,
     {"x_c", "y_c", "z_c"},
     [](const RowValues& r, double* v) { put3(r.c.head.position, v); }},
    {Having::kAll,
     {"phi_c", "theta_c", "psi_c"},
     [](const RowValues& r, double* v) { put3(r.c.head.attitude.vector(), v); }},
    {Having::kAll,
     {"vx_c", "vy_c", "vz_c"},
     [](const RowValues& r, double* v) { put3(r.c.velocity, v); }},
    {Having::kAll,
     {"beta_cx", "beta_cy", "beta_cz"},
     [](const RowValues& r, double* v) { put3(r.c.cab_sensed.beta, v); }},
    {Having::kAll,
     {"beta_Ax", "beta_Ay", "beta_Az"},
     [](const RowValues& r, double* v) { put3(r.o.aircraft.beta, v); }},
    {Having::kAll,
     {"p_c", "q_c", "r_c"},
     [](const RowValues& r, double* v) { put3(r.c.cab_sensed.omega, v); }},
    {Having::kAll,
     {"p_A", "q_A", "r_A"},
     [](const RowValues& r, double* v) { put3(r.o.aircraft.omega, v); }},
    {Having::kAll,
     {"phi_A", "theta_A", "psi_A"},  // λ_A, eq. (2.4)
     [](const RowValues& r, double* v) {
       put3(gimbal_from_conventional(r.f.sample.attitude).vector(), v);
     }},
    {Having::kAll, {"a_x", "a_y", "a_z"}, [](const RowValues& r, double* v) { put3(r.o.a, v); }},
    {Having::kAll,
     {"u_phi", "u_theta", "u_psi"},
     [](const RowValues& r, double* v) { put3(r.o.u, v); }},
    {Having::kAll,
     {"gamma_x", "gamma_y", "gamma_z"},
     [](const RowValues& r, double* v) { put3(r.o.cab.gamma, v); }},
    {Having::kAll,
     {"M_beta", "M_omega", "L", "S_rate", "false_cues_beta", "false_cues_omega"},
     [](const RowValues& r, double* v) {
       v[0] = r.pi.M_beta ? *r.pi.M_beta : std::nan("");
       v[1] = r.pi.M_omega ? *r.pi.M_omega : std::nan("");
       v[2] = r.pi.L;
       v[3] = r.pi.total;
       v[4] = r.false_beta;
       v[5] = r.false_omega;
     }},
    {Having::kAircraftPosition,
     {"x_A", "y_A", "z_A"},
     [](const RowValues& r, double* v) { put3(*r.f.position, v); }},
    {Having::kMachine,
     {"x_law", "y_law", "z_law"},
     [](const RowValues& r, double* v) { put3(r.c.law.position, v); }},
    {Having::kMachine,
     {"phi_law", "theta_law", "psi_law"},
     [](const RowValues& r, double* v) { put3(r.c.law.attitude.vector(), v); }},
    {Having::kMachine,
     {"limited"},
     [](const RowValues& r, double* v) { v[0] = r.c.limited != 0 ? 1 : 0; }},
    {Having::kHexapod,
     {"leg_1", "leg_2", "leg_3", "leg_4", "leg_5", "leg_6"},
     [](const RowValues& r, double* v) {
       for (int i = 0; i < 6; ++i) v[i] = r.c.actuators[i];
     }},
    {Having::kRotaryHexapod,  // rad from horizontal, up + (RotaryHexapod)
     {"crank_1", "crank_2", "crank_3", "crank_4", "crank_5", "crank_6"},
     [](const RowValues& r, double* v) {
       for (int i = 0; i < 6; ++i) v[i] = r.c.actuators[i];
     }},
    // A seat mover's actuators, joint to joint (ft), as many as it has, and its yaw axis (rad).
    {Having::kSeat2,
     {"actuator_1", "actuator_2"},
     [](const RowValues& r, double* v) {
       for (int i = 0; i < 2; ++i) v[i] = r.c.actuators[i];
     }},
    {Having::kSeat3,
     {"actuator_1", "actuator_2", "actuator_3"},
     [](const RowValues& r, double* v) {
       for (int i = 0; i < 3; ++i) v[i] = r.c.actuators[i];
     }},
    {Having::kSeat4,
     {"actuator_1", "actuator_2", "actuator_3", "actuator_4"},
     [](const RowValues& r, double* v) {
       for (int i = 0; i < 4; ++i) v[i] = r.c.actuators[i];
     }},
    {Having::kYawAxis, {"yaw"}, [](const RowValues& r, double* v) { v[0] = r.c.actuators[5]; }},
};

bool is_seat(const Machine* machine, int count) {
  return machine != nullptr && machine->kind == MachineKind::kSeatMover &&
         machine->seat.count == count;
}

bool has(Having h, bool with_aircraft_position, const Machine* machine) {
  switch (h) {
    case Having::kAll: return true;
    case Having::kAircraftPosition: return with_aircraft_position;
    case Having::kMachine: return machine != nullptr;
    case Having::kHexapod: return machine != nullptr && machine->kind == MachineKind::kHexapod;
    case Having::kRotaryHexapod:
      return machine != nullptr && machine->kind == MachineKind::kRotaryHexapod;
    case Having::kSeat2: return is_seat(machine, 2);
    case Having::kSeat3: return is_seat(machine, 3);
    case Having::kSeat4: return is_seat(machine, 4);
    case Having::kYawAxis:
      return machine != nullptr && machine->kind == MachineKind::kSeatMover && machine->seat.yaw;
  }
  return false;
}

// The values of a row into `out` (as many as column_names has); their number.
std::size_t row_values(const RowValues& r, const Machine* machine, double* out) {
  std::size_t k = 0;
  for (const ColumnGroup& g : kColumns) {
    if (!has(g.having, r.f.position.has_value(), machine)) continue;
    g.values(r, out + k);
    k += g.names.size();
  }
  return k;
}

}  // namespace

std::vector<std::string> column_names(bool with_aircraft_position, const Machine* machine) {
  std::vector<std::string> names;
  for (const ColumnGroup& g : kColumns)
    if (has(g.having, with_aircraft_position, machine))
      names.insert(names.end(), g.names.begin(), g.names.end());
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

namespace {

// The seconds no E counts: the engage window on a machine, none for the law alone.
double window(const std::optional<Machine>& machine) {
  return machine ? engage_window(*machine) : 0.0;
}

// One run of the one pipeline for a law: its measures and rows.
template <class Law>
class Run {
 public:
  Run(Pipeline<Law> pipe, const Parameters& p, RowSink* sink, std::string source,
      const std::optional<Machine>& machine, const app::RefereeChoice& referee)
      : pipe_(std::move(pipe)),
        p_(p),
        d_(p.d_x, p.d_y, p.d_z),
        sink_(sink),
        source_(std::move(source)),
        machine_(machine),
        referee_(referee.model, p.h, p.g, referee.measure, window(machine)),
        referee_fixed_(referee.model, p.h, p.g, referee.measure, window(machine)) {
    s.referee = referee;
    if (machine) {
      s.machine = machine->name;
      s.machine_kind = machine->kind;
      s.hexapod = machine->hexapod;
      s.rotary = machine->rotary;
      s.seat = machine->seat;
    }
  }

  // Engaged on the first frame (and on the first after a park), then stepped on every
  // frame, the engaging one included.
  void frame(const Frame& f) {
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

  Status freeze() { return pipe_.freeze(); }
  Status resume() { return pipe_.resume(); }
  Status park() { return pipe_.park(); }
  Status idle() { return pipe_.idle(); }
  [[nodiscard]] const Command& command() const { return pipe_.command(); }
  [[nodiscard]] double h() const { return pipe_.h(); }
  [[nodiscard]] const Referee& referee() const { return referee_; }

  [[nodiscard]] Summary finish() const {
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
    if (machine_ && machine_->kind == MachineKind::kSeatMover) {  // its linear actuators
      for (int i = 0; i < machine_->seat.count; ++i) {
        s.leg_min = std::min(s.leg_min, c.actuators[i]);
        s.leg_max = std::max(s.leg_max, c.actuators[i]);
      }
      if (const Projection* p = pipe_.projection()) s.dropped = p->dropped();
    } else if (machine_ && machine_->kind != MachineKind::kGantry) {  // legs or cranks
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
        count_false(cab.beta, o.aircraft.beta, kBensonSpecificForceThreshold, s.false_beta);
    const int false_omega =
        count_false(cab.omega, o.aircraft.omega, kBensonAngularRateThreshold, s.false_omega);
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
    (void)row_values({f, c, o, pi, false_beta, false_omega}, machine_ ? &*machine_ : nullptr,
                     values_.data());
    sink_->row(values_.data());
  }

  Summary s;  // the measures so far (finish() completes them)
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
// Every job of `lanes` is a quasi-optimum's (replay_many's batch_key).
template <int N>
void replay_batch(const std::vector<ReplayJob>& jobs, const std::vector<std::size_t>& lanes,
                  std::vector<ReplayOutcome>& out) {
  const std::size_t used = lanes.size();
  std::array<Parameters, N> params;
  for (std::size_t i = 0; i < params.size(); ++i)
    params[i] = std::get<Parameters>(jobs[lanes[std::min(i, used - 1)]].system.law);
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
    const MotionSystem& system = jobs[lanes[i]].system;
    runs.push_back(std::make_unique<Run<BatchLane<N>>>(
        app::lane_pipeline(BatchLane<N>(batch, i), system), system.index, nullptr, "input",
        system.machine, system.referee));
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

std::vector<ReplayOutcome> replay_many(const std::vector<ReplayJob>& jobs, unsigned threads,
                                       int lanes) {
  if (!(lanes == 0 || lanes == 1 || lanes == 2 || lanes == 4 || lanes == 8))
    throw std::invalid_argument("replay_many: lanes must be 0, 1, 2, 4 or 8");
#if defined(WASHOUT_SANITIZED)
  // A sanitizer build steps every batch two lanes wide: each width runs the same code on its
  // own lanes (batch_test checks the widths against each other on BatchStepper itself), and
  // each width more would multiply this file's compile time.
  const int width = lanes == 1 ? 1 : 2;
#else
  const int width = lanes == 0 ? fastest_batch_width() : lanes;
#endif
  // Work items: batches of up to `width` quasi-optimum jobs of one batch_key, and lone
  // jobs (the other laws, listing mode, width 1, or parameters that do not validate:
  // their replay throws, alone).
  struct Item {
    std::vector<std::size_t> jobs;
    bool batched;
  };
  std::vector<Item> items;
  std::map<std::string, std::vector<std::size_t>> open;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const auto* p = std::get_if<Parameters>(&jobs[j].system.law);
    const std::string key = p != nullptr ? batch_key(*p) : std::string();
    if (key.empty() || width == 1 || !valid(*p)) {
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
        out[item.jobs[0]].summary = replay(*job.frames, job.system);
      } else if (width == 2) {
        replay_batch<2>(jobs, item.jobs, out);
      } else {
#if !defined(WASHOUT_SANITIZED)
        if (width == 8) {
          replay_batch<8>(jobs, item.jobs, out);
        } else {
          replay_batch<4>(jobs, item.jobs, out);
        }
#endif
      }
    } catch (const std::exception& e) {  // a lone job's error
      for (std::size_t j : item.jobs) out[j].error = e.what();
    }
  });
  return out;
}

// The session's run, whichever its law: one of the builder's pipelines (app::AnyPipeline).
struct Session::Impl {
  std::variant<Run<Stepperd>, Run<ClassicalStepper>, Run<PlaybackLaw>> run;
  template <class F>
  decltype(auto) with(F&& f) {
    return std::visit(std::forward<F>(f), run);
  }
  template <class F>
  decltype(auto) with(F&& f) const {
    return std::visit(std::forward<F>(f), run);
  }
};

Session::Session(const MotionSystem& system, RowSink* sink, std::string source) {
  impl_ = std::visit(
      [&](auto&& pipe) {
        using Law = std::decay_t<decltype(pipe.law())>;
        return std::unique_ptr<Impl>(new Impl{
            decltype(Impl::run)(std::in_place_type<Run<Law>>, std::move(pipe), system.index, sink,
                                std::move(source), system.machine, system.referee)});
      },
      app::build_pipeline(system));
}

Session::~Session() = default;
Session::Session(Session&&) noexcept = default;
Session& Session::operator=(Session&&) noexcept = default;

void Session::frame(const Frame& f) {
  impl_->with([&](auto& r) { r.frame(f); });
}
Status Session::freeze() {
  return impl_->with([](auto& r) { return r.freeze(); });
}
Status Session::resume() {
  return impl_->with([](auto& r) { return r.resume(); });
}
Status Session::park() {
  return impl_->with([](auto& r) { return r.park(); });
}
Status Session::idle() {
  return impl_->with([](auto& r) { return r.idle(); });
}
MachineState Session::state() const {
  return command().state;
}
const Command& Session::command() const {
  return impl_->with([](const auto& r) -> const Command& { return r.command(); });
}
double Session::h() const {
  return impl_->with([](const auto& r) { return r.h(); });
}
const Referee& Session::referee() const {
  return impl_->with([](const auto& r) -> const Referee& { return r.referee(); });
}
Summary Session::summary() const {
  return impl_->with([](const auto& r) { return r.finish(); });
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

}  // namespace washout::replay
