#pragma once
/// @file lanes.hpp
/// `Lanes<N>`: N doubles that the washout law treats as one scalar, so that N independent
/// filters (a batch: batch.hpp) step together with the law written once.  Each operation
/// acts lane by lane with the same IEEE arithmetic as a double (so lane i of a batch is, to
/// the bit, the scalar filter of lane i); GCC's and clang's vector extensions turn it into
/// SIMD instructions (SSE2 on any x86-64: two lanes per instruction, N/2 independent
/// instructions per operation that the processor overlaps).
///
/// A comparison gives a `LaneMask<N>`; where the scalar law branches on its data, the
/// generic law selects with `where(mask, a, b)` (for double, `c ? a : b`), and where it
/// branches on a parameter, on `all_lanes`/`any_lane` of it (a batch's lanes share which
/// terms of the law are on: BatchStepper checks).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "washout/sincos.hpp"

#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace washout {

namespace detail {
// GCC does not take a dependent vector_size, hence one specialisation per width.
template <int N>
struct LaneVectors;
template <>
struct LaneVectors<2> {
  using Double = double __attribute__((vector_size(16)));
  using Bits = std::uint64_t __attribute__((vector_size(16)));
};
template <>
struct LaneVectors<4> {
  using Double = double __attribute__((vector_size(32)));
  using Bits = std::uint64_t __attribute__((vector_size(32)));
};
template <>
struct LaneVectors<8> {
  using Double = double __attribute__((vector_size(64)));
  using Bits = std::uint64_t __attribute__((vector_size(64)));
};
}  // namespace detail

/// Per lane true (all bits set) or false (all clear).
template <int N>
struct LaneMask {
  using Bits = typename detail::LaneVectors<N>::Bits;
  Bits bits;
  friend LaneMask operator&&(const LaneMask& a, const LaneMask& b) { return {a.bits & b.bits}; }
  friend LaneMask operator||(const LaneMask& a, const LaneMask& b) { return {a.bits | b.bits}; }
  friend LaneMask operator!(const LaneMask& a) { return {~a.bits}; }
  [[nodiscard]] bool operator[](std::size_t i) const { return bits[i] != 0; }
  void set(std::size_t i, bool on) { bits[i] = on ? ~std::uint64_t{0} : 0; }
  [[nodiscard]] static LaneMask none() { return {Bits{}}; }
  [[nodiscard]] static LaneMask all() { return {~Bits{}}; }
};

/// N doubles, one per independent filter.
template <int N>
struct Lanes {
  static_assert(N == 2 || N == 4 || N == 8, "2, 4 or 8 lanes");
  using Double = typename detail::LaneVectors<N>::Double;
  using Bits = typename detail::LaneVectors<N>::Bits;
  using Mask = LaneMask<N>;
  static constexpr int kLanes = N;

  Double v;

  Lanes() = default;
  /// Every lane x: a literal or a constant of the law.
  Lanes(double x) : v(Double{} + x) {}  // NOLINT(google-explicit-constructor)
  [[nodiscard]] static Lanes of(const Double& x) {
    Lanes r;
    r.v = x;
    return r;
  }
  [[nodiscard]] double operator[](std::size_t i) const { return v[i]; }
  void set(std::size_t i, double x) { v[i] = x; }

  friend Lanes operator+(const Lanes& a, const Lanes& b) { return of(a.v + b.v); }
  friend Lanes operator-(const Lanes& a, const Lanes& b) { return of(a.v - b.v); }
  friend Lanes operator*(const Lanes& a, const Lanes& b) { return of(a.v * b.v); }
  friend Lanes operator/(const Lanes& a, const Lanes& b) { return of(a.v / b.v); }
  friend Lanes operator-(const Lanes& a) { return of(-a.v); }
  Lanes& operator+=(const Lanes& b) { return v += b.v, *this; }
  Lanes& operator-=(const Lanes& b) { return v -= b.v, *this; }
  Lanes& operator*=(const Lanes& b) { return v *= b.v, *this; }
  Lanes& operator/=(const Lanes& b) { return v /= b.v, *this; }

  friend Mask operator<(const Lanes& a, const Lanes& b) { return {Bits(a.v < b.v)}; }
  friend Mask operator>(const Lanes& a, const Lanes& b) { return {Bits(a.v > b.v)}; }
  friend Mask operator<=(const Lanes& a, const Lanes& b) { return {Bits(a.v <= b.v)}; }
  friend Mask operator>=(const Lanes& a, const Lanes& b) { return {Bits(a.v >= b.v)}; }
  friend Mask operator==(const Lanes& a, const Lanes& b) { return {Bits(a.v == b.v)}; }
  friend Mask operator!=(const Lanes& a, const Lanes& b) { return {Bits(a.v != b.v)}; }

