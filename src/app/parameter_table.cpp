#include "parameter_table.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <washout/gravity.hpp>
#include <washout/presets.hpp>

#include "referees.hpp"

namespace washout::app {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Where the entries land: a member of the quasi-optimum's Parameters, of the classical's,
// or of both (the law limits).
#define QUASI(member)                                 \
  [](Laws& l, int, double v) { l.quasi.member = v; }, \
      [](const Laws& l, int) { return l.quasi.member; }
#define CLASSICAL(member)                                 \
  [](Laws& l, int, double v) { l.classical.member = v; }, \
      [](const Laws& l, int) { return l.classical.member; }
#define BOTH(member)                                                       \
  [](Laws& l, int, double v) { l.quasi.member = l.classical.member = v; }, \
      [](const Laws& l, int) { return l.quasi.member; }
#define WORD nullptr, nullptr

const std::vector<AlgorithmEntry> kAlgorithms = {
    {Algorithm::kQuasiOptimum, "quasi-optimum", Scope::kQuasiOptimum},
    {Algorithm::kClassical, "classical", Scope::kClassical},
};

// The algorithm entry's words: the names, '|'-separated.
std::string_view algorithm_words() {
  static const std::string words = [] {
    std::string w;
    for (const AlgorithmEntry& a : kAlgorithms) w += (w.empty() ? "" : "|") + std::string(a.name);
    return w;
  }();
  return words;
}

// clang-format off
const std::vector<ParameterEntry> kTable = {
  // The quasi-optimum: the index (2.14) and its laws (Report Section 2, Tables 3.2-3.4).
  {"T", Scope::kQuasiOptimum, 1, "s", 1, "", 0, kInf, true, true,
   "horizon T of the performance index, eq. (2.14)", "8", TuneRange{1.0, 100.0, true}, QUASI(T)},
  {"eps", Scope::kQuasiOptimum, 1, "", 1, "", 0, kInf, false, true,
   "excursion weight epsilon, eq. (2.14)", "0.2", TuneRange{1e-9, 0, true, 100.0}, QUASI(eps)},
  {"k", Scope::kQuasiOptimum, 1, "", 1, "", 0, kInf, true, true,
   "angular-error weight k, eq. (2.14)", "120", TuneRange{10.0, 1e8, true}, QUASI(k)},
  {"k_beta", Scope::kQuasiOptimum, 1, "", 1, "", 0, kInf, false, false,
   "translational phase weight K_beta, eq. (2.20)", "0.3", TuneRange{0.0, 5.0, false}, QUASI(K_beta)},
  {"k_omega", Scope::kQuasiOptimum, 1, "", 1, "", 0, kInf, false, false,
   "angular phase weight K_omega, eq. (2.32)", "2", TuneRange{0.0, 50.0, false}, QUASI(K_omega)},
  {"beta_max_sq", Scope::kQuasiOptimum, 1, "(ft/s^2)^2", 1, "", 0, kInf, true, false,
   "beta_Amax^2 of the extrapolation, eq. (2.91)", "300", TuneRange{30.0, 3000.0, true},
   QUASI(beta_max_sq)},
  {"d", Scope::kQuasiOptimum, 3, "ft", 1, "", 0, kInf, true, true,
   "excursion scales d_x, d_y, d_z, eq. (2.36)", "12", TuneRange{1e-9, 0, true, 4.0},
   [](Laws& l, int i, double v) { (i == 0 ? l.quasi.d_x : i == 1 ? l.quasi.d_y : l.quasi.d_z) = v; },
   [](const Laws& l, int i) { return i == 0 ? l.quasi.d_x : i == 1 ? l.quasi.d_y : l.quasi.d_z; }},
  {"mode", Scope::kQuasiOptimum, 1, "", 1, "corrected|listing", 0, 0, false, false,
   "the report's equations (corrected) or the FORTRAN listing of Appendix IV as printed", "listing",
   std::nullopt, WORD},
  // Its stabilisers (docs/errata.md items 23-26).
  {"beta_floor_sq", Scope::kQuasiOptimum, 1, "(ft/s^2)^2", 1, "", 0, kInf, false, false,
   "floor on |beta_A|^2 in the laws (0: the report's)", "0.5", std::nullopt, QUASI(beta_floor_sq)},
  {"omega_floor_sq", Scope::kQuasiOptimum, 1, "(rad/s)^2", 1, "", 0, kInf, false, false,
   "floor on |omega_A|^2 in the laws (0: the report's)", "0.0001", TuneRange{0.0, 0.25, false},
   QUASI(omega_floor_sq)},
  {"trim_return", Scope::kQuasiOptimum, 1, "rad/s", 1, "", 0, kInf, false, false,
   "natural frequency of the translational return at trim, a floor on |beta_A|^2 (0: off)", "0.4",
   TuneRange{0.5, 5.0, true}, QUASI(trim_return_frequency)},
  {"attitude_return", Scope::kQuasiOptimum, 1, "s", 1, "", 0, kInf, false, false,
   "time constant of the cab attitude's return to neutral, at most 2 deg/s (0: off)", "4",
   TuneRange{2.0, 10.0, true}, QUASI(attitude_return_time)},
  {"gamma_leak", Scope::kQuasiOptimum, 1, "s", 1, "", 0, kInf, false, false,
   "time constant of a leak on the adjoint gamma, e.g. T (0: off)", "5", TuneRange{2.0, 200.0, true},
   QUASI(gamma_leak_time)},
  {"tilt_rate_max", Scope::kQuasiOptimum, 1, "deg/s", kDeg, "", 0, kInf, false, false,
   "bound on the residual-tilt rate (0: free)", "0.2", TuneRange{0.01, 12.0, true}, QUASI(tilt_rate_max)},
  {"attitude_weight", Scope::kQuasiOptimum, 1, "1/rad^2", 1, "", 0, kInf, false, false,
   "weight of the cab attitude's excursion in the index, washed out through gamma (0: the "
   "report's index)", "2", TuneRange{0.01, 1000.0, true}, QUASI(attitude_weight)},
  {"tilt_coordination", Scope::kQuasiOptimum, 1, "", 1, "", 0, kInf, false, false,
   "fraction of the aircraft's horizontal specific force the attitude settles at the tilt for "
   "(with attitude_weight; 0: neutral)", "0.5", TuneRange{0.0, 1.0, false}, QUASI(tilt_coordination)},
  {"attitude_horizon", Scope::kQuasiOptimum, 1, "", 1, "", 0, kInf, true, false,
   "horizon the attitude's excursion is weighed over, a fraction of T (with attitude_weight; 1: T)",
   "0.5", std::nullopt, QUASI(attitude_horizon)},
  {"attitude_rate_max", Scope::kQuasiOptimum, 1, "deg/s", kDeg, "", 0, kInf, false, false,
   "bound on the rate the attitude's excursion turns the cab at (with attitude_weight; 0: free)",
   "0.05", std::nullopt, QUASI(attitude_rate_max)},
  {"tilt_force_time", Scope::kQuasiOptimum, 1, "s", 1, "", 0, kInf, false, false,
   "time constant of a low-pass on the specific force the tilt coordination aims for (with "
   "tilt_coordination; 0: none)", "0.5", std::nullopt, QUASI(tilt_force_time)},
  {"rotation_scale", Scope::kQuasiOptimum, 1, "", 1, "", 0, kInf, true, false,
   "scale of the angular velocity the rotational washout reproduces (1: the report's)", "0.5",
   TuneRange{0.05, 1.0, false}, QUASI(rotation_scale)},
  {"tilt_gain_fraction", Scope::kQuasiOptimum, 1, "", 1, "", 0, 1, false, false,
   "bound on the gamma loop's gain, a fraction (< 1) of its stability limit (0: free)", "0.4",
   // Not tuned: a stability bound, which on the tuning flights (flown, after the host's
   // start-up) binds nowhere in 0.05-0.95 (tracking E 4.6192 at 0.95, 4.6188 at 1e-4).
   std::nullopt, QUASI(tilt_gain_fraction)},
  // The classical washout (classical.hpp).
  {"classical_scale", Scope::kClassical, 1, "", 1, "", 0, kInf, true, false,
   "classical: specific-force scale, every axis", "0.5", TuneRange{0.1, 1.0, false},
   [](Laws& l, int, double v) { l.classical.scale.setConstant(v); },
   [](const Laws& l, int) { return l.classical.scale.x(); }},
  {"classical_force_limit", Scope::kClassical, 1, "ft/s^2", 1, "", 0, kInf, true, false,
   "classical: limit on the scaled specific-force deviation", "2", std::nullopt, CLASSICAL(force_limit)},
  {"classical_hp_omega", Scope::kClassical, 1, "rad/s", 1, "", 0, kInf, true, false,
   "classical: translational high-pass omega_n", "1.1", TuneRange{0.2, 5.0, true}, CLASSICAL(hp_omega)},
  {"classical_hp_zeta", Scope::kClassical, 1, "", 1, "", 0, kInf, true, false,
   "classical: its damping ratio", "0.9", std::nullopt, CLASSICAL(hp_zeta)},
  {"classical_hp_break", Scope::kClassical, 1, "rad/s", 1, "", 0, kInf, true, false,
   "classical: its first-order break", "0.2", TuneRange{0.1, 1.0, true}, CLASSICAL(hp_break)},
  {"classical_tilt_omega", Scope::kClassical, 1, "rad/s", 1, "", 0, kInf, true, false,
   "classical: tilt-coordination low-pass omega", "1.5", TuneRange{0.2, 5.0, true}, CLASSICAL(tilt_omega)},
  {"classical_tilt_rate", Scope::kClassical, 1, "deg/s", kDeg, "", 0, kInf, true, false,
   "classical: tilt-rate limit", "0.5", TuneRange{0.5, 12.0, true}, CLASSICAL(tilt_rate_limit)},
  {"classical_rotation_scale", Scope::kClassical, 1, "", 1, "", 0, kInf, true, false,
   "classical: angular-rate scale", "0.7", TuneRange{0.1, 1.0, false}, CLASSICAL(rotation_scale)},
  {"classical_rotation_break", Scope::kClassical, 1, "rad/s", 1, "", 0, kInf, true, false,
   "classical: rotational high-pass break", "0.4", TuneRange{0.05, 2.0, true}, CLASSICAL(rotation_break)},
  // Both laws: gravity, the heading stage, the law limits (law_limits.hpp, errata item 26).
  {"g", Scope::kCommon, 1, "ft/s^2", 1, "", 0, kInf, true, false,
   "gravitational acceleration", "32.174", std::nullopt, BOTH(g)},
  {"heading", Scope::kCommon, 1, "", 1, "none|initial|washout", 0, 0, false, false,
   "the heading stage: none (the host's axes), initial (the first heading is north) or washout "
   "(the reference follows the aircraft's heading: yaw washes out)", "initial", std::nullopt, WORD},
  {"yaw_washout", Scope::kCommon, 1, "rad/s", 1, "", 0, kInf, true, false,
   "break frequency of heading washout (also in Hz: 0.03Hz)", "0.3", TuneRange{0.1, 2.0, true},
   BOTH(yaw_washout)},
  {"attitude_limit", Scope::kCommon, 1, "deg", kDeg, "", 0, kInf, false, false,
   "soft limit on the cab's gimbal angles: the law slows the cab short of it (0: free; the "
   "classical's default 25)", "12", TuneRange{1.0, 25.0, true}, BOTH(limits.attitude)},
  {"accel_limit", Scope::kCommon, 1, "ft/s^2", 1, "", 0, kInf, false, false,
   "bound on the cab's acceleration per axis (0: free; the classical's default 15)", "6",
   TuneRange{1.0, 15.0, true}, BOTH(limits.accel)},
  {"attitude_accel_limit", Scope::kCommon, 1, "deg/s^2", kDeg, "", 0, kInf, false, false,
   "bound on the gimbals' angular acceleration (0: free; the classical's default 100)", "20",
   TuneRange{10.0, 100.0, true}, BOTH(limits.attitude_accel)},
  // The motion system around the law.
  {"algorithm", Scope::kSystem, 1, "", 1, algorithm_words(), 0, 0, false, false,
   "the law", "classical", std::nullopt, WORD},
  {"preset", Scope::kSystem, 1, "", 1, "*", 0, 0, false, false,
   "a row of Tables 3.2-3.4 (tracking-case2-T40) or a stabilised one (tracking-case2-stable): "
   "washout presets", "landing-case1-T10", std::nullopt, WORD},
  {"preset_file", Scope::kSystem, 1, "", 1, "*", 0, 0, false, false,
   "a preset file (washout tune writes them; washout presets --recommended names the "
   "recommended one): its algorithm, preset and values, under any option given with it",
   "data/presets/tuned-quasi-optimum-report-gantry.json", std::nullopt, WORD},
  {"machine", Scope::kSystem, 1, "", 1, "*", 0, 0, false, false,
   "the machine the commands are limited to: a built-in name (washout machines) or a machine "
   "file; none: the law's command, unlimited", "report-gantry", std::nullopt, WORD},
  {"referee", Scope::kSystem, 1, "", 1, referee_words(), 0, 0, false, false,
   "the referee that scores the motion sent (washout referees)", "jnd-benson", std::nullopt,
   WORD},
  {"h", Scope::kSystem, 1, "s", 1, "", 0, kInf, true, false,
   "the law's step (default: the input's, which must then be uniform)", "0.004166666666666667",
   std::nullopt,
   [](Laws& l, int, double v) { l.quasi.h = l.classical.h = v; },
   [](const Laws& l, int) { return l.quasi.h; }},
};
// clang-format on
#undef QUASI
#undef CLASSICAL
#undef BOTH
#undef WORD

const char* const kAxes[] = {"_x", "_y", "_z"};

std::string format_number(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

void check_bounds(const ParameterEntry& e, std::string_view name, double v) {
  const bool ok =
      std::isfinite(v) && (e.lo_open ? v > e.lo : v >= e.lo) && (e.hi == kInf || v < e.hi);
  if (ok) return;
  std::string need = e.lo_open ? "> " + format_number(e.lo) : ">= " + format_number(e.lo);
  if (e.hi != kInf) need += " and < " + format_number(e.hi);
  throw OptionError(e.option(), e.option() + ": " + std::string(name) + " = " + format_number(v) +
                                    " is invalid (must be finite and " + need + ")");
}

// A number as typed: digits and an optional unit, the entry's or (yaw_washout) Hz.
double parse_number(const ParameterEntry& e, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin) throw OptionError(e.option(), e.option() + ": cannot read '" + text + "'");
  const std::string unit(end);
  if (unit.empty() || unit == e.unit) return v;
  if (e.unit == "rad/s" && unit == "Hz") return 2 * M_PI * v;
  throw OptionError(e.option(), e.option() + ": unit '" + unit + "' is not " +
                                    (e.unit == "rad/s" ? std::string("Hz or rad/s")
                                     : e.unit.empty()  ? std::string("none")
                                                       : std::string(e.unit)));
}

}  // namespace

