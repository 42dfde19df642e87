// The one frame source: the frame clock, JSBSim's and FlightGear's columns, frames placed on
// the step's grid (FrameSource), CSV files read through it (FrameReader).
#include <cmath>
#include <utility>

#include "replay.hpp"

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

FrameSource::FrameSource(Read read, std::optional<double> step, Fail fail, bool host_time)
    : read_(std::move(read)),
      fail_(std::move(fail)),
      uniform_check_(!step.has_value()),
      host_time_(host_time) {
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
  if (!read_(second, second_resolution))
    fail_(first.line, false, "one data row: give --h to set the step");
  if (!(second.t > first.t)) fail_(second.line, true, "time does not increase strictly");
  step_ = hosts::step_of(second.t - first.t, std::min(first_resolution, second_resolution));
  clock_ = FrameClock(step_);
  (void)clock_.next(first.t, first_resolution);
  (void)clock_.next(second.t, second_resolution);
  last_t_ = second.t;
  pending_ = first;
  second_ = second;
  if (!host_time_ || !hosts::in_startup(first.t)) return;
  // The host's start-up, after the step is measured on it: the first frame flown starts
  // the clock afresh, and each after it must be one step later.
  Frame f = second;
  double resolution = second_resolution;
  while (hosts::in_startup(f.t)) {
    if (!read_(f, resolution)) fail_(0, false, "no data rows after the host's start-up");
    if (!(f.t > *last_t_)) fail_(f.line, true, "time does not increase strictly");
    last_t_ = f.t;
  }
  clock_ = FrameClock(step_);
  (void)clock_.next(f.t, resolution);
  pending_ = f;
  second_.reset();
}

bool FrameSource::read(Frame& f) {
  double resolution = 0;
  do {  // with a step given: the host's start-up is not read
    if (!read_(f, resolution)) return false;
  } while (host_time_ && !last_t_ && hosts::in_startup(f.t));
  if (last_t_ && !(f.t > *last_t_)) fail_(f.line, true, "time does not increase strictly");
  if (!uniform_check_) {
    if (last_t_ && f.t - *last_t_ > kLongestFilledGap) {
      fail_(f.line, true,
            "time jumps by " + io::format_double(f.t - *last_t_) +
                " s after the last row: more than the " + io::format_double(kLongestFilledGap) +
                " s a replay fills (a pause or reposition: split the file there)");
    }
    steps_ = clock_.next(f.t, resolution) != FrameClock::Verdict::kFirst ? clock_.steps() : 1;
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
  if (gap_.next(f, step_)) return true;  // the frame again, one step later
  if (pending_) {
    f = *pending_;
    pending_ = second_;
    second_.reset();
    return true;
  }
  if (!read(f)) return false;
  gap_ = GapFill(f, steps_);  // a frame several steps after the last: first the steps before it
  return gap_.next(f, step_);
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
              },
              format != InputFormat::kReplay) {}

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

}  // namespace washout::replay
