#include "convoy/mission/mission_loader.h"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string_view>
#include <system_error>
#include <utility>

#include "convoy/common/validation.h"
#include "mission.pb.h"

namespace convoy::mission {

namespace {

namespace pb = convoy::mission_pb;
using behaviours::Point2;
using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::RepeatedPtrField;
using google::protobuf::TextFormat;

std::string quoted(std::string_view text) {
  return quote_value(text);
}

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

bool parse_finite(std::string_view s, double& out) {
  s = trim(s);
  if (s.empty()) return false;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), out);
  return res.ec == std::errc() && res.ptr == s.data() + s.size() && std::isfinite(out);
}

// Keeps the first error of the text parser, with its 1-based line and column.
class FirstErrorCollector final : public google::protobuf::io::ErrorCollector {
 public:
  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override {
    if (!error_.empty()) return;
    std::string located(1, ':');
    if (line >= 0) {
      located += std::to_string(line + 1);
      located += ':';
      located += std::to_string(column + 1);
      located += ':';
    }
    located += ' ';
    located += message;
    error_ = std::move(located);
  }
  void AddWarning(int, google::protobuf::io::ColumnNumber, const std::string&) override {}

  /// ":LINE:COL: message" (": message" without a location), to follow the file name.
  std::string error() const { return error_.empty() ? ": cannot parse" : error_; }

 private:
  std::string error_;
};

// Config-struct keys (as validate() names them) whose mission-file field has another name.
// Keys not listed are the same in both (environment.*, comms.*, baseline.*, ...).
struct KeyRename {
  std::string_view config_key;
  std::string_view file_key;
};

constexpr KeyRename kKeyRenames[] = {
    {"vehicles", "vehicle"},
    {"waypoint.points", "circuit"},
    {"waypoint.laps", "laps"},
    {"waypoint.speed_mps", "nominal_speed_mps"},
    {"convoy_pd.nominal_speed_mps", "nominal_speed_mps"},
    {"convoy_pd.max_speed_mps", "max_speed_mps"},
    {"convoy_pd.ideal_range_m", "ideal_range_m"},
    {"convoy_pd.point_spacing_m", "point_spacing_m"},
    {"convoy_pd.full_stop_range_m", "full_stop_range_m"},
    {"convoy_pd.capture_range_m", "capture_range_m"},
    {"convoy_pd.slip_range_m", "slip_range_m"},
    {"convoy_pd.max_lag_m", "max_lag_m"},
    {"convoy_pd.kp1", "gains.kp1"},
    {"convoy_pd.kp2", "gains.kp2"},
    {"convoy_pd.kd1", "gains.kd1"},
    {"convoy_pd.kd2", "gains.kd2"},
    {"convoy_pd.coupling_case", "gains.coupling_case"},
    {"convoy_pd.kpc_lead", "gains.kpc_lead"},
    {"convoy_pd.kdc_lead", "gains.kdc_lead"},
    {"convoy_pd.kpc_trail", "gains.kpc_trail"},
    {"convoy_pd.kdc_trail", "gains.kdc_trail"},
    {"convoy_pd.neighbour_timeout_s", "gains.neighbour_timeout_s"},
    {"convoy_pd.error_publish_period_s", "gains.error_publish_period_s"},
    {"convoy_pd.turn_rate_time_constant_s", "turn_rate_time_constant_s"},
    {"convoy_pd.empty_queue_speed_fraction", "empty_queue_speed_fraction"},
    {"convoy_pd.course_base_width_deg", "convoy_course_base_width_deg"},
    {"convoy_pd.course_lookahead_m", "course_lookahead_m"},
    {"convoy_pd.course_extension_chord_m", "course_extension_chord_m"},
    {"convoy_pd.join_turn_lead_m", "join_turn_lead_m"},
    {"convoy_pd.empty_queue_hold_range_m", "empty_queue_hold_range_m"},
    {"convoy_pd.coupling_error_limit_m", "gains.coupling_error_limit_m"},
    {"frontseat.heading_pid.kp", "frontseat.heading_kp"},
    {"frontseat.heading_pid.ki", "frontseat.heading_ki"},
    {"frontseat.heading_pid.kd", "frontseat.heading_kd"},
    {"frontseat.heading_pid.integral_limit", "frontseat.heading_integral_limit"},
    {"frontseat.speed_pid.kp", "frontseat.speed_kp"},
    {"frontseat.speed_pid.ki", "frontseat.speed_ki"},
    {"frontseat.speed_pid.kd", "frontseat.speed_kd"},
    {"frontseat.speed_pid.integral_limit", "frontseat.speed_integral_limit"},
    {"convoy_pd.priority", "convoy_priority"},
};