const std::vector<AlgorithmEntry>& algorithm_table() {
  return kAlgorithms;
}

std::string_view name(Algorithm a) {
  for (const AlgorithmEntry& e : kAlgorithms)
    if (e.id == a) return e.name;
  return {};
}

std::optional<Algorithm> find_algorithm(std::string_view name) {
  for (const AlgorithmEntry& e : kAlgorithms)
    if (e.name == name) return e.id;
  return std::nullopt;
}

Scope scope(Algorithm a) {
  for (const AlgorithmEntry& e : kAlgorithms)
    if (e.id == a) return e.scope;
  return Scope::kQuasiOptimum;
}

std::string ParameterEntry::option() const {
  std::string o = "--" + std::string(name);
  for (char& c : o)
    if (c == '_') c = '-';
  return o;
}

std::string ParameterEntry::component(int i) const {
  return components == 1 ? std::string(name) : std::string(name) + kAxes[i];
}

const std::vector<ParameterEntry>& parameter_table() {
  return kTable;
}

const ParameterEntry* find_parameter(std::string_view name, int* component) {
  for (const ParameterEntry& e : kTable) {
    if (e.components == 3 && name == e.name) {
      if (component) *component = -1;
      return &e;
    }
    for (int i = 0; i < e.components; ++i) {
      if (e.component(i) == name) {
        if (component) *component = i;
        return &e;
      }
    }
  }
  return nullptr;
}

