#include "convoy/sweep/sweep_report.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>

#include <fmt/core.h>

#include "convoy/metrics/run_report.h"

namespace convoy::sweep {

namespace {

nlohmann::json stats_json(const Stats& s) {
  return {{"n", s.n},
          {"non_finite", s.non_finite},
          {"mean", metrics::json_number(s.mean)},
          {"min", metrics::json_number(s.min)},
          {"p5", metrics::json_number(s.p5)},
          {"p50", metrics::json_number(s.p50)},
          {"p95", metrics::json_number(s.p95)},
          {"max", metrics::json_number(s.max)}};
}

std::string seeds_text(const Matrix& m) {
  const std::uint64_t last = m.seed_first + static_cast<std::uint64_t>(m.seed_count) - 1;
  return m.seed_count == 1 ? std::to_string(m.seed_first)
                           : fmt::format("{}-{}", m.seed_first, last);
}

template <typename T, typename F>
std::string joined(const std::vector<T>& items, F&& text) {
  std::string out;
  for (const T& item : items) out += (out.empty() ? "" : ", ") + text(item);
  return out;
}

std::string bin_label(std::size_t bin) {
  constexpr std::size_t kBins = std::size(kSeparationBinEdgesM);
  if (bin == 0) return fmt::format("< {:g} m", kSeparationBinEdgesM[0]);
  if (bin == kBins) return fmt::format(">= {:g} m", kSeparationBinEdgesM[kBins - 1]);
  return fmt::format("{:g}-{:g} m", kSeparationBinEdgesM[bin - 1], kSeparationBinEdgesM[bin]);
}

// The worst ratio over the cells whose convoy formed, and how many never did.
std::string formed_ratio_text(const Stats& s) {
  std::string text = s.n > 0 ? fmt::format("{:.2f}", s.max) : std::string("-");
  if (s.non_finite > 0) text += fmt::format(" ({} never all in range)", s.non_finite);
  return text;
}

std::string cell_line(const Matrix& m, const CellResult& r) {
  if (!r.error.empty()) return fmt::format("`{}`: failed: {}", cell_label(m, r.cell), r.error);
  return fmt::format(
      "`{}`: PTIC(all) {:.3f}, I_s {:.3f}, min sep {:.2f} m ({} at t = {:.1f} s), collisions {}{}",
      cell_label(m, r.cell), r.ptic_all, r.I_s, r.min_separation_m, r.closest_pair,
      r.min_separation_t_s, r.collisions, r.formed ? "" : ", not formed");
}

}  // namespace

nlohmann::json report_json(const Matrix& m, const std::vector<CellResult>& results,
                           const std::vector<PolicySummary>& summaries) {
  nlohmann::json circuits = nlohmann::json::array();
  for (const Circuit& c : m.circuits) {
    nlohmann::json points = nlohmann::json::array();
    for (const Point2& p : c.points) points.push_back({p.x_m, p.y_m});
    circuits.push_back({{"name", c.name}, {"points", points}});
  }
  nlohmann::json policies = nlohmann::json::array();
  for (behaviours::Policy p : m.policies) policies.push_back(behaviours::to_string(p));
  nlohmann::json out;
  out["matrix"] = {
      {"name", m.name},         {"mission", m.mission_path},  {"circuits", circuits},
      {"agents", m.agents},     {"seed_first", m.seed_first}, {"seed_count", m.seed_count},
      {"wind_mps", m.wind_mps}, {"policies", policies}};
  nlohmann::json summary = nlohmann::json::array();
  for (const PolicySummary& s : summaries) {
    nlohmann::json histogram = nlohmann::json::object();
    for (std::size_t b = 0; b < s.separation_histogram.size(); ++b) {
      histogram[bin_label(b)] = s.separation_histogram[b];
    }
    const auto labels = [&](const std::vector<std::size_t>& idx) {
      nlohmann::json a = nlohmann::json::array();
      for (std::size_t i : idx) a.push_back(cell_label(m, results[i].cell));
      return a;
    };
    summary.push_back({{"policy", behaviours::to_string(s.policy)},
                       {"cells", s.cells},
                       {"failed", s.failed},
                       {"not_formed", s.not_formed},
                       {"ptic_all", stats_json(s.ptic_all)},
                       {"I_s", stats_json(s.I_s)},
                       {"I_t", stats_json(s.I_t)},
                       {"min_separation_m", stats_json(s.min_separation_m)},
                       {"max_string_ratio", stats_json(s.max_string_ratio)},
                       {"max_formed_string_ratio", stats_json(s.max_formed_string_ratio)},
                       {"collisions", s.collisions},
                       {"cells_with_collision", s.cells_with_collision},
                       {"near_misses", s.near_misses},
                       {"near_miss_m", kNearMissM},
                       {"separation_histogram", histogram},
                       {"worst_ptic", labels(s.worst_ptic)},
                       {"worst_separation", labels(s.worst_separation)}});
  }
  out["summary"] = summary;
  nlohmann::json cells = nlohmann::json::array();
  for (const CellResult& r : results) {
    nlohmann::json c = {
        {"label", cell_label(m, r.cell)},   {"circuit", m.circuits.at(r.cell.circuit).name},
        {"agents", r.cell.agents},          {"seed", r.cell.seed},
        {"wind_mps", r.cell.wind_mps},      {"policy", behaviours::to_string(r.cell.policy)},
        {"rerun", rerun_command(m, r.cell)}};
    if (!r.error.empty()) {
      c["error"] = r.error;
    } else {
      c["formed"] = r.formed;
      c["ptic_all"] = metrics::json_number(r.ptic_all);
      c["I_s"] = metrics::json_number(r.I_s);
      c["I_t"] = metrics::json_number(r.I_t);
      c["collisions"] = r.collisions;
      c["min_separation_m"] = metrics::json_number(r.min_separation_m);
      c["min_separation_t_s"] = r.min_separation_t_s;
      c["closest_pair"] = r.closest_pair;
      c["max_string_ratio"] = metrics::json_number(r.max_string_ratio);
      c["max_formed_string_ratio"] = metrics::json_number(r.max_formed_string_ratio);
      c["wall_s"] = r.wall_s;
    }
    cells.push_back(std::move(c));
  }
  out["cells"] = cells;
  return out;
}

std::string report_markdown(const Matrix& m, const std::vector<CellResult>& results,
                            const std::vector<PolicySummary>& summaries) {
  std::string md = fmt::format("# Sweep {}\n\n", m.name.empty() ? "(unnamed)" : m.name);
  md += fmt::format(
      "Mission `{}`; circuits {}; vehicles {}; seeds {}; wind {} m/s; policies {}: {} cells, "
      "every vehicle placed afresh from the seed.\n\n",
      m.mission_path, joined(m.circuits, [](const Circuit& c) { return c.name; }),
      joined(m.agents, [](int n) { return std::to_string(n); }), seeds_text(m),
      joined(m.wind_mps, [](double w) { return fmt::format("{:g}", w); }),
      joined(m.policies,
             [](behaviours::Policy p) { return std::string(behaviours::to_string(p)); }),
      results.size());

  md +=
      "| policy | cells | failed | not formed | PTIC(all) mean | min | p5 | p50 | p95 | I_s mean | "
      "I_s p5 | I_t mean | collisions (cells) | near misses < 2 m | min sep min | p5 | p50 | "
      "worst string ratio | formed: worst string ratio |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const PolicySummary& s : summaries) {
    md += fmt::format(
        "| {} | {} | {} | {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | "
        "{:.3f} | {} ({}) | {} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {} |\n",
        behaviours::to_string(s.policy), s.cells, s.failed, s.not_formed, s.ptic_all.mean,
        s.ptic_all.min, s.ptic_all.p5, s.ptic_all.p50, s.ptic_all.p95, s.I_s.mean, s.I_s.p5,
        s.I_t.mean, s.collisions, s.cells_with_collision, s.near_misses, s.min_separation_m.min,
        s.min_separation_m.p5, s.min_separation_m.p50, s.max_string_ratio.max,
        formed_ratio_text(s.max_formed_string_ratio));
  }

