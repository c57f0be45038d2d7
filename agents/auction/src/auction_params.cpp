#include "convoy/auction/auction_params.h"

#include "convoy/common/validation.h"

namespace convoy::auction {

void AuctionParams::validate(const std::string& p) const {
  require_in_range(p + ".bid_window_s", bid_window_s, 0.1, 60.0);
  require_positive(p + ".rebid_period_s", rebid_period_s);
  if (rebid_period_s > bid_window_s) {
    fail_config(p + ".rebid_period_s", rebid_period_s, "must be <= bid_window_s");
  }
  require_in_range(p + ".turn_radius_m", turn_radius_m, 0.1, 100.0);
  require_in_range(p + ".reopen_period_s", reopen_period_s, 0.0, 1e6);
  if (reopen_period_s > 0.0 && reopen_period_s < bid_window_s) {
    fail_config(p + ".reopen_period_s", reopen_period_s, "must be 0 or >= bid_window_s");
  }
}

}  // namespace convoy::auction
