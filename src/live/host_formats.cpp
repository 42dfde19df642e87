// The table of the hosts the bridge reads (host_format.hpp): a new simulator is a decoder
// in src/live/hosts/ and a row here.  And a host's recorded stream read through its decoder
// and the one frame source.
#include <fstream>
#include <stdexcept>

#include "host_format.hpp"

namespace washout::live {

const std::vector<HostFormat>& host_formats() {
  static const std::vector<HostFormat> kTable = {
      {"jsbsim", "JSBSim's socket output, columns by its <LABELS> line", make_jsbsim_decoder},
      {"flightgear", "FlightGear's generic protocol with data/flightgear/washout.xml",
       make_flightgear_decoder},
      {"xplane",
       "X-Plane 10, 11, 12: RREF replies to the bridge's subscriptions (--xplane) or the "
       "Data Output screen's DATA rows 1, 4, 16, 17",
       make_xplane_decoder},
      {"dcs", "DCS World through share/washout/dcs/Export.lua", make_dcs_decoder},
      {"msfs", "MSFS through the SimConnect program of docs/hosts.md (\"MSFS\")",
       make_msfs_decoder},
  };
  return kTable;
}

const HostFormat& host_format(std::string_view name) {
  for (const HostFormat& f : host_formats())
    if (name == f.name) return f;
  std::string known;
  for (const std::string& n : host_format_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("host format '" + std::string(name) + "' is none of " + known);
}

std::vector<std::string> host_format_names() {
  std::vector<std::string> names;
  for (const HostFormat& f : host_formats()) names.emplace_back(f.name);
  return names;
}

std::size_t TextCells::split(std::string_view datagram) {
  while (!datagram.empty() && (datagram.back() == '\n' || datagram.back() == '\r'))
    datagram.remove_suffix(1);
  io::split_cells(datagram, cells_);
  bad_ = false;
  return cells_.size();
}

double TextCells::number(std::size_t i) {
  double v = 0.0;
  bool finite = false;
  if (!io::parse_number(cells_[i], v, finite) || !finite) bad_ = true;
  return v;
}

Decoded::Kind frame_kind(const replay::Frame& f, double gravity, bool bad) {
  if (bad || !(gravity > 0.0)) return Decoded::Kind::kGarbage;
  return hosts::implausible(f.t, f.sample, gravity) ? Decoded::Kind::kImplausible
                                                    : Decoded::Kind::kFrame;
}

namespace {

// A line of a recording: the datagram, a '!' line's hexadecimal turned back into bytes.
bool datagram_of(const std::string& line, std::string& out) {
  if (line.empty() || line[0] != '!') {
    out = line + "\n";
    return true;
  }
  out.clear();
  auto nibble = [](char c) {
    return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
  };
  if ((line.size() - 1) % 2 != 0) return false;
  for (std::size_t i = 1; i + 1 < line.size(); i += 2) {
    const int hi = nibble(line[i]), lo = nibble(line[i + 1]);
    if (hi < 0 || lo < 0) return false;
    out.push_back(static_cast<char>(hi * 16 + lo));
  }
  return true;
}

}  // namespace

std::vector<replay::Frame> recorded_frames(const std::string& path, std::string_view format,
                                           std::optional<double> step, double* step_out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io::CsvError(path, 0, 0, "cannot open");
  Decoder decoder(format);
  std::size_t line_number = 0;
  std::string line, datagram;
  auto read = [&](replay::Frame& f, double& resolution) {
    while (std::getline(in, line)) {
      ++line_number;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty() || line[0] == '#') continue;
      if (!datagram_of(line, datagram))
        throw io::CsvError(path, line_number, 1, "not a datagram in hexadecimal");
      Decoded d = decoder.decode(datagram);
      if (d.kind != Decoded::Kind::kFrame) continue;  // as the bridge counts them
      decoder.host().lock_labels();                   // the stream began, as the bridge's
      f = d.frame;
      f.line = line_number;
      resolution = d.resolution;
      return true;
    }
    return false;
  };
  replay::FrameSource source(
      read, step,
      [&](std::size_t at, bool, const std::string& what) {
        throw io::CsvError(path, at > 0 ? at : line_number, 0, what);
      },
      true);  // a host's recording: its start-up is not flown
  std::vector<replay::Frame> frames;
  replay::Frame f;
  while (source.next(f)) frames.push_back(f);
  if (step_out) *step_out = source.step();
  return frames;
}

}  // namespace washout::live
