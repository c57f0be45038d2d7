#include "convoy/dds/dds_fleet_port.h"

#include <chrono>
#include <cmath>

#include <fastdds/dds/core/status/LivelinessChangedStatus.hpp>

#include "convoy/dds/topics.h"
#include "convoy/dds/wire.h"
#include "convoy/dds/writer_identity.h"
#include "convoy_typesPubSubTypes.h"

namespace convoy::dds {

using eprosima::fastrtps::types::ReturnCode_t;

namespace {

template <class W>
std::uint32_t serialized_bytes(fdds::DataWriter* writer, W& sample) {
  return writer->get_type()->getSerializedSizeProvider(&sample)();
}

}  // namespace

// Maps node-report writers to vehicles as their samples arrive, and turns a writer's lost
// liveliness into the vehicle's name (called on a DDS thread).
class DdsFleetPort::NodeReportListener : public fdds::DataReaderListener {
 public:
  // A writer that stops asserting liveliness (a killed process), or one that goes away.
  void on_liveliness_changed(fdds::DataReader*,
                             const fdds::LivelinessChangedStatus& status) override {
    if (status.not_alive_count_change > 0 || status.alive_count_change < 0) {
      lose(status.last_publication_handle);
    }
  }
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& status) override {
    if (status.current_count_change < 0) lose(status.last_publication_handle);
  }
  void lose(const fdds::InstanceHandle_t& writer) {
    std::lock_guard<std::mutex> lock(mutex);
    const auto it = writers.find(writer);
    if (it == writers.end()) return;
    lost.push_back(it->second);
    writers.erase(it);
  }
  // `writer` speaks for `vehicle`. Another writer speaking for it before means its process
  // restarted under the same name (a new participant): the old one, and its place in the
  // convoy, are gone, though its liveliness may not have lapsed yet. The old writer is
  // forgotten, so its lapse later is not taken for the new one's.
  void heard(const fdds::InstanceHandle_t& writer, const std::string& vehicle) {
    std::lock_guard<std::mutex> lock(mutex);
    for (auto it = writers.begin(); it != writers.end();) {
      if (it->second == vehicle && it->first != writer) {
        lost.push_back(vehicle);
        it = writers.erase(it);
      } else {
        ++it;
      }
    }
    writers[writer] = vehicle;
  }
  std::mutex mutex;
  std::map<fdds::InstanceHandle_t, std::string> writers;
  std::vector<std::string> lost;
};

DdsFleetPort::DdsFleetPort(Participant& p, std::string self, FleetEndpoint endpoint)
    : participant_(p), self_(std::move(self)), report_listener_(new NodeReportListener) {
  auto* points = p.topic<convoy_idl::TrajectoryPointPubSubType>(kTrajectoryPointTopic);
  auto* errors = p.topic<convoy_idl::NeighbourErrorPubSubType>(kNeighbourErrorTopic);
  auto* reports = p.topic<convoy_idl::NodeReportPubSubType>(kNodeReportTopic);
  auto* tasks = p.topic<convoy_idl::TaskPubSubType>(kTaskTopic);
  auto* bids = p.topic<convoy_idl::BidPubSubType>(kBidTopic);
  auto* status = p.topic<convoy_idl::ConvoyStatusPubSubType>(kConvoyStatusTopic);
  auto* commands = p.topic<convoy_idl::GroundCommandPubSubType>(kGroundCommandTopic);
  const bool vehicle = endpoint == FleetEndpoint::kVehicle || endpoint == FleetEndpoint::kAll;
  const bool ground = endpoint == FleetEndpoint::kGroundStation || endpoint == FleetEndpoint::kAll;
  const bool reads_status = endpoint != FleetEndpoint::kVehicle;
  if (vehicle) {
    point_w_ = p.writer(points, kRoleTrajectoryPoint);
    error_w_ = p.writer(errors, kRoleNeighbourError);
    report_w_ = p.writer(reports, kRoleNodeReport);
    bid_w_ = p.writer(bids, kRoleBid);
    status_w_ = p.writer(status, kRoleConvoyStatus);
  }
  if (vehicle || ground) task_w_ = p.writer(tasks, kRoleTask);
  if (ground) command_w_ = p.writer(commands, kRoleGroundCommand);
  point_r_ = p.reader(points, kRoleTrajectoryPoint);
  error_r_ = p.reader(errors, kRoleNeighbourError);
  report_r_ =
      p.reader(reports, kRoleNodeReport, report_listener_.get(),
               fdds::StatusMask::liveliness_changed() << fdds::StatusMask::subscription_matched());
  task_r_ = p.reader(tasks, kRoleTask);
  bid_r_ = p.reader(bids, kRoleBid);
  if (reads_status) status_r_ = p.reader(status, kRoleConvoyStatus);
  command_r_ = p.reader(commands, kRoleGroundCommand);
  for (fdds::DataReader* r :
       {point_r_, error_r_, report_r_, task_r_, bid_r_, status_r_, command_r_}) {
    if (r == nullptr) continue;
    r->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
    waitset_.attach_condition(r->get_statuscondition());
  }
}

