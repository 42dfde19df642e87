#include "platform_output.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace washout::live {

namespace {

[[noreturn]] void fail(std::string_view field, const std::string& what) {
  throw std::invalid_argument("platform output: " + std::string(field) + " " + what);
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// What a template's placeholder stands for.
struct Field {
  bool actuator = true;  // else a pose axis
  int index = 0;         // 0–5
};

constexpr std::array<std::string_view, 6> kPoseNames{"Surge", "Sway",  "Heave",
                                                     "Roll",  "Pitch", "Yaw"};

std::optional<Field> placeholder(std::string_view name) {
  if (name.size() == 6 && name.substr(0, 4) == "Axis" && name[4] >= '1' && name[4] <= '6' &&
      name[5] == 'a') {
    return Field{true, name[4] - '1'};
  }
  for (std::size_t i = 0; i < kPoseNames.size(); ++i)
    if (name == kPoseNames[i]) return Field{false, static_cast<int>(i)};
  return std::nullopt;
}

// A template, parsed: literal bytes, each followed by the field after it (the last none).
struct Piece {
  std::string literal;
  std::optional<Field> field;
};

// The escapes of unescape, and placeholders when `pieces` is given.
std::string parse(std::string_view s, std::string_view field, std::vector<Piece>* pieces) {
  std::string out;
  auto bad = [&](std::size_t at, const std::string& what) {
    fail(field, "'" + std::string(s) + "': " + what + " at character " + std::to_string(at + 1));
  };
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '\\') {
      if (i + 1 >= s.size()) bad(i, "a '\\' ends the string");
      const char e = s[++i];
      switch (e) {
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case '0': out += '\0'; break;
        case '\\': out += '\\'; break;
        case '<': out += '<'; break;
        case 'x': {
          const int hi = i + 1 < s.size() ? hex_digit(s[i + 1]) : -1;
          const int lo = i + 2 < s.size() ? hex_digit(s[i + 2]) : -1;
          if (hi < 0 || lo < 0) bad(i - 1, "'\\x' needs two hex digits");
          out += static_cast<char>(hi * 16 + lo);
          i += 2;
          break;
        }
        default: bad(i - 1, std::string("unknown escape '\\") + e + "'");
      }
      continue;
    }
    if (c != '<') {
      out += c;
      continue;
    }
    const std::size_t close = s.find('>', i + 1);
    if (close == std::string_view::npos)
      bad(i, "a '<' is not closed (write '\\<' for the character)");
    const std::string_view name = s.substr(i + 1, close - i - 1);
    bool digits = !name.empty() && name.size() <= 3;
    for (char d : name) digits = digits && d >= '0' && d <= '9';
    if (digits) {
      const int v = std::stoi(std::string(name));
      if (v > 255) bad(i, "<" + std::string(name) + "> is not a byte (0-255)");
      out += static_cast<char>(v);
    } else if (const std::optional<Field> f = pieces ? placeholder(name) : std::nullopt) {
      pieces->push_back({std::move(out), f});
      out.clear();
    } else {
      bad(i, "<" + std::string(name) + "> is " +
                 (pieces ? "neither a byte nor a placeholder (<Axis1a>-<Axis6a>, <Surge>, "
                           "<Sway>, <Heave>, <Roll>, <Pitch>, <Yaw>)"
                         : "not a byte (0-255)"));
    }
    i = close;
  }
  if (pieces) pieces->push_back({out, std::nullopt});
  return out;
}

// The count formats' coordinates (platform_output.hpp: up positive): each actuator's and
// pose axis's value times its sign, over its range.
struct Ranges {
  std::array<double, 6> actuator_lo{}, actuator_hi{}, pose_half{};
  std::array<double, 6> actuator_sign{1, 1, 1, 1, 1, 1}, pose_sign{1, 1, -1, 1, 1, 1};
};