std::vector<std::string> numeric_names(Scope law) {
  std::vector<std::string> names;
  for (const ParameterEntry& e : kTable)
    if (e.is_number() && (e.scope == law || e.scope == Scope::kCommon))
      for (int i = 0; i < e.components; ++i) names.push_back(e.component(i));
  return names;
}

void Choices::set(std::string_view name, double value) {
  int i = 0;
  const ParameterEntry* e = find_parameter(name, &i);
  if (!e || !e->is_number() || i < 0)
    throw OptionError("", "unknown parameter '" + std::string(name) + "'");
  check_bounds(*e, name, value);
  numbers[std::string(name)] = value;
}

void Choices::set_text(std::string_view name, const std::string& text) {
  const ParameterEntry* e = find_parameter(name);
  if (!e) throw OptionError("", "unknown parameter '" + std::string(name) + "'");
  if (!e->is_number()) {
    if (e->words != "*") {
      const std::string allowed = "|" + std::string(e->words) + "|";
      if (allowed.find("|" + text + "|") == std::string::npos) {
        std::string list(e->words);
        for (char& c : list)
          if (c == '|') c = ',';
        throw OptionError(e->option(), e->option() + ": '" + text + "' is not one of " + list);
      }
    }
    words[std::string(name)] = text;
    return;
  }
  if (e->components == 1 || name != e->name) {
    set(name, parse_number(*e, text));
    return;
  }
  std::vector<double> v;
  std::stringstream ss(text);
  for (std::string part; std::getline(ss, part, ',');) v.push_back(parse_number(*e, part));
  if (v.size() != 3)
    throw OptionError(e->option(), e->option() + ": needs three values " + e->component(0) + ", " +
                                       e->component(1) + ", " + e->component(2));
  for (int i = 0; i < 3; ++i) set(e->component(i), v[static_cast<std::size_t>(i)]);
}

