#include "convoy/runner/decisions_csv.h"

#include <string>

#include <fmt/core.h>
#include <fmt/os.h>

namespace convoy::runner {

namespace {

// A CSV field: quoted, with inner quotes doubled, when it holds a comma, quote or line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

// The safety guard's say: "-" none, "slowed", "turned" (the course, perhaps the speed too).
const char* guard_column(const DecisionSample& d) {
  if (d.guard_pivot) return "pivot";
  if (d.guard_turned) return "turned";
  return d.guard_slowed ? "slowed" : "-";
}

}  // namespace

void write_decisions_csv(const std::filesystem::path& dir, const RunResult& r) {
  const std::string policy = behaviours::to_string(r.policy);
  if (r.decisions.empty()) return;
  {
    auto out = fmt::output_file((dir / ("decisions_" + policy + ".csv")).string());
    out.print(
        "t_s,vehicle,role,activity,halted,target,rank,follow_valid,queue_length,range_along_m,"
        "range_error_m,convoy_course_deg,convoy_speed_mps,helm_course_deg,helm_speed_mps,"
        "commanded_course_deg,commanded_speed_mps,guard,objectives,all_stop_reason,follower,crab_"
        "deg\n");
    for (const DecisionSample& d : r.decisions) {
      out.print(
          "{:.2f},{},{},{},{},{},{},{},{},{:.3f},{:.3f},{:.1f},{:.2f},{:.1f},{:.2f},{:.1f},{:.2f},{"
          "},{},"
          "{},{},{:.1f}\n",
          d.t_s, d.vehicle, agent::to_string(d.role), fleet::to_string(d.activity),
          d.halted ? 1 : 0, d.target, d.rank, d.follow_valid ? 1 : 0, d.queue_length,
          d.range_along_m, d.range_error_m, d.convoy_course_deg, d.convoy_speed_mps,
          d.helm_course_deg, d.helm_speed_mps, d.commanded_course_deg, d.commanded_speed_mps,
          guard_column(d), d.objectives, csv_field(d.all_stop_reason), d.follower, d.crab_deg);
    }
  }
}

}  // namespace convoy::runner
