#include "scout/core/seed_rules.hpp"

#include <gtest/gtest.h>

namespace scout {
namespace {

// Frozen values: every map, start and episode of existing results databases
// and datasets depends on them. They were computed by an independent
// implementation of SplitMix64, not by this code.
TEST(SeedRulesTest, ValuesNeverChange) {
  EXPECT_EQ(generatedMapSeed(7, 30, 20, 3), 6786514758097419186ULL);
  EXPECT_EQ(fileMapSeed(7, 2), 16616101746815609346ULL);
  EXPECT_EQ(episodeSeed(12345, 4), 8306133262765922677ULL);
  EXPECT_EQ(startCellSeed(12345), 15053266523799369830ULL);
}

TEST(SeedRulesTest, SizeWidthAndHeightAreNotInterchangeable) {
  EXPECT_NE(generatedMapSeed(7, 30, 20, 3), generatedMapSeed(7, 20, 30, 3));
  EXPECT_NE(episodeSeed(1, 0), episodeSeed(1, 1));
  EXPECT_NE(startCellSeed(1), episodeSeed(1, 0));
}

}  // namespace
}  // namespace scout