// key is prefix, or prefix followed by a ".field" or "[index]" component.
bool has_component_prefix(std::string_view key, std::string_view prefix) {
  if (!key.starts_with(prefix)) return false;
  return key.size() == prefix.size() || key[prefix.size()] == '.' || key[prefix.size()] == '[';
}

// Line (1-based) of every field present in the file, by field path: "laps", "gains.kp1",
// "vehicle[1].name", and "vehicle" for the first element of a repeated field.
void record_lines(const Message& message, const TextFormat::ParseInfoTree& tree,
                  const std::string& prefix, std::map<std::string, int>& lines) {
  const google::protobuf::Reflection* reflection = message.GetReflection();
  std::vector<const FieldDescriptor*> fields;
  reflection->ListFields(message, &fields);
  for (const FieldDescriptor* field : fields) {
    const std::string path = prefix + field->name();
    const bool is_message = field->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE;
    if (field->is_repeated()) {
      for (int i = 0; i < reflection->FieldSize(message, field); ++i) {
        const std::string element = path + "[" + std::to_string(i) + "]";
        const int line = tree.GetLocation(field, i).line;
        if (line >= 0) {
          lines.emplace(path, line + 1);
          lines[element] = line + 1;
        }
        const TextFormat::ParseInfoTree* nested = tree.GetTreeForNested(field, i);
        if (is_message && nested != nullptr) {
          record_lines(reflection->GetRepeatedMessage(message, field, i), *nested, element + ".",
                       lines);
        }
      }
    } else {
      const int line = tree.GetLocation(field, -1).line;
      if (line >= 0) lines[path] = line + 1;
      const TextFormat::ParseInfoTree* nested = tree.GetTreeForNested(field, -1);
      if (is_message && nested != nullptr) {
        record_lines(reflection->GetMessage(message, field), *nested, path + ".", lines);
      }
    }
  }
}

void read_waypoint(const pb::Waypoint& in, behaviours::WaypointParams& out) {
  if (in.has_capture_radius_m()) out.capture_radius_m = in.capture_radius_m();
  if (in.has_slip_radius_m()) out.slip_radius_m = in.slip_radius_m();
  if (in.has_lead_distance_m()) out.lead_distance_m = in.lead_distance_m();
  if (in.has_priority()) out.priority = in.priority();
}

