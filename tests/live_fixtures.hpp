#pragma once
// What the live bridge's tests share: the JSBSim stream recorded from a real run
// (data/jsbsim/steep-turn.udp.txt), its host's source, and the sessions the bridge runs.

#include <fstream>
#include <string>
#include <vector>
#include <washout/presets.hpp>

#include "live.hpp"

namespace washout::test {

inline const std::string kStream = std::string(WASHOUT_DATA_DIR) + "/jsbsim/steep-turn.udp.txt";

/// The stream's datagrams: the labels, then one frame each (120 Hz).
inline std::vector<std::string> datagrams() {
  std::ifstream in(kStream, std::ios::binary);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l + "\n");
  return lines;
}

/// Whether a frame datagram of the stream is flown: after the host's start-up
/// (hosts::in_startup; the labels are not a frame).
inline bool flown(const std::string& datagram) {
  return datagram[0] != '<' &&
         !hosts::in_startup(std::stod(datagram.substr(0, datagram.find(','))));
}

/// The frames of `lines` flown.
inline std::size_t flown_frames(const std::vector<std::string>& lines) {
  std::size_t n = 0;
  for (const std::string& l : lines) n += flown(l) ? 1 : 0;
  return n;
}

/// The host's source (the bridge pins the first that streams).
inline const live::Source kHost{0x7f000001U, 5600};

/// Options that engage on the first frame, as the tests of the law's side want (the
/// default is the owner's engage: LiveSecurity.OnlyTheOwnerEngagesAndReleases).
inline live::Options auto_options() {
  live::Options o;
  o.engage = live::Engage::kAuto;
  return o;
}

inline Parameters preset(double h) {
  return find_preset("landing-case1-stable")->parameters(h);
}

inline live::SystemFactory factory(const Machine& m) {
  return [m](double h) { return app::MotionSystem::quasi_optimum(preset(h), m); };
}

}  // namespace washout::test
