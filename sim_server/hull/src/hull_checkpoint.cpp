#include "convoy/hull/hull_checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "convoy/common/hash.h"
#include "convoy/hull/hull_fleet.h"

namespace convoy::hull {

namespace {

constexpr char kMagic[8] = {'C', 'V', 'Y', 'H', 'U', 'L', 'L', 'S'};
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + 8 + 8 + 8 + 8 + 8;
constexpr std::size_t kHullBytes = 10 * sizeof(double);

template <typename T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

template <typename T>
T get(std::string_view bytes, std::size_t& at) {
  T v;
  std::memcpy(&v, bytes.data() + at, sizeof(T));
  at += sizeof(T);
  return v;
}

}  // namespace

HullCheckpoint take_checkpoint(const HullFleet& fleet, std::uint64_t fingerprint,
                               std::uint64_t control_step) {
  HullCheckpoint c;
  c.fingerprint = fingerprint;
  c.steps = fleet.steps();
  c.control_step = control_step;
  for (std::size_t i = 0; i < fleet.size(); ++i) {
    c.states.push_back(fleet.state(i));
    c.commands.push_back(fleet.command(i));
  }
  return c;
}

std::uint64_t checkpoint_fingerprint(std::string_view description) {
  return fnv1a_64(description);
}

std::string encode_checkpoint(const HullCheckpoint& c) {
  std::string out;
  out.reserve(kHeaderBytes + c.states.size() * kHullBytes + 8);
  out.append(kMagic, sizeof(kMagic));
  put(out, kVersion);
  put(out, static_cast<std::uint32_t>(c.states.size()));
  put(out, c.fingerprint);
  put(out, c.steps);
  put(out, c.control_step);
  put(out, c.min_separation_m);
  put(out, c.collisions);
  for (std::size_t i = 0; i < c.states.size(); ++i) {
    const HullState& s = c.states[i];
    for (const double v : {s.x_m, s.y_m, s.psi_rad, s.u_mps, s.v_mps, s.r_radps, s.zeta_left_pct,
                           s.zeta_right_pct}) {
      put(out, v);
    }
    const ThrusterCommand cmd = i < c.commands.size() ? c.commands[i] : ThrusterCommand{};
    put(out, cmd.left_pct);
    put(out, cmd.right_pct);
  }
  put(out, fnv1a_64(out));
  return out;
}

HullCheckpoint decode_checkpoint(std::string_view bytes, const std::string& source,
                                 std::uint64_t fingerprint, std::size_t hulls) {
  const auto fail = [&](const std::string& why) {
    return std::runtime_error("checkpoint " + source + ": " + why);
  };
  if (bytes.size() < kHeaderBytes + 8) {
    throw fail(std::to_string(bytes.size()) + " bytes, too short for a sim server checkpoint");
  }
  if (std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
    throw fail("not a sim server checkpoint (no CVYHULLS magic)");
  }
  std::size_t at = sizeof(kMagic);
  const auto version = get<std::uint32_t>(bytes, at);
  if (version != kVersion) {
    throw fail("version " + std::to_string(version) + ", this sim server reads version " +
               std::to_string(kVersion));
  }
  const auto count = get<std::uint32_t>(bytes, at);
  if (bytes.size() != kHeaderBytes + count * kHullBytes + 8) {
    throw fail(std::to_string(bytes.size()) + " bytes for " + std::to_string(count) +
               " hulls: torn or altered");
  }
  std::size_t sum_at = bytes.size() - 8;
  if (get<std::uint64_t>(bytes, sum_at) != fnv1a_64(bytes.substr(0, bytes.size() - 8))) {
    throw fail("checksum mismatch: torn or altered");
  }
  HullCheckpoint c;
  c.fingerprint = get<std::uint64_t>(bytes, at);
  if (c.fingerprint != fingerprint) {
    throw fail("written for another mission (vehicles, starts, seed or physics step differ)");
  }
  if (count != hulls) {
    throw fail("holds " + std::to_string(count) + " hulls, this fleet has " +
               std::to_string(hulls));
  }
  c.steps = get<std::uint64_t>(bytes, at);
  c.control_step = get<std::uint64_t>(bytes, at);
  c.min_separation_m = get<double>(bytes, at);
  c.collisions = get<std::uint64_t>(bytes, at);
  if (std::isnan(c.min_separation_m)) throw fail("the closest approach is not a number");
  for (std::uint32_t i = 0; i < count; ++i) {
    HullState s;
    for (double* v : {&s.x_m, &s.y_m, &s.psi_rad, &s.u_mps, &s.v_mps, &s.r_radps, &s.zeta_left_pct,
                      &s.zeta_right_pct}) {
      *v = get<double>(bytes, at);
      if (!std::isfinite(*v)) throw fail("hull " + std::to_string(i) + ": state is not finite");
    }
    ThrusterCommand cmd;
    cmd.left_pct = get<double>(bytes, at);
    cmd.right_pct = get<double>(bytes, at);
    c.states.push_back(s);
    c.commands.push_back(cmd);
  }
  return c;
}

CheckpointFile::CheckpointFile(const std::string& path)
    : path_(path), fd_(::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644)) {
  if (fd_ < 0) {
    throw std::runtime_error("checkpoint " + path +
                             ": cannot open for writing: " + std::strerror(errno));
  }
}

CheckpointFile::~CheckpointFile() {
  if (fd_ >= 0) ::close(fd_);
}

bool CheckpointFile::write(const HullCheckpoint& checkpoint) {
  const std::string bytes = encode_checkpoint(checkpoint);
  const ssize_t n = ::pwrite(fd_, bytes.data(), bytes.size(), 0);
  // A fleet's size never changes, so the file never holds a longer, older tail; cut it anyway
  // the first time (a file left by a larger fleet).
  if (n != static_cast<ssize_t>(bytes.size()) ||
      (!truncated_ && ::ftruncate(fd_, static_cast<off_t>(bytes.size())) != 0)) {
    ++write_failures_;
    return false;
  }
  truncated_ = true;
  return true;
}

std::optional<std::string> CheckpointFile::read(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec) && !ec) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("checkpoint " + path + ": cannot read");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace convoy::hull