void read_convoy_pd(const pb::Mission& in, behaviours::ConvoyPdParams& out) {
  if (in.has_nominal_speed_mps()) out.nominal_speed_mps = in.nominal_speed_mps();
  if (in.has_ideal_range_m()) out.ideal_range_m = in.ideal_range_m();
  if (in.has_point_spacing_m()) out.point_spacing_m = in.point_spacing_m();
  if (in.has_capture_range_m()) out.capture_range_m = in.capture_range_m();
  if (in.has_slip_range_m()) out.slip_range_m = in.slip_range_m();
  if (in.has_max_lag_m()) out.max_lag_m = in.max_lag_m();
  if (in.has_max_speed_mps()) out.max_speed_mps = in.max_speed_mps();
  if (in.has_full_stop_range_m()) out.full_stop_range_m = in.full_stop_range_m();
  if (in.has_turn_rate_time_constant_s()) {
    out.turn_rate_time_constant_s = in.turn_rate_time_constant_s();
  }
  if (in.has_empty_queue_speed_fraction()) {
    out.empty_queue_speed_fraction = in.empty_queue_speed_fraction();
  }
  if (in.has_convoy_course_base_width_deg()) {
    out.course_base_width_deg = in.convoy_course_base_width_deg();
  }
  if (in.has_convoy_priority()) out.priority = in.convoy_priority();
  if (in.has_course_lookahead_m()) out.course_lookahead_m = in.course_lookahead_m();
  if (in.has_course_extension_chord_m()) {
    out.course_extension_chord_m = in.course_extension_chord_m();
  }
  if (in.has_empty_queue_hold_range_m()) {
    out.empty_queue_hold_range_m = in.empty_queue_hold_range_m();
  }
  if (in.has_join_turn_lead_m()) out.join_turn_lead_m = in.join_turn_lead_m();

  const pb::Gains& g = in.gains();
  if (g.has_kp1()) out.kp1 = g.kp1();
  if (g.has_kp2()) out.kp2 = g.kp2();
  if (g.has_kd1()) out.kd1 = g.kd1();
  if (g.has_kd2()) out.kd2 = g.kd2();
  if (g.has_coupling()) out.coupling = g.coupling();
  if (g.has_coupling_case()) out.coupling_case = g.coupling_case();
  if (g.has_kpc_lead()) out.kpc_lead = g.kpc_lead();
  if (g.has_kdc_lead()) out.kdc_lead = g.kdc_lead();
  if (g.has_kpc_trail()) out.kpc_trail = g.kpc_trail();
  if (g.has_kdc_trail()) out.kdc_trail = g.kdc_trail();
  if (g.has_coupling_error_limit_m()) out.coupling_error_limit_m = g.coupling_error_limit_m();
  if (g.has_neighbour_timeout_s()) out.neighbour_timeout_s = g.neighbour_timeout_s();
  if (g.has_error_publish_period_s()) out.error_publish_period_s = g.error_publish_period_s();
}

void read_baseline(const pb::Baseline& in, behaviours::BaselineParams& out) {
  if (in.has_hold_range_m()) out.hold_range_m = in.hold_range_m();
  if (in.has_full_stop_range_m()) out.full_stop_range_m = in.full_stop_range_m();
  if (in.has_slower_range_m()) out.slower_range_m = in.slower_range_m();
  if (in.has_ideal_range_m()) out.ideal_range_m = in.ideal_range_m();
  if (in.has_faster_range_m()) out.faster_range_m = in.faster_range_m();
  if (in.has_full_lag_range_m()) out.full_lag_range_m = in.full_lag_range_m();
  if (in.has_lag_speed_delta_mps()) out.lag_speed_delta_mps = in.lag_speed_delta_mps();
  if (in.has_lead_speed_window_s()) out.lead_speed_window_s = in.lead_speed_window_s();
  if (in.has_inter_mark_range_m()) out.inter_mark_range_m = in.inter_mark_range_m();
  if (in.has_capture_range_m()) out.capture_range_m = in.capture_range_m();
  if (in.has_slip_range_m()) out.slip_range_m = in.slip_range_m();
  if (in.has_tail_length_max_m()) out.tail_length_max_m = in.tail_length_max_m();
  if (in.has_max_speed_mps()) out.max_speed_mps = in.max_speed_mps();
  if (in.has_course_base_width_deg()) out.course_base_width_deg = in.course_base_width_deg();
  if (in.has_priority()) out.priority = in.priority();
}

void read_collision_avoidance(const pb::CollisionAvoidance& in,
                              behaviours::CollisionAvoidanceParams& out) {
  if (in.has_outer_range_m()) out.outer_range_m = in.outer_range_m();
  if (in.has_inner_range_m()) out.inner_range_m = in.inner_range_m();
  if (in.has_completed_range_m()) out.completed_range_m = in.completed_range_m();
  if (in.has_min_util_cpa_m()) out.min_util_cpa_m = in.min_util_cpa_m();
  if (in.has_max_util_cpa_m()) out.max_util_cpa_m = in.max_util_cpa_m();
  if (in.has_horizon_s()) out.horizon_s = in.horizon_s();
  if (in.has_contact_timeout_s()) out.contact_timeout_s = in.contact_timeout_s();
  if (in.has_priority()) out.priority = in.priority();
  if (in.has_committed_time_s()) out.committed_time_s = in.committed_time_s();
  if (in.has_turn_rate_degps()) out.turn_rate_degps = in.turn_rate_degps();
}

