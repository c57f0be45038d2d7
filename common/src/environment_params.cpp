#include "convoy/common/environment_params.h"

#include "convoy/common/validation.h"

namespace convoy {

void EnvironmentParams::validate() const {
  check_fields("environment", *this);
}

}  // namespace convoy
