#include "convoy/gs/map_frame.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace convoy::gs {

namespace {

double cm(double v) {
  return std::round(v * 100.0) / 100.0;
}

bool in_convoy(const fleet::ConvoyStatus& s) {
  return s.role == fleet::Role::kLeader || s.role == fleet::Role::kFollower;
}

}  // namespace

MapFrame make_frame(const StatusBoard& board, double now_s, double stale_s) {
  MapFrame f;
  f.t_s = now_s;
  f.route_complete = board.route_complete();
  for (const std::string& name : board.convoy_order()) {
    MapVehicle v;
    v.name = name;
    if (const fleet::NodeReport* r = board.report(name)) {
      v.has_pose = true;
      v.x_m = r->x_m;
      v.y_m = r->y_m;
      v.heading_deg = r->heading_deg;
      v.speed_mps = r->speed_mps;
      v.role = fleet::to_string(r->role);
    }
    if (const fleet::ConvoyStatus* s = board.status(name)) {
      v.has_status = true;
      v.role = fleet::to_string(s->role);
      v.state = state_label(*s);
      v.rank = s->rank;
      v.target = s->target;
      v.range_error_m = s->range_error_m;
      v.speed_error_mps = s->speed_error_mps;
      v.queue_length = s->queue_length;
      v.in_range = s->in_range;
      v.halted = s->halted;
      if (in_convoy(*s)) f.chain.push_back(name);
    }
    v.last_heard_s = board.last_heard_s(name).value_or(0.0);
    v.silent = now_s - v.last_heard_s > stale_s;
    f.vehicles.push_back(std::move(v));
  }
  return f;
}

void PticCounter::count(MapFrame& frame) {
  bool leader = false;
  int followers = 0;
  bool all_in = true;
  for (const MapVehicle& v : frame.vehicles) {
    if (!v.has_status) continue;
    if (v.role == fleet::to_string(fleet::Role::kLeader)) leader = true;
    if (v.role == fleet::to_string(fleet::Role::kFollower)) {
      ++followers;
      all_in = all_in && v.in_range && !v.silent;
    }
  }
  if (frames_ > 0 || (leader && followers > 0)) {
    ++frames_;
    if (leader && followers > 0 && all_in) ++all_in_;
  }
  frame.ptic = value();
}

std::optional<double> PticCounter::value() const {
  if (frames_ == 0) return std::nullopt;
  return static_cast<double>(all_in_) / static_cast<double>(frames_);
}

std::vector<MapFrame> replay_frames(const FleetLog& log, double step_s, double stale_s) {
  if (!(step_s > 0.0)) throw std::invalid_argument("replay_frames: step_s must be > 0");
  std::vector<MapFrame> frames;
  if (log.messages.empty()) return frames;
  const double first_s = log.messages.front().received_sim_s;
  double last_s = first_s;
  for (const LoggedMessage& m : log.messages) last_s = std::max(last_s, m.received_sim_s);
  // Receive times too large for the step's bits (a hostile log) would make the frames' time
  // stand still; and the frames are counted, so that no log makes more than the bound.
  const double far_s = std::max(std::abs(first_s), std::abs(last_s));
  if (!(far_s + step_s > far_s)) {
    throw std::runtime_error("replay: receive times of " + std::to_string(far_s) +
                             " s are too large for a step of " + std::to_string(step_s) +
                             " s (a corrupt log?)");
  }
  const double span_frames = (last_s - first_s) / step_s;
  if (!(span_frames < static_cast<double>(kMaxReplayFrames))) {
    throw std::runtime_error("replay: the log's receive times span " + std::to_string(first_s) +
                             " to " + std::to_string(last_s) + " s, more than " +
                             std::to_string(kMaxReplayFrames) + " frames of " +
                             std::to_string(step_s) + " s (a corrupt log, or a step too small)");
  }
  const auto frame_s = [&](std::size_t i) { return first_s + static_cast<double>(i) * step_s; };
  StatusBoard board;
  PticCounter ptic;
  std::size_t i = 0;
  std::size_t entries = 0;
  const auto add = [&](MapFrame f) {
    entries += f.vehicles.size();
    if (entries > kMaxReplayVehicleEntries) {
      throw std::runtime_error("replay: the log holds more than " +
                               std::to_string(kMaxReplayVehicleEntries) +
                               " vehicle entries over its frames; try a larger frame step");
    }
    ptic.count(f);
    frames.push_back(std::move(f));
  };
  for (const LoggedMessage& m : log.messages) {
    while (i < kMaxReplayFrames && m.received_sim_s >= frame_s(i)) {
      add(make_frame(board, frame_s(i), stale_s));
      ++i;
    }
    board.update(m.message);
  }
  add(make_frame(board, frame_s(i), stale_s));
  return frames;
}

std::optional<std::vector<Point2>> route_of(const fleet::FleetMessage& message) {
  const auto* t = std::get_if<fleet::Task>(&message);
  if (t == nullptr || t->kind != fleet::TaskKind::kWaypoint || t->points.empty()) {
    return std::nullopt;
  }
  return t->points;
}

nlohmann::json frame_to_json(const MapFrame& f) {
  nlohmann::json vehicles = nlohmann::json::array();
  for (const MapVehicle& v : f.vehicles) {
    nlohmann::json j{{"name", v.name},
                     {"role", v.role},
                     {"state", v.state},
                     {"silent", v.silent},
                     {"heard_s", cm(v.last_heard_s)}};
    if (v.has_pose) {
      j["x"] = cm(v.x_m);
      j["y"] = cm(v.y_m);
      j["hdg"] = cm(v.heading_deg);
      j["speed"] = cm(v.speed_mps);
    }
    if (v.has_status) {
      j["k"] = v.rank;
      j["target"] = v.target;
      j["re"] = cm(v.range_error_m);
      j["ue"] = cm(v.speed_error_mps);
      j["queue"] = v.queue_length;
      j["in_range"] = v.in_range;
      j["halted"] = v.halted;
    }
    vehicles.push_back(std::move(j));
  }
  nlohmann::json out{{"t", cm(f.t_s)},
                     {"vehicles", std::move(vehicles)},
                     {"chain", f.chain},
                     {"route_complete", f.route_complete}};
  out["ptic"] = f.ptic ? nlohmann::json(std::round(*f.ptic * 1000.0) / 1000.0) : nlohmann::json();
  return out;
}

}  // namespace convoy::gs
