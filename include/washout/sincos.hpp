#pragma once
/// @file sincos.hpp
/// Sines and cosines of several angles at once, for the corrected step's six (the
/// aircraft's three and the cab's three): one straight-line evaluation that the
/// compiler turns into SIMD instructions (SSE2 on any x86-64: two lanes), where libm
/// makes six calls that cannot be vectorised.
///
/// Method (the classic one of fdlibm's e_rem_pio2.c, k_sin.c and k_cos.c, whose constants
/// are used; written branch-free):
/// - reduction: n = nearest integer to x·2/π, r = x − n·π/2 with π/2 in three parts of
///   33 bits each and a tail (Cody–Waite), so that n·(each part) is exact for |n| < 2²⁰
///   and r keeps its relative accuracy next to the multiples of π/2;
/// - on |r| ≤ π/4, sin r and cos r from fdlibm's minimax polynomials (degree 13 and 14,
///   error below 2⁻⁵⁸ on the interval);
/// - the quadrant n mod 4 swaps the pair and sets the signs.
/// Accuracy: within 2 ulp of glibc's sin and cos for |x| ≤ kReducedRange (checked on a
/// million points and at the multiples of π/2 by tests/sincos_test.cpp); any lane
/// beyond that range, and any non-finite one, is evaluated by libm instead.

#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

namespace washout {

/// The largest |x| (rad) the vector path reduces itself: 2¹⁹·π/2 rad.
inline constexpr double kReducedRange = 823549.6;

namespace detail {
// Two doubles and two 64-bit integers in one SSE2 register (GCC's and clang's vector
// extensions: no intrinsics, so the same source builds on any target).
using Double2 = double __attribute__((vector_size(16)));
using Bits2 = std::uint64_t __attribute__((vector_size(16)));

// One packet of doubles (Double2, or a batch's wider Lanes vector) and its 64-bit lanes.
template <class Double, class Bits>
inline void sincos_packet(const Double& x, Double& s, Double& c) {
  constexpr double two_over_pi = 6.36619772367581382433e-01;
  constexpr double pio2_1 = 1.57079632673412561417e+00;   // first 33 bits of π/2
  constexpr double pio2_2 = 6.07710050630396597660e-11;   // next 33 bits
  constexpr double pio2_3 = 2.02226624871116645580e-21;   // next 33 bits
  constexpr double pio2_3t = 8.47842766036889956997e-32;  // π/2 − the three parts
  constexpr double shifter = 6755399441055744.0;  // 1.5·2⁵²: adding it rounds to an integer
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const Double t = x * two_over_pi + shifter;
  const Double n = t - shifter;
  // n mod 4 in the low bits of t (the shifter keeps t positive and its ulp 1).
  const Bits q = reinterpret_cast<Bits>(t);
  const Double r = (((x - n * pio2_1) - n * pio2_2) - n * pio2_3) - n * pio2_3t;
  // The polynomials in z = r² by Estrin's scheme (pairs, then z², z⁴): half the chain
  // of dependent operations of Horner's, which is what a step waits for.
  const Double z = r * r;
  const Double z2 = z * z;
  const Double z4 = z2 * z2;
  const Double sin_poly = (S1 + z * S2) + z2 * (S3 + z * S4) + z4 * (S5 + z * S6);
  const Double cos_poly = (C1 + z * C2) + z2 * (C3 + z * C4) + z4 * (C5 + z * C6);
  const Double sin_r = r + (r * z) * sin_poly;
  const Double cos_r = (1.0 - 0.5 * z) + z2 * cos_poly;
  // Quadrant q: (sin, cos) = (s, c), (c, −s), (−s, −c), (−c, s).
  const Bits swap = -(q & 1U);  // all ones where q is odd
  const Bits sb = reinterpret_cast<Bits>(sin_r), cb = reinterpret_cast<Bits>(cos_r);
  s = reinterpret_cast<Double>(((cb & swap) | (sb & ~swap)) ^ ((q & 2U) << 62));
  c = reinterpret_cast<Double>(((sb & swap) | (cb & ~swap)) ^ (((q + 1U) & 2U) << 62));
}
inline void sincos2(Double2 x, Double2& s, Double2& c) {
  sincos_packet<Double2, Bits2>(x, s, c);
}
}  // namespace detail

/// s[i] = sin x[i], c[i] = cos x[i] for i < N.
template <std::size_t N>
void sincos(const std::array<double, N>& x, std::array<double, N>& s, std::array<double, N>& c) {
  constexpr std::size_t kPackets = (N + 1) / 2;
  detail::Double2 in[kPackets], si[kPackets], ci[kPackets];
  detail::Bits2 outside = {0, 0};
  for (std::size_t k = 0; k < kPackets; ++k) {
    in[k] = detail::Double2{x[2 * k], 2 * k + 1 < N ? x[2 * k + 1] : 0.0};
    // All ones in a lane that is beyond the range or not a number (the comparison fails).
    const detail::Double2 magnitude =
        reinterpret_cast<detail::Double2>(reinterpret_cast<detail::Bits2>(in[k]) & ~(1ULL << 63));
    outside |= reinterpret_cast<detail::Bits2>(~(magnitude <= kReducedRange));
  }
#ifdef __FAST_MATH__
  // -ffast-math lets the compiler fold the rounding by the shifter away: libm instead.
  outside[0] = 1;
#endif
  if ((outside[0] | outside[1]) != 0) {
    for (std::size_t i = 0; i < N; ++i) {
      s[i] = std::sin(x[i]);
      c[i] = std::cos(x[i]);
    }
    return;
  }
  for (std::size_t k = 0; k < kPackets; ++k) detail::sincos2(in[k], si[k], ci[k]);
  for (std::size_t i = 0; i < N; ++i) {
    s[i] = si[i / 2][i % 2];
    c[i] = ci[i / 2][i % 2];
  }
}

/// sin x and cos x of one angle: the vector path for double, the C++ library's otherwise.
template <class Scalar>
[[nodiscard]] std::pair<Scalar, Scalar> sin_cos(Scalar x) {
  if constexpr (std::is_same_v<Scalar, double>) {
    std::array<double, 1> s{}, c{};
    sincos(std::array<double, 1>{x}, s, c);
    return {s[0], c[0]};
  } else {
    return {std::sin(x), std::cos(x)};
  }
}

/// x − 2π·n for the integer n nearest x/2π: the angle in [−π, π].  The same as std::remainder(x,
/// 2π) within an ulp of 2π·n, without its libm call, for |x| < 2³⁰ rad; beyond, std::remainder.
template <class Scalar>
[[nodiscard]] Scalar wrapped_angle(Scalar x) {
  constexpr Scalar two_pi = Scalar(2 * M_PI);
#ifndef __FAST_MATH__  // where the rounding by the shifter holds (see sincos)
  if constexpr (std::is_same_v<Scalar, double>) {
    constexpr double shifter = 6755399441055744.0;  // 1.5·2⁵²
    if (std::fabs(x) < 1073741824.0) {
      const double n = (x * (1 / (2 * M_PI)) + shifter) - shifter;
      return x - n * two_pi;
    }
  }
#endif
  return std::remainder(x, two_pi);
}

}  // namespace washout
