#include "live.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <stdexcept>

namespace washout::live {

namespace {

std::string_view without_newline(std::string_view s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

constexpr std::string_view kLabelsTag = "<LABELS>";
constexpr std::size_t kFlightgearFields = 12;

}  // namespace

Decoded Decoder::decode(std::string_view datagram) {
  Decoded d;
  const std::string_view text = without_newline(datagram);
  io::split_cells(text, cells_);
  if (format_ == HostFormat::kJsbsim && !cells_.empty() && cells_[0] == kLabelsTag) {
    std::vector<std::string> names(cells_.begin() + 1, cells_.end());
    std::string missing;
    columns_ = replay::JsbsimColumns::find(names, &missing);
    labels_error_ = columns_ ? "" : "labels have no column for " + missing;
    d.kind = Decoded::Kind::kLabels;
    return d;
  }
  std::size_t needed = kFlightgearFields;
  if (format_ == HostFormat::kJsbsim) {
    if (!columns_) {
      d.kind = Decoded::Kind::kUnlabelled;
      return d;
    }
    needed = columns_->last() + 1;
  }
  if (cells_.size() < needed) {
    d.kind = Decoded::Kind::kTruncated;
    return d;
  }
  bool bad = false;
  auto number = [this, &bad](std::size_t i) {
    double v = 0.0;
    bool finite = false;
    if (!io::parse_number(cells_[i], v, finite) || !finite) bad = true;
    return v;
  };
  // FlightGear's /accelerations/pilot/* are JSBSim's a-pilot-*: body specific force.
  static const replay::JsbsimColumns kFlightgearColumns{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const replay::JsbsimColumns& c = format_ == HostFormat::kJsbsim ? *columns_ : kFlightgearColumns;
  d.frame.t = number(c.t);
  d.resolution = io::printed_resolution(cells_[c.t]);
  d.frame.sample = c.sample(number);
  if (format_ == HostFormat::kFlightgear) d.paused = number(11) != 0.0;
  // Gravity is positive: FlightGear sends frames of zeros, gravity included, while its
  // flight model starts.
  if (bad || (c.g && !(number(*c.g) > 0.0))) {
    d.kind = Decoded::Kind::kGarbage;
    return d;
  }
  d.kind = Decoded::Kind::kFrame;
  return d;
}

std::string encode(PlatformFormat format, std::uint32_t seq, double t, const Command& c) {
  const Vector6d pose = c.head.vector();
  if (format == PlatformFormat::kCsv) {
    std::string s = "washout," + std::to_string(seq) + "," + io::format_double(t) + "," +
                    std::string(to_string(c.state)) + "," + std::to_string(c.limited);
    for (int i = 0; i < 6; ++i) s += "," + io::format_double(pose[i]);
    for (int i = 0; i < 6; ++i) s += "," + io::format_double(c.actuators[i]);
    return s + "\n";
  }
  std::string s;
  s.reserve(kPlatformPacketSize);
  auto put = [&s](std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xffU));
  };
  auto put_double = [&put](double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    put(bits, 8);
  };
  s += "WSHT";
  put(1, 2);
  put(static_cast<std::uint64_t>(c.state), 2);
  put(seq, 4);
  put(c.limited, 4);
  put_double(t);
  for (int i = 0; i < 6; ++i) put_double(pose[i]);
  for (int i = 0; i < 6; ++i) put_double(c.actuators[i]);
  return s;
}

void Options::validate() const {
  auto positive = [](const char* field, double v) {
    if (!(std::isfinite(v) && v > 0)) {
      throw std::invalid_argument(std::string(field) + " must be finite and > 0, is " +
                                  io::format_double(v));
    }
  };
  if (h) positive("h", *h);
  positive("rate", rate);
  positive("watchdog", watchdog);
  if (late) positive("late", *late);
  if (idle_timeout) positive("idle_timeout", *idle_timeout);
}

Bridge::Bridge(const Options& options, SessionFactory factory, replay::RowSink* log,
               std::ostream* events)
    : options_((options.validate(), options)),
      factory_(std::move(factory)),
      log_(log),
      events_(events),
      decoder_(options.format) {}

void Bridge::event(const std::string& line) {
  if (events_) *events_ << "washout live: " << line << std::endl;
}

MachineState Bridge::state() const {
  return session_ ? session_->state() : MachineState::kParked;
}

const Command& Bridge::command() const {
  static const Command neutral{};
  return session_ ? session_->command() : neutral;
}

void Bridge::receive(std::string_view datagram, double now) {
  ++counts_.datagrams;
  const Decoded d = decoder_.decode(datagram);
  switch (d.kind) {
    case Decoded::Kind::kLabels:
      ++counts_.labels;
      if (!decoder_.labels_error().empty()) event(decoder_.labels_error());
      if (decoder_.standard_gravity_assumed() && !gravity_said_) {
        event("no accelerations/gravity-ft_sec2 column: the standard 32.174 ft/s^2 is used");
        gravity_said_ = true;
      }
      return;
    case Decoded::Kind::kGarbage: ++counts_.garbage; return;
    case Decoded::Kind::kTruncated: ++counts_.truncated; return;
    case Decoded::Kind::kUnlabelled: ++counts_.unlabelled; return;
    case Decoded::Kind::kFrame: accept(d, now); return;
  }
}

void Bridge::accept(const Decoded& d, double now) {
  last_arrival_ = now;
  if (interrupted_) {
    ++counts_.ignored;
    return;
  }
  if (!h_) {
    if (options_.h) {
      h_ = options_.h;
    } else if (!first_) {
      first_ = d;
      return;
    } else {
      const double dt = d.frame.t - first_->frame.t;
      if (!(dt > 0)) {
        ++(dt == 0 ? counts_.duplicate : counts_.late);
        return;
      }
      h_ = dt;
    }
    session_ = factory_(*h_, log_);
    host_dt_ = *h_;
    clock_ = replay::FrameClock(*h_);
    event("host frame time " + io::format_double(*h_) + " s (" + io::format_double(1.0 / *h_) +
          " Hz): the pipeline's step");
    if (first_) {
      const Decoded first = *first_;
      first_.reset();
      accept(first, now);
    }
  }
  const MachineState st = session_->state();
  if (st == MachineState::kParking) {
    ++counts_.ignored;
    return;
  }
  if (st == MachineState::kParked) clock_.reset();  // a new engagement
  using V = replay::FrameClock::Verdict;
  const std::optional<double> before = clock_.last();
  if (before && d.frame.t - *before > options_.watchdog) {
    // A jump in host time (a reposition, a restart, a stall longer than the watchdog):
    // never filled step by step; the machine parks and engages anew.
    ++counts_.jumps;
    event("host time jumped by " + io::format_double(d.frame.t - *before) + " s");
    park("host time jumped");
    clock_.reset();
    return;
  }
  long n = 1;
  switch (clock_.next(d.frame.t, d.resolution)) {
    case V::kFirst: break;
    case V::kStep:
    case V::kGap: n = clock_.steps(); break;
    case V::kDuplicate:
      ++counts_.duplicate;
      // The host's time stopped: two repeats or more, or FlightGear's flag, is a pause.
      if (++duplicates_in_a_row_ >= 2 || d.paused) pause();
      return;
    case V::kLate: ++counts_.late; return;
    case V::kOffStep:
      ++counts_.off_step;
      n = clock_.steps();
      break;
  }
  duplicates_in_a_row_ = 0;
  if (d.paused) {
    ++counts_.paused;
    pause();
    return;
  }
  if (session_->state() == MachineState::kFrozen && session_->resume() == Status::kOk) {
    event("host resumed");
  }
  counts_.filled += static_cast<std::size_t>(n - 1);
  host_dt_ = double(n) * *h_;
  // A frame rate below the pipeline's (frames several steps apart) is reported once it
  // holds for five frames, and so is the return to one step a frame.
  if ((n > 1) != slow_) {
    if (++against_ == 5) {
      slow_ = !slow_;
      against_ = 0;
      ++counts_.rate_changes;
      event(slow_ ? "host frame rate changed: about " + io::format_double(1.0 / (*h_ * double(n))) +
                        " Hz, each frame fills " + std::to_string(n) + " steps of the pipeline"
                  : std::string("host frame rate back to the pipeline's step"));
    }
  } else {
    against_ = 0;
  }
  // Frames missing in a gap: the pipeline steps on, the frame that ended it held.
  for (long k = n - 1; k >= 1; --k) {
    replay::Frame filled = d.frame;
    filled.t = d.frame.t - double(k) * *h_;
    step(filled, now);
  }
  step(d.frame, now);
  ++counts_.frames;
}

void Bridge::step(const replay::Frame& f, double now) {
  const bool engaging = session_->state() == MachineState::kParked;
  try {
    session_->frame(f);
  } catch (const replay::ReplayError& e) {
    if (counts_.refused++ == 0) event(e.what());
    return;
  }
  if (engaging) event("engaged at host time " + io::format_double(f.t) + " s");
  last_frame_time_ = f.t;
  unsent_since_ = now;
  idling_ = false;
}

void Bridge::pause() {
  const MachineState st = session_->state();
  if ((st == MachineState::kRunning || st == MachineState::kEngaging) &&
      session_->freeze() == Status::kOk) {
    event("host paused: frozen");
  }
}

void Bridge::park(const char* why) {
  const MachineState st = state();
  if (!session_ || st == MachineState::kParked || st == MachineState::kParking) return;
  if (session_->park() == Status::kOk) event(std::string("parking: ") + why);
}

void Bridge::interrupt() {
  interrupted_ = true;
  park("interrupted");
}

std::string Bridge::tick(double now) {
  if (!start_) start_ = now;
  const double silent = now - last_arrival_.value_or(*start_);
  if (options_.idle_timeout && silent > *options_.idle_timeout && !interrupted_) {
    event("no frame for " + io::format_double(*options_.idle_timeout) + " s: ending");
    interrupt();
  }
  if (session_) {
    const MachineState st = session_->state();
    if ((st == MachineState::kRunning || st == MachineState::kEngaging ||
         st == MachineState::kFrozen) &&
        silent > options_.watchdog) {
      ++counts_.watchdog_parks;
      park("host silent (watchdog)");
    }
    // Without a frame the machine is not left standing where the last one put it (a stop
    // beyond any acceleration limit): frozen, parking, or running with the host late by
    // more than `late`, the pipeline steps on the wall clock without a sample (the law
    // held; the limit stage brings the machine to the pose wanted within its limits).
    const MachineState now_st = session_->state();
    const double late = options_.late.value_or(1.5 * host_dt_);
    if (now_st == MachineState::kFrozen || now_st == MachineState::kParking ||
        ((now_st == MachineState::kRunning || now_st == MachineState::kEngaging) &&
         silent > late)) {
      // Half a step back, so that a platform ticking at 1/h gets one step a tick, not 0
      // or 2 as rounding falls.
      if (!idling_) idle_clock_ = now - 0.5 * *h_;
      idling_ = true;
      while (idle_clock_ + *h_ <= now && session_->idle() == Status::kOk) {
        idle_clock_ += *h_;
        ++counts_.idle_steps;
        if (session_->state() == MachineState::kParked) {
          event("parked");
          break;
        }
      }
    } else {
      idling_ = false;
    }
  }
  if (interrupted_ && state() == MachineState::kParked) done_ = true;
  if (unsent_since_) {
    latencies_.push_back(now - *unsent_since_);
    unsent_since_.reset();
  }
  ++counts_.commands;
  return encode(options_.platform, seq_++, last_frame_time_, command());
}

Percentiles percentiles(std::vector<double> v) {
  Percentiles p;
  if (v.empty()) return p;
  std::sort(v.begin(), v.end());
  auto at = [&v](double q) {
    return v[static_cast<std::size_t>(std::ceil(q * double(v.size()))) - 1];
  };
  p.p50 = at(0.5);
  p.p99 = at(0.99);
  p.max = v.back();
  return p;
}

namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void on_sigint(int) {
  g_interrupted.store(true);
}

sockaddr_in resolve(const std::string& endpoint, const char* what) {
  const std::size_t colon = endpoint.rfind(':');
  if (colon == std::string::npos) {
    throw std::runtime_error(std::string(what) + " '" + endpoint + "' is not HOST:PORT");
  }
  const std::string host = endpoint.substr(0, colon), port = endpoint.substr(colon + 1);
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* res = nullptr;
  const int rc = getaddrinfo(host.empty() ? nullptr : host.c_str(), port.c_str(), &hints, &res);
  if (rc != 0 || !res) {
    throw std::runtime_error(std::string(what) + " '" + endpoint + "': " + gai_strerror(rc));
  }
  sockaddr_in a{};
  std::memcpy(&a, res->ai_addr, sizeof a);
  freeaddrinfo(res);
  return a;
}

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Socket {
  int fd = -1;
  Socket() : fd(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0)) {
    if (fd < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  }
  ~Socket() { ::close(fd); }
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;
};

}  // namespace

