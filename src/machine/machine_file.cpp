#include "machine_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>

#include "json_file.hpp"

namespace washout::machine_file {
namespace {

using nlohmann::json;

constexpr const char* kAxes[] = {"x", "y", "z", "phi", "theta", "psi"};

// Reads one object, refusing keys it does not know (a misspelt limit must not pass).
class Reader {
 public:
  Reader(std::string path, double length_scale, double angle_scale)
      : path_(std::move(path)), length_(length_scale), angle_(angle_scale) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw MachineFileError(path_ + ": '" + key + "' " + what);
  }

  const json& member(const json& obj, const std::string& where, const char* key) const {
    if (!obj.contains(key)) fail(where + key, "is missing");
    return obj.at(key);
  }
  void only(const json& obj, const std::string& where, std::set<std::string> keys) const {
    if (!obj.is_object()) fail(where, "must be an object");
    for (const auto& [k, v] : obj.items()) {
      (void)v;
      if (keys.count(k) == 0) fail(where + k, "is not a known key");
    }
  }
  double number(const json& obj, const std::string& where, const char* key) const {
    const json& v = member(obj, where, key);
    if (!v.is_number()) fail(where + key, "must be a number");
    return v.get<double>();
  }
  double length(const json& obj, const std::string& where, const char* key) const {
    return number(obj, where, key) * length_;
  }
  double angle(const json& obj, const std::string& where, const char* key) const {
    return number(obj, where, key) * angle_;
  }
  Vector3d point(const json& v, const std::string& key) const {
    if (!v.is_array() || v.size() != 3) fail(key, "must be an array of 3 numbers");
    Vector3d p;
    for (int i = 0; i < 3; ++i) {
      if (!v[static_cast<std::size_t>(i)].is_number()) fail(key, "must be an array of 3 numbers");
      p[i] = v[static_cast<std::size_t>(i)].get<double>() * length_;
    }
    return p;
  }
  std::array<Vector3d, 6> six_points(const json& obj, const char* key) const {
    const json& v = member(obj, "", key);
    if (!v.is_array() || v.size() != 6) fail(key, "must be an array of 6 points");
    std::array<Vector3d, 6> out;
    for (std::size_t i = 0; i < 6; ++i)
      out[i] = point(v[i], std::string(key) + "[" + std::to_string(i) + "]");
    return out;
  }

 private:
  std::string path_;
  double length_, angle_;
};

double unit(const json& units, const char* key, const std::string& path) {
  static const std::pair<const char*, double> kUnits[] = {
      {"ft", 1.0}, {"m", 1.0 / 0.3048}, {"in", 1.0 / 12.0}, {"deg", M_PI / 180.0}, {"rad", 1.0}};
  if (!units.contains(key)) throw MachineFileError(path + ": 'units." + key + "' is missing");
  const std::string u = units.at(key).is_string() ? units.at(key).get<std::string>() : "";
  const bool is_length = std::string(key) == "length";
  for (const auto& [name, scale] : kUnits) {
    const bool length_unit = std::string(name) != "deg" && std::string(name) != "rad";
    if (u == name && length_unit == is_length) return scale;
  }
  throw MachineFileError(path + ": 'units." + key + "' = '" + u + "' is not one of " +
                         (is_length ? "ft, m, in" : "deg, rad"));
}

}  // namespace

