// network_scenario: checks a network scenario file and prints it resolved (sets expanded) as
// JSON, for the kernel back-end (scripts/network_kernel.py) and for anyone checking a file.
// Bad files exit 1 with one line naming the file, line, key and value.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <nlohmann/json.hpp>
#include <string>

#include "convoy/network/scenario_loader.h"

namespace {

nlohmann::json rule_json(const convoy::network::LinkRule& r) {
  using convoy::network::LossModel;
  nlohmann::json j;
  j["line"] = r.line;
  j["from"] = r.from;
  j["to"] = r.to;
  j["both_ways"] = r.both_ways;
  j["cut"] = r.cut;
  j["loss"] = r.loss.kind == LossModel::Kind::kBernoulli ? nlohmann::json(r.loss.p) : nullptr;
  if (r.loss.kind == LossModel::Kind::kGilbertElliott) {
    j["bursty_loss"] = {{"p_good_to_bad", r.loss.p_good_to_bad},
                        {"p_bad_to_good", r.loss.p_bad_to_good},
                        {"loss_good", r.loss.loss_good},
                        {"loss_bad", r.loss.loss_bad}};
  } else {
    j["bursty_loss"] = nullptr;
  }
  j["delay_ms"] = r.delay.delay_s * 1e3;
  j["jitter_ms"] = r.delay.jitter_s * 1e3;
  j["reorder"] = r.delay.reorder;
  j["duplicate"] = r.duplicate_p;
  if (r.cap.rate_bps > 0.0) {
    j["cap"] = {{"kbit_per_s", r.cap.rate_bps / 1e3},
                {"bucket_bytes", r.cap.bucket_bytes},
                {"queue_ms", r.cap.queue_s * 1e3},
                {"shared", r.cap.shared}};
  } else {
    j["cap"] = nullptr;
  }
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Check a network scenario file and print it resolved, as JSON"};
  std::string path;
  app.add_option("file", path, "scenario file (missions/network/*.pbtxt)")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    const convoy::network::Scenario s = convoy::network::load_scenario(path);
    nlohmann::json j;
    j["name"] = s.name;
    j["description"] = s.description;
    j["seed"] = s.seed;
    j["phases"] = nlohmann::json::array();
    for (const auto& p : s.phases) {
      nlohmann::json pj;
      pj["line"] = p.line;
      pj["at_s"] = p.start_s;
      pj["for_s"] = p.duration_s;
      pj["every_s"] = p.period_s;
      pj["until_s"] = p.until_s;
      pj["links"] = nlohmann::json::array();
      for (const auto& r : p.rules) pj["links"].push_back(rule_json(r));
      j["phases"].push_back(pj);
    }
    std::printf("%s\n", j.dump(1).c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "network_scenario: %s\n", e.what());
    return 1;
  }
  return 0;
}