void run(Bridge& bridge, const Options& options, const Endpoints& endpoints) {
  const sockaddr_in listen = resolve(endpoints.listen, "--listen");
  Socket in;
  const int big = 1 << 22;
  (void)::setsockopt(in.fd, SOL_SOCKET, SO_RCVBUF, &big, sizeof big);
  if (::bind(in.fd, reinterpret_cast<const sockaddr*>(&listen), sizeof listen) != 0) {
    throw std::runtime_error("--listen " + endpoints.listen + ": " + std::strerror(errno));
  }
  std::optional<sockaddr_in> to;
  if (!endpoints.send.empty()) to = resolve(endpoints.send, "--send");
  g_interrupted.store(false);
  struct sigaction sa {};
  sa.sa_handler = on_sigint;
  sigemptyset(&sa.sa_mask);
  struct sigaction old_int {
  }, old_term{};
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);

  const double period = 1.0 / options.rate;
  double next_tick = wall_seconds();
  std::vector<char> buf(65536);
  while (!bridge.done()) {
    if (g_interrupted.exchange(false)) bridge.interrupt();
    const double wait = next_tick - wall_seconds();
    pollfd p{in.fd, POLLIN, 0};
    const int timeout_ms = wait > 0 ? static_cast<int>(std::ceil(wait * 1000.0)) : 0;
    const int ready = ::poll(&p, 1, timeout_ms);
    if (ready > 0 && (p.revents & POLLIN)) {
      while (true) {
        const ssize_t n = ::recv(in.fd, buf.data(), buf.size(), MSG_DONTWAIT);
        if (n < 0) break;
        bridge.receive(std::string_view(buf.data(), static_cast<std::size_t>(n)), wall_seconds());
      }
    }
    const double now = wall_seconds();
    if (now >= next_tick) {
      const std::string packet = bridge.tick(now);
      if (to) {
        (void)::sendto(in.fd, packet.data(), packet.size(), 0,
                       reinterpret_cast<const sockaddr*>(&*to), sizeof *to);
      }
      next_tick += period;
      if (next_tick < now) next_tick = now + period;  // fell behind: no burst to catch up
    }
  }
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
}

}  // namespace washout::live
