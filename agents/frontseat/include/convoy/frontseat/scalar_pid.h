#pragma once
// Scalar PID with the semantics of MOOS-IvP's ScalarPID, as used by the paper's pMarinePID:
//
//   out = clamp(kp*e + kd*mean(de/dt over the last 9 samples) + I, +-output_limit)
//   I   = clamp(I + ki*e*dt, +-integral_limit)       (ki is applied before the clamp)
//
// The first call after construction or reset() has no derivative and adds no integral. A call
// whose time does not advance returns the previous output unchanged. One deliberate departure:
// a gap longer than max_gap_s restarts the controller (derivative history and integral cleared)
// instead of integrating the whole gap at once.

#include <array>
#include <cstddef>

#include "convoy/common/param_fields.h"

namespace convoy::frontseat {

struct PidGains {
  double kp = 0.0;
  double ki = 0.0;
  double kd = 0.0;
  double integral_limit = 0.0;  ///< bound on |I|; 0 disables the integral
  double output_limit = 100.0;  ///< bound on |out|
  double max_gap_s = 1.0;       ///< longer gaps between calls restart the controller

  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("kp", s.kp, non_negative());
    v("ki", s.ki, non_negative());
    v("kd", s.kd, non_negative());
    v("integral_limit", s.integral_limit, non_negative());
    v("output_limit", s.output_limit, positive());
    v("max_gap_s", s.max_gap_s, positive());
  }
  /// Throws convoy::ConfigError naming prefix.<field> and the value.
  void validate(const char* prefix) const;
};

class ScalarPid {
 public:
  static constexpr std::size_t kDerivativeHistory = 9;

  explicit ScalarPid(const PidGains& gains);  ///< validates gains

  /// Runs one update with error e at time time_s; returns the clamped output.
  double run(double error, double time_s);
  /// As run(error, time_s), but the derivative term is taken on derivative_signal instead of
  /// the error (e.g. minus the measured heading: no derivative kick from setpoint steps).
  double run(double error, double time_s, double derivative_signal);

  void reset();

  double integral() const { return integral_; }
  double derivative() const;
  const PidGains& gains() const { return gains_; }

 private:
  PidGains gains_;
  bool started_ = false;
  double last_derivative_signal_ = 0.0;
  double last_time_s_ = 0.0;
  double last_output_ = 0.0;
  double integral_ = 0.0;
  std::array<double, kDerivativeHistory> history_{};
  std::size_t history_size_ = 0;
  std::size_t history_next_ = 0;
};

}  // namespace convoy::frontseat