DdsFleetPort::~DdsFleetPort() {
  // Listeners must not fire into a destroyed object: detach before the members go.
  if (report_r_ != nullptr) report_r_->set_listener(nullptr);
  for (fdds::DataReader* r :
       {point_r_, error_r_, report_r_, task_r_, bid_r_, status_r_, command_r_}) {
    if (r != nullptr) waitset_.detach_condition(r->get_statuscondition());
  }
}

void DdsFleetPort::flush_points() {
  if (point_w_ == nullptr && !pending_points_.empty()) {
    pending_points_.clear();
    throw DdsError("dds: fleet endpoint '" + self_ + "' does not write trajectory_point");
  }
  while (!pending_points_.empty()) {
    convoy_idl::TrajectoryPoint w = to_wire(pending_points_.front());
    if (point_w_->write(&w) != true) {
      std::lock_guard<std::mutex> lock(mutex_);
      ++counters_.write_failures;
      return;  // history full: try again on the next call
    }
    std::lock_guard<std::mutex> lock(mutex_);
    ++counters_.published;
    ++counters_.published_by_kind["trajectory_point"];
    counters_.published_bytes += serialized_bytes(point_w_, w);
    pending_points_.pop_front();
  }
}

void DdsFleetPort::publish(const fleet::FleetMessage& message) {
  if (const auto* p = std::get_if<fleet::TrajectoryPoint>(&message)) {
    pending_points_.push_back(*p);
    flush_points();
    return;
  }
  std::uint32_t bytes = 0;
  bool written = false;
  auto send = [this, &bytes, &written, &message](fdds::DataWriter* writer, auto wire) {
    if (writer == nullptr) {
      throw DdsError("dds: fleet endpoint '" + self_ + "' does not write " +
                     fleet::kind_name(message));
    }
    written = writer->write(&wire);
    bytes = serialized_bytes(writer, wire);
  };
  std::visit(
      [&](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, fleet::NeighbourError>) send(error_w_, to_wire(m));
        if constexpr (std::is_same_v<T, fleet::NodeReport>) send(report_w_, to_wire(m));
        if constexpr (std::is_same_v<T, fleet::Task>) send(task_w_, to_wire(m));
        if constexpr (std::is_same_v<T, fleet::Bid>) send(bid_w_, to_wire(m));
        if constexpr (std::is_same_v<T, fleet::ConvoyStatus>) send(status_w_, to_wire(m));
        if constexpr (std::is_same_v<T, fleet::GroundCommand>) {
          send(command_w_, to_wire(m, self_));
        }
      },
      message);
  std::lock_guard<std::mutex> lock(mutex_);
  if (!written) {
    ++counters_.write_failures;
    return;
  }
  ++counters_.published;
  ++counters_.published_by_kind[fleet::kind_name(message)];
  counters_.published_bytes += bytes;
}

