#pragma once
/// @file heading.hpp
/// The heading reference: the stage between the host's conventions and the washout law
/// that decides which inertial frame the aircraft's motion is taken in
/// (docs/conventions.md, "Heading").
///
/// The frame is the host's rotated about z (down) by a reference heading ψ_ref:
/// the sample's heading becomes ψ* − ψ_ref (wrapped), its inertial acceleration's
/// components are rotated by −ψ_ref, and, when ψ_ref moves, its body rates lose the
/// frame's rate ψ̇_ref ẑ (in body axes ψ̇_ref·C(λ*)ẑ).  The rotating frame's own
/// accelerations (its centripetal and Coriolis terms on the cab's excursion) are
/// neglected: the cab moves feet while the aircraft moves miles.
/// - kNone: ψ_ref = 0, the host's axes.
/// - kInitial: ψ_ref = the heading at `initialize`, held.
/// - kWashout: ψ_ref follows the (unwrapped) heading ψ through (2ωs + ω²)/(s + ω)², ω =
///   `yaw_washout` rad/s, so that ψ − ψ_ref = s²/(s + ω)² ψ, a critically damped
///   second-order high-pass: in a steady turn it returns to zero (a first-order one would
///   settle at rate/ω, a plain second-order low-pass for ψ_ref at 2·rate/ω).  The pilot loses the
///   sustained yaw rate: a turn is felt as its onset, the yaw then washing out with time constant
///   1/ω.

#include <cmath>
#include <tuple>

#include "washout/frames.hpp"
#include "washout/parameters.hpp"
#include "washout/sample.hpp"

namespace washout {

template <class Scalar>
class HeadingFilter {
 public:
  using Sample = AircraftSample<Scalar>;

  HeadingFilter() = default;
  HeadingFilter(HeadingReference mode, Scalar yaw_washout, Scalar h)
      : mode_(mode), omega_(yaw_washout), h_(h) {}

  /// Starts at the sample: ψ_ref = ψ* (kInitial, kWashout) or 0, at rest.
  void initialize(const Sample& s) {
    heading_ = s.attitude.psi;
    reference_ = mode_ == HeadingReference::kNone ? Scalar(0) : s.attitude.psi;
    rate_ = Scalar(0);
    update_trig();
  }

  /// The filter after one more sample (kWashout moves; the others do not).  Backward
  /// Euler on ψ̈_ref = ω²(ψ − ψ_ref) + 2ω(ψ̇ − ψ̇_ref), with ψ̇ the heading's difference
  /// over the step (exact for a steady turn, defined at any attitude): stable for every h.
  [[nodiscard]] HeadingFilter advanced(const Sample& s) const { return advanced(s, h_); }
  /// The same over a step of length h (a host's variable frame time).
  [[nodiscard]] HeadingFilter advanced(const Sample& s, Scalar h) const {
    HeadingFilter next = *this;
    if (mode_ != HeadingReference::kWashout) return next;
    next.heading_ = heading_ + wrapped(s.attitude.psi - heading_);  // unwrapped
    const Scalar w = omega_;
    const Scalar heading_rate = (next.heading_ - heading_) / h;
    next.rate_ =
        (rate_ + h * w * w * (next.heading_ - reference_) + Scalar(2) * h * w * heading_rate) /
        ((Scalar(1) + h * w) * (Scalar(1) + h * w));
    // Settled, the rate would decay through the subnormals (frames.hpp, kFlushBelow).
    using std::abs;
    next.rate_ = where(abs(next.rate_) < Scalar(kFlushBelow), Scalar(0), next.rate_);
    next.reference_ = reference_ + h * next.rate_;
    next.update_trig();
    return next;
  }

  /// The sample in the reference frame.
  [[nodiscard]] Sample rereferenced(const Sample& s) const {
    if (mode_ == HeadingReference::kNone) return s;
    Sample r = s;
    r.attitude.psi = wrapped(s.attitude.psi - reference_);
    r.accel.x() = cos_ * s.accel.x() + sin_ * s.accel.y();
    r.accel.y() = -sin_ * s.accel.x() + cos_ * s.accel.y();
    const auto turning = rate_ != Scalar(0);
    if (any_lane(turning)) {
      // ẑ of the frame in body axes: the third column of C*(λ*).
      const AngleTrig<Scalar> t(s.attitude);
      const Scalar rate = where(turning, rate_, Scalar(0));  // a batch's lanes at rest: x − 0 = x
      r.omega -= rate * Vector3<Scalar>(-t.s_theta, t.s_phi * t.c_theta, t.c_phi * t.c_theta);
    }
    return r;
  }

  /// Lane by lane, a's state where m holds and b's elsewhere (a batch: batch.hpp).
  template <class Mask>
  [[nodiscard]] friend HeadingFilter where(const Mask& m, const HeadingFilter& a,
                                           const HeadingFilter& b) {
    HeadingFilter r = b;
    r.heading_ = where(m, a.heading_, b.heading_);
    r.reference_ = where(m, a.reference_, b.reference_);
    r.rate_ = where(m, a.rate_, b.rate_);
    r.cos_ = where(m, a.cos_, b.cos_);
    r.sin_ = where(m, a.sin_, b.sin_);
    return r;
  }

  [[nodiscard]] Scalar reference() const { return reference_; }
  [[nodiscard]] Scalar rate() const { return rate_; }

 private:
  static Scalar wrapped(Scalar a) { return wrapped_angle(a); }
  void update_trig() { std::tie(sin_, cos_) = sin_cos(reference_); }

  HeadingReference mode_ = HeadingReference::kNone;
  Scalar omega_{0}, h_{0};
  Scalar heading_{0};    ///< the aircraft's heading, unwrapped, rad
  Scalar reference_{0};  ///< ψ_ref, rad
  Scalar rate_{0};       ///< ψ̇_ref, rad/s
  Scalar cos_{1}, sin_{0};
};

}  // namespace washout
