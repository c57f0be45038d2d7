#include "convoy/network/scenario_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "convoy/common/validation.h"

namespace convoy::network {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "net.pbtxt");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ScenarioLoader, ReadsPhasesSetsAndEveryCondition) {
  const Scenario s = parse_scenario(R"(
name: "demo"
seed: 9
set { name: "front" host: "abe" host: "ben" }
phase { at_s: 60 for_s: 30 link { from: "front" to: "cal" both_ways: true cut: true } }
phase {
  at_s: 10 for_s: 2 every_s: 10 until_s: 100
  link { loss: 0.25 delay_ms: 300 jitter_ms: 60 reorder: true duplicate: 0.01 }
  link { from: "ground_station" bursty_loss { p_good_to_bad: 0.1 p_bad_to_good: 0.5 loss_bad: 1 } }
  link { cap { kbit_per_s: 64 queue_ms: 200 } }
}
)",
                                    "net.pbtxt");
  EXPECT_EQ(s.name, "demo");
  EXPECT_EQ(s.seed, 9u);
  ASSERT_EQ(s.phases.size(), 2u);
  const LinkRule& cut = s.phases[0].rules[0];
  EXPECT_EQ(cut.from, (std::vector<std::string>{"abe", "ben"}));
  EXPECT_EQ(cut.to, (std::vector<std::string>{"cal"}));
  EXPECT_TRUE(cut.both_ways && cut.cut);
  EXPECT_EQ(cut.line, 5);
  const Phase& p = s.phases[1];
  EXPECT_DOUBLE_EQ(p.period_s, 10.0);
  EXPECT_DOUBLE_EQ(p.until_s, 100.0);
  EXPECT_EQ(p.rules[0].loss.kind, LossModel::Kind::kBernoulli);
  EXPECT_DOUBLE_EQ(p.rules[0].delay.delay_s, 0.3);
  EXPECT_DOUBLE_EQ(p.rules[0].delay.jitter_s, 0.06);
  EXPECT_TRUE(p.rules[0].delay.reorder);
  EXPECT_EQ(p.rules[0].line, 8);
  EXPECT_EQ(p.rules[1].loss.kind, LossModel::Kind::kGilbertElliott);
  EXPECT_DOUBLE_EQ(p.rules[1].loss.mean_loss(), 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(p.rules[2].cap.rate_bps, 64e3);
  EXPECT_DOUBLE_EQ(p.rules[2].cap.queue_s, 0.2);
}

TEST(ScenarioLoader, ErrorsNameTheFileLineKeyAndValue) {
  EXPECT_EQ(error_of("phase { link { loss: 1.5 } }"),
            "net.pbtxt:1: phase[0].link[0].loss = 1.5: must be in [0, 1]");
  EXPECT_EQ(error_of("phase {\n  link { lost: 0.1 }\n}"),
            "net.pbtxt:2:14: Message type \"convoy.network_pb.Link\" has no field named "
            "\"lost\".");
  EXPECT_EQ(error_of("\nphase { link { from: \"a b\" cut: true } }"),
            "net.pbtxt:2: phase[0].link[0].from[0] = \"a b\": not a host name ([A-Za-z0-9_-], "
            "1-64)");
  EXPECT_EQ(error_of("phase { link { to: \"sim_server\" cut: true } }"),
            "net.pbtxt:1: phase[0].link[0].to[0] = \"sim_server\": the sim server's clock is "
            "never degraded");
  EXPECT_EQ(error_of("phase { link { from: \"abe\" } }"),
            "net.pbtxt:1: phase[0].link[0]: does nothing (give cut, loss, bursty_loss, delay_ms, "
            "duplicate or cap)");
  EXPECT_EQ(error_of("phase { at_s: 5 }"), "net.pbtxt:1: phase[0]: has no link rule");
  EXPECT_EQ(error_of("set { name: \"a\" host: \"x\" }\nset { name: \"a\" host: \"y\" }"),
            "net.pbtxt:2: set[1].name = \"a\": declared twice");
  EXPECT_EQ(error_of("phase { link { loss: 0.1 bursty_loss { p_bad_to_good: 1 } } }"),
            "net.pbtxt:1: phase[0].link[0].loss: give loss or bursty_loss, not both");
  EXPECT_EQ(error_of("phase { link { cap { queue_ms: 5 } } }"),
            "net.pbtxt:1: phase[0].link[0].cap.kbit_per_s = 0: a cap needs a rate > 0");
  EXPECT_EQ(error_of("phase { at_s: 1 for_s: 20 every_s: 10 link { cut: true } }"),
            "net.pbtxt:1: phase[0].for_s = 20: a repeating phase must last > 0 and less than "
            "every_s = 10");
}

TEST(ScenarioLoader, AMissingFileIsOneLine) {
  try {
    load_scenario("/nonexistent/x.pbtxt");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/x.pbtxt: cannot open: No such file or directory");
  }
}

TEST(ScenarioLoader, EveryShippedScenarioLoads) {
  const std::filesystem::path dir = std::filesystem::path(CONVOY_SOURCE_DIR) / "missions/network";
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".pbtxt") continue;
    SCOPED_TRACE(entry.path().string());
    const Scenario s = load_scenario(entry.path().string());
    EXPECT_FALSE(s.name.empty());
    EXPECT_FALSE(s.description.empty());
    EXPECT_FALSE(s.phases.empty());
    ++n;
  }
  EXPECT_GE(n, 7);
}

}  // namespace
}  // namespace convoy::network