std::vector<fleet::FleetMessage> DdsFleetPort::take_inbox() {
  flush_points();
  std::vector<fleet::FleetMessage> inbox;
  std::uint64_t unknown = 0;
  std::uint64_t forged = 0;
  // Secured, a sample (or a dispose) counts only if its writer's certificate may have
  // written it.
  const auto authentic = [this, &forged](const fleet::FleetMessage& m,
                                         const fdds::SampleInfo& info) {
    if (!participant_.secured()) return true;
    const auto who = participant_.writer_identity(info);
    if (who && may_write(*who, m)) return true;
    ++forged;
    return false;
  };
  const auto accept = [&inbox, &authentic](fleet::FleetMessage&& m, const fdds::SampleInfo& info) {
    if (authentic(m, info)) inbox.emplace_back(std::move(m));
  };
  auto add = [&accept, &unknown, this](auto* type, fdds::DataReader* reader) {
    using Sample = typename std::remove_pointer_t<decltype(type)>::type;
    std::vector<fdds::SampleInfo> infos;
    const std::vector<Sample> samples = take_all<Sample>(reader, &participant_, &infos);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      auto m = from_wire(samples[i]);
      if constexpr (std::is_same_v<decltype(m), fleet::FleetMessage> ||
                    !requires { m.has_value(); }) {
        accept(fleet::FleetMessage(std::move(m)), infos[i]);
      } else if (m) {
        accept(fleet::FleetMessage(std::move(*m)), infos[i]);
      } else {
        ++unknown;
      }
    }
  };
  add(static_cast<convoy_idl::TaskPubSubType*>(nullptr), task_r_);
  add(static_cast<convoy_idl::BidPubSubType*>(nullptr), bid_r_);
  add(static_cast<convoy_idl::TrajectoryPointPubSubType*>(nullptr), point_r_);
  add(static_cast<convoy_idl::NeighbourErrorPubSubType*>(nullptr), error_r_);
  if (status_r_ != nullptr)
    add(static_cast<convoy_idl::ConvoyStatusPubSubType*>(nullptr), status_r_);
  add(static_cast<convoy_idl::GroundCommandPubSubType*>(nullptr), command_r_);

  // Node reports by hand: their infos map writers to vehicles, and an instance whose writers
  // are all gone means that vehicle left.
  convoy_idl::NodeReport report;
  fdds::SampleInfo info;
  while (report_r_->take_next_sample(&report, &info) == ReturnCode_t::RETCODE_OK) {
    if (participant_.is_own(info)) continue;
    if (info.valid_data) {
      auto m = from_wire(report);
      if (!m) {
        ++unknown;
        continue;
      }
      // A writer speaks for a vehicle (its liveliness is that vehicle's) only once authentic.
      if (!authentic(*m, info)) continue;
      report_listener_->heard(info.publication_handle, report.vehicle());
      inbox.emplace_back(std::move(*m));
    } else if (info.instance_state != fdds::ALIVE_INSTANCE_STATE) {
      convoy_idl::NodeReport key;
      if (report_r_->get_key_value(&key, info.instance_handle) != ReturnCode_t::RETCODE_OK) {
        continue;
      }
      // A forger's writer disposes the instance it wrote as it goes: not the vehicle leaving.
      fleet::NodeReport gone;
      gone.vehicle = key.vehicle();
      if (!authentic(fleet::FleetMessage(gone), info)) continue;
      std::lock_guard<std::mutex> lock(report_listener_->mutex);
      report_listener_->lost.push_back(key.vehicle());
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  counters_.received += inbox.size();
  counters_.unknown_kind += unknown;
  counters_.forged += forged;
  return inbox;
}

std::vector<std::string> DdsFleetPort::take_lost_peers() {
  std::lock_guard<std::mutex> lock(report_listener_->mutex);
  std::vector<std::string> out;
  out.swap(report_listener_->lost);
  return out;
}

void DdsFleetPort::wait_for_data(double timeout_s) {
  fdds::ConditionSeq active;
  const double whole = std::floor(timeout_s);
  waitset_.wait(active, eprosima::fastrtps::Duration_t(
                            static_cast<std::int32_t>(whole),
                            static_cast<std::uint32_t>((timeout_s - whole) * 1e9)));
}

void DdsFleetPort::wait_for_acknowledgments(double timeout_s) {
  const double whole = std::floor(timeout_s);
  const eprosima::fastrtps::Duration_t d(static_cast<std::int32_t>(whole),
                                         static_cast<std::uint32_t>((timeout_s - whole) * 1e9));
  for (fdds::DataWriter* w : {point_w_, task_w_, bid_w_, command_w_})
    if (w != nullptr) w->wait_for_acknowledgments(d);
}

FleetPortCounters DdsFleetPort::counters() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counters_;
}

int DdsFleetPort::matched_point_readers() const {
  fdds::PublicationMatchedStatus s;
  if (point_w_ == nullptr) return 0;
  point_w_->get_publication_matched_status(s);
  return s.current_count;
}

}  // namespace convoy::dds
