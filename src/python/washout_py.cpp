// The Python module `washout` (pybind11, numpy): the presets and machines, the one
// pipeline with engage/step, and `replay`, which runs the library's replay (the CLI's,
// with the same parameter resolution) and returns its columns as numpy arrays.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "machine_file.hpp"
#include "replay.hpp"

namespace py = pybind11;
using washout::replay::ParameterChoices;

namespace {

// The replay's rows straight into one (columns × rows) array; each column a view.
class ArraySink : public washout::replay::RowSink {
 public:
  explicit ArraySink(py::ssize_t rows) : rows_(rows) {}
  void columns(const std::vector<std::string>& names) override {
    names_ = names;
    data_ = py::array_t<double>({static_cast<py::ssize_t>(names.size()), rows_});
    out_ = data_.mutable_data();
  }
  void row(const double* values) override {
    for (std::size_t c = 0; c < names_.size(); ++c) {
      out_[static_cast<py::ssize_t>(c) * rows_ + r_] = values[c];
    }
    ++r_;
  }
  [[nodiscard]] py::dict result() const {
    py::dict d;
    for (std::size_t c = 0; c < names_.size(); ++c) {
      d[py::str(names_[c])] = data_[py::int_(c)];
    }
    return d;
  }

 private:
  py::ssize_t rows_, r_ = 0;
  std::vector<std::string> names_;
  py::array_t<double> data_;
  double* out_ = nullptr;
};

double number(const py::handle& v, const std::string& name) {
  try {
    return v.cast<double>();
  } catch (const py::cast_error&) {
    throw py::type_error(name + ": expected a number");
  }
}

// The keyword options, named as the CLI's with '_' for '-' (tilt_rate_max in deg/s, as
// --tilt-rate-max), into the library's ParameterChoices.
ParameterChoices choices_from(const std::optional<std::string>& preset, const py::kwargs& options) {
  ParameterChoices c;
  if (preset) c.preset = *preset;
  struct Field {
    const char* name;
    std::optional<double> ParameterChoices::*member;
  };
  static const Field fields[] = {
      {"T", &ParameterChoices::T},
      {"eps", &ParameterChoices::eps},
      {"k", &ParameterChoices::k},
      {"k_beta", &ParameterChoices::K_beta},
      {"k_omega", &ParameterChoices::K_omega},
      {"beta_max_sq", &ParameterChoices::beta_max_sq},
      {"g", &ParameterChoices::g},
      {"beta_floor_sq", &ParameterChoices::beta_floor_sq},
      {"omega_floor_sq", &ParameterChoices::omega_floor_sq},
      {"attitude_return", &ParameterChoices::attitude_return},
      {"gamma_leak", &ParameterChoices::gamma_leak},
      {"tilt_rate_max", &ParameterChoices::tilt_rate_max},
      {"tilt_gain_fraction", &ParameterChoices::tilt_gain_fraction},
      {"trim_return", &ParameterChoices::trim_return_frequency},
      {"attitude_limit", &ParameterChoices::attitude_limit},
      {"accel_limit", &ParameterChoices::accel_limit},
      {"attitude_accel_limit", &ParameterChoices::attitude_accel_limit},
  };
  for (const auto& [key, value] : options) {
    const std::string name = py::str(key);
    bool known = false;
    for (const Field& f : fields) {
      if (name == f.name) {
        c.*(f.member) = number(value, name);
        known = true;
      }
    }
    if (name == "d") {
      for (const py::handle v : value) c.d.push_back(number(v, "d"));
      known = true;
    } else if (name == "heading" || name == "mode") {
      (name == "heading" ? c.heading : c.mode) = py::str(value);
      known = true;
    } else if (name == "yaw_washout") {
      c.yaw_washout = py::isinstance<py::str>(value) ? std::string(py::str(value))
                                                     : std::to_string(number(value, name));
      known = true;
    }
    if (!known) throw py::type_error("replay: unknown option '" + name + "'");
  }
  return c;
}

std::optional<washout::Machine> machine_from(const std::optional<std::string>& machine) {
  if (!machine) return std::nullopt;
  try {
    return washout::machine_file::load(*machine);
  } catch (const std::exception& e) {
    throw py::value_error(std::string("--machine: ") + e.what());
  }
}

py::object replay(const py::array_t<double, py::array::c_style | py::array::forcecast>& samples,
                  const std::optional<std::string>& preset, std::optional<double> h,
                  const std::optional<std::string>& machine, const std::string& algorithm,
                  bool with_summary, const py::kwargs& options) {
  if (samples.ndim() != 2 || samples.shape(1) != 10) {
    throw py::value_error("samples: an N x 10 array (t, phi, theta, psi, ax, ay, az, p, q, r)");
  }
  const py::ssize_t n = samples.shape(0);
  if (n < 1 || (!h && n < 2)) throw py::value_error("samples: one row: give h to set the step");
  const auto x = samples.unchecked<2>();
  const double step = h ? *h : x(1, 0) - x(0, 0);
  if (!(std::isfinite(step) && step > 0)) throw py::value_error("h: must be finite and > 0");
  const ParameterChoices c = choices_from(preset, options);
  const std::optional<washout::Machine> m = machine_from(machine);
  washout::Parameters p;
  try {
    p = c.resolve(step, algorithm != "classical");
  } catch (const washout::replay::OptionError& e) {
    throw py::value_error(e.what());
  }
  // Frames straight from the array, with the replay's checks on time (FrameReader's).
  py::ssize_t i = 0;
  washout::replay::FrameClock clock(step);
  auto next = [&](washout::replay::Frame& f) {
    if (i == n) return false;
    f.t = x(i, 0);
    if (i > 0 && !(f.t > x(i - 1, 0))) {
      throw py::value_error("samples row " + std::to_string(i) + ": t does not increase");
    }
    using Verdict = washout::replay::FrameClock::Verdict;
    if (const Verdict v = clock.next(f.t); !h && v != Verdict::kFirst && v != Verdict::kStep) {
      throw py::value_error("samples row " + std::to_string(i) +
                            ": the step is not uniform (give h)");
    }
    f.sample.attitude = {x(i, 1), x(i, 2), x(i, 3)};
    f.sample.accel = washout::Vector3d(x(i, 4), x(i, 5), x(i, 6));
    f.sample.omega = washout::Vector3d(x(i, 7), x(i, 8), x(i, 9));
    f.position.reset();
    f.line = static_cast<std::size_t>(i) + 1;
    ++i;
    return true;
  };
  ArraySink sink(n);
  washout::replay::Summary summary;
  try {
    if (algorithm == "classical") {
      summary = washout::replay::replay_classical(next, c.classical(p), p, &sink, "samples", m);
    } else if (algorithm == "quasi-optimum") {
      summary = washout::replay::replay(next, p, &sink, "samples", m);
    } else {
      throw py::value_error("algorithm: '" + algorithm + "' is not quasi-optimum or classical");
    }
  } catch (const washout::replay::ReplayError& e) {
    throw py::value_error(e.what());
  }
  if (!with_summary) return sink.result();
  // The summary exactly as `replay --summary` writes it (the referee's perceived_error in it).
  std::ostringstream os;
  washout::replay::write_summary_json(os, summary);
  return py::make_tuple(sink.result(), py::module_::import("json").attr("loads")(os.str()));
}

// The pipeline for a host loop in Python: one frame in, the machine's command out.
class PyPipeline {
 public:
  PyPipeline(const std::string& preset, const std::string& machine, double h,
             const std::string& heading)
      : pipe_(make(preset, machine, h, heading)) {}

