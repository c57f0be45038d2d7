#pragma once
// Convoy formation by recursive auctions (paper section III.B, convoy-facts section 3), as
// seen by one vehicle. Decentralised: every vehicle hears the same tasks and bids and computes
// the same winner (lowest bid, ties by name); nobody assigns anyone.
//
// A waypoint task (from the ground station) is bid on by every free vehicle with the Dubins
// bid to the route's first point; its winner leads. The winner of each auction posts a convoy
// task "follow me" carrying the convoy ordered so far (`chain`); free vehicles not in the
// chain bid the Dubins distance to the winner's position; the winner of that follows it and
// posts the next task. A convoy task that draws no bid ends the recursion.
//
// Bids close at task.posted_s + bid_window_s (the same instant for every vehicle). Inside the
// window bidders re-send their bid, and the issuer its task, every rebid_period_s, so that a
// lossy radio rarely leaves two vehicles with different bid sets.
//
// The convoy stays open: the tail re-posts a "follow me" task every reopen_period_s after its
// last one closed, so a late vehicle joins at the tail. A vehicle declared lost (its
// participant gone, or silent) is taken out of the chain for good: the one behind it then
// follows the one ahead (target_of), and a chain that loses its leader is led by the next.
//
// A partition leaves two convoys (each took the others for lost; the cut-off part's first
// vehicle leads it). When they hear each other again they merge: the leader of the convoy
// behind (which the agent tells, merge_behind) bids as a block on the other convoy's tail
// task; winning, it follows that tail and its own followers keep their places behind it, as
// its "follow me" task now carries both chains. The tail of a convoy re-opens it soon
// (rejoin_delay_s) when it hears a vehicle that could join (note_candidate).
//
// Two issuers can post the same task id at once after a partition (each side counted ids
// on its own): everyone keeps the first issuer's by name, and the other posts again under a
// new id.
//
// A lossy radio can still leave two vehicles each sure it won the same place (each missed the
// other's lower bid). Both then post a task for the next place with the same chain ahead of
// them; everyone who hears both keeps the claim of the alphabetically first issuer and voids
// the other, and the voided claimant withdraws (Step::withdrawn) and bids again.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "convoy/auction/auction_params.h"
#include "convoy/fleet/messages.h"

namespace convoy::auction {

struct Pose {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_deg = 0.0;
};

/// What this vehicle won.
struct Assignment {
  bool leader = false;
  std::string target;              ///< followers: the vehicle ahead
  int rank = 0;                    ///< 0 leader, k follower
  std::vector<std::string> chain;  ///< convoy order up to and including this vehicle
  fleet::Task task;                ///< the task won (the route, for the leader)
};

class AuctionEngine {
 public:
  AuctionEngine(std::string self, const AuctionParams& params);  ///< validates params

  void on_task(const fleet::Task& task);
  void on_bid(const fleet::Bid& bid);

  struct Step {
    std::vector<fleet::FleetMessage> to_send;
    std::optional<Assignment> won;
    bool withdrawn = false;  ///< this vehicle's claim was voided: it is free again
  };
  /// Sends (re)bids and re-posts, closes auctions whose window ended, and posts the next
  /// convoy task when this vehicle wins.
  Step tick(double now_s, const Pose& pose);

  bool assigned() const { return assigned_; }
  /// The longest convoy order heard so far (leader first).
  const std::vector<std::string>& chain() const { return chain_; }
  /// The vehicle right behind `self` in the chain, if known.
  std::optional<std::string> follower() const;
  /// True once a convoy task closed without bids: everyone is in the chain.
  bool formation_complete() const { return complete_; }

  /// Takes `name` out of the chain (and out of every chain heard later).
  void remove_vehicle(const std::string& name);
  /// A removed vehicle is heard again (it was cut off, not dead): it may join again, by a new
  /// auction. Chains of the tasks known so far still leave it out (its old place is gone);
  /// those of newer tasks may hold it.
  void restore_vehicle(const std::string& name);
  /// `name` could join this convoy now: it is free, or leads another convoy. The tail re-opens
  /// the convoy rejoin_delay_s after its last task closed instead of reopen_period_s.
  void note_candidate(const std::string& name);
  /// This vehicle leads a convoy that is behind the one `leader` leads (empty: none): it bids
  /// on that convoy's tasks as a block (see the top). Ignored unless it leads.
  void merge_behind(const std::string& leader);
  /// This vehicle drops out of its convoy without leaving for good (it hears nobody): free,
  /// its chain forgotten, it bids again on the tasks it hears from now on.
  void release();
  /// This vehicle leaves the convoy for good (a return command): out of its own chain, and it
  /// bids on, wins and posts nothing from now on.
  void leave();
  bool left() const { return left_; }
  /// The vehicle ahead of `name` in the chain; empty for the leader or a vehicle not in it.
  std::string target_of(const std::string& name) const;
  /// Position of `name` in the chain (0: leader), or -1.
  int rank_of(const std::string& name) const;

 private:
  struct Auction {
    fleet::Task task;
    std::map<std::string, double> bids;
    bool bidding = false;  ///< this vehicle takes part
    std::optional<double> my_cost;
    double last_send_s = -1e9;
    bool closed = false;
    bool voided = false;  ///< a conflicting claim won: no winner, chain ignored
  };
  void learn_chain(const std::vector<std::string>& chain, std::uint32_t task_id);
  /// Two claims of the same place: keeps the first issuer by name, voids the other.
  void resolve_conflict(const fleet::Task& incoming);
  void recompute_chain();
  void reopen(double now_s, const Pose& pose, Step& step);
  /// Whether this vehicle bids on `task` as the leader of a block (merge_behind).
  bool merging_into(const fleet::Task& task) const;

  std::string self_;
  AuctionParams params_;
  std::map<std::uint32_t, Auction> auctions_;
  bool assigned_ = false;
  bool complete_ = false;
  std::vector<std::string> chain_;
  std::vector<std::string> removed_;
  std::map<std::string, std::uint32_t> restored_after_task_;  ///< restored: task id then
  std::uint32_t max_task_id_ = 0;
  double last_issued_close_s_ = -1.0;  ///< when the last task this vehicle posted closed
  std::optional<fleet::Task> route_;   ///< the route, from the tasks heard
  bool withdrawn_ = false;             ///< reported by the next tick
  bool repost_due_ = false;            ///< our open task's id clashed with another issuer's
  bool left_ = false;
  std::vector<std::vector<std::string>> void_chains_;  ///< voided claims: chain up to claimant
  std::vector<std::string> candidates_;                ///< heard since the last re-open, could join
  std::string merge_leader_;                           ///< merge_behind()
};

}  // namespace convoy::auction
