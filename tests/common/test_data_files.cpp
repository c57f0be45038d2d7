// Data files are found beside the executable, whatever the current directory.
#include "convoy/common/data_files.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace convoy {
namespace {

TEST(DataFiles, TheShippedMissionIsFoundFromAnyDirectory) {
  namespace fs = std::filesystem;
  const fs::path before = fs::current_path();
  fs::current_path(fs::temp_directory_path());
  const std::string path = find_data_file("missions/stress_circuit.pbtxt");
  fs::current_path(before);
  EXPECT_TRUE(fs::path(path).is_absolute()) << path;
  EXPECT_TRUE(fs::is_regular_file(path)) << path;
  EXPECT_EQ(fs::path(path).filename(), "stress_circuit.pbtxt");
}

TEST(DataFiles, AFileThatIsNowhereComesBackAsGiven) {
  EXPECT_EQ(find_data_file("missions/no_such_mission.pbtxt"), "missions/no_such_mission.pbtxt");
}

}  // namespace
}  // namespace convoy
