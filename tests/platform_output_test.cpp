// The formats motion controllers read (src/live/platform_output.hpp), byte for byte against
// their vendors' documents and against independent computations; the serial sink through a
// pseudo-terminal, read back byte for byte.

#include "platform_output.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace washout {
namespace {

using live::PlatformOutput;

std::string bytes(std::initializer_list<int> b) {
  std::string s;
  for (int v : b) s += static_cast<char>(v);
  return s;
}

// A Maestro Set Target's bytes (Pololu's guide, Section 5.e) by the guide's own C code: target &
// 0x7F, (target >> 7) & 0x7F.
std::string documented_set_target(int channel, int quarter_us) {
  return bytes({0x84, channel, quarter_us & 0x7F, (quarter_us >> 7) & 0x7F});
}

// Hex dump, for failure messages that show the bytes.
std::string hex(const std::string& s) {
  static const char* d = "0123456789abcdef";
  std::string out;
  for (unsigned char c : s) {
    out += d[c >> 4];
    out += d[c & 15];
    out += ' ';
  }
  return out;
}

#define EXPECT_BYTES(actual, expected) EXPECT_EQ(hex(actual), hex(expected))

template <class F>
std::string invalid_argument_message(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument thrown)";
}

PlatformCommand command_with_actuators(const Vector6d& a) {
  PlatformCommand c;
  c.actuators = a;
  return c;
}

// --- quantize --------------------------------------------------------------------------

// The reference: u in long double (64 or more mantissa bits), rounded to nearest by its
// fraction, ties down; returns false where u is within 1e-6 of a tie, where the double
// and long double roundings of u may legitimately fall on different sides.
bool reference_count(double v, double lo, double hi, std::uint32_t n, std::uint32_t& count,
                     long double& u) {
  u = (static_cast<long double>(v) - lo) / (static_cast<long double>(hi) - lo) * n;
  const long double f = std::floor(u), frac = u - f;
  long double c = frac > 0.5L ? f + 1 : f;
  c = std::clamp(c, 0.0L, static_cast<long double>(n));
  count = static_cast<std::uint32_t>(c);
  return std::fabs(frac - 0.5L) > 1e-6L;
}

TEST(Quantize, MatchesAnIndependentRoundingWithinHalfAnLsb) {
  const Machine hexapod = hexapod_generic();
  const std::vector<std::pair<double, double>> strokes{
      {-10.0, 10.0},
      {hexapod.hexapod.leg_min, hexapod.hexapod.leg_max},
      {-0.5235987755982988, 0.5235987755982988}};
  std::mt19937_64 rng(29);
  for (int bits = 8; bits <= 24; ++bits) {
    const std::uint32_t n = (std::uint32_t{1} << bits) - 1U;
    for (const auto& [lo, hi] : strokes) {
      std::uniform_real_distribution<double> in(lo, hi);
      long double worst = 0;
      int compared = 0;
      for (int k = 0; k < 4000; ++k) {
        const double v = in(rng);
        const std::uint32_t c = live::quantize(v, lo, hi, n);
        std::uint32_t ref = 0;
        long double u = 0;
        if (reference_count(v, lo, hi, n, ref, u)) {
          ++compared;
          ASSERT_EQ(c, ref) << "bits " << bits << " v " << v << " u " << static_cast<double>(u);
        }
        worst = std::max(worst, std::fabs(static_cast<long double>(c) - u));
      }
      EXPECT_GT(compared, 3990);
      EXPECT_LE(static_cast<double>(worst), 0.5 + 1e-8) << "bits " << bits;
    }
  }
}

TEST(Quantize, TiesGoToTheLowerCount) {
  for (int bits = 8; bits <= 24; ++bits) {
    const std::uint32_t n = (std::uint32_t{1} << bits) - 1U;
    // The middle of a symmetric stroke is u = n/2 = 2^(bits-1) - 1/2, exactly.
    EXPECT_EQ(live::quantize(0.0, -10.0, 10.0, n), (std::uint32_t{1} << (bits - 1)) - 1U) << bits;
  }
  // Over [0, n], u = value: k + 1/2 is a tie, the next double above it is not.
  const std::uint32_t n = 255;
  for (std::uint32_t k = 0; k < n; ++k) {
    const double tie = k + 0.5;
    EXPECT_EQ(live::quantize(tie, 0.0, n, n), k);
    EXPECT_EQ(live::quantize(std::nextafter(tie, 1e9), 0.0, n, n), k + 1);
    EXPECT_EQ(live::quantize(std::nextafter(tie, -1e9), 0.0, n, n), k);
  }
}

TEST(Quantize, ClampsOutsideTheStrokeAndRefusesNonFinite) {
  EXPECT_EQ(live::quantize(-10.0, -10.0, 10.0, 1023), 0U);
  EXPECT_EQ(live::quantize(-11.0, -10.0, 10.0, 1023), 0U);
  EXPECT_EQ(live::quantize(10.0, -10.0, 10.0, 1023), 1023U);
  EXPECT_EQ(live::quantize(1e300, -10.0, 10.0, 1023), 1023U);
  EXPECT_THROW((void)live::quantize(std::nan(""), -10.0, 10.0, 1023), std::domain_error);
  EXPECT_THROW((void)live::quantize(INFINITY, -10.0, 10.0, 1023), std::domain_error);
}

