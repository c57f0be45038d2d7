#include "convoy/fleet/comms_params.h"

#include "convoy/common/validation.h"

namespace convoy::fleet {

void CommsParams::validate(const std::string& p) const {
  check_fields(p, *this);
  if (drop_fraction < 0.0 || drop_fraction >= 1.0) {
    fail_config(p + ".drop_fraction", drop_fraction, "must be in [0, 1)");
  }
}

}  // namespace convoy::fleet
