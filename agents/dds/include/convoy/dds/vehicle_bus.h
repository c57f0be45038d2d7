#pragma once
// The vehicle bus on DDS (the onboard frontseat link, one pair of topics per hull): the agent
// side reads its hull's navigation and writes thruster commands; the sim server side writes
// every hull's navigation and the clock and reads every hull's commands. Received samples are
// checked here (finite, in range); rejected ones are counted and never used.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <fastdds/dds/core/condition/WaitSet.hpp>

#include "convoy/common/nav_state.h"
#include "convoy/dds/participant.h"
#include "convoy/frontseat/thrust_mixer.h"

namespace convoy::dds {

/// Plausibility of a navigation sample: finite, |x|,|y| <= 1e6 m, heading in [0, 360],
/// |speed| <= 50 m/s, |yaw rate| <= 720 deg/s, stamp >= 0.
bool valid_nav(const NavState& nav);
/// Plausibility of a thruster command: finite, each side in [-100, 100] %, stamp >= 0.
bool valid_thrust(double left_pct, double right_pct, double stamp_s);

class AgentBusLink {
 public:
  AgentBusLink(Participant& participant, const std::string& vehicle);
  ~AgentBusLink();
  /// The newest navigation sample that arrives within timeout_s of wall time (older ones in
  /// the same batch are skipped: the control loop wants the latest).
  std::optional<NavState> wait_nav(double timeout_s);
  /// Calls on_nav with the newest valid navigation sample of each delivery, on the DDS thread
  /// that received it, until stop_listening(); wait_nav() is not to be used meanwhile. The
  /// control loop then runs where the sample lands: one thread wake-up per tick fewer than
  /// handing it to a thread of our own. on_nav should be short (it holds up that receive
  /// thread) and may call send().
  void listen(std::function<void(const NavState&)> on_nav);
  /// When it returns, no call of on_nav is running and none will start.
  void stop_listening();
  void send(const frontseat::ThrusterPair& command, double stamp_s);
  std::uint64_t rejected() const { return rejected_; }
  /// Commands whose write() failed (not sent).
  std::uint64_t write_failures() const { return write_failures_; }

 private:
  Participant& participant_;
  std::string vehicle_;
  fdds::DataReader* nav_r_ = nullptr;
  fdds::DataWriter* cmd_w_ = nullptr;
  fdds::WaitSet waitset_;
  class NavListener;
  std::unique_ptr<NavListener> listener_;
  std::mutex listen_mutex_;  // on_nav_; taken inside the reader's lock, never around it
  std::function<void(const NavState&)> on_nav_;
  std::atomic<std::uint64_t> rejected_{0};
  std::uint64_t write_failures_ = 0;

  std::optional<NavState> take_newest();
  void deliver();
};

struct HullCommand {
  std::size_t index = 0;
  double left_pct = 0.0;
  double right_pct = 0.0;
  double stamp_s = 0.0;
};

class SimBusLink {
 public:
  SimBusLink(Participant& participant, const std::vector<std::string>& vehicles);
  void publish_nav(std::size_t index, const NavState& nav, double course_over_ground_deg);
  /// The newest valid command per hull since the last call.
  std::vector<HullCommand> take_commands();
  std::uint64_t rejected() const { return rejected_; }
  /// Navigation samples whose write() failed (not sent).
  std::uint64_t write_failures() const { return write_failures_; }
  /// True once hull `index`'s agent reads its navigation and writes its commands.
  bool connected(std::size_t index) const;

 private:
  Participant& participant_;
  std::vector<std::string> vehicles_;
  std::vector<fdds::DataWriter*> nav_w_;
  std::vector<fdds::DataReader*> cmd_r_;
  std::uint64_t rejected_ = 0;
  std::uint64_t write_failures_ = 0;
};

/// Writes the sim clock on one participant (the sim server writes it on both networks).
class ClockWriter {
 public:
  explicit ClockWriter(Participant& participant);
  void publish(double sim_time_s, double warp, std::uint64_t step);
  /// Clock samples whose write() failed (not sent).
  std::uint64_t write_failures() const { return write_failures_; }

 private:
  fdds::DataWriter* writer_ = nullptr;
  std::uint64_t write_failures_ = 0;
};

/// Reads the sim clock (ground station, tools). Invalid samples are ignored.
class ClockReader {
 public:
  explicit ClockReader(Participant& participant);
  /// The newest sim time seen, waiting up to timeout_s of wall time for one if none yet.
  std::optional<double> now_s(double timeout_s);
  double warp() const { return warp_; }

 private:
  fdds::DataReader* reader_ = nullptr;
  fdds::WaitSet waitset_;
  std::optional<double> last_s_;
  double warp_ = 1.0;
};

}  // namespace convoy::dds