  md += "\nMinimum separation per cell (cells per bin):\n\n| policy |";
  std::string rule = "|---|";
  for (std::size_t b = 0; b <= std::size(kSeparationBinEdgesM); ++b) {
    md += fmt::format(" {} |", bin_label(b));
    rule += "---|";
  }
  md += fmt::format("\n{}\n", rule);
  for (const PolicySummary& s : summaries) {
    md += fmt::format("| {} |", behaviours::to_string(s.policy));
    for (std::size_t count : s.separation_histogram) md += fmt::format(" {} |", count);
    md += "\n";
  }

  // Breakdown: mean PTIC(all), collisions and near misses per circuit and fleet size.
  md +=
      "\nPer circuit and fleet size: mean PTIC(all) / cells with a collision / near misses\n\n"
      "| circuit | vehicles |";
  std::string breakdown_rule = "|---|---|";
  for (const PolicySummary& s : summaries) {
    md += fmt::format(" {} |", behaviours::to_string(s.policy));
    breakdown_rule += "---|";
  }
  md += fmt::format("\n{}\n", breakdown_rule);
  for (std::size_t c = 0; c < m.circuits.size(); ++c) {
    for (int n : m.agents) {
      md += fmt::format("| {} | {} |", m.circuits[c].name, n);
      for (const PolicySummary& s : summaries) {
        double sum = 0.0;
        int count = 0, collided = 0, near = 0;
        for (const CellResult& r : results) {
          if (r.cell.circuit != c || r.cell.agents != n || r.cell.policy != s.policy) continue;
          if (!r.error.empty()) continue;
          sum += r.ptic_all;
          ++count;
          collided += r.collisions > 0 ? 1 : 0;
          near += r.min_separation_m < kNearMissM ? 1 : 0;
        }
        md += count == 0 ? " - |" : fmt::format(" {:.3f} / {} / {} |", sum / count, collided, near);
      }
      md += "\n";
    }
  }

  for (const PolicySummary& s : summaries) {
    md += fmt::format(
        "\nWorst cells of {} (each re-run alone by its command; add --out DIR for "
        "plots):\n\n",
        behaviours::to_string(s.policy));
    std::vector<std::size_t> listed;
    for (const auto* list : {&s.worst_separation, &s.worst_ptic}) {
      for (std::size_t i : *list) {
        if (std::find(listed.begin(), listed.end(), i) != listed.end()) continue;
        listed.push_back(i);
        md += fmt::format("- {}\n  `{}`\n", cell_line(m, results[i]),
                          rerun_command(m, results[i].cell));
      }
    }
  }
  return md;
}

}  // namespace convoy::sweep