Ranges ranges(const PlatformOutput& o, const Machine& m) {
  Ranges r;
  for (std::size_t i = 0; i < 6; ++i) {
    if (m.kind == MachineKind::kHexapod) {
      r.actuator_lo[i] = m.hexapod.leg_min;
      r.actuator_hi[i] = m.hexapod.leg_max;
      r.pose_half[i] = i < 3 ? 0.5 * (m.hexapod.leg_max - m.hexapod.leg_min) : m.hexapod.angle_max;
    } else if (m.kind == MachineKind::kRotaryHexapod) {
      // The cranks' own range; the pose's: a crank's length (heave at most about ±a).
      r.actuator_lo[i] = m.rotary.crank_min;
      r.actuator_hi[i] = m.rotary.crank_max;
      r.pose_half[i] = i < 3 ? m.rotary.crank_length : m.rotary.angle_max;
    } else if (m.kind == MachineKind::kSeatMover) {
      // Its actuators' own ranges (slots it lacks: a unit range, sent at rest).
      const Machine::ActuatorRange a = m.actuator_ranges()[i];
      r.actuator_lo[i] = m.has_actuator(static_cast<int>(i)) ? a.lo : -1.0;
      r.actuator_hi[i] = m.has_actuator(static_cast<int>(i)) ? a.hi : 1.0;
      r.pose_half[i] = i < 3 ? 0.5 * (m.seat.actuator_max - m.seat.actuator_min) : m.seat.angle_max;
      if (i < 3 && m.seat.count == 0) r.pose_half[i] = 1.0;
      if (i == 5 && m.seat.yaw) r.pose_half[i] = m.seat.yaw_continuous ? M_PI : m.seat.yaw_max;
      if (i == 5 && m.seat.yaw_continuous) r.actuator_lo[i] = -(r.actuator_hi[i] = M_PI);
    } else {
      r.actuator_lo[i] = -m.gantry.axes[i].position;
      r.actuator_hi[i] = m.gantry.axes[i].position;
      r.pose_half[i] = m.gantry.axes[i].position;
    }
  }
  if (m.kind == MachineKind::kGantry) r.actuator_sign[2] = -1;  // z: the height, −z
  if (o.pose_range) r.pose_half = *o.pose_range;
  return r;
}

// The largest count a count format writes (validate's bound on the windows).
std::uint32_t max_count(const PlatformOutput& o) {
  if (o.format == "motion4sim") return (std::uint32_t{1} << 24) - 1U;
  if (o.format == "maestro") return 16383U;
  return (std::uint32_t{1} << o.bits) - 1U;
}

// The six actuators' counts: each one's value, signed, over its stroke, through its map.
class ActuatorCounts {
 public:
  // `whole`: the format's window where an actuator's map has none.
  ActuatorCounts(const PlatformOutput& o, const Ranges& r, std::array<std::uint32_t, 2> whole)
      : ranges_(r), maps_(o.actuator_map) {
    for (ActuatorMap& m : maps_)
      if (!m.window) m.window = whole;
  }
  [[nodiscard]] std::uint32_t operator()(std::size_t i, double value) const {
    const ActuatorMap& m = maps_[i];
    const auto [lo, hi] = *m.window;
    const double s = ranges_.actuator_sign[i];
    const double a = s * ranges_.actuator_lo[i], b = s * ranges_.actuator_hi[i];
    const std::uint32_t q = quantize(s * value, std::min(a, b), std::max(a, b), hi - lo);
    const long count =
        (m.invert ? static_cast<long>(hi - q) : static_cast<long>(lo + q)) + m.offset;
    return static_cast<std::uint32_t>(std::clamp<long>(count, lo, hi));
  }

 private:
  Ranges ranges_;
  std::array<ActuatorMap, 6> maps_;
};

class PacketEncoder : public PlatformEncoder {
 public:
  PacketEncoder(PlatformFormat f, std::string start, std::string stop) : format_(f) {
    start_ = std::move(start);
    stop_ = std::move(stop);
  }
  [[nodiscard]] std::string encode(std::uint32_t seq, const PlatformCommand& c) const override {
    return live::encode(format_, seq, c);
  }

 private:
  PlatformFormat format_;
};

class TemplateEncoder : public PlatformEncoder {
 public:
  enum class Encoding { kBinary, kDecimal, kHex };
  TemplateEncoder(std::vector<Piece> pieces, int bits, Encoding encoding, bool little_endian,
                  Ranges r, const PlatformOutput& o, std::string start, std::string stop)
      : pieces_(std::move(pieces)),
        bits_(bits),
        max_count_((std::uint32_t{1} << bits) - 1U),
        encoding_(encoding),
        little_endian_(little_endian),
        ranges_(r),
        counts_(o, r, {0U, max_count_}) {
    start_ = std::move(start);
    stop_ = std::move(stop);
  }

