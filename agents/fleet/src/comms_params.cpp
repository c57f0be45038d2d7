#include "convoy/fleet/comms_params.h"

#include "convoy/common/validation.h"

namespace convoy::fleet {

void CommsParams::validate(const std::string& p) const {
  require_finite(p + ".drop_fraction", drop_fraction);
  if (drop_fraction < 0.0 || drop_fraction >= 1.0) {
    fail_config(p + ".drop_fraction", drop_fraction, "must be in [0, 1)");
  }
  require_in_range(p + ".latency_s", latency_s, 0.0, 60.0);
  require_non_negative(p + ".range_m", range_m);
  require_non_negative(p + ".critical_range_m", critical_range_m);
}

}  // namespace convoy::fleet
