#pragma once
/// @file playback.hpp
/// A law that plays a schedule of poses computed beforehand (the offline optimum,
/// src/judges/optimum): step k commands pose k at the pilot's head, for t_k + h.  It runs in the
/// one pipeline like any washout, so the schedule is faded in on engage, passes the
/// machine's limit stage and parks like every law's command; the schedule itself does
/// not react (a limited step does not move it: `continue_from` keeps nothing).

#include <utility>
#include <vector>

#include "washout/gravity.hpp"
#include "washout/machine.hpp"
#include "washout/referee.hpp"
#include "washout/stepper.hpp"

namespace washout {

class PlaybackLaw {
 public:
  using Sample = AircraftSampled;
  using Output = StepOutputd;
  /// The step and gravity, as the pipeline reads them from any law.
  struct Parameters {
    double h = 0.0, g = kStandardGravity;
  };

  /// `poses[k]`: the head pose for t_k + h.  After the last, the last is held.
  PlaybackLaw(std::vector<Pose> poses, double h, double g) : poses_(std::move(poses)), p_{h, g} {}

  [[nodiscard]] const Parameters& parameters() const { return p_; }
  [[nodiscard]] const CabStated& state() const { return out_.cab; }
  [[nodiscard]] const Output& output() const { return out_; }

  /// At neutral, the schedule from its start.
  [[nodiscard]] Status initialize(const Sample& s) {
    if (!detail::all_finite(s)) return Status::kNonFiniteSample;
    next_ = 0;
    out_ = Output{};
    out_.aircraft = aircraft_motion(s, p_.g);
    return Status::kOk;
  }
  [[nodiscard]] Status step(const Sample& s) {
    if (!detail::all_finite(s)) return Status::kNonFiniteSample;
    out_.aircraft = aircraft_motion(s, p_.g);
    if (next_ < poses_.size()) {
      out_.cab.position = poses_[next_].position;
      out_.cab.attitude = poses_[next_].attitude;
      ++next_;
    }
    return Status::kOk;
  }
  void continue_from(const Vector3d&, const Vector3d&, const GimbalAngles<double>&) {}

 private:
  std::vector<Pose> poses_;
  Parameters p_;
  Output out_{};
  std::size_t next_ = 0;
};

}  // namespace washout