TEST(Quantize, IsMonotoneAndReachesEveryCount) {
  const std::uint32_t n = 255;
  std::vector<bool> seen(n + 1, false);
  std::uint32_t last = 0;
  for (int k = 0; k <= 100000; ++k) {
    const double v = -3.0 + 6.0 * k / 100000.0;
    const std::uint32_t c = live::quantize(v, -3.0, 3.0, n);
    EXPECT_GE(c, last);
    last = c;
    seen[c] = true;
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), true), 256);
}

// --- escapes and validation --------------------------------------------------------------

TEST(Unescape, DecodesBackslashEscapesAndDecimalBytes) {
  EXPECT_BYTES(live::unescape("a\\n\\r\\t\\0\\\\\\<\\x00\\xff\\xA5<255><0><10><13>z", "start"),
               bytes({'a', 0x0a, 0x0d, 0x09, 0x00, '\\', '<', 0x00, 0xff, 0xa5, 0xff, 0x00, 0x0a,
                      0x0d, 'z'}));
  EXPECT_EQ(live::unescape("", "stop"), "");
}

TEST(Unescape, RefusesMalformedEscapesNamingTheFieldAndPosition) {
  EXPECT_NE(invalid_argument_message([] {
              (void)live::unescape("ab\\q", "start");
            }).find("start 'ab\\q': unknown escape '\\q' at character 3"),
            std::string::npos);
  EXPECT_NE(invalid_argument_message([] { (void)live::unescape("\\x4", "stop"); }).find("stop"),
            std::string::npos);
  EXPECT_NE(
      invalid_argument_message([] { (void)live::unescape("<256>", "start"); }).find("not a byte"),
      std::string::npos);
  EXPECT_NE(invalid_argument_message([] {
              (void)live::unescape("<Axis1a>", "start");
            }).find("not a byte"),
            std::string::npos);
  EXPECT_NE(
      invalid_argument_message([] { (void)live::unescape("a<b", "stop"); }).find("not closed"),
      std::string::npos);
  EXPECT_NE(
      invalid_argument_message([] { (void)live::unescape("a\\", "stop"); }).find("ends the string"),
      std::string::npos);
}

TEST(PlatformOutput, DefaultsValidate) {
  EXPECT_NO_THROW(PlatformOutput{}.validate());
}

TEST(PlatformOutput, EachBadFieldIsNamed) {
  auto message = [](auto change) {
    PlatformOutput o;
    o.format = "template";
    o.templ = "<Axis1a>";
    change(o);
    return invalid_argument_message([&] { o.validate(); });
  };
  auto names = [](const std::string& m, const std::string& field) {
    return m.find("platform output: " + field + " ") != std::string::npos;
  };
  EXPECT_TRUE(names(message([](PlatformOutput& o) { o.format = "xsim"; }), "format"));
  EXPECT_TRUE(names(message([](PlatformOutput& o) { o.bits = 7; }), "bits"));
  EXPECT_TRUE(names(message([](PlatformOutput& o) { o.bits = 25; }), "bits"));
  EXPECT_TRUE(names(message([](PlatformOutput& o) { o.encoding = "octal"; }), "encoding"));
  EXPECT_TRUE(names(message([](PlatformOutput& o) { o.byte_order = "middle"; }), "byte_order"));
  EXPECT_TRUE(names(message([](PlatformOutput& o) { o.templ.clear(); }), "template"));
  EXPECT_TRUE(names(message([](PlatformOutput& o) { o.templ = "<Axis7a>"; }), "template"));
  EXPECT_TRUE(names(message([](PlatformOutput& o) { o.templ = "<Axis1b>"; }), "template"));
  EXPECT_TRUE(names(message([](PlatformOutput& o) { o.start = "\\z"; }), "start"));
  EXPECT_TRUE(names(message([](PlatformOutput& o) { o.stop = "<300>"; }), "stop"));
  EXPECT_TRUE(names(
      message([](PlatformOutput& o) { o.pose_range = std::array<double, 6>{1, 1, 0, 1, 1, 1}; }),
      "pose_range"));
  EXPECT_TRUE(names(message([](PlatformOutput& o) { o.maestro_channel = 19; }), "maestro_channel"));
  EXPECT_TRUE(names(message([](PlatformOutput& o) { o.maestro_device = 128; }), "maestro_device"));
  EXPECT_TRUE(
      names(message([](PlatformOutput& o) { o.maestro_min_us = 992.1; }), "maestro_min_us"));
  EXPECT_TRUE(names(message([](PlatformOutput& o) { o.maestro_max_us = 900; }), "maestro_max_us"));
  EXPECT_TRUE(names(message([](PlatformOutput& o) { o.maestro_max_us = 4096; }), "maestro_max_us"));
  EXPECT_TRUE(names(message([](PlatformOutput& o) {
                      o.serial = "/dev/ttyUSB0";
                      o.baud = 0;
                    }),
                    "baud"));
  // A window past the template's 10 bits (1023), one upside down, a map on the bridge's
  // own packets (ft and rad, not counts), an offset beyond every count.
  EXPECT_TRUE(names(message([](PlatformOutput& o) {
                      o.bits = 10;
                      o.actuator_map[2].window = std::array<std::uint32_t, 2>{100, 1024};
                    }),
                    "actuator_map[3]"));
  EXPECT_TRUE(names(message([](PlatformOutput& o) {
                      o.actuator_map[0].window = std::array<std::uint32_t, 2>{900, 100};
                    }),
                    "actuator_map[1]"));
  EXPECT_TRUE(names(message([](PlatformOutput& o) {
                      o.format = "csv";
                      o.actuator_map[5].invert = true;
                    }),
                    "actuator_map[6]"));
  EXPECT_TRUE(names(message([](PlatformOutput& o) { o.actuator_map[1].offset = 70000; }),
                    "actuator_map[2]"));
  EXPECT_TRUE(names(message([](PlatformOutput& o) { o.opening.dtr = "high"; }), "dtr"));
  EXPECT_TRUE(names(message([](PlatformOutput& o) { o.opening.rts = "1"; }), "rts"));
  EXPECT_TRUE(names(message([](PlatformOutput& o) { o.opening.delay = -1; }), "serial delay"));
  EXPECT_TRUE(names(message([](PlatformOutput& o) { o.opening.delay = 11; }), "serial delay"));
}

