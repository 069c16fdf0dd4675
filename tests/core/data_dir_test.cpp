#include "scout/core/data_dir.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "support/temp_dir.hpp"

namespace scout {
namespace {

// Sets or clears SCOUT_SHARE_DIR for one test, restoring it afterwards.
class ShareDirEnv {
 public:
  explicit ShareDirEnv(const char* value) {
    if (const char* old = std::getenv("SCOUT_SHARE_DIR")) old_ = old;
    if (value != nullptr) {
      ::setenv("SCOUT_SHARE_DIR", value, 1);
    } else {
      ::unsetenv("SCOUT_SHARE_DIR");
    }
  }
  ~ShareDirEnv() {
    if (old_.empty()) {
      ::unsetenv("SCOUT_SHARE_DIR");
    } else {
      ::setenv("SCOUT_SHARE_DIR", old_.c_str(), 1);
    }
  }
  ShareDirEnv(const ShareDirEnv&) = delete;
  ShareDirEnv& operator=(const ShareDirEnv&) = delete;

 private:
  std::string old_;
};

TEST(DataDirTest, EnvironmentVariableWins) {
  testing::TempDir dir("share");
  std::filesystem::create_directories(dir / "models");
  std::ofstream(dir / "models" / "m.json") << "{}";
  const ShareDirEnv env(dir.path().c_str());
  EXPECT_EQ(shareDir(), dir.path());
  EXPECT_EQ(shippedFile("models/m.json"), std::filesystem::canonical(dir / "models" / "m.json"));
  EXPECT_FALSE(shippedFile("models/none.json").has_value());
}

// Without the variable, a test executable of the build tree (build/tests/core/)
// finds build/share/scout, which links to the source tree's shipped files.
TEST(DataDirTest, BuildTreeFindsTheShippedFilesAboveTheExecutable) {
  const ShareDirEnv env(nullptr);
  const auto dir = shareDir();
  ASSERT_TRUE(dir.has_value());
  EXPECT_EQ(dir->filename(), "scout");
  EXPECT_EQ(dir->parent_path().filename(), "share");
  for (const char* file : {"models/h3_d40_T1.pt", "models/cost_to_go.json",
                           "scripts/plot_report.py", "configs/beyond.toml"}) {
    const auto found = shippedFile(file);
    ASSERT_TRUE(found.has_value()) << file;
    EXPECT_TRUE(std::filesystem::is_regular_file(*found)) << *found;
  }
}

}  // namespace
}  // namespace scout
