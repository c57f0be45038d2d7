#include "convoy/gs/status_board.h"

#include <algorithm>
#include <set>

#include <fmt/core.h>

namespace convoy::gs {

std::string state_label(const fleet::ConvoyStatus& status) {
  return status.halted ? "halted" : fleet::to_string(status.activity);
}

void StatusBoard::update(const fleet::FleetMessage& message) {
  if (const auto* s = std::get_if<fleet::ConvoyStatus>(&message)) {
    auto it = status_.find(s->vehicle);
    if (it == status_.end() || s->stamp_s >= it->second.stamp_s) status_[s->vehicle] = *s;
  } else if (const auto* n = std::get_if<fleet::NodeReport>(&message)) {
    auto it = reports_.find(n->vehicle);
    if (it == reports_.end() || n->stamp_s >= it->second.stamp_s) reports_[n->vehicle] = *n;
  }
}

std::vector<std::string> StatusBoard::names() const {
  std::set<std::string> names;
  for (const auto& [n, s] : status_) names.insert(n);
  for (const auto& [n, r] : reports_) names.insert(n);
  return {names.begin(), names.end()};
}

std::size_t StatusBoard::vehicles() const {
  return names().size();
}

std::optional<double> StatusBoard::last_heard_s(const std::string& name) const {
  std::optional<double> t;
  if (const auto s = status_.find(name); s != status_.end()) t = s->second.stamp_s;
  if (const auto r = reports_.find(name); r != reports_.end()) {
    t = std::max(t.value_or(r->second.stamp_s), r->second.stamp_s);
  }
  return t;
}

const fleet::ConvoyStatus* StatusBoard::status(const std::string& name) const {
  const auto it = status_.find(name);
  return it == status_.end() ? nullptr : &it->second;
}

bool StatusBoard::route_complete() const {
  return std::any_of(status_.begin(), status_.end(),
                     [](const auto& entry) { return entry.second.route_complete; });
}

const fleet::NodeReport* StatusBoard::report(const std::string& name) const {
  const auto it = reports_.find(name);
  return it == reports_.end() ? nullptr : &it->second;
}

std::vector<std::string> StatusBoard::convoy_order() const {
  std::vector<std::string> order = names();
  auto rank = [this](const std::string& n) {
    const auto it = status_.find(n);
    if (it == status_.end() ||
        (it->second.role != fleet::Role::kLeader && it->second.role != fleet::Role::kFollower)) {
      return 1000;
    }
    return it->second.rank;
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](const auto& a, const auto& b) { return rank(a) < rank(b); });
  return order;
}

std::string StatusBoard::render(double now_s, double stale_s) const {
  const std::vector<std::string> order = convoy_order();
  std::string out = fmt::format("sim t = {:.1f} s, {} vehicles\n", now_s, order.size());
  out +=
      fmt::format("{:<8}{:<10}{:>3}  {:<8}{:<11}{:>8}{:>9}{:>7}{:>7}{:>4}  {}\n", "vehicle", "role",
                  "k", "target", "state", "r_e m", "u_e m/s", "speed", "queue", "in", "heard");
  int in_range = 0, convoying = 0, followers = 0;
  for (const std::string& n : order) {
    const auto s = status_.find(n);
    const auto r = reports_.find(n);
    const bool have = s != status_.end();
    const double silent_s = now_s - last_heard_s(n).value_or(-1e9);
    const std::string heard =
        silent_s > stale_s ? fmt::format("silent {:.0f} s", silent_s) : std::string("now");
    const bool follower = have && s->second.role == fleet::Role::kFollower;
    const bool on_trail = follower && s->second.activity == fleet::Activity::kConvoying;
    followers += follower ? 1 : 0;
    convoying += on_trail ? 1 : 0;
    in_range += on_trail && s->second.in_range ? 1 : 0;
    out += fmt::format(
        "{:<8}{:<10}{:>3}  {:<8}{:<11}{:>8}{:>9}{:>7}{:>7}{:>4}  {}\n", n,
        have ? std::string(fleet::to_string(s->second.role)) : std::string("?"),
        have && (follower || s->second.role == fleet::Role::kLeader)
            ? std::to_string(s->second.rank)
            : "-",
        have ? s->second.target : std::string(), have ? state_label(s->second) : std::string("?"),
        on_trail ? fmt::format("{:.2f}", s->second.range_error_m) : std::string("-"),
        on_trail ? fmt::format("{:.2f}", s->second.speed_error_mps) : std::string("-"),
        r == reports_.end() ? std::string("-") : fmt::format("{:.2f}", r->second.speed_mps),
        have ? std::to_string(s->second.queue_length) : std::string("-"),
        on_trail ? (s->second.in_range ? "yes" : "no") : "-", heard);
  }
  out += fmt::format("followers in range: {} of {} ({} joining){}\n", in_range, followers,
                     followers - convoying, route_complete() ? "   (route complete)" : "");
  return out;
}

}  // namespace convoy::gs