std::string Choices::word(std::string_view name, std::string otherwise) const {
  const auto it = words.find(name);
  return it == words.end() ? otherwise : it->second;
}

void Choices::fill_from(const Choices& other) {
  numbers.insert(other.numbers.begin(), other.numbers.end());  // keeps existing keys
  words.insert(other.words.begin(), other.words.end());
}

std::string Choices::preset() const {
  return word("preset");
}
std::string Choices::preset_file() const {
  return word("preset_file");
}
std::string Choices::machine() const {
  return word("machine");
}
std::string Choices::referee() const {
  return word("referee", referees().front().name);
}
Algorithm Choices::algorithm() const {
  return find_algorithm(word("algorithm")).value_or(Algorithm::kQuasiOptimum);
}
bool Choices::algorithm_chosen() const {
  return words.count("algorithm") > 0;
}
std::optional<double> Choices::step() const {
  const auto it = numbers.find("h");
  return it == numbers.end() ? std::nullopt : std::optional<double>(it->second);
}

Laws resolve(const Choices& c, double step) {
  const bool law_needed = c.algorithm() != Algorithm::kClassical;
  Laws laws;
  if (const std::string preset = c.preset(); !preset.empty()) {
    const auto found = find_preset(preset);
    if (!found) throw OptionError("--preset", "unknown preset '" + preset + "'");
    laws.quasi = found->parameters(step);
  } else if (law_needed) {
    for (const ParameterEntry& e : kTable) {
      if (!e.required) continue;
      for (int i = 0; i < e.components; ++i)
        if (!c.has(e.component(i)))
          throw OptionError(e.option(), e.option() + ": required without --preset");
    }
  }
  // The classical washout's gravity and heading stage are the preset's (the index's) unless
  // chosen: the table's entries of both laws set both (with_values, set_value).
  laws.classical.g = laws.quasi.g;
  laws.classical.heading_reference = laws.quasi.heading_reference;
  laws.classical.yaw_washout = laws.quasi.yaw_washout;
  laws = with_values(laws, c);
  laws.quasi.h = laws.classical.h = step;
  try {
    laws.quasi.validate();
    laws.classical.validate();
  } catch (const std::invalid_argument& e) {
    throw OptionError("", e.what());
  }
  return laws;
}

