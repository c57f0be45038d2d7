#include "convoy/gs/fleet_log.h"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/util/delimited_message_util.h>

#include <cmath>
#include <filesystem>
#include <iterator>
#include <limits>
#include <optional>
#include <stdexcept>

#include "convoy/common/validation.h"

namespace convoy::gs {

namespace pb = convoy::log;

namespace {

// The log's enums are the core's, in the same order, shifted by one: 0 means unset.
template <class Pb, class E>
Pb typed(E value) {
  return static_cast<Pb>(static_cast<int>(value) + 1);
}

// The typed value, else the text of an older log's legacy field, else nothing.
template <class E>
std::optional<E> read_typed(int value, int count, const std::string& legacy,
                            std::optional<E> (*from_text)(const std::string&)) {
  if (value >= 1 && value <= count) return static_cast<E>(value - 1);
  if (value == 0 && !legacy.empty()) return from_text(legacy);
  return std::nullopt;
}

}  // namespace

pb::FleetRecord to_record(const fleet::FleetMessage& message, double received_sim_s) {
  pb::FleetRecord r;
  r.set_received_sim_s(received_sim_s);
  std::visit(
      [&r](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, fleet::TrajectoryPoint>) {
          auto* p = r.mutable_trajectory_point();
          p->set_sender(m.sender);
          p->set_recipient(m.recipient);
          p->set_convoy_id(m.convoy_id);
          p->set_seq(m.seq);
          p->set_x_m(m.x_m);
          p->set_y_m(m.y_m);
          p->set_seed_time_s(m.seed_time_s);
          p->set_speed_mps(m.speed_mps);
          p->set_heading_deg(m.heading_deg);
          p->set_turn_rate_degps(m.turn_rate_degps);
        } else if constexpr (std::is_same_v<T, fleet::NeighbourError>) {
          auto* p = r.mutable_neighbour_error();
          p->set_vehicle(m.vehicle);
          p->set_rank(m.rank);
          p->set_range_error_m(m.range_error_m);
          p->set_speed_error_mps(m.speed_error_mps);
          p->set_stamp_s(m.stamp_s);
        } else if constexpr (std::is_same_v<T, fleet::NodeReport>) {
          auto* p = r.mutable_node_report();
          p->set_vehicle(m.vehicle);
          p->set_x_m(m.x_m);
          p->set_y_m(m.y_m);
          p->set_heading_deg(m.heading_deg);
          p->set_speed_mps(m.speed_mps);
          p->set_stamp_s(m.stamp_s);
          p->set_role(typed<pb::Role>(m.role));
        } else if constexpr (std::is_same_v<T, fleet::Task>) {
          auto* p = r.mutable_task();
          p->set_task_id(m.task_id);
          p->set_convoy(m.kind == fleet::TaskKind::kConvoy);
          p->set_issuer(m.issuer);
          p->set_posted_s(m.posted_s);
          for (const Point2& q : m.points) {
            p->add_points_xy_m(q.x_m);
            p->add_points_xy_m(q.y_m);
          }
          p->set_laps(m.laps);
          p->set_speed_mps(m.speed_mps);
          p->set_target(m.target);
          for (const auto& c : m.chain) p->add_chain(c);
          p->set_target_x_m(m.target_x_m);
          p->set_target_y_m(m.target_y_m);
        } else if constexpr (std::is_same_v<T, fleet::Bid>) {
          auto* p = r.mutable_bid();
          p->set_task_id(m.task_id);
          p->set_bidder(m.bidder);
          p->set_cost_m(m.cost_m);
          p->set_stamp_s(m.stamp_s);
        } else if constexpr (std::is_same_v<T, fleet::ConvoyStatus>) {
          auto* p = r.mutable_status();
          p->set_vehicle(m.vehicle);
          p->set_role(typed<pb::Role>(m.role));
          p->set_target(m.target);
          p->set_rank(m.rank);
          p->set_queue_length(m.queue_length);
          p->set_range_error_m(m.range_error_m);
          p->set_speed_error_mps(m.speed_error_mps);
          p->set_desired_speed_mps(m.desired_speed_mps);
          p->set_desired_heading_deg(m.desired_heading_deg);
          p->set_in_range(m.in_range);
          p->set_behaviours(m.behaviours);
          p->set_stamp_s(m.stamp_s);
          p->set_peers_heard(m.peers_heard);
          p->set_activity(typed<pb::Activity>(m.activity));
          p->set_halted(m.halted);
          p->set_last_command_id(m.last_command_id);
          p->set_route_complete(m.route_complete);
        } else if constexpr (std::is_same_v<T, fleet::GroundCommand>) {
          auto* p = r.mutable_ground_command();
          p->set_kind(typed<pb::CommandKind>(m.kind));
          p->set_stamp_s(m.stamp_s);
          p->set_command_id(m.command_id);
          p->set_vehicle(m.vehicle);
        }
      },
      message);
  return r;
}

