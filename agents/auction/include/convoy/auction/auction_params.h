#pragma once
// Parameters of convoy formation by recursive auctions (convoy-facts section 3).

#include <string>

#include "convoy/common/param_fields.h"

namespace convoy::auction {

struct AuctionParams {
  double bid_window_s = 2.0;    ///< bids are collected for this long after a task appears
  double rebid_period_s = 0.5;  ///< bids are re-sent this often inside the window (lossy radio)
  double turn_radius_m = 5.0;   ///< Dubins-turn radius of the bid
  /// The convoy's tail re-opens the convoy (a new "follow me" task) this long after its last
  /// task closed, so a vehicle that starts late, or comes free, can still join. 0: never.
  double reopen_period_s = 30.0;
  /// ... but only this long when a vehicle that could join was heard since (one that is free,
  /// or leads another convoy: note_candidate), so that a vehicle cut off and heard again
  /// rejoins within seconds. 0: never sooner than reopen_period_s.
  double rejoin_delay_s = 3.0;
  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("bid_window_s", s.bid_window_s, in_range(0.1, 60.0));
    v("rebid_period_s", s.rebid_period_s, positive());
    v("turn_radius_m", s.turn_radius_m, in_range(0.1, 100.0));
    v("reopen_period_s", s.reopen_period_s, in_range(0.0, 1e6));
    v("rejoin_delay_s", s.rejoin_delay_s, in_range(0.0, 1e6));
  }
  void validate(const std::string& prefix = "auction") const;
};

}  // namespace convoy::auction
