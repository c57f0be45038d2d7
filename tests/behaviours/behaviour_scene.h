#pragma once
// A behaviour's world for one tick in the behaviour tests: the contacts, the context and a grid.

#include <vector>

#include "convoy/helm/behaviour.h"
#include "convoy/helm/decision_domain.h"

namespace convoy::behaviours {

struct Scene {
  std::vector<helm::Contact> contacts;
  helm::HelmContext ctx;
  helm::UtilityGrid grid;
  Scene() { ctx.contacts = &contacts; }
  /// One tick of `b` at time t with own position, heading and speed as given.
  helm::BehaviourOutput at(helm::Behaviour& b, double t, double x, double y, double heading,
                           double speed) {
    ctx.time_s = t;
    ctx.nav = {x, y, heading, speed, 0.0, t};
    return b.tick(ctx, grid);
  }
};

}  // namespace convoy::behaviours