bool from_record(const pb::FleetRecord& r, fleet::FleetMessage& out) {
  switch (r.sample_case()) {
    case pb::FleetRecord::kTrajectoryPoint: {
      const auto& p = r.trajectory_point();
      out = fleet::TrajectoryPoint{
          p.sender(), p.recipient(),   p.convoy_id(), p.seq(),         p.x_m(),
          p.y_m(),    p.seed_time_s(), p.speed_mps(), p.heading_deg(), p.turn_rate_degps()};
      return true;
    }
    case pb::FleetRecord::kNeighbourError: {
      const auto& p = r.neighbour_error();
      out = fleet::NeighbourError{p.vehicle(), p.rank(), p.range_error_m(), p.speed_error_mps(),
                                  p.stamp_s()};
      return true;
    }
    case pb::FleetRecord::kNodeReport: {
      const auto& p = r.node_report();
      const auto role = read_typed(p.role(), 4, p.legacy_mode(), fleet::role_from_string);
      if (!role) return false;
      out = fleet::NodeReport{p.vehicle(),   p.x_m(),     p.y_m(), p.heading_deg(),
                              p.speed_mps(), p.stamp_s(), *role};
      return true;
    }
    case pb::FleetRecord::kTask: {
      const auto& p = r.task();
      fleet::Task t;
      t.task_id = p.task_id();
      t.kind = p.convoy() ? fleet::TaskKind::kConvoy : fleet::TaskKind::kWaypoint;
      t.issuer = p.issuer();
      t.posted_s = p.posted_s();
      for (int i = 0; i + 1 < p.points_xy_m_size(); i += 2) {
        t.points.push_back({p.points_xy_m(i), p.points_xy_m(i + 1)});
      }
      t.laps = p.laps();
      t.speed_mps = p.speed_mps();
      t.target = p.target();
      t.chain.assign(p.chain().begin(), p.chain().end());
      t.target_x_m = p.target_x_m();
      t.target_y_m = p.target_y_m();
      out = t;
      return true;
    }
    case pb::FleetRecord::kBid: {
      const auto& p = r.bid();
      out = fleet::Bid{p.task_id(), p.bidder(), p.cost_m(), p.stamp_s()};
      return true;
    }
    case pb::FleetRecord::kStatus: {
      const auto& p = r.status();
      fleet::ConvoyStatus s;
      s.vehicle = p.vehicle();
      const auto role = read_typed(p.role(), 4, p.legacy_role(), fleet::role_from_string);
      if (!role) return false;
      s.role = *role;
      s.target = p.target();
      s.rank = p.rank();
      s.queue_length = p.queue_length();
      s.range_error_m = p.range_error_m();
      s.speed_error_mps = p.speed_error_mps();
      s.desired_speed_mps = p.desired_speed_mps();
      s.desired_heading_deg = p.desired_heading_deg();
      s.in_range = p.in_range();
      s.behaviours = p.behaviours();
      s.stamp_s = p.stamp_s();
      s.peers_heard = p.peers_heard();
      // Logs written before activities were recorded read as idle.
      if (p.activity() != pb::ACTIVITY_UNSPECIFIED || !p.legacy_activity().empty()) {
        const auto activity =
            read_typed(p.activity(), 6, p.legacy_activity(), fleet::activity_from_string);
        if (!activity) return false;
        s.activity = *activity;
      }
      s.halted = p.halted();
      s.last_command_id = p.last_command_id();
      s.route_complete = p.route_complete();
      out = s;
      return true;
    }
    case pb::FleetRecord::kGroundCommand: {
      const auto& p = r.ground_command();
      const auto kind = read_typed(p.kind(), 3, p.legacy_kind(), fleet::command_kind_from_string);
      if (!kind) return false;
      fleet::GroundCommand g;
      g.kind = *kind;
      g.stamp_s = p.stamp_s();
      g.command_id = p.command_id();
      g.vehicle = p.vehicle();
      out = g;
      return true;
    }
    default: return false;
  }
}

