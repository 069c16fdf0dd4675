// The paper's designs as loaded from configs/paper_*.toml, with and without
// the overrides of `scout reproduce`. The golden fingerprints are those of the
// job lists that the C++ builders made before the designs were read from the
// files (paramsExperimentConfig and calibrationConfig of experiment/paper.cpp,
// branch paper-module at 0f1d336): loading the files gives the same jobs.
#include "studies/paper/designs.hpp"

#include <gtest/gtest.h>

#include "scout/core/error.hpp"
#include "scout/experiment/jobs.hpp"
#include "studies/paper/calibration.hpp"
#include "studies/paper/comparison.hpp"
#include "support/job_fingerprint.hpp"

namespace scout::paper {
namespace {

using namespace experiment;

using scout::testing::fingerprintOf;

TEST(PaperDesigns, ParamsDesignKeepsTheJobsOfTheFormerBuilder) {
  const ExperimentConfig full = loadDesign(PaperDesign::Params);
  EXPECT_EQ(expandJobs(full).size(), 1960u);
  EXPECT_EQ(fingerprintOf(full), "99b2395b9ace4394");
  DesignOverrides quick;
  quick.episodes = 1;
  EXPECT_EQ(fingerprintOf(loadDesign(PaperDesign::Params, quick)), "86335947bf749e1c");
  DesignOverrides other;
  other.maps = 4;
  other.episodes = 2;
  other.base_seed = 5;
  other.start = StartPolicy::PerEpisode;
  const ExperimentConfig changed = loadDesign(PaperDesign::Params, other);
  EXPECT_EQ(expandJobs(changed).size(), 56u);
  EXPECT_EQ(fingerprintOf(changed), "4e4424550296ff03");
  // The changed config is what its source text says.
  EXPECT_EQ(fingerprintOf(parseExperimentConfig(changed.source_text, "changed", ".")),
            fingerprintOf(changed));
}

TEST(PaperDesigns, UnchangedDesignKeepsTheFileText) {
  const ExperimentConfig c = loadDesign(PaperDesign::Params);
  EXPECT_NE(c.source_text.find("# The paper's parameter-variation experiment"), std::string::npos);
  EXPECT_EQ(c.source_name, designFile(PaperDesign::Params).string());
}

TEST(PaperDesigns, CalibrationKeepsTheJobsOfTheFormerBuilder) {
  Calibration c;
  c.candidates = calibrationGrid({0.1, 0.2}, {0.45}, {7});
  c.maps = 3;
  c.blocks = 2;
  c.episodes = 1;
  const ExperimentConfig config = calibrationConfig(c, loadDesign(PaperDesign::Params));
  EXPECT_EQ(config.map_sets.size(), 4u);
  EXPECT_EQ(config.map_sets[1].name, "r0.1-0.45-s7.b2");
  EXPECT_EQ(fingerprintOf(config), "1f75e32f3a3a5149");
}

TEST(PaperDesigns, BadOverridesAreRefused) {
  DesignOverrides bad;
  bad.maps = -1;
  EXPECT_THROW(loadDesign(PaperDesign::Params, bad), ParameterError);
  DesignOverrides missing;
  missing.model = "/nonexistent/h3.pt";
  try {
    loadDesign(PaperDesign::Delta, missing);
    ADD_FAILURE() << "no ParseError for a missing model";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/h3.pt"), std::string::npos) << e.what();
  }
}

TEST(PaperTest, ParamsExperimentIsThePapersDesign) {
  const ExperimentConfig c = loadDesign(PaperDesign::Params);
  ASSERT_EQ(c.planners.size(), 7u);
  EXPECT_EQ(c.planners[0].label, "3:1");
  EXPECT_EQ(c.planners[6].label, "1:20");
  EXPECT_EQ(c.map_sets[0].count, 28);
  EXPECT_EQ(c.map_sets[0].base_seed, kParamsEvaluationSeed);
  EXPECT_EQ(c.episodes, 10);
  EXPECT_EQ(c.world.sensor.radius, 3);
  EXPECT_EQ(c.world.connectivity, Connectivity::Four);
  for (std::size_t i = 0; i < c.planners.size(); ++i) {
    const PlannerSpec& p = c.planners[i];
    EXPECT_EQ(p.label, weightLabel(kPaperParamsGamma0[i].alpha, kPaperParamsGamma0[i].beta));
    EXPECT_EQ(p.config.frontier.sampling.n, 15);
    EXPECT_EQ(p.config.frontier.sampling.k, 12);
    EXPECT_EQ(p.config.frontier.evaluator.weights.delta, 0);
    EXPECT_EQ(p.config.frontier.evaluator.weights.gamma, 0);
  }
  EXPECT_EQ(expandJobs(c).size(), 28u * 10u * 7u);
  ReproductionRow row;
  row.paper = kPaperParamsGamma0[kPaperRow1To12];
  row.mu = 691 * 1.049;
  row.sigma = 5080 * 0.71;
  EXPECT_TRUE(row.withinTolerance());
  row.mu = 691 * 1.051;
  EXPECT_FALSE(row.withinTolerance());
}

TEST(PaperComparison, RowsNameThePlannersOfTheDesigns) {
  EXPECT_EQ(gammaOneRows().size(), 14u);
  const std::vector<LearnedRow> sizes = stateSizeRows({1.5, 2.5, 3.5});
  ASSERT_EQ(sizes.size(), 4u);
  EXPECT_EQ(sizes[1].planner, "d20");
  EXPECT_EQ(sizes[3].mse, 3.5);
  EXPECT_NEAR(sizes[1].paper_s, 100.0 * (691 - 675) / 691, 1e-12);
  EXPECT_TRUE(std::isnan(horizonRows({})[1].mse));
  EXPECT_EQ(horizonRows({})[3].paper_mse, 40.26);
  EXPECT_EQ(deltaRows().size(), 7u);
  EXPECT_EQ(mapSizesRows().size(), 12u);
  EXPECT_EQ(mapSizesRows()[11].group, "150x150");
  EXPECT_EQ(paperPublishedS(100), 7.1);
  EXPECT_TRUE(std::isnan(paperPublishedS(60)));
}

}  // namespace
}  // namespace scout::paper