void read_environment(const pb::Environment& in, EnvironmentParams& out) {
  if (in.has_current_east_mps()) out.current_east_mps = in.current_east_mps();
  if (in.has_current_north_mps()) out.current_north_mps = in.current_north_mps();
  if (in.has_wind_mean_speed_mps()) out.wind_mean_speed_mps = in.wind_mean_speed_mps();
  if (in.has_wind_from_deg()) out.wind_from_deg = in.wind_from_deg();
  if (in.has_gust_speed_std_mps()) out.gust_speed_std_mps = in.gust_speed_std_mps();
  if (in.has_gust_direction_std_deg()) out.gust_direction_std_deg = in.gust_direction_std_deg();
  if (in.has_gust_time_constant_s()) out.gust_time_constant_s = in.gust_time_constant_s();
  if (in.has_air_density_kg_m3()) out.air_density_kg_m3 = in.air_density_kg_m3();
}

void read_comms(const pb::Comms& in, fleet::CommsParams& out) {
  if (in.has_drop_fraction()) out.drop_fraction = in.drop_fraction();
  if (in.has_latency_s()) out.latency_s = in.latency_s();
  if (in.has_range_m()) out.range_m = in.range_m();
  if (in.has_critical_range_m()) out.critical_range_m = in.critical_range_m();
}

void read_frontseat(const pb::Frontseat& in, frontseat::FrontseatParams& out) {
  if (in.has_heading_kp()) out.heading_pid.kp = in.heading_kp();
  if (in.has_heading_ki()) out.heading_pid.ki = in.heading_ki();
  if (in.has_heading_kd()) out.heading_pid.kd = in.heading_kd();
  if (in.has_heading_integral_limit()) out.heading_pid.integral_limit = in.heading_integral_limit();
  if (in.has_speed_kp()) out.speed_pid.kp = in.speed_kp();
  if (in.has_speed_ki()) out.speed_pid.ki = in.speed_ki();
  if (in.has_speed_kd()) out.speed_pid.kd = in.speed_kd();
  if (in.has_speed_integral_limit()) out.speed_pid.integral_limit = in.speed_integral_limit();
  if (in.has_speed_mode()) {
    out.speed_mode = in.speed_mode() == pb::Frontseat::SPEED_FACTOR
                         ? frontseat::SpeedMode::kSpeedFactor
                         : frontseat::SpeedMode::kIncrementalPid;
  }
  if (in.has_speed_factor_pct_per_mps()) {
    out.speed_factor_pct_per_mps = in.speed_factor_pct_per_mps();
  }
  if (in.has_max_rudder_deg()) out.max_rudder_deg = in.max_rudder_deg();
  if (in.has_full_mix_rudder_deg()) out.full_mix_rudder_deg = in.full_mix_rudder_deg();
  if (in.has_heading_derivative_on_measurement()) {
    out.heading_derivative_on_measurement = in.heading_derivative_on_measurement();
  }
}

void read_auction(const pb::Auction& in, auction::AuctionParams& out) {
  if (in.has_bid_window_s()) out.bid_window_s = in.bid_window_s();
  if (in.has_rebid_period_s()) out.rebid_period_s = in.rebid_period_s();
  if (in.has_turn_radius_m()) out.turn_radius_m = in.turn_radius_m();
  if (in.has_reopen_period_s()) out.reopen_period_s = in.reopen_period_s();
}

// Turns a parsed mission file into a validated MissionConfig; every error names the file and,
// where the field is in the file, its line.
class MissionReader {
 public:
  MissionReader(std::string source, const pb::Mission& file, const TextFormat::ParseInfoTree& tree)
      : source_(std::move(source)), file_(file) {
    record_lines(file_, tree, "", lines_);
  }