// --- the actuator map ------------------------------------------------------------------

TEST(ActuatorMap, ParsesWhichAndItemsInOrder) {
  std::array<live::ActuatorMap, 6> maps{};
  live::parse_actuator_map("all:window=100-923", maps);
  live::parse_actuator_map("2:invert", maps);
  live::parse_actuator_map("3:offset=-12,window=0-1023", maps);
  for (std::size_t i = 0; i < 6; ++i) {
    const std::array<std::uint32_t, 2> w =
        i == 2 ? std::array<std::uint32_t, 2>{0, 1023} : std::array<std::uint32_t, 2>{100, 923};
    ASSERT_TRUE(maps[i].window);
    EXPECT_EQ(*maps[i].window, w) << i;
    EXPECT_EQ(maps[i].invert, i == 1) << i;
    EXPECT_EQ(maps[i].offset, i == 2 ? -12 : 0) << i;
  }
  auto message = [](const std::string& text) {
    std::array<live::ActuatorMap, 6> m{};
    return invalid_argument_message([&] { live::parse_actuator_map(text, m); });
  };
  for (const char* bad :
       {"window=1-2", "7:invert", "0:invert", "x:invert", "all:", "all:flip", "1:window=5",
        "1:window=9-3", "1:window=-3-9", "1:offset=1.5", "1:offset=", "1:window=0-16777216"}) {
    const std::string m = message(bad);
    EXPECT_NE(m.find(std::string("actuator map '") + bad + "'"), std::string::npos) << m;
  }
}

// The map's definition, computed here from the stroke: the stroke's fraction u of the
// window's width w = hi − lo, rounded to nearest (no test value near a tie), from lo
// upward, or from hi downward when inverted; the offset added; clamped to the window.
long mapped_count(double v, double s_lo, double s_hi, long lo, long hi, bool invert, long offset) {
  const double u = std::clamp((v - s_lo) / (s_hi - s_lo), 0.0, 1.0) * static_cast<double>(hi - lo);
  const long q = std::lround(u);
  return std::clamp((invert ? hi - q : lo + q) + offset, lo, hi);
}

TEST(ActuatorMap, WindowInvertAndOffsetAreTheDefinitionsCounts) {
  const Machine m = hexapod_generic();
  const double lo = m.hexapod.leg_min, hi = m.hexapod.leg_max;
  PlatformOutput o;
  o.format = "template";
  o.templ = "<Axis1a>,<Axis2a>,<Axis3a>,<Axis4a>,<Axis5a>,<Axis6a>";
  o.bits = 10;
  o.encoding = "decimal";
  live::parse_actuator_map("all:window=100-923", o.actuator_map);
  live::parse_actuator_map("2:invert", o.actuator_map);
  live::parse_actuator_map("3:offset=-12", o.actuator_map);
  live::parse_actuator_map("4:invert,offset=40", o.actuator_map);
  live::parse_actuator_map("6:window=0-1023,offset=5", o.actuator_map);
  const auto e = live::make_encoder(o, m);
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> stroke(lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo));
  const bool inverted[6] = {false, true, false, true, false, false};
  const long offsets[6] = {0, 0, -12, 40, 0, 5};
  const long lows[6] = {100, 100, 100, 100, 100, 0}, highs[6] = {923, 923, 923, 923, 923, 1023};
  for (int k = 0; k < 200; ++k) {
    Vector6d a;
    for (int i = 0; i < 6; ++i) a[i] = stroke(rng);
    if (k == 0) a << lo, lo, lo, hi, hi, hi;  // the ends, exactly
    std::string expected;
    for (int i = 0; i < 6; ++i) {
      expected += (i ? "," : "") + std::to_string(mapped_count(a[i], lo, hi, lows[i], highs[i],
                                                               inverted[i], offsets[i]));
    }
    EXPECT_EQ(e->encode(0, command_with_actuators(a)), expected) << k;
  }
  // The ends: 100, 923 (inverted), 100 − 12 clamped to 100, 923 − 923 + 100 + 40 = 140
  // (inverted: its high end is the window's low end), 923, 1023 + 5 clamped to 1023.
  Vector6d ends;
  ends << lo, lo, lo, hi, hi, hi;
  EXPECT_EQ(e->encode(0, command_with_actuators(ends)), "100,923,100,140,923,1023");
}

