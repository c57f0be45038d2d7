#include "convoy/hull/hull_fleet.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "convoy/common/angles.h"

namespace convoy::hull {

HullFleet::HullFleet(const HeronParams& hull, const EnvironmentParams& environment,
                     const IntegratorParams& integrator)
    : model_(hull), environment_(environment), integrator_(integrator) {
  integrator_.validate();
}

std::size_t HullFleet::add_hull(double x_m, double y_m, double heading_deg) {
  HullState s;
  s.x_m = x_m;
  s.y_m = y_m;
  s.psi_rad = deg_to_rad(wrap_deg_360(heading_deg));
  states_.push_back(s);
  commands_.push_back(ThrusterCommand{});
  return states_.size() - 1;
}

void HullFleet::set_command(std::size_t index, const ThrusterCommand& command) {
  commands_.at(index) = command;
}

void HullFleet::step() {
  const EnvironmentSample& env = environment_.sample();
  for (std::size_t i = 0; i < states_.size(); ++i) {
    states_[i] = model_.step(states_[i], commands_[i], env, integrator_.dt_s);
  }
  environment_.advance(integrator_.dt_s);
  ++steps_;
  // Multiply rather than accumulate so that long runs do not drift.
  time_s_ = static_cast<double>(steps_) * integrator_.dt_s;
}

void HullFleet::restore(std::size_t steps, const std::vector<HullState>& states,
                        const std::vector<ThrusterCommand>& commands) {
  if (states.size() != states_.size() || commands.size() != states_.size()) {
    throw std::invalid_argument("hull fleet: a checkpoint of " + std::to_string(states.size()) +
                                " hulls for a fleet of " + std::to_string(states_.size()));
  }
  // The gusts are a seeded process: replaying it is exact and needs no RNG state on disk.
  environment_ = Environment(environment_.params());
  for (std::size_t s = 0; s < steps; ++s) environment_.advance(integrator_.dt_s);
  states_ = states;
  commands_ = commands;
  steps_ = steps;
  time_s_ = static_cast<double>(steps_) * integrator_.dt_s;
}

HullKinematics HullFleet::kinematics(std::size_t index) const {
  return model_.kinematics(states_.at(index), environment_.sample());
}

}  // namespace convoy::hull