  MissionConfig read() const {
    MissionConfig cfg;
    if (file_.has_name()) cfg.name = file_.name();
    for (const pb::Vehicle& v : file_.vehicle()) {
      VehicleStart start;
      if (v.has_name()) start.name = v.name();
      if (v.has_x_m()) start.x_m = v.x_m();
      if (v.has_y_m()) start.y_m = v.y_m();
      if (v.has_heading_deg()) start.heading_deg = v.heading_deg();
      if (v.has_start_s()) start.start_s = v.start_s();
      if (v.has_home()) start.home = Point2{v.home().x_m(), v.home().y_m()};
      cfg.vehicles.push_back(start);
    }

    cfg.waypoint.points = read_points(file_.circuit(), file_.has_circuit_points(),
                                      file_.circuit_points(), "circuit", "circuit_points");
    if (file_.has_laps()) cfg.waypoint.laps = file_.laps();
    if (file_.has_nominal_speed_mps()) cfg.waypoint.speed_mps = file_.nominal_speed_mps();
    read_waypoint(file_.waypoint(), cfg.waypoint);

    if (file_.has_policy()) cfg.policy = read_policy();
    read_convoy_pd(file_, cfg.convoy_pd);
    read_baseline(file_.baseline(), cfg.baseline);
    read_collision_avoidance(file_.collision_avoidance(), cfg.collision_avoidance);

    const pb::OpRegion& region = file_.op_region();
    cfg.op_region.polygon =
        read_points(region.polygon(), region.has_polygon_points(), region.polygon_points(),
                    "op_region.polygon", "op_region.polygon_points");
    if (region.has_mode()) cfg.op_region.mode = read_mode(region.mode());
    if (region.has_priority()) cfg.op_region.priority = region.priority();
    if (region.has_recover_course_tolerance_deg()) {
      cfg.op_region.recover_course_tolerance_deg = region.recover_course_tolerance_deg();
    }

    read_environment(file_.environment(), cfg.environment);
    read_comms(file_.comms(), cfg.comms);
    read_auction(file_.auction(), cfg.auction);
    read_frontseat(file_.frontseat(), cfg.frontseat);

    if (file_.has_control_period_s()) cfg.control_period_s = file_.control_period_s();
    if (file_.has_task_time_s()) cfg.task_time_s = file_.task_time_s();
    if (file_.has_duration_s()) cfg.duration_s = file_.duration_s();
    if (file_.has_seed()) cfg.seed = file_.seed();
    cfg.environment.seed = cfg.seed;

    try {
      cfg.validate();
    } catch (const ConfigError& e) {
      fail_from_config(e.what());
    }
    return cfg;
  }

 private:
  std::vector<Point2> read_points(const RepeatedPtrField<pb::Point>& list, bool has_string,
                                  const std::string& text, const std::string& list_key,
                                  const std::string& string_key) const {
    if (has_string && !list.empty()) {
      fail_at(string_key, string_key + " = " + quoted(text) + ": give either " + list_key +
                              " points or " + string_key + ", not both");
    }
    if (has_string) {
      try {
        return parse_point_string(text, string_key);
      } catch (const ConfigError& e) {
        fail_at(string_key, e.what());
      }
    }
    std::vector<Point2> points;
    for (const pb::Point& p : list) {
      Point2 point;
      if (p.has_x_m()) point.x_m = p.x_m();
      if (p.has_y_m()) point.y_m = p.y_m();
      points.push_back(point);
    }
    return points;
  }

  behaviours::Policy read_policy() const {
    switch (file_.policy()) {
      case pb::Mission::BASELINE: return behaviours::Policy::kBaseline;
      case pb::Mission::PD: return behaviours::Policy::kPd;
      case pb::Mission::PD_PSC: return behaviours::Policy::kPdPsc;
      default: break;
    }
    fail_at("policy",
            "policy = " + enum_text(pb::Mission::Policy_Name(file_.policy()), file_.policy()) +
                ": must be BASELINE, PD or PD_PSC");
  }

  behaviours::OpRegionMode read_mode(pb::OpRegion::Mode mode) const {
    switch (mode) {
      case pb::OpRegion::ALL_STOP: return behaviours::OpRegionMode::kAllStop;
      case pb::OpRegion::RECOVER: return behaviours::OpRegionMode::kRecover;
      default: break;
    }
    fail_at("op_region.mode", "op_region.mode = " + enum_text(pb::OpRegion::Mode_Name(mode), mode) +
                                  ": must be ALL_STOP or RECOVER");
  }

