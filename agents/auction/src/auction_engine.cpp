#include "convoy/auction/auction_engine.h"

#include <algorithm>
#include <cmath>

#include "convoy/auction/dubins_bid.h"

namespace convoy::auction {

namespace {

// Same place claimed: equal lengths, the same vehicles ahead, different claimants.
bool same_place(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  return !a.empty() && a.size() == b.size() && a.back() != b.back() &&
         std::equal(a.begin(), a.end() - 1, b.begin());
}

bool starts_with(const std::vector<std::string>& chain, const std::vector<std::string>& prefix) {
  return chain.size() >= prefix.size() && std::equal(prefix.begin(), prefix.end(), chain.begin());
}

}  // namespace

AuctionEngine::AuctionEngine(std::string self, const AuctionParams& params)
    : self_(std::move(self)), params_(params) {
  params_.validate();
}

void AuctionEngine::learn_chain(const std::vector<std::string>& chain_in, std::uint32_t task_id) {
  for (const auto& v : void_chains_) {
    if (starts_with(chain_in, v)) return;
  }
  std::vector<std::string> chain;
  for (const std::string& n : chain_in) {
    // A free vehicle holds no place: a chain naming it is from before it was freed (or
    // before its process restarted and heard the old tasks again).
    if (n == self_ && !assigned_) continue;
    if (std::find(removed_.begin(), removed_.end(), n) != removed_.end()) continue;
    const auto back = restored_after_task_.find(n);
    if (back != restored_after_task_.end() && task_id <= back->second) continue;  // its old place
    chain.push_back(n);
  }
  // A vehicle in a convoy keeps its own convoy's chain: a longer one without it is another
  // convoy's (a partition), which it may join only by merging.
  const auto has_self = [&](const std::vector<std::string>& c) {
    return std::find(c.begin(), c.end(), self_) != c.end();
  };
  if (assigned_ && has_self(chain_) && !has_self(chain)) return;
  if (chain.size() > chain_.size()) chain_ = chain;
}

void AuctionEngine::remove_vehicle(const std::string& name) {
  if (name == self_ || std::find(removed_.begin(), removed_.end(), name) != removed_.end()) return;
  removed_.push_back(name);
  chain_.erase(std::remove(chain_.begin(), chain_.end(), name), chain_.end());
}

void AuctionEngine::restore_vehicle(const std::string& name) {
  const auto it = std::find(removed_.begin(), removed_.end(), name);
  if (it == removed_.end() || name == self_) return;
  removed_.erase(it);
  restored_after_task_[name] = max_task_id_;
}

void AuctionEngine::release() {
  if (left_) return;
  assigned_ = false;
  chain_.clear();
  merge_leader_.clear();
  for (auto& [id, a] : auctions_) {
    const auto& c = a.task.chain;
    a.bidding = !a.closed && std::find(c.begin(), c.end(), self_) == c.end();
  }
}

void AuctionEngine::leave() {
  left_ = true;
  assigned_ = true;  // never bids again
  if (std::find(removed_.begin(), removed_.end(), self_) == removed_.end()) {
    removed_.push_back(self_);
  }
  chain_.erase(std::remove(chain_.begin(), chain_.end(), self_), chain_.end());
}

void AuctionEngine::note_candidate(const std::string& name) {
  if (name == self_ || rank_of(name) >= 0) return;
  if (std::find(candidates_.begin(), candidates_.end(), name) == candidates_.end()) {
    candidates_.push_back(name);
  }
}

void AuctionEngine::merge_behind(const std::string& leader) {
  merge_leader_ = leader;
}

bool AuctionEngine::merging_into(const fleet::Task& task) const {
  if (merge_leader_.empty() || left_ || !assigned_ || task.kind != fleet::TaskKind::kConvoy ||
      task.chain.empty() || task.chain.front() != merge_leader_ || chain_.empty() ||
      chain_.front() != self_) {
    return false;
  }
  // Another convoy: none of ours is in it.
  return std::none_of(task.chain.begin(), task.chain.end(), [&](const std::string& n) {
    return std::find(chain_.begin(), chain_.end(), n) != chain_.end();
  });
}

std::string AuctionEngine::target_of(const std::string& name) const {
  const auto it = std::find(chain_.begin(), chain_.end(), name);
  if (it == chain_.end() || it == chain_.begin()) return {};
  return *(it - 1);
}

int AuctionEngine::rank_of(const std::string& name) const {
  const auto it = std::find(chain_.begin(), chain_.end(), name);
  return it == chain_.end() ? -1 : static_cast<int>(it - chain_.begin());
}

void AuctionEngine::recompute_chain() {
  chain_.clear();
  for (const auto& [id, a] : auctions_) {
    if (!a.voided) learn_chain(a.task.chain, a.task.task_id);
  }
}

void AuctionEngine::resolve_conflict(const fleet::Task& incoming) {
  for (auto& [id, a] : auctions_) {
    // Only claims from one auction's close (posted within a bid window of each other), of
    // the convoy as this vehicle knows it now: one whose claimant or vehicles ahead were lost
    // since, or a late copy of a claim made during a partition, is history.
    if (a.voided || a.task.kind != fleet::TaskKind::kConvoy ||
        !same_place(a.task.chain, incoming.chain) || !starts_with(chain_, a.task.chain) ||
        std::abs(a.task.posted_s - incoming.posted_s) > params_.bid_window_s) {
      continue;
    }
    const bool incoming_keeps = incoming.chain.back() < a.task.chain.back();
    const std::vector<std::string> loser = incoming_keeps ? a.task.chain : incoming.chain;
    void_chains_.push_back(loser);
    if (incoming_keeps) {
      if (id == incoming.task_id) {
        a = Auction{};  // the same id: the keeper's task replaces the voided one
        a.task = incoming;
      } else {
        a.voided = true;
        a.closed = true;
      }
    }
    if (loser.back() == self_ && assigned_ && !left_) {
      assigned_ = false;
      withdrawn_ = true;
      for (auto& [other_id, other] : auctions_) {  // free again: bid where allowed
        if (other.closed || other.voided) continue;
        const auto& c = other.task.chain;
        other.bidding = std::find(c.begin(), c.end(), self_) == c.end();
      }
    }
    recompute_chain();
    return;
  }
}

void AuctionEngine::on_task(const fleet::Task& task) {
  for (const auto& v : void_chains_) {
    if (starts_with(task.chain, v)) return;  // a voided claim, or built on one
  }
  if (task.kind == fleet::TaskKind::kConvoy) resolve_conflict(task);
  for (const auto& v : void_chains_) {
    if (starts_with(task.chain, v)) return;
  }

  learn_chain(task.chain, task.task_id);
  max_task_id_ = std::max(max_task_id_, task.task_id);
  if (!route_ && !task.points.empty()) route_ = task;
  const auto known = auctions_.find(task.task_id);
  if (known != auctions_.end()) {
    const Auction& k = known->second;
    if (k.task.issuer == task.issuer || k.task.chain == task.chain) return;  // a re-post
    // Another issuer's task under a known id: each side of a healed partition counted ids on
    // its own. A closed one is history and this one is new. Two open at once: everyone keeps
    // the first issuer by name, and the other issuer posts its task again under a new id.
    if (!k.closed) {
      if (task.issuer > k.task.issuer) return;
      if (k.task.issuer == self_) repost_due_ = true;
    }
    auctions_.erase(known);
  }
  Auction a;
  a.task = task;
  const bool excluded = std::find(task.chain.begin(), task.chain.end(), self_) != task.chain.end();
  a.bidding = !assigned_ && !excluded;
  auctions_.emplace(task.task_id, std::move(a));
}

void AuctionEngine::on_bid(const fleet::Bid& bid) {
  auto it = auctions_.find(bid.task_id);
  if (it == auctions_.end() || it->second.closed) return;
  it->second.bids[bid.bidder] = bid.cost_m;
}

std::optional<std::string> AuctionEngine::follower() const {
  const auto it = std::find(chain_.begin(), chain_.end(), self_);
  if (it == chain_.end() || it + 1 == chain_.end()) return std::nullopt;
  return *(it + 1);
}

AuctionEngine::Step AuctionEngine::tick(double now_s, const Pose& pose) {
  Step step;
  step.withdrawn = withdrawn_;
  withdrawn_ = false;
  for (auto& [id, a] : auctions_) {
    if (a.closed || a.voided) continue;
    const double close_s = a.task.posted_s + params_.bid_window_s;
    if (now_s < close_s) {
      if (now_s - a.last_send_s < params_.rebid_period_s) continue;
      a.last_send_s = now_s;
      if (a.task.issuer == self_) step.to_send.emplace_back(a.task);
      if ((!a.bidding || assigned_) && !merging_into(a.task)) continue;
      if (!a.my_cost) {
        double tx = a.task.target_x_m;
        double ty = a.task.target_y_m;
        if (a.task.kind == fleet::TaskKind::kWaypoint && !a.task.points.empty()) {
          tx = a.task.points.front().x_m;
          ty = a.task.points.front().y_m;
        }
        a.my_cost =
            dubins_bid(pose.x_m, pose.y_m, pose.heading_deg, tx, ty, params_.turn_radius_m).cost_m;
        a.bids[self_] = *a.my_cost;
      }
      step.to_send.emplace_back(fleet::Bid{id, self_, *a.my_cost, now_s});
      continue;
    }
    a.closed = true;
    if (a.task.issuer == self_) last_issued_close_s_ = now_s;
    if (a.bids.empty()) {
      if (a.task.kind == fleet::TaskKind::kConvoy) complete_ = true;
      continue;
    }
    // Lowest bid; ties by name (std::map iterates names in order, strict < keeps the first).
    auto best = a.bids.begin();
    for (auto it = a.bids.begin(); it != a.bids.end(); ++it) {
      if (it->second < best->second) best = it;
    }
    const bool merge = merging_into(a.task);
    if (best->first != self_ || (assigned_ && !merge)) continue;
    assigned_ = true;
    // The vehicles ahead are the live convoy that posted this task, whatever this vehicle
    // thought of them while it could not hear them.
    for (const std::string& n : a.task.chain) {
      removed_.erase(std::remove(removed_.begin(), removed_.end(), n), removed_.end());
      restored_after_task_.erase(n);
    }
    Assignment won;
    won.leader = a.task.kind == fleet::TaskKind::kWaypoint;
    won.task = a.task;
    won.chain = won.leader ? std::vector<std::string>{} : a.task.chain;
    won.target = won.leader ? std::string() : a.task.target;
    won.rank = static_cast<int>(won.chain.size());
    // A block merging keeps its followers behind it: the new chain holds all of them.
    const std::vector<std::string> block = merge ? chain_ : std::vector<std::string>{self_};
    won.chain.insert(won.chain.end(), block.begin(), block.end());
    if (merge) {
      merge_leader_.clear();
      chain_.clear();  // the longer merged chain replaces ours
    }
    // The place won is this vehicle's chain, whatever older chains it heard said.
    chain_ = won.chain;

    fleet::Task next;
    next.task_id = std::max(id, max_task_id_) + 1;
    next.kind = fleet::TaskKind::kConvoy;
    next.issuer = self_;
    next.posted_s = now_s;
    next.points = a.task.points;
    next.laps = a.task.laps;
    next.speed_mps = a.task.speed_mps;
    next.target = self_;
    next.target_x_m = pose.x_m;
    next.target_y_m = pose.y_m;
    next.chain = won.chain;
    on_task(next);
    auctions_[next.task_id].last_send_s = now_s;
    step.to_send.emplace_back(next);
    step.won = std::move(won);
  }
  reopen(now_s, pose, step);
  return step;
}

void AuctionEngine::reopen(double now_s, const Pose& pose, Step& step) {
  // Candidates already in the chain (they joined) need nothing.
  candidates_.erase(std::remove_if(candidates_.begin(), candidates_.end(),
                                   [&](const std::string& n) { return rank_of(n) >= 0; }),
                    candidates_.end());
  const double period_s = candidates_.empty() || params_.rejoin_delay_s <= 0.0
                              ? params_.reopen_period_s
                              : std::min(params_.rejoin_delay_s, params_.reopen_period_s);
  const bool tail = assigned_ && !left_ && !chain_.empty() && chain_.back() == self_;
  if (repost_due_) {
    repost_due_ = false;  // our task lost its id to another issuer's: post it again now
    if (!tail) return;
  } else {
    if (params_.reopen_period_s <= 0.0 || !tail || last_issued_close_s_ < 0.0 ||
        now_s - last_issued_close_s_ < period_s) {
      return;
    }
    for (const auto& [id, a] : auctions_) {
      if (!a.closed) return;  // an auction is still running
    }
  }
  fleet::Task next;
  next.task_id = max_task_id_ + 1;
  next.kind = fleet::TaskKind::kConvoy;
  next.issuer = self_;
  next.posted_s = now_s;
  if (route_) {
    next.points = route_->points;
    next.laps = route_->laps;
    next.speed_mps = route_->speed_mps;
  }
  next.target = self_;
  next.target_x_m = pose.x_m;
  next.target_y_m = pose.y_m;
  next.chain = chain_;
  last_issued_close_s_ = -1.0;
  candidates_.clear();  // heard again if still free
  on_task(next);
  auctions_[next.task_id].last_send_s = now_s;
  step.to_send.emplace_back(next);
}

}  // namespace convoy::auction