  /// Lane by lane m ? a : b.
  friend Lanes where(const Mask& m, const Lanes& a, const Lanes& b) {
    return of(Double((m.bits & Bits(a.v)) | (~m.bits & Bits(b.v))));
  }
  // std::max's and std::min's semantics lane by lane (b < a ? … : the first when unordered).
  friend Lanes max(const Lanes& a, const Lanes& b) { return where(a < b, b, a); }
  friend Lanes min(const Lanes& a, const Lanes& b) { return where(b < a, b, a); }
  friend Lanes abs(const Lanes& a) { return of(Double(Bits(a.v) & ~(Bits{} + (1ULL << 63)))); }
  friend Lanes sqrt(const Lanes& a) {
    Lanes r;
#ifdef __SSE2__
    // Two lanes per instruction (a loop of std::sqrt keeps its errno branch per lane).
    for (int i = 0; i < N; i += 2) {
      const __m128d x = _mm_set_pd(a.v[i + 1], a.v[i]);
      const __m128d y = _mm_sqrt_pd(x);
      r.v[i] = _mm_cvtsd_f64(y);
      r.v[i + 1] = _mm_cvtsd_f64(_mm_unpackhi_pd(y, y));
    }
#else
    for (int i = 0; i < N; ++i) r.v[i] = std::sqrt(a.v[i]);
#endif
    return r;
  }
  // The rest of libm lane by lane (initialisation only: asin and atan2 of gimbal_from_dcm).
  friend Lanes asin(const Lanes& a) {
    Lanes r;
    for (int i = 0; i < N; ++i) r.v[i] = std::asin(a.v[i]);
    return r;
  }
  friend Lanes atan2(const Lanes& y, const Lanes& x) {
    Lanes r;
    for (int i = 0; i < N; ++i) r.v[i] = std::atan2(y.v[i], x.v[i]);
    return r;
  }
};

template <class T>
struct is_lanes : std::false_type {};
template <int N>
struct is_lanes<Lanes<N>> : std::true_type {};
template <class T>
inline constexpr bool is_lanes_v = is_lanes<T>::value;

// The same names for a plain scalar, so the law reads the same for both.
/// c ? a : b.
template <class T>
[[nodiscard]] T where(bool c, const T& a, const T& b) {
  return c ? a : b;
}
/// For a parameter's test: whether it holds in every lane (a bool as it is).
[[nodiscard]] inline bool all_lanes(bool c) {
  return c;
}
template <int N>
[[nodiscard]] bool all_lanes(const LaneMask<N>& m) {
  for (std::size_t i = 0; i < std::size_t{N}; ++i) {
    if (!m[i]) return false;
  }
  return true;
}
/// Whether it holds in any lane.
[[nodiscard]] inline bool any_lane(bool c) {
  return c;
}
template <int N>
[[nodiscard]] bool any_lane(const LaneMask<N>& m) {
  for (std::size_t i = 0; i < std::size_t{N}; ++i) {
    if (m[i]) return true;
  }
  return false;
}

namespace detail {
/// std::clamp(x, −1, 1), lane by lane for a batch.
template <class Scalar>
[[nodiscard]] Scalar clamp_unit(const Scalar& x) {
  if constexpr (is_lanes_v<Scalar>) {
    return where(x < Scalar(-1), Scalar(-1), where(Scalar(1) < x, Scalar(1), x));
  } else {
    return std::clamp(x, Scalar(-1), Scalar(1));
  }
}
}  // namespace detail

/// s = sin x, c = cos x lane by lane: sincos.hpp's evaluation on the whole packet, or libm
/// in every lane if one is beyond kReducedRange or not finite.
template <int N>
void sincos(const Lanes<N>& x, Lanes<N>& s, Lanes<N>& c) {
#ifndef __FAST_MATH__  // where the rounding by the shifter holds (sincos.hpp)
  if (all_lanes(abs(x) <= Lanes<N>(kReducedRange))) {
    detail::sincos_packet<typename Lanes<N>::Double, typename Lanes<N>::Bits>(x.v, s.v, c.v);
    return;
  }
#endif
  for (int i = 0; i < N; ++i) {
    s.v[i] = std::sin(x.v[i]);
    c.v[i] = std::cos(x.v[i]);
  }
}

/// sin_cos (sincos.hpp) lane by lane.
template <int N>
[[nodiscard]] std::pair<Lanes<N>, Lanes<N>> sin_cos(const Lanes<N>& x) {
  std::pair<Lanes<N>, Lanes<N>> r;
  sincos(x, r.first, r.second);
  return r;
}

/// wrapped_angle (sincos.hpp) lane by lane, with the same arithmetic.
template <int N>
[[nodiscard]] Lanes<N> wrapped_angle(const Lanes<N>& x) {
  Lanes<N> r;
  for (int i = 0; i < N; ++i) r.v[i] = wrapped_angle(x.v[i]);
  return r;
}

}  // namespace washout

namespace Eigen {
/// Lanes<N> as an Eigen scalar (matrices of it are N matrices of doubles, lane by lane).
template <int N>
struct NumTraits<washout::Lanes<N>> : GenericNumTraits<double> {
  using Real = washout::Lanes<N>;
  using NonInteger = washout::Lanes<N>;
  using Literal = double;
  using Nested = washout::Lanes<N>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 0,
    ReadCost = 1,
    AddCost = 1,
    MulCost = 1
  };
  static Real epsilon() { return Real(NumTraits<double>::epsilon()); }
  static Real dummy_precision() { return Real(NumTraits<double>::dummy_precision()); }
  static Real highest() { return Real(NumTraits<double>::highest()); }
  static Real lowest() { return Real(NumTraits<double>::lowest()); }
};
namespace internal {
// A fixed-size matrix of Lanes is not over-aligned for Eigen's packets (it uses none for a
// custom scalar): its array keeps the alignment of Lanes itself, which clang requires.
template <int N, int Size>
struct compute_default_alignment<washout::Lanes<N>, Size> {
  enum { value = 0 };
};
}  // namespace internal
}  // namespace Eigen