  static std::string enum_text(const std::string& name, int value) {
    return name.empty() ? std::to_string(value) : name;
  }

  // The mission-file field a config key (as validate() names it) came from.
  std::string file_key_for(std::string_view config_key) const {
    if (file_.has_circuit_points() && has_component_prefix(config_key, "waypoint.points")) {
      return "circuit_points";
    }
    if (file_.op_region().has_polygon_points() &&
        has_component_prefix(config_key, "op_region.polygon")) {
      return "op_region.polygon_points";
    }
    for (const KeyRename& rename : kKeyRenames) {
      if (has_component_prefix(config_key, rename.config_key)) {
        return std::string(rename.file_key) +
               std::string(config_key.substr(rename.config_key.size()));
      }
    }
    return std::string(config_key);
  }

  // The line of file_key, else of its closest enclosing field in the file; 0 if none.
  int line_of(std::string file_key) const {
    while (!file_key.empty()) {
      const auto it = lines_.find(file_key);
      if (it != lines_.end()) return it->second;
      const std::size_t cut = file_key.find_last_of(".[");
      if (cut == std::string::npos) break;
      file_key.resize(cut);
    }
    return 0;
  }

  [[noreturn]] void fail_at(const std::string& file_key, const std::string& message) const {
    const int line = line_of(file_key);
    if (line > 0) throw MissionError(source_ + ":" + std::to_string(line) + ": " + message);
    throw MissionError(source_ + ": " + message);
  }

  // Rewrites "config.key = VALUE: RULE" from a validate() into the mission file's terms.
  [[noreturn]] void fail_from_config(const std::string& message) const {
    const std::size_t eq = message.find(" = ");
    if (eq == std::string::npos) throw MissionError(source_ + ": " + message);
    const std::string file_key = file_key_for(std::string_view(message).substr(0, eq));
    fail_at(file_key, file_key + message.substr(eq));
  }

  std::string source_;
  const pb::Mission& file_;
  std::map<std::string, int> lines_;
};

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

std::string error_text(int error) {
  return std::error_code(error, std::generic_category()).message();
}

}  // namespace

std::vector<Point2> parse_point_string(const std::string& text, const std::string& key) {
  std::vector<Point2> points;
  if (trim(text).empty()) return points;
  std::string_view rest(text);
  for (std::size_t index = 1;; ++index) {
    const std::size_t colon = rest.find(':');
    const std::string_view token = rest.substr(0, colon);
    const std::string rule = "point " + std::to_string(index);
    if (trim(token).empty()) {
      throw ConfigError(key + " = " + quoted(trim(token)) + ": " + rule + " is empty");
    }
    const std::size_t comma = token.find(',');
    Point2 point;
    if (comma == std::string_view::npos || token.find(',', comma + 1) != std::string_view::npos ||
        !parse_finite(token.substr(0, comma), point.x_m) ||
        !parse_finite(token.substr(comma + 1), point.y_m)) {
      throw ConfigError(key + " = " + quoted(trim(token)) + ": " + rule +
                        " must be \"x,y\" with two finite numbers");
    }
    points.push_back(point);
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return points;
}

MissionConfig parse_mission(const std::string& text, const std::string& source_name) {
  pb::Mission file;
  TextFormat::ParseInfoTree tree;
  FirstErrorCollector errors;
  TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  parser.WriteLocationsTo(&tree);
  if (!parser.ParseFromString(text, &file)) {
    throw MissionError(source_name + errors.error());
  }
  return MissionReader(source_name, file, tree).read();
}

MissionConfig load_mission(const std::string& path) {
  const std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw MissionError(path + ": cannot open: " + error_text(errno));
  std::string text;
  char buf[1 << 14];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, file.get())) > 0) text.append(buf, n);
  if (std::ferror(file.get()) != 0) {
    throw MissionError(path + ": cannot read: " + error_text(errno));
  }
  return parse_mission(text, path);
}

}  // namespace convoy::mission