  [[nodiscard]] std::string encode(std::uint32_t, const PlatformCommand& c) const override {
    const Vector6d pose = c.head.vector();
    std::string s;
    for (const Piece& p : pieces_) {
      s += p.literal;
      if (!p.field) continue;
      const auto i = static_cast<std::size_t>(p.field->index);
      const std::uint32_t n =
          p.field->actuator ? counts_(i, c.actuators[p.field->index])
                            : quantize(ranges_.pose_sign[i] * pose[p.field->index],
                                       -ranges_.pose_half[i], ranges_.pose_half[i], max_count_);
      put(s, n);
    }
    return s;
  }

 private:
  void put(std::string& s, std::uint32_t n) const {
    switch (encoding_) {
      case Encoding::kBinary: {
        const int bytes = (bits_ + 7) / 8;
        for (int k = 0; k < bytes; ++k) {
          const int shift = 8 * (little_endian_ ? k : bytes - 1 - k);
          s += static_cast<char>((n >> shift) & 0xffU);
        }
        return;
      }
      case Encoding::kDecimal: s += std::to_string(n); return;
      case Encoding::kHex: {
        static constexpr char kDigits[] = "0123456789ABCDEF";
        for (int k = (bits_ + 3) / 4 - 1; k >= 0; --k) s += kDigits[(n >> (4 * k)) & 0xfU];
        return;
      }
    }
  }

  std::vector<Piece> pieces_;
  int bits_;
  std::uint32_t max_count_;
  Encoding encoding_;
  bool little_endian_;
  Ranges ranges_;
  ActuatorCounts counts_;
};

class MaestroEncoder : public PlatformEncoder {
 public:
  MaestroEncoder(const PlatformOutput& o, Ranges r, const Machine& m)
      : channel_(o.maestro_channel),
        device_(o.maestro_device),
        multiple_(o.maestro_multiple),
        counts_(o, r,
                {static_cast<std::uint32_t>(std::lround(4.0 * o.maestro_min_us)),
                 static_cast<std::uint32_t>(std::lround(4.0 * o.maestro_max_us))}) {
    start_ = unescape(o.start, "start");
    stop_ = unescape(o.stop, "stop");
    for (int i = 0; i < 6; ++i) {
      present_[static_cast<std::size_t>(i)] = m.has_actuator(i);
      if (m.has_actuator(i)) last_ = i;
    }
  }

  // A target for each of the machine's actuators, on its channel (a seat mover's 3 on
  // channels 0-2, its yaw axis on 5): none for a slot the rig lacks, whose servo channel may
  // drive something else.  Set Multiple Targets takes a run of channels: up to the last
  // actuator, a slot the rig lacks inside it at its stroke's middle (1500 us by default).
  [[nodiscard]] std::string encode(std::uint32_t, const PlatformCommand& c) const override {
    std::vector<std::uint32_t> targets(static_cast<std::size_t>(last_) + 1);
    for (std::size_t i = 0; i < targets.size(); ++i)
      targets[i] = counts_(i, c.actuators[static_cast<Eigen::Index>(i)]);
    if (multiple_) return maestro_set_multiple_targets(channel_, targets, device_);
    std::string s;
    for (int i = 0; i <= last_; ++i)
      if (present_[static_cast<std::size_t>(i)])
        s += maestro_set_target(channel_ + i, targets[static_cast<std::size_t>(i)], device_);
    return s;
  }

 private:
  int channel_, device_;
  bool multiple_;
  ActuatorCounts counts_;
  std::array<bool, 6> present_{};
  int last_ = 0;
};

// Motion4Sim's Direct Motion Mode frame as FlyPT Mover writes it for 6 DOF.
constexpr std::string_view kMotion4simTemplate =
    "<255><255><Axis1a><Axis2a><Axis3a><Axis4a><Axis5a><Axis6a>000000<10><13>";

std::string maestro_command(int device, unsigned char command) {
  std::string s;
  if (device >= 0) {
    s += static_cast<char>(0xAA);
    s += static_cast<char>(device);
    s += static_cast<char>(command & 0x7FU);
  } else {
    s += static_cast<char>(command);
  }
  return s;
}

void put_target(std::string& s, std::uint32_t target) {
  if (target > 16383U) fail("maestro target", std::to_string(target) + " exceeds 14 bits");
  s += static_cast<char>(target & 0x7FU);
  s += static_cast<char>((target >> 7) & 0x7FU);
}

}  // namespace

