// libFuzzer target: arbitrary bytes as a stream of aircraft samples (nine doubles each,
// any bit pattern: NaN, Inf, subnormals, 1e308), after two bytes that choose a preset and
// the mode.  The stepper must return kOk with every output finite, or refuse with the
// state exactly as it was.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <washout/washout.hpp>

namespace {

bool same_bits(const washout::CabStated& a, const washout::CabStated& b) {
  return std::memcmp(a.position.data(), b.position.data(), 24) == 0 &&
         std::memcmp(a.velocity.data(), b.velocity.data(), 24) == 0 &&
         std::memcmp(a.gamma.data(), b.gamma.data(), 24) == 0 &&
         std::memcmp(a.tilt_force.data(), b.tilt_force.data(), 24) == 0 &&
         std::memcmp(&a.attitude, &b.attitude, sizeof a.attitude) == 0;
}

bool finite(const washout::StepOutputd& o) {
  return o.cab.position.allFinite() && o.cab.velocity.allFinite() &&
         o.cab.attitude.vector().allFinite() && o.cab.gamma.allFinite() &&
         o.cab_sensed.alpha.allFinite() && o.cab_sensed.beta.allFinite() &&
         o.cab_sensed.omega.allFinite() && o.aircraft.beta.allFinite() && o.a.allFinite() &&
         o.u.allFinite() && o.cab_rates.allFinite() && o.gamma_rate.allFinite() &&
         o.p_v.allFinite();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  washout::Parameters p = washout::kPresets[data[0] % washout::kPresets.size()].parameters();
  p.mode = (data[1] & 1) ? washout::Mode::kListing : washout::Mode::kCorrected;
  const washout::HeadingReference headings[] = {washout::HeadingReference::kNone,
                                                washout::HeadingReference::kInitial,
                                                washout::HeadingReference::kWashout};
  p.heading_reference = headings[(data[1] >> 1) % 3];
  p.attitude_return_time = (data[1] & 8) ? 4.0 : 0.0;
  washout::Stepperd stepper(p);
  bool initialized = false;
  for (size_t off = 2; off + 72 <= size; off += 72) {
    double v[9];
    std::memcpy(v, data + off, sizeof v);
    const washout::AircraftSampled s{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, {v[6], v[7], v[8]}};
    const washout::CabStated before = stepper.state();
    const washout::Status st = initialized ? stepper.step(s) : stepper.initialize(s);
    if (st == washout::Status::kOk) {
      initialized = true;
      if (!finite(stepper.output())) __builtin_trap();
    } else if (!same_bits(stepper.state(), before)) {
      __builtin_trap();
    }
  }
  return 0;
}
