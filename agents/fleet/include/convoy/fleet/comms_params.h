#pragma once
// Parameters of the in-memory fleet bus's comms model (after MOOS-IvP's uFldNodeComms,
// convoy-facts section 9): seeded random drops per recipient, a latency in sim time and a
// range limit with a critical range inside which messages always arrive.

#include <string>

#include "convoy/common/param_fields.h"

namespace convoy::fleet {

struct CommsParams {
  double drop_fraction = 0.0;      ///< in [0, 1): fraction of messages dropped per recipient
  double latency_s = 0.0;          ///< delivery delay in sim seconds
  double range_m = 0.0;            ///< messages beyond this range are blocked; 0 = unlimited
  double critical_range_m = 30.0;  ///< inside this range nothing is dropped
  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("drop_fraction", s.drop_fraction, finite());
    v("latency_s", s.latency_s, in_range(0.0, 60.0));
    v("range_m", s.range_m, non_negative());
    v("critical_range_m", s.critical_range_m, non_negative());
  }
  void validate(const std::string& prefix = "comms") const;
};

}  // namespace convoy::fleet
