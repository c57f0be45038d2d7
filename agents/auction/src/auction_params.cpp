#include "convoy/auction/auction_params.h"

#include "convoy/common/validation.h"

namespace convoy::auction {

void AuctionParams::validate(const std::string& p) const {
  check_fields(p, *this);
  if (rebid_period_s > bid_window_s) {
    fail_config(p + ".rebid_period_s", rebid_period_s, "must be <= bid_window_s");
  }
  if (reopen_period_s > 0.0 && reopen_period_s < bid_window_s) {
    fail_config(p + ".reopen_period_s", reopen_period_s, "must be 0 or >= bid_window_s");
  }
}

}  // namespace convoy::auction
