// The paper's learned designs (H3 models, so libtorch) as loaded from
// configs/paper_*.toml with the models `scout reproduce` puts in place. The
// golden fingerprints are those of the job lists that the C++ builders
// (gammaOneConfig, stateSizeConfig, horizonConfig, deltaConfig, mapSizesConfig,
// h4FinalConfig) made with models/h3_d40_T1.pt before the designs were read
// from the files (branch paper-module at 0f1d336). The jobs hold the model's
// hash, so a retrained shipped model changes these values.
#include <gtest/gtest.h>

#include "scout/experiment/jobs.hpp"
#include "studies/paper/designs.hpp"
#include "studies/paper/h4.hpp"
#include "support/job_fingerprint.hpp"

namespace scout::paper {
namespace {

using namespace experiment;
namespace fs = std::filesystem;

const fs::path kModel = fs::path(SCOUT_SOURCE_DIR) / "models" / "h3_d40_T1.pt";

using scout::testing::fingerprintOf;

DesignOverrides withModel(int episodes = 0, int maps = 0) {
  DesignOverrides o;
  o.model = kModel;
  o.episodes = episodes;
  o.maps = maps;
  return o;
}

TEST(PaperLearnedDesigns, KeepTheJobsOfTheFormerBuilders) {
  EXPECT_EQ(fingerprintOf(loadDesign(PaperDesign::GammaOne)), "2eea190db8feaa25");
  EXPECT_EQ(fingerprintOf(loadDesign(PaperDesign::GammaOne, withModel())), "2eea190db8feaa25");
  EXPECT_EQ(fingerprintOf(loadDesign(PaperDesign::GammaOne, withModel(1))), "8552b719e75f5aa1");
  EXPECT_EQ(fingerprintOf(loadDesign(PaperDesign::Delta)), "015ad2a169ef6d1c");
  EXPECT_EQ(fingerprintOf(loadDesign(PaperDesign::Delta, withModel(1))), "9cebb0db78577fb6");
  const ExperimentConfig sizes = loadDesign(PaperDesign::MapSizes);
  EXPECT_EQ(fingerprintOf(sizes), "b769f4c7a9f1e851");
  EXPECT_EQ(expandJobs(sizes).size(), 4u * 20u * 3u * 10u);
  EXPECT_EQ(fingerprintOf(loadDesign(PaperDesign::MapSizes, withModel(1, 3))), "36487595a26fdb86");
}

// The sweeps' files name models under build/reproduce-cache/full/; the
// overrides put others in their place before the config is checked.
TEST(PaperLearnedDesigns, SweepsTakeTheirModelsFromTheOverrides) {
  DesignOverrides sizes;
  for (const char* label : {"d20", "d30", "d40"}) sizes.planner_models[label] = kModel;
  const ExperimentConfig d = loadDesign(PaperDesign::StateSize, sizes);
  EXPECT_EQ(fingerprintOf(d), "c4ea52b80786663d");
  EXPECT_EQ(d.planners.at(1).model.path, kModel.lexically_normal());
  DesignOverrides horizons;
  for (const char* label : {"T1", "T2", "T3"}) horizons.planner_models[label] = kModel;
  EXPECT_EQ(fingerprintOf(loadDesign(PaperDesign::Horizon, horizons)), "ee93b871130359b1");
}

TEST(PaperLearnedDesigns, H4FinalAndSweepKeepTheirJobs) {
  EXPECT_EQ(fingerprintOf(h4FinalConfig(withModel(), chosenReading())), "50787bc3795fd42d");
  EXPECT_EQ(fingerprintOf(h4FinalConfig(withModel(1), chosenReading())), "5114321ccedb5df5");
  EXPECT_EQ(fingerprintOf(h4SweepConfig({}, kModel)), "f11a0ad84f9f02dd");
}

}  // namespace
}  // namespace scout::paper
