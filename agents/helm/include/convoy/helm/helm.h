#pragma once
// The IvP helm (paper Eq. 1): each tick, every behaviour whose run condition holds produces a
// weighted utility over course x speed; the decision is the argmax of the weighted sum. Ties
// break toward the lower speed, then the lower course, so the result is deterministic. With
// set_speed_between_steps(true) the speed is then refined between grid steps from the best
// cell's speed neighbours (refined_speed_mps in decision_domain.h), so that a wanted speed is
// not rounded away (off by default: docs/autonomy.md says what it does and why). With no
// objective at all, or when a guardrail demands it, the decision is all-stop (speed 0).

#include <memory>
#include <string>
#include <vector>

#include "convoy/helm/behaviour.h"

namespace convoy::helm {

struct HelmDecision {
  double course_deg = 0.0;
  double speed_mps = 0.0;
  bool all_stop = false;
  std::string all_stop_reason;  ///< empty unless all_stop; "no objective" when nobody spoke
  int objectives = 0;           ///< behaviours that contributed this tick
};

class Helm {
 public:
  /// Adds a behaviour; the helm owns it. Returns a non-owning pointer for the caller.
  template <typename B>
  B* add(std::unique_ptr<B> behaviour) {
    B* raw = behaviour.get();
    behaviours_.push_back(std::move(behaviour));
    return raw;
  }

  /// One helm iteration.
  HelmDecision tick(const HelmContext& ctx);

  void set_speed_between_steps(bool on) { speed_between_steps_ = on; }

  const std::vector<std::unique_ptr<Behaviour>>& behaviours() const { return behaviours_; }
  Behaviour* find(const std::string& name) const;

 private:
  std::vector<std::unique_ptr<Behaviour>> behaviours_;
  UtilityGrid scratch_;
  std::vector<float> total_ = std::vector<float>(kCellCount, 0.0f);
  bool speed_between_steps_ = false;
};

}  // namespace convoy::helm
