// Tests of sincos.hpp against glibc's sin and cos (an independent implementation): the
// largest difference in ulp over a million random angles, at and next to the multiples of
// π/2 where the reduction cancels, symmetry, and the fall-back beyond the range.

#include "washout/sincos.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "washout/frames.hpp"

namespace washout {
namespace {

// |a − b| in units of the last place of b (the spacing of doubles at |b|; at b = 0, the
// smallest normal's).
double ulps(double a, double b) {
  const double m = std::max(std::fabs(b), std::numeric_limits<double>::min());
  const double spacing = std::nextafter(m, std::numeric_limits<double>::infinity()) - m;
  return std::fabs(a - b) / spacing;
}

// The largest difference from libm over the six angles x, for sine and cosine.
double worst_ulps(const std::array<double, 6>& x) {
  std::array<double, 6> s{}, c{};
  sincos(x, s, c);
  double worst = 0;
  for (std::size_t i = 0; i < 6; ++i) {
    worst = std::max({worst, ulps(s[i], std::sin(x[i])), ulps(c[i], std::cos(x[i]))});
  }
  return worst;
}

TEST(Sincos, WithinTwoUlpOfLibmOnAMillionAngles) {
  std::mt19937_64 rng(11);
  for (const double range : {M_PI / 4, 4 * M_PI, 1000.0, kReducedRange}) {
    std::uniform_real_distribution<double> u(-range, range);
    double worst = 0;
    for (int k = 0; k < 1000000 / 6; ++k) {
      std::array<double, 6> x{};
      for (double& v : x) v = u(rng);
      worst = std::max(worst, worst_ulps(x));
    }
    EXPECT_LE(worst, 2.0) << "range ±" << range;
  }
}

// Next to k·π/2 the reduced angle is tiny and all of its bits come from the three-part
// π/2: the sine (or cosine) there is relative to a value near 0.
TEST(Sincos, WithinTwoUlpNextToTheMultiplesOfHalfPi) {
  double worst = 0;
  for (long k = -(1L << 19); k <= (1L << 19); k += 997) {
    const double m = static_cast<double>(k) * M_PI_2;
    std::array<double, 6> x{m,
                            std::nextafter(m, 1e9),
                            std::nextafter(m, -1e9),
                            m + 1e-9,
                            m - 1e-7,
                            std::nextafter(std::nextafter(m, 1e9), 1e9)};
    for (double& v : x) v = std::clamp(v, -kReducedRange, kReducedRange);
    worst = std::max(worst, worst_ulps(x));
  }
  EXPECT_LE(worst, 2.0);
}

TEST(Sincos, IsOddAndEvenExactly) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(0, 50);
  for (int k = 0; k < 10000; ++k) {
    const double a = u(rng), b = u(rng), c = u(rng);
    std::array<double, 6> x{a, b, c, -a, -b, -c}, s{}, co{};
    sincos(x, s, co);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(s[i], -s[i + 3]);
      EXPECT_EQ(co[i], co[i + 3]);
    }
  }
}

TEST(Sincos, ExactAtZeroAndLibmBeyondTheRange) {
  std::array<double, 6> x{0.0, -0.0, 1e7, -3e12, 0.5, 1e300}, s{}, c{};
  sincos(x, s, c);
  EXPECT_EQ(s[0], 0.0);
  EXPECT_EQ(c[0], 1.0);
  EXPECT_TRUE(std::signbit(s[1]));
  for (std::size_t i = 2; i < 6; ++i) {
    EXPECT_EQ(s[i], std::sin(x[i]));  // a lane out of range sends all six to libm
    EXPECT_EQ(c[i], std::cos(x[i]));
  }
  x[5] = std::numeric_limits<double>::quiet_NaN();
  sincos(x, s, c);
  EXPECT_TRUE(std::isnan(s[5]) && std::isnan(c[5]));
}

// The pair the corrected step uses gives the same matrices as AngleTrig through libm.
TEST(Sincos, AngleTrigPairMatchesLibm) {
  const ConventionalAnglesd a{0.3, -1.2, 2.9};
  const GimbalAnglesd b{-0.05, 0.4, 1.5};
  const auto [ta, tb] = angle_trig<double>(a, b);
  EXPECT_LE((C_body_inertial_conventional(ta) - C_body_inertial(a)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LE((C_body_inertial(tb) - C_body_inertial(b)).cwiseAbs().maxCoeff(), 1e-15);
}

}  // namespace
}  // namespace washout
