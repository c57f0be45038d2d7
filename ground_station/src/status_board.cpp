#include "convoy/gs/status_board.h"

#include <algorithm>
#include <set>
#include <vector>

#include <fmt/core.h>

namespace convoy::gs {

void StatusBoard::update(const fleet::FleetMessage& message) {
  if (const auto* s = std::get_if<fleet::ConvoyStatus>(&message)) {
    auto it = status_.find(s->vehicle);
    if (it == status_.end() || s->stamp_s >= it->second.stamp_s) status_[s->vehicle] = *s;
  } else if (const auto* n = std::get_if<fleet::NodeReport>(&message)) {
    auto it = reports_.find(n->vehicle);
    if (it == reports_.end() || n->stamp_s >= it->second.stamp_s) reports_[n->vehicle] = *n;
  }
}

std::size_t StatusBoard::vehicles() const {
  std::set<std::string> names;
  for (const auto& [n, s] : status_) names.insert(n);
  for (const auto& [n, r] : reports_) names.insert(n);
  return names.size();
}

bool StatusBoard::route_complete() const {
  for (const auto& [n, s] : status_) {
    if (s.role == "leader" && s.behaviours.find("waypoint:complete") != std::string::npos) {
      return true;
    }
  }
  return false;
}

std::string StatusBoard::render(double now_s, double stale_s) const {
  std::set<std::string> names;
  for (const auto& [n, s] : status_) names.insert(n);
  for (const auto& [n, r] : reports_) names.insert(n);
  // Convoy order first (rank), then the rest by name.
  std::vector<std::string> order(names.begin(), names.end());
  auto rank = [this](const std::string& n) {
    const auto it = status_.find(n);
    if (it == status_.end() || it->second.role == "idle") return 1000;
    return it->second.rank;
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](const auto& a, const auto& b) { return rank(a) < rank(b); });
  std::string out = fmt::format("sim t = {:.1f} s, {} vehicles\n", now_s, order.size());
  out += fmt::format("{:<8}{:<10}{:>5}{:<8}{:>9}{:>9}{:>8}{:>8}{:>6}{:>10}\n", "vehicle", "role",
                     "k", "  target", "r_e m", "u_e m/s", "speed", "queue", "in", "");
  int in_range = 0, followers = 0;
  for (const std::string& n : order) {
    const auto s = status_.find(n);
    const auto r = reports_.find(n);
    const double stamp = std::max(s == status_.end() ? -1e9 : s->second.stamp_s,
                                  r == reports_.end() ? -1e9 : r->second.stamp_s);
    const std::string note = now_s - stamp > stale_s ? "silent" : "";
    const std::string role = s == status_.end() ? "?" : s->second.role;
    const bool follower = role == "follower";
    if (follower) {
      ++followers;
      in_range += s->second.in_range ? 1 : 0;
    }
    out += fmt::format(
        "{:<8}{:<10}{:>5}{:<8}{:>9}{:>9}{:>8}{:>8}{:>6}{:>10}\n", n, role,
        s == status_.end() ? std::string("-") : std::to_string(s->second.rank),
        "  " + (s == status_.end() ? std::string() : s->second.target),
        follower ? fmt::format("{:.2f}", s->second.range_error_m) : std::string("-"),
        follower ? fmt::format("{:.2f}", s->second.speed_error_mps) : std::string("-"),
        r == reports_.end() ? std::string("-") : fmt::format("{:.2f}", r->second.speed_mps),
        s == status_.end() ? std::string("-") : std::to_string(s->second.queue_length),
        follower ? (s->second.in_range ? "yes" : "no") : "-", note);
  }
  out += fmt::format("followers in range: {} of {}{}\n", in_range, followers,
                     route_complete() ? "   (route complete)" : "");
  return out;
}

}  // namespace convoy::gs