std::uint32_t quantize(double value, double lo, double hi, std::uint32_t max_count) {
  if (!std::isfinite(value)) throw std::domain_error("quantize: the value is not finite");
  if (!(value > lo)) return 0;
  if (!(value < hi)) return max_count;
  const double u = (value - lo) / (hi - lo) * static_cast<double>(max_count);
  // ceil(u − 0.5): the nearest integer, a tie (u = k + 0.5) to k.
  const double n = std::ceil(u - 0.5);
  if (n <= 0.0) return 0;
  if (n >= static_cast<double>(max_count)) return max_count;
  return static_cast<std::uint32_t>(n);
}

std::string unescape(std::string_view s, std::string_view field) {
  return parse(s, field, nullptr);
}

void parse_actuator_map(std::string_view text, std::array<ActuatorMap, 6>& maps) {
  auto bad = [&](const std::string& what) {
    throw std::invalid_argument("actuator map '" + std::string(text) + "': " + what);
  };
  // A whole non-negative (or, with `sign`, signed) decimal integer.
  auto integer = [&](std::string_view v, bool sign) -> long {
    const std::string t(v);
    std::size_t used = 0;
    long n = 0;
    try {
      n = std::stol(t, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (t.empty() || used != t.size() || (!sign && (t[0] == '-' || t[0] == '+')))
      bad("'" + t + "' is not " + (sign ? "an integer" : "a count"));
    return n;
  };
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos) bad("not WHICH:ITEM,... (WHICH: all or 1-6)");
  const std::string_view which = text.substr(0, colon);
  std::size_t first = 0, last = maps.size();
  if (which != "all") {
    const long n = which.size() == 1 ? integer(which, false) : 0;
    if (n < 1 || n > 6) bad("'" + std::string(which) + "' is neither all nor an actuator 1-6");
    first = static_cast<std::size_t>(n - 1);
    last = first + 1;
  }
  std::string_view items = text.substr(colon + 1);
  if (items.empty()) bad("no item (invert, offset=K, window=LO-HI)");
  ActuatorMap change;
  bool invert = false, offset = false;
  while (!items.empty()) {
    const std::size_t comma = items.find(',');
    const std::string_view item = items.substr(0, comma);
    items = comma == std::string_view::npos ? std::string_view() : items.substr(comma + 1);
    if (item == "invert") {
      invert = true;
    } else if (item.substr(0, 7) == "offset=") {
      offset = true;
      change.offset = integer(item.substr(7), true);
    } else if (item.substr(0, 7) == "window=") {
      const std::string_view w = item.substr(7);
      const std::size_t dash = w.find('-');
      if (dash == std::string_view::npos) bad("window '" + std::string(w) + "' is not LO-HI");
      const long lo = integer(w.substr(0, dash), false), hi = integer(w.substr(dash + 1), false);
      if (!(lo < hi) || hi > 0xffffffL)
        bad("window " + std::string(w) + " is not LO < HI <= 2^24 - 1");
      change.window = std::array<std::uint32_t, 2>{static_cast<std::uint32_t>(lo),
                                                   static_cast<std::uint32_t>(hi)};
    } else {
      bad("'" + std::string(item) + "' is not invert, offset=K or window=LO-HI");
    }
  }
  for (std::size_t i = first; i < last; ++i) {
    if (invert) maps[i].invert = true;
    if (offset) maps[i].offset = change.offset;
    if (change.window) maps[i].window = change.window;
  }
}

void PlatformOutput::validate() const {
  auto one_of = [](std::string_view field, const std::string& v,
                   std::initializer_list<std::string_view> allowed) {
    for (std::string_view a : allowed)
      if (v == a) return;
    std::string list;
    for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    fail(field, "'" + v + "' is not one of " + list);
  };
  one_of("format", format, {"csv", "binary", "template", "motion4sim", "maestro"});
  one_of("encoding", encoding, {"binary", "decimal", "hex"});
  one_of("byte_order", byte_order, {"big", "little"});
  if (bits < 8 || bits > 24) fail("bits", std::to_string(bits) + " is not in 8-24");
  (void)unescape(start, "start");
  (void)unescape(stop, "stop");
  if (format == "template") {
    if (templ.empty()) fail("template", "is empty (format template needs one)");
    std::vector<Piece> pieces;
    (void)parse(templ, "template", &pieces);
  }
  if (pose_range) {
    for (std::size_t i = 0; i < 6; ++i) {
      const double r = (*pose_range)[i];
      if (!(std::isfinite(r) && r > 0)) {
        fail("pose_range",
             "[" + std::to_string(i) + "] = " + io::format_double(r) + " is not finite and > 0");
      }
    }
  }
  if (maestro_channel < 0 || maestro_channel + 5 > 23) {
    fail("maestro_channel",
         std::to_string(maestro_channel) + " is not in 0-18 (six channels up to 23)");
  }
  if (maestro_device < -1 || maestro_device > 127) {
    fail("maestro_device", std::to_string(maestro_device) + " is not -1 (compact) or 0-127");
  }
  auto quarter = [](std::string_view field, double us) {
    const double q = 4.0 * us;
    if (!(std::isfinite(q) && q > 0 && q < 16384.0 && q == std::round(q))) {
      fail(field, io::format_double(us) + " is not a multiple of 0.25 us in (0, 4096)");
    }
  };
  quarter("maestro_min_us", maestro_min_us);
  quarter("maestro_max_us", maestro_max_us);
  if (!(maestro_min_us < maestro_max_us)) {
    fail("maestro_max_us", io::format_double(maestro_max_us) + " is not > maestro_min_us");
  }
  for (std::size_t i = 0; i < actuator_map.size(); ++i) {
    const ActuatorMap& m = actuator_map[i];
    const std::string name = "actuator_map[" + std::to_string(i + 1) + "]";
    if ((format == "csv" || format == "binary") && (m.invert || m.offset != 0 || m.window))
      fail(name, "maps counts: format " + format + " writes ft and rad, not counts");
    const std::uint32_t top = max_count(*this);
    if (m.window && !((*m.window)[0] < (*m.window)[1] && (*m.window)[1] <= top)) {
      fail(name, "window " + std::to_string((*m.window)[0]) + "-" + std::to_string((*m.window)[1]) +
                     " is not LO < HI <= " + std::to_string(top) + " (the format's largest count)");
    }
    if (m.offset < -static_cast<long>(top) || m.offset > static_cast<long>(top))
      fail(name, "offset " + std::to_string(m.offset) + " is beyond the format's counts");
  }
  auto line = [](std::string_view field, const std::string& v) {
    if (v != "keep" && v != "on" && v != "off") fail(field, "'" + v + "' is not keep, on or off");
  };
  line("dtr", opening.dtr);
  line("rts", opening.rts);
  if (!(opening.delay >= 0 && opening.delay <= 10))
    fail("serial delay", io::format_double(opening.delay) + " s is not in 0-10");
  if (!serial.empty() && !serial_baud_supported(baud)) {
    fail("baud", std::to_string(baud) + " is not a rate this system's serial ports take");
  }
}

std::unique_ptr<PlatformEncoder> make_encoder(const PlatformOutput& o, const Machine& m) {
  o.validate();
  const Ranges r = ranges(o, m);
  std::string start = unescape(o.start, "start"), stop = unescape(o.stop, "stop");
  if (o.format == "csv") return std::make_unique<PacketEncoder>(PlatformFormat::kCsv, start, stop);
  if (o.format == "binary")
    return std::make_unique<PacketEncoder>(PlatformFormat::kBinary, start, stop);
  if (o.format == "maestro") return std::make_unique<MaestroEncoder>(o, r, m);
  using E = TemplateEncoder::Encoding;
  std::vector<Piece> pieces;
  if (o.format == "motion4sim") {
    (void)parse(kMotion4simTemplate, "template", &pieces);
    return std::make_unique<TemplateEncoder>(std::move(pieces), 24, E::kBinary, false, r, o, start,
                                             stop);
  }
  (void)parse(o.templ, "template", &pieces);
  const E e = o.encoding == "binary" ? E::kBinary : o.encoding == "decimal" ? E::kDecimal : E::kHex;
  return std::make_unique<TemplateEncoder>(std::move(pieces), o.bits, e, o.byte_order == "little",
                                           r, o, start, stop);
}

std::string maestro_set_target(int channel, std::uint32_t target, int device) {
  std::string s = maestro_command(device, 0x84);
  s += static_cast<char>(channel & 0x7F);
  put_target(s, target);
  return s;
}

std::string maestro_set_multiple_targets(int first_channel,
                                         const std::vector<std::uint32_t>& targets, int device) {
  std::string s = maestro_command(device, 0x9F);
  s += static_cast<char>(targets.size() & 0x7FU);
  s += static_cast<char>(first_channel & 0x7F);
  for (std::uint32_t t : targets) put_target(s, t);
  return s;
}

}  // namespace washout::live
