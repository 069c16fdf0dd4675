// The model recipes of the sweeps and the model card's verdict on a cached
// model (the rebuild itself is tests/experiment/rebuilds_stale_model.cmake).
#include "studies/paper/models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "scout/learn/model.hpp"
#include "support/temp_dir.hpp"

namespace scout::paper {
namespace {

namespace fs = std::filesystem;

void writeCard(const fs::path& model, const std::string& json) {
  std::ofstream(learn::modelCardPath(model)) << json;
}

TEST(PaperModels, RecipesDifferOnlyWhereTheSweepSays) {
  EXPECT_EQ(shippedRecipe(20).d, 20);
  EXPECT_EQ(shippedRecipe(20).maps, ModelRecipe{}.maps);
  EXPECT_EQ(quickRecipe(30, 2).tag(), "d30_T2");
  EXPECT_EQ(quickRecipe(30, 2).maps, 8);
  EXPECT_EQ(horizonRecipe(3).d, 40);
  EXPECT_EQ(horizonRecipe(3).maps, 60);
}

TEST(PaperModels, CardSaysWhetherACachedModelIsCurrent) {
  const scout::testing::TempDir dir("paper");
  const fs::path model = dir / "h3_d20_T1.pt";
  EXPECT_FALSE(modelIsCurrent(model, "abc"));
  EXPECT_TRUE(std::isnan(cardValMse(model)));
  const std::string layout = learn::NetworkArch{}.name;
  writeCard(model, R"({"data": {"card_hash": "abc"}, "architecture": {"name": ")" + layout +
                       R"("}, "metrics": {"val_mse": 2.5}})");
  EXPECT_TRUE(modelIsCurrent(model, "abc"));
  EXPECT_FALSE(modelIsCurrent(model, "other dataset"));
  EXPECT_EQ(cardValMse(model), 2.5);
  writeCard(model, R"({"data": {"card_hash": "abc"}, "architecture": {"name": "old-layout"}})");
  EXPECT_FALSE(modelIsCurrent(model, "abc"));
  EXPECT_TRUE(std::isnan(cardValMse(model)));
  writeCard(model, "not json");
  EXPECT_FALSE(modelIsCurrent(model, "abc"));
}

}  // namespace
}  // namespace scout::paper