// The map is the same on every count format: Motion4Sim's 24-bit values, a Maestro's
// quarter-µs targets.
TEST(ActuatorMap, AppliesToMotion4simAndMaestro) {
  const Machine m = hexapod_generic();
  const double lo = m.hexapod.leg_min, hi = m.hexapod.leg_max;
  Vector6d a = Vector6d::Constant(lo + 0.3 * (hi - lo));
  PlatformOutput o;
  o.format = "motion4sim";
  live::parse_actuator_map("1:invert", o.actuator_map);
  live::parse_actuator_map("2:window=1000-2000000,offset=-7", o.actuator_map);
  const std::string frame = live::make_encoder(o, m)->encode(0, command_with_actuators(a));
  auto value24 = [&](int i) {
    const auto b = [&](int k) { return static_cast<long>(static_cast<unsigned char>(frame[k])); };
    return (b(2 + 3 * i) << 16) | (b(3 + 3 * i) << 8) | b(4 + 3 * i);
  };
  const long top = (1L << 24) - 1;
  EXPECT_EQ(value24(0), mapped_count(a[0], lo, hi, 0, top, true, 0));
  EXPECT_EQ(value24(1), mapped_count(a[1], lo, hi, 1000, 2000000, false, -7));
  EXPECT_EQ(value24(2), mapped_count(a[2], lo, hi, 0, top, false, 0));
  o.format = "maestro";
  o.actuator_map = {};
  live::parse_actuator_map("5:invert", o.actuator_map);
  live::parse_actuator_map("6:window=4400-7600", o.actuator_map);
  const std::string s = live::make_encoder(o, m)->encode(0, command_with_actuators(a));
  EXPECT_BYTES(
      s.substr(16, 4),
      documented_set_target(4, static_cast<int>(mapped_count(a[4], lo, hi, 4000, 8000, true, 0))));
  EXPECT_BYTES(
      s.substr(20, 4),
      documented_set_target(5, static_cast<int>(mapped_count(a[5], lo, hi, 4400, 7600, false, 0))));
}

// --- the template ----------------------------------------------------------------------

std::unique_ptr<live::PlatformEncoder> template_encoder(const std::string& t, int bits,
                                                        const std::string& encoding,
                                                        const Machine& m,
                                                        const std::string& order = "big") {
  PlatformOutput o;
  o.format = "template";
  o.templ = t;
  o.bits = bits;
  o.encoding = encoding;
  o.byte_order = order;
  return live::make_encoder(o, m);
}

// SMC3's SimTools setting (its README: "[A<Axis1a>][B<Axis2a>][C<Axis3a>]", 10-bit
// binary): each value two bytes, most significant first.
TEST(TemplateEncoder, BinaryTenBitsBigEndianAsSmc3ReadsIt) {
  const Machine m = report_gantry();  // axis 1, 2, 3: ±10 ft
  Vector6d a;
  a << -10.0, 10.0, 0.0, 0, 0, 0;
  const auto e = template_encoder("[A<Axis1a>][B<Axis2a>][C<Axis3a>]", 10, "binary", m);
  // 0; 2^10 - 1 = 1023 = 0x3FF; the middle, u = 511.5, ties down: 511 = 0x1FF.
  EXPECT_BYTES(
      e->encode(7, command_with_actuators(a)),
      bytes({'[', 'A', 0x00, 0x00, ']', '[', 'B', 0x03, 0xff, ']', '[', 'C', 0x01, 0xff, ']'}));
  const auto little =
      template_encoder("[A<Axis1a>][B<Axis2a>][C<Axis3a>]", 10, "binary", m, "little");
  EXPECT_BYTES(
      little->encode(7, command_with_actuators(a)),
      bytes({'[', 'A', 0x00, 0x00, ']', '[', 'B', 0xff, 0x03, ']', '[', 'C', 0xff, 0x01, ']'}));
}

// The decimal output of an 8-bit SimTools interface at rest, as an Arduino sketch for it
// documents its input: "A<Axis1a>B<Axis2a>...F<Axis6a>X (eg. A127B127C127D127E127F127X)".
TEST(TemplateEncoder, DecimalEightBitsAtNeutral) {
  const auto e = template_encoder("A<Axis1a>B<Axis2a>C<Axis3a>D<Axis4a>E<Axis5a>F<Axis6a>X", 8,
                                  "decimal", report_gantry());
  EXPECT_EQ(e->encode(0, command_with_actuators(Vector6d::Zero())), "A127B127C127D127E127F127X");
  Vector6d a = Vector6d::Zero();
  a[0] = -10.0;  // 0: no padding
  a[1] = 10.0;   // 255
  EXPECT_EQ(e->encode(0, command_with_actuators(a)), "A0B255C127D127E127F127X");
}

TEST(TemplateEncoder, HexTextIsUpperCaseAndPaddedToTheBits) {
  PlatformCommand c;
  c.actuators << 10.0, 0, 0, 0, 0, 0;
  c.head.position << 5.0, -10.0, 0.0;  // of ±10 ft: u = 0.75 and 0
  const auto e = template_encoder("<Axis1a>,<Surge>,<Sway>\\r\\n", 12, "hex", report_gantry());
  // 4095 = 0xFFF; 0.75 * 4095 = 3071.25 -> 3071 = 0xBFF; 0 -> "000".
  EXPECT_EQ(e->encode(0, c), "FFF,BFF,000\r\n");
  const auto e16 = template_encoder("<Axis1a>", 16, "hex", report_gantry());
  EXPECT_EQ(e16->encode(0, c), "FFFF");
  const auto e9 =
      template_encoder("<Axis2a>", 9, "hex", report_gantry());  // 511 levels: 255 = 0x0FF
  EXPECT_EQ(e9->encode(0, c), "0FF");
}