Laws with_values(Laws laws, const Choices& c) {
  for (const auto& [name, v] : c.numbers) {
    int i = 0;
    const ParameterEntry* e = find_parameter(name, &i);
    if (e->scope != Scope::kSystem) e->set(laws, i, v * e->to_library);
  }
  if (const std::string heading = c.word("heading"); !heading.empty()) {
    laws.quasi.heading_reference = heading == "initial"   ? HeadingReference::kInitial
                                   : heading == "washout" ? HeadingReference::kWashout
                                                          : HeadingReference::kNone;
    laws.classical.heading_reference = laws.quasi.heading_reference;
  }
  if (const std::string mode = c.word("mode"); !mode.empty())
    laws.quasi.mode = mode == "listing" ? Mode::kListing : Mode::kCorrected;
  return laws;
}

double value(const Laws& laws, std::string_view name) {
  int i = 0;
  const ParameterEntry* e = find_parameter(name, &i);
  if (!e || !e->is_number() || !e->get || i < 0)
    throw OptionError("", "unknown parameter '" + std::string(name) + "'");
  return e->get(laws, i) / e->to_library;
}

void set_value(Laws& laws, std::string_view name, double user_value) {
  int i = 0;
  const ParameterEntry* e = find_parameter(name, &i);
  if (!e || !e->is_number() || !e->set || i < 0)
    throw OptionError("", "unknown parameter '" + std::string(name) + "'");
  check_bounds(*e, name, user_value);
  e->set(laws, i, user_value * e->to_library);
}