  void engage(const std::vector<double>& frame) { check(pipe_.engage(sample(frame))); }
  py::dict step(const std::vector<double>& frame) {
    check(pipe_.step(sample(frame)));
    const washout::Command& c = pipe_.command();
    py::dict d;
    d["position"] = std::vector<double>(c.head.position.data(), c.head.position.data() + 3);
    const washout::Vector3d a = c.head.attitude.vector();
    d["gimbal_angles"] = std::vector<double>(a.data(), a.data() + 3);
    d["limited"] = c.limited;
    d["state"] = std::string(washout::to_string(c.state));
    return d;
  }
  void freeze() { check(pipe_.freeze()); }
  void resume() { check(pipe_.resume()); }
  void park() { check(pipe_.park()); }
  void idle() { check(pipe_.idle()); }
  [[nodiscard]] std::string state() const { return std::string(washout::to_string(pipe_.state())); }

 private:
  static washout::Pipeline<washout::Stepperd> make(const std::string& preset,
                                                   const std::string& machine, double h,
                                                   const std::string& heading) {
    ParameterChoices c;
    c.preset = preset;
    c.heading = heading;
    try {
      const washout::Parameters p = c.resolve(h);
      return washout::Pipeline<washout::Stepperd>(washout::Stepperd(p), *machine_from(machine));
    } catch (const washout::replay::OptionError& e) {
      throw py::value_error(e.what());
    }
  }
  static washout::AircraftSampled sample(const std::vector<double>& f) {
    if (f.size() != 9) throw py::value_error("frame: phi, theta, psi, ax, ay, az, p, q, r");
    washout::AircraftSampled s;
    s.attitude = {f[0], f[1], f[2]};
    s.accel = washout::Vector3d(f[3], f[4], f[5]);
    s.omega = washout::Vector3d(f[6], f[7], f[8]);
    return s;
  }
  static void check(washout::Status st) {
    if (st != washout::Status::kOk) throw py::value_error(std::string(washout::to_string(st)));
  }
  washout::Pipeline<washout::Stepperd> pipe_;
};

}  // namespace

PYBIND11_MODULE(washout, m) {
  m.doc() = "The quasi-optimum motion-simulator washout of Friedland, Ling and Hutton";
  m.def(
      "presets",
      [] {
        std::vector<std::string> names;
        for (const auto& p : washout::kPresets) names.push_back(p.name());
        for (const auto& p : washout::kStablePresets) names.push_back(p.name());
        return names;
      },
      "The preset names: the report's 26 rows and the 10 stabilised ones.");
  m.def(
      "machines",
      [] {
        std::vector<std::string> names;
        for (const auto& mm : washout::builtin_machines()) names.push_back(mm.name);
        return names;
      },
      "The built-in machine names (a machine file's path works too).");
  m.def("replay", &replay, py::arg("samples"), py::kw_only(), py::arg("preset") = py::none(),
        py::arg("h") = py::none(), py::arg("machine") = py::none(),
        py::arg("algorithm") = "quasi-optimum", py::arg("summary") = false,
        "Replays an N x 10 array (t, phi, theta, psi, ax, ay, az, p, q, r) as `washout replay` "
        "does with the same options; returns {column name: array}, or with summary=True "
        "({column name: array}, the summary of `replay --summary` as a dict, the referee's "
        "perceived_error in it).");
  py::class_<PyPipeline>(m, "Pipeline")
      .def(py::init<const std::string&, const std::string&, double, const std::string&>(),
           py::arg("preset"), py::arg("machine"), py::arg("h"), py::arg("heading") = "washout")
      .def("engage", &PyPipeline::engage, py::arg("frame"))
      .def("step", &PyPipeline::step, py::arg("frame"))
      .def("idle", &PyPipeline::idle)
      .def("freeze", &PyPipeline::freeze)
      .def("resume", &PyPipeline::resume)
      .def("park", &PyPipeline::park)
      .def_property_readonly("state", &PyPipeline::state);
}
