#pragma once
// Many Heron hulls stepped together in one shared environment: what the sim server hosts.
// Hulls are addressed by index; names and the mapping to vehicles belong to the caller.

#include <cstddef>
#include <vector>

#include "convoy/hull/environment.h"
#include "convoy/hull/heron_hull.h"

namespace convoy::hull {

class HullFleet {
 public:
  /// Validates every params struct (throws convoy::ConfigError).
  HullFleet(const HeronParams& hull, const EnvironmentParams& environment,
            const IntegratorParams& integrator);

  /// Adds a hull at rest with the given pose; returns its index.
  std::size_t add_hull(double x_m, double y_m, double heading_deg);

  /// Sets the command a hull holds until the next call (clamped by the model on use).
  void set_command(std::size_t index, const ThrusterCommand& command);

  /// Advances every hull by one fixed step, then the environment.
  void step();

  std::size_t size() const { return states_.size(); }
  const HullState& state(std::size_t index) const { return states_.at(index); }
  HullState& mutable_state(std::size_t index) { return states_.at(index); }
  HullKinematics kinematics(std::size_t index) const;
  const ThrusterCommand& command(std::size_t index) const { return commands_.at(index); }
  double time_s() const { return time_s_; }
  /// Fixed steps taken since t = 0.
  std::size_t steps() const { return steps_; }

  /// Puts the fleet where a run of the same hulls and environment stood after `steps` steps
  /// (a checkpoint): hull states and commands as given, the environment replayed from its
  /// seed. Throws std::invalid_argument unless there is one state and command per hull.
  void restore(std::size_t steps, const std::vector<HullState>& states,
               const std::vector<ThrusterCommand>& commands);
  double dt_s() const { return integrator_.dt_s; }
  const HeronHull& model() const { return model_; }
  const Environment& environment() const { return environment_; }

 private:
  HeronHull model_;
  Environment environment_;
  IntegratorParams integrator_;
  std::vector<HullState> states_;
  std::vector<ThrusterCommand> commands_;
  double time_s_ = 0.0;
  std::size_t steps_ = 0;
};

}  // namespace convoy::hull
