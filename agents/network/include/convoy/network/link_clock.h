#pragma once
// The two times a degraded link needs (pure): the sim time, which selects the scenario's
// phases, and link time, a monotonic sim-equivalent time (wall time scaled by the current
// warp) in which delays, queues and token buckets run. Before the first sim clock sample the
// sim time is 0 and the warp 1.

namespace convoy::network {

class LinkClock {
 public:
  /// A sim clock sample (sim_s, warp sim s per wall s) heard at wall time wall_s.
  void update(double sim_s, double warp, double wall_s);
  /// Sim time at wall_s: the last sample moved on at its warp, for at most 1 wall second (a
  /// stopped sim server stops the phases).
  double sim_s(double wall_s) const;
  /// Link time at wall_s; never decreases.
  double link_s(double wall_s);
  /// Wall seconds that a link-time interval lasts at the current warp.
  double to_wall_s(double link_interval_s) const { return link_interval_s / warp_; }
  double warp() const { return warp_; }

 private:
  bool have_sample_ = false;
  double sim_at_sample_ = 0.0;
  double wall_at_sample_ = 0.0;
  double warp_ = 1.0;
  bool started_ = false;
  double link_at_wall_ = 0.0;  ///< link time at wall_ref_
  double wall_ref_ = 0.0;
};

}  // namespace convoy::network
