// The studies' seed constants against the one list of seed ranges
// (configs/seed_ranges.toml): each lies in a range of its role, so the
// protocol the studies run under is the one `scout dataset` enforces.
#include "scout/experiment/seed_ranges.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "studies/paper/beyond.hpp"
#include "studies/paper/h4.hpp"
#include "studies/paper/published.hpp"

namespace scout::experiment {
namespace {

SeedRole roleOf(std::uint64_t seed) {
  const std::vector<SeedRange>& ranges = shippedSeedRanges();
  const auto hit = std::find_if(ranges.begin(), ranges.end(),
                                [seed](const SeedRange& r) { return r.contains(seed); });
  if (hit == ranges.end()) {
    ADD_FAILURE() << seed << " is in no range of configs/seed_ranges.toml";
    return SeedRole::Training;
  }
  return hit->role;
}

TEST(StudySeeds, EveryConstantLiesInARangeOfItsRole) {
  using namespace scout::paper;
  EXPECT_EQ(roleOf(kParamsEvaluationSeed), SeedRole::Evaluation);
  EXPECT_EQ(roleOf(kMapSizesEvaluationSeed), SeedRole::Evaluation);
  EXPECT_EQ(roleOf(kCalibrationSeed), SeedRole::Development);
  EXPECT_EQ(roleOf(kH4DevelopmentSeed), SeedRole::Development);
  EXPECT_EQ(roleOf(kBeyondConfirmationSeed), SeedRole::Evaluation);
  for (int f = 0; f < kBeyondFamilies; ++f) {
    EXPECT_EQ(roleOf(kBeyondDevelopmentSeed + f), SeedRole::Development) << f;
    EXPECT_EQ(roleOf(kBeyondEvaluationSeed + f), SeedRole::Evaluation) << f;
    EXPECT_EQ(roleOf(kBeyondRetiredEvaluationSeed + f), SeedRole::Retired) << f;
  }
}

}  // namespace
}  // namespace scout::experiment