TEST(TemplateEncoder, HexapodLegsMapTheirStroke) {
  const Machine m = hexapod_generic();
  const double lo = m.hexapod.leg_min, hi = m.hexapod.leg_max;
  Vector6d a;
  a << lo, hi, lo + 0.25 * (hi - lo), lo - 1.0, hi + 1.0, lo + 0.5 * (hi - lo);
  const auto e =
      template_encoder("<Axis1a><Axis2a><Axis3a><Axis4a><Axis5a><Axis6a>", 16, "binary", m);
  // 0, 65535, 0.25 * 65535 = 16383.75 -> 16384 = 0x4000, clamped 0 and 65535, the middle
  // (within rounding of the stroke's ends, u = 32767.5 +- 1e-11) 0x7FFF or 0x8000.
  const std::string s = e->encode(0, command_with_actuators(a));
  ASSERT_EQ(s.size(), 12U);
  EXPECT_BYTES(s.substr(0, 10),
               bytes({0x00, 0x00, 0xff, 0xff, 0x40, 0x00, 0x00, 0x00, 0xff, 0xff}));
  EXPECT_TRUE(s.substr(10) == bytes({0x7f, 0xff}) || s.substr(10) == bytes({0x80, 0x00})) << hex(s);
}

TEST(TemplateEncoder, PoseAxesUseTheMachineOrTheGivenRanges) {
  const Machine m = hexapod_generic();
  PlatformCommand c;
  c.head.attitude = GimbalAngles<double>::from_vector(
      Vector3d(0.5 * m.hexapod.angle_max, 0.0, -m.hexapod.angle_max));
  c.head.position << 0.0, 0.0,
      -0.25 * (m.hexapod.leg_max - m.hexapod.leg_min);  // half of the half stroke, up
  const auto e = template_encoder("<Roll>,<Pitch>,<Yaw>,<Heave>", 8, "decimal", m);
  // Roll u = 0.75 * 255 = 191.25 -> 191; pitch the middle 127; yaw the low end 0;
  // heave up positive (the height −z): u = 0.75 * 255 -> 191.
  EXPECT_EQ(e->encode(0, c), "191,127,0,191");
  c.head.position.z() = -c.head.position.z();  // as far down: u = 0.25 * 255 = 63.75 -> 64
  EXPECT_EQ(e->encode(0, c), "191,127,0,64");
  PlatformOutput o;
  o.format = "template";
  o.templ = "<Surge>";
  o.bits = 8;
  o.encoding = "decimal";
  o.pose_range = std::array<double, 6>{2.0, 1, 1, 1, 1, 1};
  c.head.position << 1.0, 0.0, 0.0;  // of ±2 ft: u = 0.75
  EXPECT_EQ(live::make_encoder(o, m)->encode(0, c), "191");
}

TEST(TemplateEncoder, StartAndStopAreDecodedOnce) {
  PlatformOutput o;
  o.format = "template";
  o.templ = "<Axis1a>";
  o.start = "<249><249>\\x06\\x00\\x00\\x00\\n\\r";
  o.stop = "END\\r\\n";
  const auto e = live::make_encoder(o, report_gantry());
  EXPECT_BYTES(e->start(), bytes({0xf9, 0xf9, 0x06, 0x00, 0x00, 0x00, 0x0a, 0x0d}));
  EXPECT_EQ(e->stop(), "END\r\n");
}

TEST(TemplateEncoder, CsvAndBinaryAreTheBridgesOwnPackets) {
  PlatformCommand c;
  c.actuators << 1, 2, 3, 4, 5, 6;
  c.t = 0.5;
  PlatformOutput o;
  EXPECT_EQ(live::make_encoder(o, report_gantry())->encode(3, c),
            live::encode(live::PlatformFormat::kCsv, 3, c));
  o.format = "binary";
  EXPECT_EQ(live::make_encoder(o, report_gantry())->encode(3, c),
            live::encode(live::PlatformFormat::kBinary, 3, c));
}

// --- Motion4Sim --------------------------------------------------------------------------

// docs.motion4sim.com, "Direct Motion Mode": start bytes <255><255>, 24 bits (3 bytes) per
// actuator for up to 8, stop bytes <10><13>, always 28 bytes; 0x000000 the lowest position,
// 0x7FFFFF the middle, 0xFFFFFF the highest.  Its "Flypt Mover" page gives the 6-DOF string
// "<255><255><Axis1a><Axis2a><Axis3a><Axis4a><Axis5a><Axis6a>000000<10><13>", and FlyPT
// Mover writes a binary value most significant byte first ("The binary output string":
// <<1234> is the bytes 4 and 210).
TEST(Motion4sim, DirectModeFrameAsDocumented) {
  const Machine m = report_gantry();
  PlatformOutput o;
  o.format = "motion4sim";
  const auto e = live::make_encoder(o, m);
  Vector6d a;  // z −10 ft: the top of the stroke (up positive)
  a << -10.0, 0.0, -10.0, -m.gantry.axes[3].position, 0.0, m.gantry.axes[5].position;
  const std::string frame = e->encode(0, command_with_actuators(a));
  EXPECT_EQ(frame.size(), 28U);
  EXPECT_BYTES(frame, bytes({0xff, 0xff,                                            //
                             0x00, 0x00, 0x00, 0x7f, 0xff, 0xff, 0xff, 0xff, 0xff,  //
                             0x00, 0x00, 0x00, 0x7f, 0xff, 0xff, 0xff, 0xff, 0xff,  //
                             '0',  '0',  '0',  '0',  '0',  '0',                     //
                             0x0a, 0x0d}));
}

