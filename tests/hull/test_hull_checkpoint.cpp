#include "convoy/hull/hull_checkpoint.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "convoy/hull/hull_fleet.h"

namespace convoy::hull {
namespace {

EnvironmentParams gusty() {
  EnvironmentParams env;
  env.wind_mean_speed_mps = 6.0;
  env.seed = 7;
  return env;
}

HullFleet two_hulls() {
  HullFleet fleet(HeronParams{}, gusty(), IntegratorParams{});
  fleet.add_hull(0.0, 0.0, 0.0);
  fleet.add_hull(20.0, 5.0, 90.0);
  return fleet;
}

void drive(HullFleet& fleet, int steps) {
  for (int i = 0; i < steps; ++i) {
    fleet.set_command(0, {60.0, 40.0 + (i % 50)});
    fleet.set_command(1, {30.0, 80.0});
    fleet.step();
  }
}

TEST(HullCheckpoint, ARestoredFleetRunsOnExactlyAsTheOneThatWasNeverStopped) {
  HullFleet original = two_hulls();
  drive(original, 700);
  HullCheckpoint taken = take_checkpoint(original, 42, 35);
  taken.min_separation_m = 3.25;
  taken.collisions = 1;
  const std::string bytes = encode_checkpoint(taken);

  HullFleet restarted = two_hulls();
  const HullCheckpoint c = decode_checkpoint(bytes, "state.bin", 42, 2);
  EXPECT_EQ(c.steps, 700u);
  EXPECT_EQ(c.control_step, 35u);
  EXPECT_EQ(c.min_separation_m, 3.25);
  EXPECT_EQ(c.collisions, 1u);
  restarted.restore(c.steps, c.states, c.commands);
  EXPECT_EQ(restarted.time_s(), original.time_s());
  EXPECT_EQ(restarted.environment().wind_speed_mps(), original.environment().wind_speed_mps());
  drive(original, 300);
  drive(restarted, 300);
  for (std::size_t i = 0; i < 2; ++i) {  // bit for bit: the gusts replayed from the seed
    EXPECT_EQ(restarted.state(i).x_m, original.state(i).x_m);
    EXPECT_EQ(restarted.state(i).y_m, original.state(i).y_m);
    EXPECT_EQ(restarted.state(i).psi_rad, original.state(i).psi_rad);
    EXPECT_EQ(restarted.state(i).u_mps, original.state(i).u_mps);
  }
}

std::string what_of(const std::string& bytes, std::uint64_t fingerprint = 42,
                    std::size_t hulls = 2) {
  try {
    decode_checkpoint(bytes, "state.bin", fingerprint, hulls);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(HullCheckpoint, ATornAlteredOrForeignFileIsRefusedByName) {
  HullFleet fleet = two_hulls();
  drive(fleet, 100);
  const std::string good = encode_checkpoint(take_checkpoint(fleet, 42, 5));
  EXPECT_EQ(what_of(good), "");
  EXPECT_EQ(what_of(good.substr(0, 20)),
            "checkpoint state.bin: 20 bytes, too short for a sim server checkpoint");
  EXPECT_EQ(what_of(good.substr(0, good.size() - 3)),
            "checkpoint state.bin: " + std::to_string(good.size() - 3) +
                " bytes for 2 hulls: torn or altered");
  std::string flipped = good;
  flipped[60] ^= 0x10;
  EXPECT_EQ(what_of(flipped), "checkpoint state.bin: checksum mismatch: torn or altered");
  std::string other = good;
  other[0] = 'X';
  EXPECT_EQ(what_of(other),
            "checkpoint state.bin: not a sim server checkpoint (no CVYHULLS magic)");
  EXPECT_EQ(what_of(good, 43),
            "checkpoint state.bin: written for another mission (vehicles, "
            "starts, seed or physics step differ)");
  EXPECT_EQ(what_of(good, 42, 3), "checkpoint state.bin: holds 2 hulls, this fleet has 3");

  HullCheckpoint nan = take_checkpoint(fleet, 42, 5);
  nan.states[1].u_mps = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(what_of(encode_checkpoint(nan)), "checkpoint state.bin: hull 1: state is not finite");
}

TEST(HullCheckpoint, AFleetOfOtherSizeCannotBeRestored) {
  HullFleet fleet = two_hulls();
  EXPECT_THROW(fleet.restore(10, {HullState{}}, {ThrusterCommand{}}), std::invalid_argument);
}

TEST(CheckpointFile, EachWriteReplacesTheLastAndAMissingFileReadsAsNone) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("convoy_checkpoint_" + std::to_string(::getpid()) + ".bin"))
                               .string();
  std::filesystem::remove(path);
  EXPECT_FALSE(CheckpointFile::read(path).has_value());
  {
    std::ofstream longer(path);
    longer << std::string(4096, 'x');  // left by a larger fleet
  }
  HullFleet fleet = two_hulls();
  {
    CheckpointFile file(path);
    drive(fleet, 10);
    ASSERT_TRUE(file.write(take_checkpoint(fleet, 42, 1)));
    drive(fleet, 10);
    ASSERT_TRUE(file.write(take_checkpoint(fleet, 42, 2)));
    EXPECT_EQ(file.write_failures(), 0u);
  }
  const auto bytes = CheckpointFile::read(path);
  ASSERT_TRUE(bytes.has_value());
  const HullCheckpoint c = decode_checkpoint(*bytes, path, 42, 2);
  EXPECT_EQ(c.control_step, 2u);
  EXPECT_EQ(c.steps, 20u);
  EXPECT_EQ(c.states[0].x_m, fleet.state(0).x_m);
  std::filesystem::remove(path);
  EXPECT_THROW(CheckpointFile("/nonexistent-dir/state.bin"), std::runtime_error);
}

}  // namespace
}  // namespace convoy::hull