std::string parameter_table_markdown() {
  const Laws defaults;
  std::ostringstream md;
  md << "| name | law | unit | default | range | tuned over | what it is |\n"
     << "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const ParameterEntry& e : kTable) {
    const char* scope = e.scope == Scope::kQuasiOptimum ? "quasi-optimum"
                        : e.scope == Scope::kClassical  ? "classical"
                        : e.scope == Scope::kCommon     ? "both"
                                                        : "system";
    std::string name(e.name), dflt, range, tune = "";
    if (e.components == 3)
      name += " (" + e.component(0) + ", " + e.component(1) + ", " + e.component(2) + ")";
    if (!e.is_number()) {
      range = e.words == "*" ? "a name" : std::string(e.words);
      for (char& c : range)
        if (c == '|') c = ',';
    } else {
      range = (e.lo_open ? "> " : ">= ") + format_number(e.lo);
      if (e.hi != kInf) range += ", < " + format_number(e.hi);
    }
    if (e.required) {
      dflt = "the preset's; required without one";
    } else if (e.name == "h") {
      dflt = "the input's";
    } else if (e.is_number() && e.get) {
      dflt = format_number(e.get(defaults, 0) / e.to_library);
      if (e.scope == Scope::kQuasiOptimum) dflt += " (or the preset's)";
    } else if (e.name == "mode") {
      dflt = "corrected";
    } else if (e.name == "heading") {
      dflt = "the preset's, else none";
    } else if (e.name == "algorithm") {
      dflt = std::string(app::name(Algorithm::kQuasiOptimum));
    } else {
      dflt = "none";
    }
    if (e.tune) {
      tune = e.tune->factor > 0
                 ? "base ÷/× " + format_number(e.tune->factor)
                 : "[" + format_number(e.tune->lo) + ", " + format_number(e.tune->hi) + "]";
      if (e.tune->log_scale) tune += ", log";
    }
    md << "| `" << name << "` | " << scope << " | " << (e.unit.empty() ? "" : std::string(e.unit))
       << " | " << dflt << " | " << range << " | " << tune << " | " << e.doc << " |\n";
  }
  return md.str();
}

}  // namespace washout::app