// Up positive: a gantry's z (down in the project's axes) counts its height, −z; the
// bridge's own packets keep z.
TEST(Motion4sim, GantryHeightCountsUp) {
  const Machine m = report_gantry();
  PlatformOutput o;
  o.format = "motion4sim";
  const auto e = live::make_encoder(o, m);
  Vector6d up = Vector6d::Zero(), down = Vector6d::Zero();
  up[2] = -m.gantry.axes[2].position;
  down[2] = m.gantry.axes[2].position;
  EXPECT_BYTES(e->encode(0, command_with_actuators(up)).substr(8, 3), bytes({0xff, 0xff, 0xff}));
  EXPECT_BYTES(e->encode(0, command_with_actuators(down)).substr(8, 3), bytes({0, 0, 0}));
  o.format = "csv";
  EXPECT_EQ(live::make_encoder(o, m)->encode(0, command_with_actuators(up)),
            live::encode(live::PlatformFormat::kCsv, 0, command_with_actuators(up)));
}

TEST(Motion4sim, HexapodLegsEndsAreLowestAndHighest) {
  const Machine m = hexapod_generic();
  PlatformOutput o;
  o.format = "motion4sim";
  Vector6d a = Vector6d::Constant(m.hexapod.leg_min);
  a[5] = m.hexapod.leg_max;
  const std::string frame = live::make_encoder(o, m)->encode(0, command_with_actuators(a));
  ASSERT_EQ(frame.size(), 28U);
  EXPECT_EQ(frame.substr(2, 15), std::string(15, '\0'));
  EXPECT_BYTES(frame.substr(17, 3), bytes({0xff, 0xff, 0xff}));
}

// --- Pololu Maestro ----------------------------------------------------------------------

// Pololu Maestro Servo Controller User's Guide, Section 5.e "Serial Servo Commands"
// (https://www.pololu.com/docs/0J40/5.e): channel 2 to 1500 us (6000 quarter-us) is
// 0x84, 0x02, 0x70, 0x2E.  Section 5.c "Command Protocols": servo 0 to 1500 us is
// 0x84, 0x00, 0x70, 0x2E, and a Pololu-protocol packet is "0xAA, device number byte,
// command byte with MSB cleared, any necessary data bytes" (5.e: "0xAA, device number,
// 0x04, channel number, target low bits, target high bits").
TEST(Maestro, SetTargetAsDocumented) {
  EXPECT_BYTES(live::maestro_set_target(2, 6000), bytes({0x84, 0x02, 0x70, 0x2E}));
  EXPECT_BYTES(live::maestro_set_target(0, 6000), bytes({0x84, 0x00, 0x70, 0x2E}));
  EXPECT_BYTES(live::maestro_set_target(0, 6000, 12), bytes({0xAA, 0x0C, 0x04, 0x00, 0x70, 0x2E}));
  EXPECT_THROW((void)live::maestro_set_target(0, 16384), std::invalid_argument);
}

// 5.e "Set Multiple Targets": channel 3 to 0 and channel 4 to 6000 is
// 0x9F, 0x02, 0x03, 0x00, 0x00, 0x70, 0x2E.
TEST(Maestro, SetMultipleTargetsAsDocumented) {
  EXPECT_BYTES(live::maestro_set_multiple_targets(3, {0, 6000}),
               bytes({0x9F, 0x02, 0x03, 0x00, 0x00, 0x70, 0x2E}));
  EXPECT_BYTES(live::maestro_set_multiple_targets(3, {0, 6000}, 12),
               bytes({0xAA, 0x0C, 0x1F, 0x02, 0x03, 0x00, 0x00, 0x70, 0x2E}));
}

TEST(Maestro, EncoderMapsTheStrokeOnThePulseWidths) {
  PlatformOutput o;
  o.format = "maestro";
  o.maestro_channel = 2;
  o.maestro_min_us = 1000;
  o.maestro_max_us = 2000;
  const Machine m = report_gantry();
  Vector6d a;  // z −10 ft: the top (up positive)
  a << 0.0, -10.0, -10.0, 0.5 * m.gantry.axes[3].position, -m.gantry.axes[4].position, 0.0;
  const std::string s = live::make_encoder(o, m)->encode(0, command_with_actuators(a));
  // The middle of the stroke is 1500 us: the guide's example, byte for byte.
  EXPECT_BYTES(s.substr(0, 4), bytes({0x84, 0x02, 0x70, 0x2E}));
  // 1000 us, 2000 us, 1750 us (u = 0.75 of 4000 quarter-us), 1000 us, 1500 us.
  EXPECT_BYTES(s.substr(4), documented_set_target(3, 4000) + documented_set_target(4, 8000) +
                                documented_set_target(5, 7000) + documented_set_target(6, 4000) +
                                documented_set_target(7, 6000));
  o.maestro_multiple = true;
  o.maestro_device = 12;
  const std::string multi = live::make_encoder(o, m)->encode(0, command_with_actuators(a));
  EXPECT_BYTES(multi,
               bytes({0xAA, 0x0C, 0x1F, 0x06, 0x02, 0x70, 0x2E, 4000 & 0x7F, 4000 >> 7, 8000 & 0x7F,
                      8000 >> 7, 7000 & 0x7F, 7000 >> 7, 4000 & 0x7F, 4000 >> 7, 0x70, 0x2E}));
}