Machine read(const std::string& path) {
  json doc;
  try {
    doc = io::read_json_file(path);
  } catch (const io::JsonFileError& e) {
    throw MachineFileError(e.what());
  }
  if (!doc.is_object()) throw MachineFileError(path + ": the document must be an object");
  if (!doc.contains("units") || !doc.at("units").is_object())
    throw MachineFileError(path + ": 'units' is missing");
  const Reader r(path, unit(doc["units"], "length", path), unit(doc["units"], "angle", path));
  r.only(doc["units"], "units.", {"length", "angle"});
  Machine m;
  const json& kind = r.member(doc, "", "kind");
  if (kind == "gantry") {
    m.kind = MachineKind::kGantry;
    r.only(doc, "",
           {"name", "kind", "units", "head_offset", "engage_time", "park_time", "actuator_lag",
            "park_pose", "source", "axes"});
    const json& axes = r.member(doc, "", "axes");
    r.only(axes, "axes.", {kAxes, kAxes + 6});
    for (std::size_t i = 0; i < 6; ++i) {
      const std::string where = std::string("axes.") + kAxes[i] + ".";
      const json& a = r.member(axes, "axes.", kAxes[i]);
      r.only(a, where, {"position", "velocity", "acceleration"});
      // x, y, z in lengths; φ, θ, ψ in angles.
      auto value = [&](const char* key) {
        return i < 3 ? r.length(a, where, key) : r.angle(a, where, key);
      };
      m.gantry.axes[i] = {value("position"), value("velocity"), value("acceleration")};
    }
  } else if (kind == "hexapod") {
    m.kind = MachineKind::kHexapod;
    r.only(doc, "",
           {"name", "kind", "units", "head_offset", "engage_time", "park_time", "actuator_lag",
            "park_pose", "source", "base_joints", "platform_joints", "leg", "angle_max"});
    m.hexapod.base = r.six_points(doc, "base_joints");
    m.hexapod.platform = r.six_points(doc, "platform_joints");
    const json& leg = r.member(doc, "", "leg");
    r.only(leg, "leg.", {"min", "max", "velocity", "acceleration"});
    m.hexapod.leg_min = r.length(leg, "leg.", "min");
    m.hexapod.leg_max = r.length(leg, "leg.", "max");
    m.hexapod.leg_velocity = r.length(leg, "leg.", "velocity");
    m.hexapod.leg_acceleration = r.length(leg, "leg.", "acceleration");
    if (doc.contains("angle_max")) m.hexapod.angle_max = r.angle(doc, "", "angle_max");
  } else {
    r.fail("kind", "must be \"gantry\" or \"hexapod\"");
  }
  const json& name = r.member(doc, "", "name");
  if (!name.is_string()) r.fail("name", "must be a string");
  m.name = name.get<std::string>();
  if (doc.contains("head_offset")) m.head_offset = r.point(doc["head_offset"], "head_offset");
  if (doc.contains("engage_time")) m.engage_time = r.number(doc, "", "engage_time");
  if (doc.contains("park_time")) m.park_time = r.number(doc, "", "park_time");
  if (doc.contains("actuator_lag")) m.actuator_lag = r.number(doc, "", "actuator_lag");
  if (doc.contains("park_pose")) {
    // x, y, z in lengths; phi, theta, psi (gimbal angles) in angles; absent ones 0.
    const json& p = doc["park_pose"];
    if (!p.is_object()) r.fail("park_pose", "must be an object");
    r.only(p, "park_pose.", {kAxes, kAxes + 6});
    Vector6d v = Vector6d::Zero();
    for (std::size_t i = 0; i < 6; ++i)
      if (p.contains(kAxes[i]))
        v[static_cast<int>(i)] =
            i < 3 ? r.length(p, "park_pose.", kAxes[i]) : r.angle(p, "park_pose.", kAxes[i]);
    m.park_pose = Pose::from_vector(v);
  }
  if (doc.contains("source") && doc["source"].is_string())
    m.source = doc["source"].get<std::string>();
  try {
    m.validate();
  } catch (const std::invalid_argument& e) {
    throw MachineFileError(path + ": " + e.what());
  }
  return m;
}

Machine load(const std::string& name_or_path) {
  Machine m;
  if (find_builtin_machine(name_or_path, m)) return m;
  if (!std::filesystem::exists(name_or_path)) {
    std::string names;
    for (const Machine& b : builtin_machines()) names += (names.empty() ? "" : ", ") + b.name;
    throw MachineFileError("'" + name_or_path + "' is neither a built-in machine (" + names +
                           ") nor a file");
  }
  return read(name_or_path);
}

void write(std::ostream& os, const Machine& m) {
  // Degrees to 12 significant digits, so that 30° reads 30 and not 29.999999999999996.
  auto deg = [](double rad) {
    const double d = rad * 180.0 / M_PI;
    return d == 0 ? 0.0 : std::round(d * 1e10) / 1e10;
  };
  auto arr = [](const Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); };
  json doc;
  doc["name"] = m.name;
  doc["kind"] = std::string(to_string(m.kind));
  doc["units"] = {{"length", "ft"}, {"angle", "deg"}};
  doc["source"] = m.source;
  doc["head_offset"] = arr(m.head_offset);
  doc["engage_time"] = m.engage_time;
  doc["park_time"] = m.park_time;
  if (m.actuator_lag != 0) doc["actuator_lag"] = m.actuator_lag;
  if (!m.park_pose.vector().isZero(0.0)) {
    const Vector6d v = m.park_pose.vector();
    for (std::size_t i = 0; i < 6; ++i)
      doc["park_pose"][kAxes[i]] = i < 3 ? v[static_cast<int>(i)] : deg(v[static_cast<int>(i)]);
  }
  if (m.kind == MachineKind::kGantry) {
    for (std::size_t i = 0; i < 6; ++i) {
      const AxisLimits& a = m.gantry.axes[i];
      auto v = [&](double x) { return i < 3 ? x : deg(x); };
      doc["axes"][kAxes[i]] = {{"position", v(a.position)},
                               {"velocity", v(a.velocity)},
                               {"acceleration", v(a.acceleration)}};
    }
  } else {
    for (std::size_t i = 0; i < 6; ++i) {
      doc["base_joints"].push_back(arr(m.hexapod.base[i]));
      doc["platform_joints"].push_back(arr(m.hexapod.platform[i]));
    }
    doc["leg"] = {{"min", m.hexapod.leg_min},
                  {"max", m.hexapod.leg_max},
                  {"velocity", m.hexapod.leg_velocity},
                  {"acceleration", m.hexapod.leg_acceleration}};
    doc["angle_max"] = deg(m.hexapod.angle_max);
  }
  os << doc.dump(2) << '\n';
}

}  // namespace washout::machine_file
