#pragma once
// What the browser map shows at one sim time: every vehicle heard (pose, role, place, target,
// r_e, u_e, speed, queue, in range, silence), the convoy chain leader first, and PTIC so far.
// Made from the StatusBoard, the same view `convoy_gs status` prints, so the page and the
// table agree; a fleet log replayed gives the same frames as the live run logged. Pure: no
// middleware, no HTTP.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "convoy/fleet/messages.h"
#include "convoy/gs/fleet_log.h"
#include "convoy/gs/status_board.h"

namespace convoy::gs {

struct MapVehicle {
  std::string name;
  bool has_pose = false;  ///< a node report was heard (else x, y, heading, speed are 0)
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_deg = 0.0;  ///< compass: 0 north, clockwise
  double speed_mps = 0.0;
  bool has_status = false;  ///< a convoy status was heard (else the fields below are defaults)
  std::string role;         ///< "leader", "follower", ... (the node report's when no status)
  std::string state;        ///< state_label(): "halted" or the activity
  int rank = 0;             ///< place in the convoy: 0 the leader, k the k-th follower
  std::string target;       ///< whom it follows; empty for none
  double range_error_m = 0.0;
  double speed_error_mps = 0.0;
  int queue_length = 0;
  bool in_range = false;
  bool halted = false;
  double last_heard_s = 0.0;
  bool silent = false;  ///< not heard for the frame's stale time
};

struct MapFrame {
  double t_s = 0.0;
  std::vector<MapVehicle> vehicles;  ///< the chain's order first, then the rest by name
  std::vector<std::string> chain;    ///< the leader, then each follower by rank
  std::optional<double> ptic;        ///< all followers in range, fraction of frames so far
  bool route_complete = false;
};

/// The frame at sim time now_s: a vehicle not heard for stale_s is silent.
MapFrame make_frame(const StatusBoard& board, double now_s, double stale_s);

/// PTIC so far, the paper's "all followers in range at once", over frames taken at a fixed
/// sim-time step: counted from the first frame with a leader and a follower.
class PticCounter {
 public:
  /// Counts the frame and sets its ptic.
  void count(MapFrame& frame);
  std::optional<double> value() const;

 private:
  std::size_t frames_ = 0;
  std::size_t all_in_ = 0;
};

/// The most frames a replay makes (13.9 h of a run at the default 0.5 s step) and the most
/// vehicle entries over all its frames (6.9 h of twenty vehicles at 0.5 s, about 0.25 GB).
inline constexpr std::size_t kMaxReplayFrames = 100000;
inline constexpr std::size_t kMaxReplayVehicleEntries = 1000000;

/// Frames every step_s of sim time over a whole fleet log (messages in the order received),
/// PTIC counted as the live server counts it. Throws std::invalid_argument for step_s <= 0 and
/// std::runtime_error for a log that would need more than kMaxReplayFrames frames or
/// kMaxReplayVehicleEntries vehicle entries.
std::vector<MapFrame> replay_frames(const FleetLog& log, double step_s, double stale_s);

/// The waypoint task's route in messages (the newest), if any.
std::optional<std::vector<Point2>> route_of(const fleet::FleetMessage& message);

/// Compact JSON for the page: numbers rounded to centimetres and hundredths.
nlohmann::json frame_to_json(const MapFrame& frame);

}  // namespace convoy::gs