// A rig of fewer actuators drives only its own channels: the 3-actuator seat's Set Targets on
// channels 0-2 and none beyond (a channel it lacks may drive another servo); the turntable's
// one on channel 5, its yaw slot; Set Multiple Targets over the run up to the last actuator,
// a slot the rig lacks at the stroke's middle (1500 us).
TEST(Maestro, OnlyTheRigsOwnActuators) {
  PlatformOutput o;
  o.format = "maestro";
  const Machine seat = seat_3dof_diy();
  Vector6d a = Vector6d::Zero();
  a.head<3>() << seat.seat.actuator_min, seat.seat.actuator_max,
      0.5 * (seat.seat.actuator_min + seat.seat.actuator_max);
  EXPECT_BYTES(live::make_encoder(o, seat)->encode(0, command_with_actuators(a)),
               documented_set_target(0, 4000) + documented_set_target(1, 8000) +
                   documented_set_target(2, 6000));
  const Machine yaw = yaw_turntable();
  Vector6d b = Vector6d::Zero();
  b[5] = M_PI / 2;  // a quarter turn of the continuous axis's ±π: 1750 us
  EXPECT_BYTES(live::make_encoder(o, yaw)->encode(0, command_with_actuators(b)),
               documented_set_target(5, 7000));
  o.maestro_multiple = true;
  EXPECT_BYTES(live::make_encoder(o, yaw)->encode(0, command_with_actuators(b)),
               bytes({0x9F, 6, 0, 0x70, 0x2E, 0x70, 0x2E, 0x70, 0x2E, 0x70, 0x2E, 0x70, 0x2E,
                      7000 & 0x7F, 7000 >> 7}));
}

// The default range rests at 1500 us, where servos rest: a stroke's middle, on a hexapod's
// legs and a crank rig's cranks, is the guide's 1500-us target (6000 quarter-us), where the
// Maestro's own 992-2000 would give 1496.
TEST(Maestro, TheDefaultRangeIsCentredOn1500us) {
  PlatformOutput o;
  o.format = "maestro";
  EXPECT_EQ(o.maestro_min_us + o.maestro_max_us, 3000.0);
  for (const Machine& m : {hexapod_generic(), rotary_hexapod_diy()}) {
    const bool legs = m.kind == MachineKind::kHexapod;
    const double lo = legs ? m.hexapod.leg_min : m.rotary.crank_min;
    const double hi = legs ? m.hexapod.leg_max : m.rotary.crank_max;
    // u = 2000 of 4000 quarter-us, within rounding: no tie near it.
    const Vector6d mid = Vector6d::Constant(lo + 0.5 * (hi - lo));
    const std::string s = live::make_encoder(o, m)->encode(0, command_with_actuators(mid));
    EXPECT_BYTES(s.substr(0, 4), bytes({0x84, 0x00, 0x70, 0x2E})) << m.name;
  }
}

// --- sinks -------------------------------------------------------------------------------

// Every byte value, and the ones a terminal in cooked mode would act on: NUL, LF, CR
// (ONLCR, ICRNL), ^C (ISIG), ^D (EOF), ^Q ^S (IXON), ^Z, DEL, 0xFF (ISTRIP, PARMRK).
std::string awkward_bytes() {
  std::string s = bytes({0x00, 0x0a, 0x0d, 0xff, 0x03, 0x04, 0x11, 0x13, 0x1a, 0x7f, 0x0d, 0x0a});
  for (int i = 0; i < 256; ++i) s += static_cast<char>(i);
  return s;
}

