#include "convoy/frontseat/scalar_pid.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "convoy/common/validation.h"

namespace convoy::frontseat {

void PidGains::validate(const char* prefix) const {
  check_fields(prefix, *this);
}

ScalarPid::ScalarPid(const PidGains& gains) : gains_(gains) {
  gains_.validate("pid");
}

void ScalarPid::reset() {
  started_ = false;
  last_output_ = 0.0;
  integral_ = 0.0;
  history_size_ = 0;
  history_next_ = 0;
}

double ScalarPid::derivative() const {
  if (history_size_ == 0) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < history_size_; ++i) sum += history_[i];
  return sum / static_cast<double>(history_size_);
}

double ScalarPid::run(double error, double time_s) {
  return run(error, time_s, error);
}

double ScalarPid::run(double error, double time_s, double derivative_signal) {
  if (started_) {
    const double dt = time_s - last_time_s_;
    if (!(dt > 0.0)) return last_output_;
    if (dt > gains_.max_gap_s) reset();
  }
  if (started_) {
    const double dt = time_s - last_time_s_;
    history_[history_next_] = (derivative_signal - last_derivative_signal_) / dt;
    history_next_ = (history_next_ + 1) % kDerivativeHistory;
    history_size_ = std::min(history_size_ + 1, kDerivativeHistory);
    if (gains_.ki > 0.0) {
      integral_ = std::clamp(integral_ + gains_.ki * error * dt, -gains_.integral_limit,
                             gains_.integral_limit);
    } else {
      integral_ = 0.0;
    }
  }
  started_ = true;
  last_derivative_signal_ = derivative_signal;
  last_time_s_ = time_s;
  const double out = gains_.kp * error + gains_.kd * derivative() + integral_;
  last_output_ = std::clamp(out, -gains_.output_limit, gains_.output_limit);
  return last_output_;
}

}  // namespace convoy::frontseat