behaviours::Policy header_policy(const pb::LogHeader& header) {
  const auto text = [](const std::string& t) -> std::optional<behaviours::Policy> {
    try {
      return behaviours::policy_from_string(t);
    } catch (const ConfigError&) {
      return std::nullopt;
    }
  };
  const auto policy =
      read_typed<behaviours::Policy>(header.policy(), 3, header.legacy_policy(), +text);
  if (!policy) {
    throw std::runtime_error("log header: policy = " + std::to_string(header.policy()) + " \"" +
                             header.legacy_policy() + "\": names no policy (baseline, pd, pd_psc)");
  }
  return *policy;
}

void set_header_policy(pb::LogHeader& header, behaviours::Policy policy) {
  header.set_policy(typed<pb::Policy>(policy));
}

LogWriter::LogWriter(const std::string& path, const pb::LogHeader& header, LogMode mode)
    : path_(path) {
  std::error_code ec;
  if (mode == LogMode::kAppend && std::filesystem::exists(path, ec)) {
    const FleetLog old = read_log(path);
    if (old.header.mission() != header.mission() || old.header.vehicles() != header.vehicles()) {
      throw std::runtime_error("log: " + path + " is the log of " + old.header.mission() + " (" +
                               std::to_string(old.header.vehicles()) + " vehicles), not of " +
                               header.mission() + " (" + std::to_string(header.vehicles()) +
                               "): give another --out");
    }
    cut_bytes_ = std::filesystem::file_size(path) - old.whole_bytes;
    if (cut_bytes_ > 0) std::filesystem::resize_file(path, old.whole_bytes);
    appended_to_ = old.records;
    out_.open(path, std::ios::binary | std::ios::app);
    if (!out_) throw std::runtime_error("log: cannot append to " + path);
    return;
  }
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("log: cannot create " + path);
  pb::FleetRecord r;
  *r.mutable_header() = header;
  write_record(r);
  out_.flush();
}

LogWriter::~LogWriter() {
  close();
}

void LogWriter::write_record(const pb::FleetRecord& r) {
  if (!google::protobuf::util::SerializeDelimitedToOstream(r, &out_)) {
    throw std::runtime_error("log: write to " + path_ + " failed");
  }
  ++records_;
}

void LogWriter::write(const fleet::FleetMessage& message, double received_sim_s) {
  write_record(to_record(message, received_sim_s));
  if (records_ % 256 == 0) out_.flush();
}

void LogWriter::flush() {
  if (out_.is_open()) out_.flush();
}

void LogWriter::close() {
  if (out_.is_open()) {
    out_.flush();
    out_.close();
  }
}

FleetLog read_log(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("log: cannot open " + path);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_log(bytes, path);
}

FleetLog parse_log(const std::string& bytes, const std::string& path) {
  FleetLog log;
  google::protobuf::io::CodedInputStream coded(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                               static_cast<int>(bytes.size()));
  coded.SetTotalBytesLimit(std::numeric_limits<int>::max());
  std::size_t offset = 0;
  for (std::uint64_t n = 1; offset < bytes.size(); ++n) {
    std::uint32_t length = 0;
    if (!coded.ReadVarint32(&length)) {
      log.truncated = true;  // the length itself was cut short
      break;
    }
    const std::size_t start = static_cast<std::size_t>(coded.CurrentPosition());
    if (start + length > bytes.size()) {
      log.truncated = true;  // what a writer killed mid-record leaves
      break;
    }
    pb::FleetRecord r;
    if (!r.ParseFromArray(bytes.data() + start, static_cast<int>(length))) {
      throw std::runtime_error("log: " + path + ": record " + std::to_string(n) + " is corrupt");
    }
    coded.Skip(static_cast<int>(length));
    offset = start + length;
    log.whole_bytes = offset;
    log.records = n;
    if (n == 1) {
      if (!r.has_header()) {
        throw std::runtime_error("log: " + path + ": no header (not a convoy_gs log)");
      }
      log.header = r.header();
      continue;
    }
    LoggedMessage m;
    m.received_sim_s = r.received_sim_s();
    if (!from_record(r, m.message)) continue;
    if (!std::isfinite(m.received_sim_s)) {
      ++log.rejected.non_finite;
      continue;
    }
    if (fleet::sanitize(m.message, log.rejected)) log.messages.push_back(std::move(m));
  }
  if (offset == 0) throw std::runtime_error("log: " + path + ": empty (not a convoy_gs log)");
  return log;
}

}  // namespace convoy::gs