TEST(UdpSink, SendsTheBytesAsOneDatagram) {
  const int rx = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(rx, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(rx, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  socklen_t len = sizeof a;
  ASSERT_EQ(::getsockname(rx, reinterpret_cast<sockaddr*>(&a), &len), 0);
  live::UdpSink sink("127.0.0.1:" + std::to_string(ntohs(a.sin_port)));
  const std::string sent = awkward_bytes();
  sink.send(sent);
  pollfd p{rx, POLLIN, 0};
  ASSERT_EQ(::poll(&p, 1, 2000), 1);
  std::string got(4096, '\0');
  const ssize_t n = ::recv(rx, got.data(), got.size(), 0);
  ASSERT_GT(n, 0);
  got.resize(static_cast<std::size_t>(n));
  EXPECT_BYTES(got, sent);
  EXPECT_EQ(sink.failed(), 0U);
  ::close(rx);
  EXPECT_THROW(live::UdpSink("127.0.0.1"), std::runtime_error);
}

// A pseudo-terminal pair: the slave plays the serial port, the master the controller.
struct Pty {
  int master = -1;
  std::string slave;
  Pty() {
    master = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) return;
    slave = ::ptsname(master);
  }
  ~Pty() {
    if (master >= 0) ::close(master);
  }
  // What the master reads within `ms` of quiet, up to `want` bytes.
  [[nodiscard]] std::string read(std::size_t want, int ms = 2000) const {
    std::string out;
    char buf[1024];
    while (out.size() < want) {
      pollfd p{master, POLLIN, 0};
      if (::poll(&p, 1, ms) != 1) break;
      const ssize_t n = ::read(master, buf, sizeof buf);
      if (n <= 0) break;
      out.append(buf, static_cast<std::size_t>(n));
    }
    return out;
  }
};

// The premise: a terminal left in its default (cooked) mode mangles the bytes, so the
// test below can tell raw mode from it.
TEST(SerialSink, ACookedTerminalWouldMangleTheBytes) {
  Pty pty;
  ASSERT_FALSE(pty.slave.empty());
  const int fd = ::open(pty.slave.c_str(), O_RDWR | O_NOCTTY);
  ASSERT_GE(fd, 0);
  termios tio{};
  ASSERT_EQ(::tcgetattr(fd, &tio), 0);
  ASSERT_TRUE(tio.c_oflag & OPOST) << "the pty starts cooked on this system";
  ASSERT_EQ(::write(fd, "\n", 1), 1);
  EXPECT_BYTES(pty.read(2), bytes({0x0d, 0x0a}));
  ::close(fd);
}

TEST(SerialSink, EveryByteArrivesAsSent) {
  Pty pty;
  ASSERT_FALSE(pty.slave.empty());
  live::SerialSink sink(pty.slave, 115200);
  const std::string sent = awkward_bytes();
  sink.send(sent);
  sink.send(sent);
  EXPECT_BYTES(pty.read(2 * sent.size()), sent + sent);
}

// A controller that stops reading: the port's buffer fills and a write waits no longer
// than its deadline, then says so (the bridge parks), where it used to block the tick.
TEST(SerialSink, AStuckLineMissesItsDeadlineInsteadOfBlocking) {
  Pty pty;
  ASSERT_FALSE(pty.slave.empty());
  live::SerialSink sink(pty.slave, 115200, 0.05);
  const std::string packet(4096, 'x');
  bool missed = false;
  double longest = 0;
  for (int k = 0; k < 1000 && !missed; ++k) {  // a pty buffers some kB: it fills soon
    const auto t0 = std::chrono::steady_clock::now();
    missed = !sink.send(packet);
    longest = std::max(
        longest, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  EXPECT_TRUE(missed) << "the master never read, yet every write went through";
  EXPECT_LT(longest, 0.5) << "a write blocked far past its 0.05-s deadline";
  (void)pty.read(1 << 20, 50);  // the controller reads again: the line takes packets
  EXPECT_TRUE(sink.send("y"));
}

TEST(SerialSink, TheTerminalIsRaw8N1AtTheBaud) {
  Pty pty;
  ASSERT_FALSE(pty.slave.empty());
  live::SerialSink sink(pty.slave, 57600);
  const int fd = ::open(pty.slave.c_str(), O_RDONLY | O_NOCTTY);  // the same terminal's settings
  ASSERT_GE(fd, 0);
  termios tio{};
  ASSERT_EQ(::tcgetattr(fd, &tio), 0);
  ::close(fd);
  EXPECT_EQ(tio.c_lflag & (ICANON | ECHO | ECHONL | ISIG | IEXTEN), 0U);
  EXPECT_EQ(tio.c_oflag & OPOST, 0U);
  EXPECT_EQ(tio.c_iflag & (ICRNL | INLCR | IGNCR | ISTRIP | IXON | IXOFF | PARMRK | BRKINT), 0U);
  EXPECT_EQ(tio.c_cflag & CSIZE, static_cast<tcflag_t>(CS8));
  EXPECT_EQ(tio.c_cflag & (PARENB | CSTOPB | CRTSCTS), 0U);
  EXPECT_NE(tio.c_cflag & CLOCAL, 0U);
  EXPECT_EQ(::cfgetospeed(&tio), static_cast<speed_t>(B57600));
  EXPECT_EQ(::cfgetispeed(&tio), static_cast<speed_t>(B57600));
}

TEST(SerialSink, ANonStandardRateMotion4simUses) {
  Pty pty;
  ASSERT_FALSE(pty.slave.empty());
  PlatformOutput o;
  o.format = "motion4sim";
  o.serial = pty.slave;
  o.baud = 250000;
  const auto encoder = live::make_encoder(o, report_gantry());
  const auto sink = live::make_sink(o, "unused:0");
  const std::string frame = encoder->encode(0, command_with_actuators(Vector6d::Zero()));
  sink->send(frame);
  EXPECT_BYTES(pty.read(frame.size()), frame);
}

// The open delay: nothing reaches the controller before it (the start string waits for a
// board reset by the open); DTR and RTS set on a port without modem lines (a pty) are
// refused, naming the line, the device and the reason.
TEST(SerialSink, WaitsTheOpenDelayAndSetsTheModemLinesOrSaysWhyNot) {
  Pty pty;
  ASSERT_FALSE(pty.slave.empty());
  live::SerialOpening opening;
  opening.delay = 0.3;
  const auto t0 = std::chrono::steady_clock::now();
  live::SerialSink sink(pty.slave, 115200, 0.1, opening);
  EXPECT_GE(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.3);
  EXPECT_TRUE(sink.send("start"));
  EXPECT_EQ(pty.read(5), "start");
  for (const char* line : {"dtr", "rts"}) {
    live::SerialOpening lines;
    (std::string(line) == "dtr" ? lines.dtr : lines.rts) = "off";
    std::string m;
    try {
      live::SerialSink s(pty.slave, 115200, 0.1, lines);
    } catch (const std::runtime_error& e) {
      m = e.what();
    }
    const std::string name = std::string(line) == "dtr" ? "DTR off" : "RTS off";
    EXPECT_NE(m.find(pty.slave), std::string::npos) << m;
    EXPECT_NE(m.find(name), std::string::npos) << m;
    EXPECT_NE(m.find(std::strerror(ENOTTY)), std::string::npos) << m;
  }
}

TEST(SerialSink, ErrorsNameTheDeviceAndTheReason) {
  auto message = [](const std::string& device) -> std::string {
    try {
      live::SerialSink s(device, 115200);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "(no std::runtime_error thrown)";
  };
  const std::string missing = message("/nonexistent/washout-tty");
  EXPECT_NE(missing.find("/nonexistent/washout-tty"), std::string::npos) << missing;
  EXPECT_NE(missing.find(std::strerror(ENOENT)), std::string::npos) << missing;
  const std::string not_a_tty = message("/dev/null");
  EXPECT_NE(not_a_tty.find("/dev/null"), std::string::npos) << not_a_tty;
  EXPECT_NE(not_a_tty.find(std::strerror(ENOTTY)), std::string::npos) << not_a_tty;
  EXPECT_NE(invalid_argument_message([] { live::SerialSink s("/dev/null", 0); }).find("baud 0"),
            std::string::npos);
}

}  // namespace
}  // namespace washout
