#include "scout/experiment/config.hpp"

#include <gtest/gtest.h>

#include "experiment_test_support.hpp"
#include "scout/core/error.hpp"
#include "scout/experiment/jobs.hpp"
#include "support/job_fingerprint.hpp"

namespace scout::experiment {
namespace {

using testing::TempFolder;
namespace fs = std::filesystem;

constexpr const char* kValid = R"(name = "t"
episodes = 2
baseline = "cu"
[world]
radius = 3
connectivity = 4
[[map_sets]]
name = "rect"
generator = "rectangles"
sizes = [30, [40, 20]]
count = 2
base_seed = 5
density_min = 0.1
density_max = 0.3
max_obstacle_size = 6
[[planners]]
name = "cu"
planner = "cost-utility"
beta = 15
[[planners]]
name = "p"
planner = "paper"
alpha = 1
beta = 12
delta = 20
N = 10
k = 8
)";

// Replaces the first occurrence of `from` in kValid.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = kValid;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  return text;
}

// The ParseError of parsing `text`, as "line: message".
std::pair<std::size_t, std::string> parseFailure(const std::string& text) {
  try {
    parseExperimentConfig(text, "exp.toml", ".");
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "exp.toml");
    return {e.line(), e.what()};
  }
  ADD_FAILURE() << "no ParseError for:\n" << text;
  return {0, ""};
}

TEST(ConfigTest, ParsesEveryKey) {
  const ExperimentConfig c = parseExperimentConfig(kValid, "exp.toml", ".");
  EXPECT_EQ(c.name, "t");
  EXPECT_EQ(c.episodes, 2);
  ASSERT_EQ(c.map_sets.size(), 1u);
  const MapSetSpec& set = c.map_sets[0];
  ASSERT_EQ(set.sizes.size(), 2u);
  EXPECT_EQ(set.sizes[0], (MapSize{30, 30}));
  EXPECT_EQ(set.sizes[1], (MapSize{40, 20}));
  const auto& rect = std::get<RandomRectanglesParams>(*set.generator);
  EXPECT_DOUBLE_EQ(rect.density_min, 0.1);
  EXPECT_DOUBLE_EQ(rect.density_max, 0.3);
  EXPECT_EQ(rect.max_obstacle_size, 6);
  ASSERT_EQ(c.planners.size(), 2u);
  EXPECT_EQ(c.planners[0].baseline, "");  // the default baseline is not its own
  EXPECT_EQ(c.planners[1].baseline, "cu");
  const FrontierPlannerParams& f = c.planners[1].config.frontier;
  EXPECT_EQ(f.sampling.n, 10);
  EXPECT_EQ(f.sampling.k, 8);
  EXPECT_DOUBLE_EQ(f.evaluator.weights.beta, 12);
  EXPECT_DOUBLE_EQ(f.evaluator.weights.delta, 20);
  EXPECT_EQ(expandJobs(c).size(), 2u * 2u * 2u * 2u);  // sizes x maps x planners x episodes
}

TEST(ConfigTest, UnknownKeyNamesKeyAndLine) {
  const auto [line, what] = parseFailure(edited("max_obstacle_size = 6", "max_obstacle_sise = 6"));
  EXPECT_EQ(line, 15u);
  EXPECT_NE(what.find("exp.toml:15"), std::string::npos) << what;
  EXPECT_NE(what.find("unknown key map_sets[0].max_obstacle_sise"), std::string::npos) << what;
  EXPECT_NE(what.find("max_obstacle_size"), std::string::npos) << what;  // the known keys

  const auto [top_line, top] = parseFailure(std::string("episodez = 3\n") + kValid);
  EXPECT_EQ(top_line, 1u);
  EXPECT_NE(top.find("unknown key episodez"), std::string::npos) << top;

  const auto [world_line, world] = parseFailure(edited("radius = 3", "radius = 3\nnoise = 0.1"));
  EXPECT_EQ(world_line, 6u);
  EXPECT_NE(world.find("world.noise"), std::string::npos) << world;
}

TEST(ConfigTest, WrongTypeNamesKeyLineAndExpectedType) {
  const auto [line, what] = parseFailure(edited("count = 2", "count = \"two\""));
  EXPECT_EQ(line, 11u);
  EXPECT_NE(what.find("map_sets[0].count: expected an integer, got string"), std::string::npos)
      << what;

  const auto [beta_line, beta] = parseFailure(edited("beta = 12", "beta = \"12\""));
  EXPECT_EQ(beta_line, 24u);
  EXPECT_NE(beta.find("planners[1].beta: expected a number, got string"), std::string::npos)
      << beta;

  const auto [flag_line, flag] = parseFailure(edited("radius = 3", "radius = 3\nocclusion = 1"));
  EXPECT_EQ(flag_line, 6u);
  EXPECT_NE(flag.find("world.occlusion: expected a boolean"), std::string::npos) << flag;

  const auto [sizes_line, sizes] =
      parseFailure(edited("sizes = [30, [40, 20]]", "sizes = [30, \"big\"]"));
  EXPECT_EQ(sizes_line, 10u);
  EXPECT_NE(sizes.find("map_sets[0].sizes"), std::string::npos) << sizes;
}

TEST(ConfigTest, BadValuesNameTheKey) {
  const auto [line, what] = parseFailure(edited("density_max = 0.3", "density_max = 0.95"));
  EXPECT_EQ(line, 14u);
  EXPECT_NE(what.find("map_sets[0].density_max"), std::string::npos) << what;

  const auto [k_line, k] = parseFailure(edited("k = 8", "k = 11"));
  EXPECT_EQ(k_line, 27u);
  EXPECT_NE(k.find("planners[1].k"), std::string::npos) << k;

  const auto [g_line, g] =
      parseFailure(edited("generator = \"rectangles\"", "generator = \"caves\""));
  EXPECT_EQ(g_line, 9u);
  EXPECT_NE(g.find("map_sets[0].generator"), std::string::npos) << g;

  const auto [c_line, c] = parseFailure(edited("connectivity = 4", "connectivity = 6"));
  EXPECT_EQ(c_line, 6u);
  EXPECT_NE(c.find("world.connectivity: expected 4 or 8"), std::string::npos) << c;

  const auto [gamma_line, gamma] = parseFailure(edited("delta = 20", "delta = 20\ngamma = 1"));
  EXPECT_EQ(gamma_line, 26u);
  EXPECT_NE(gamma.find("planners[1].gamma"), std::string::npos) << gamma;
}

TEST(ConfigTest, MissingAndInconsistentKeys) {
  const auto [seed_line, seed] = parseFailure(edited("base_seed = 5\n", ""));
  EXPECT_EQ(seed_line, 7u);  // the [[map_sets]] header
  EXPECT_NE(seed.find("missing key map_sets[0].base_seed"), std::string::npos) << seed;

  const auto [b_line, b] = parseFailure(edited("baseline = \"cu\"", "baseline = \"cu2\""));
  EXPECT_EQ(b_line, 3u);
  EXPECT_NE(b.find("no planner is named \"cu2\""), std::string::npos) << b;

  const auto [dup_line, dup] = parseFailure(edited("name = \"p\"", "name = \"cu\""));
  EXPECT_EQ(dup_line, 21u);
  EXPECT_NE(dup.find("used twice"), std::string::npos) << dup;

  const auto [label_line, label] = parseFailure(edited("name = \"p\"", "name = \"a/b\""));
  EXPECT_EQ(label_line, 21u);
  EXPECT_NE(label.find("planners[1].name"), std::string::npos) << label;

  const auto [syntax_line, syntax] = parseFailure(edited("count = 2", "count = = 2"));
  EXPECT_EQ(syntax_line, 11u);
  EXPECT_NE(syntax.find("TOML syntax"), std::string::npos) << syntax;
}

TEST(ConfigTest, FileSetsResolveRelativeToTheConfig) {
  TempFolder dir;
  fs::create_directories(dir / "maps");
  testing::writeFile(dir / "maps" / "b.map",
                     "type octile\nheight 3\nwidth 4\nmap\n....\n.@..\n....\n");
  testing::writeFile(dir / "maps" / "a.map", "type octile\nheight 2\nwidth 3\nmap\n...\n...\n");
  testing::writeFile(dir / "maps" / "notes.txt", "not a map");
  testing::writeFile(dir / "exp.toml",
                     "[[map_sets]]\nname = \"files\"\nfolder = \"maps\"\nbase_seed = 1\n"
                     "[[planners]]\nname = \"n\"\nplanner = \"nearest\"\n");
  const ExperimentConfig c = loadExperimentConfig(dir / "exp.toml");
  ASSERT_EQ(c.map_sets[0].files.size(), 2u);
  EXPECT_EQ(c.map_sets[0].files[0].filename(), "a.map");
  const std::vector<Job> jobs = expandJobs(c);
  ASSERT_EQ(jobs.size(), 2u * 10u);
  EXPECT_EQ(jobs[0].key, "files/files/0/n/0");
  EXPECT_EQ(jobs[0].map_seed, fileMapSeed(1, 0));
  // Editing a map file changes its jobs.
  testing::writeFile(dir / "maps" / "a.map", "type octile\nheight 2\nwidth 3\nmap\n...\n.@.\n");
  EXPECT_NE(expandJobs(loadExperimentConfig(dir / "exp.toml"))[0].params, jobs[0].params);

  testing::writeFile(dir / "bad.toml",
                     "[[map_sets]]\nname = \"files\"\nfiles = [\"maps/zzz.map\"]\nbase_seed = 1\n"
                     "[[planners]]\nname = \"n\"\nplanner = \"nearest\"\n");
  try {
    loadExperimentConfig(dir / "bad.toml");
    FAIL() << "no error for a missing map file";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 3u);
    EXPECT_NE(std::string(e.what()).find("no such map file"), std::string::npos) << e.what();
  }
}

TEST(ConfigTest, TomlRoundTripKeepsTheJobs) {
  const ExperimentConfig c = parseExperimentConfig(kValid, "exp.toml", ".");
  const ExperimentConfig back = parseExperimentConfig(configToToml(c), "back.toml", ".");
  const std::vector<Job> a = expandJobs(c);
  const std::vector<Job> b = expandJobs(back);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].key, b[i].key);
    EXPECT_EQ(a[i].params, b[i].params);
  }
  EXPECT_EQ(back.planners[1].baseline, "cu");
}

using scout::testing::fingerprintOf;

// Golden values computed with the code before the laser and HouseExpo maps
// existed (main at 5bb3ee0): square and circle jobs keep their params and
// fingerprints.
TEST(ConfigTest, SquareAndCircleJobsKeepTheirFingerprints) {
  WorldParams w;
  EXPECT_EQ(worldParamsJson(w),
            R"({"sensor":"square","radius":3,"occlusion":false,"connectivity":4,)"
            R"("replan":"follow","max_steps":0,"start":"per-map"})");
  w.sensor.shape = SensorShape::Circle;
  w.sensor.radius = 10;
  w.sensor.occlusion = true;
  w.connectivity = Connectivity::Eight;
  EXPECT_EQ(worldParamsJson(w),
            R"({"sensor":"circle","radius":10,"occlusion":true,"connectivity":8,)"
            R"("replan":"follow","max_steps":0,"start":"per-map"})");
  const std::string golden = R"(
name = "golden"
episodes = 2
[world]
sensor = "circle"
radius = 5
occlusion = true
[[map_sets]]
name = "gen"
base_seed = 7
generator = "rooms"
size = 40
count = 2
[[map_sets]]
name = "files"
base_seed = 9
files = [")" + (fs::path(SCOUT_DATA_DIR) / "movingai" / "arena.map").string() +
                             R"("]
[[planners]]
name = "cu"
planner = "cost-utility"
)";
  EXPECT_EQ(fingerprintOf(parseExperimentConfig(golden, "golden.toml", ".")), "697e692c686bc87d");
}

// Golden value computed at main 0f1d336, before the planner parameters had one
// serializer: every registered planner without a model, with non-default
// weights, sampling, H4 readings, reference evaluation and look-ahead options,
// keeps its job params and so the fingerprint of every database made with it.
TEST(ConfigTest, EveryPlannerKindKeepsItsFingerprint) {
  const std::string golden = R"(
name = "golden-planners"
episodes = 1
[[map_sets]]
name = "gen"
base_seed = 7
generator = "rectangles"
size = 30
count = 1
[[planners]]
name = "p"
planner = "paper"
alpha = 2.5
beta = 11
delta = 7
N = 9
k = 4
filter_reading = "temp.count.all.free.gt"
filter_sizes = [5, 7, 9]
filter_thresholds = [20, 40, 70]
reference = true
[[planners]]
name = "cu"
planner = "cost-utility"
[[planners]]
name = "mg"
planner = "max-gain"
[[planners]]
name = "nf"
planner = "nearest"
[[planners]]
name = "b"
planner = "bound"
base = "nearest"
horizon = 40
rollout_seeds = 3
rollout_threads = 2
[[planners]]
name = "r"
planner = "rollout"
beta = 12
horizon = 30
samples = 2
prior = "free"
budget_ms = 5
)";
  const ExperimentConfig c = parseExperimentConfig(golden, "golden.toml", ".");
  EXPECT_EQ(fingerprintOf(c), "fa224c95a78d32ba");
  // The TOML a config is written back as parses to the same jobs.
  EXPECT_EQ(fingerprintOf(parseExperimentConfig(configToToml(c), "again.toml", ".")),
            fingerprintOf(c));
}

TEST(ConfigTest, LaserKeysAndFloorPlanResolution) {
  const std::string text = R"(
name = "laser"
[world]
sensor = "laser"
range = 40
fov = 270
beams = 90
range_noise = 2
noise_seed = 5
[[map_sets]]
name = "plans"
base_seed = 1
folder = ")" + (fs::path(SCOUT_DATA_DIR) / "houseexpo").string() +
                           R"("
resolution = 0.2
[[planners]]
name = "cu"
planner = "cost-utility"
)";
  const ExperimentConfig c = parseExperimentConfig(text, "laser.toml", ".");
  EXPECT_EQ(c.world.sensor.shape, SensorShape::Laser);
  EXPECT_EQ(c.world.sensor.laser, (LaserParams{40, 270, 90, 2, 5}));
  ASSERT_EQ(c.map_sets.front().files.size(), 5u);  // the .json plans; SOURCES.txt is skipped
  EXPECT_DOUBLE_EQ(c.map_sets.front().read.resolution, 0.2);
  const std::vector<Job> jobs = expandJobs(c);
  EXPECT_NE(jobs.front().params.find(R"("sensor":"laser","range":40.0,"fov":270.0,"beams":90)"),
            std::string::npos)
      << jobs.front().params;
  EXPECT_NE(jobs.front().params.find(R"("resolution":0.2)"), std::string::npos);
  // The round trip keeps the jobs.
  const std::vector<Job> back =
      expandJobs(parseExperimentConfig(configToToml(c), "back.toml", "."));
  ASSERT_EQ(back.size(), jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) EXPECT_EQ(back[i].params, jobs[i].params);
  const OccupancyGrid plan = buildMap(c, jobs.front());
  EXPECT_GT(plan.width(), 20);
  // Laser keys with another sensor, and bad laser values, name the key.
  const auto errorOf = [](const std::string& t) {
    try {
      parseExperimentConfig(t, "bad.toml", ".");
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string tail = R"(
[[map_sets]]
name = "g"
base_seed = 1
generator = "rooms"
size = 40
count = 1
[[planners]]
name = "cu"
planner = "cost-utility"
)";
  EXPECT_NE(errorOf("[world]\nsensor = \"square\"\nfov = 90\n" + tail).find("world.fov"),
            std::string::npos);
  EXPECT_NE(errorOf("[world]\nsensor = \"laser\"\nfov = 400\n" + tail).find("world.fov"),
            std::string::npos)
      << errorOf("[world]\nsensor = \"laser\"\nfov = 400\n" + tail);
  EXPECT_NE(errorOf("[world]\nsensor = \"laser\"\nrange = 0\n" + tail).find("world.range"),
            std::string::npos);
}

TEST(ConfigTest, ExploreLiteKeys) {
  const std::string head = R"(
name = "el"
[[map_sets]]
name = "g"
base_seed = 1
generator = "rooms"
size = 40
count = 1
)";
  const ExperimentConfig defaults = parseExperimentConfig(
      head + "[[planners]]\nname = \"el\"\nplanner = \"explore-lite\"\n", "el.toml", ".");
  EXPECT_EQ(defaults.planners.front().config.explore_lite.min_frontier_size, 0.5);
  const std::string text = head + R"(
[[planners]]
name = "el"
planner = "explore-lite"
potential_scale = 0.01
gain_scale = 2
min_frontier_size = 0.2
resolution = 0.1
[[planners]]
name = "b"
planner = "bound"
base = "explore-lite"
min_frontier_size = 0
)";
  const ExperimentConfig c = parseExperimentConfig(text, "el.toml", ".");
  const ExploreLiteParams& el = c.planners[0].config.explore_lite;
  EXPECT_EQ(el.potential_scale, 0.01);
  EXPECT_EQ(el.gain_scale, 2);
  EXPECT_EQ(el.min_frontier_size, 0.2);
  EXPECT_EQ(el.resolution, 0.1);
  EXPECT_EQ(c.planners[1].config.explore_lite.min_frontier_size, 0);
  const std::vector<Job> jobs = expandJobs(c);
  EXPECT_NE(jobs.front().params.find(R"("name":"explore-lite","potential_scale":0.01,)"
                                     R"("gain_scale":2.0,"min_frontier_size":0.2,)"
                                     R"("resolution":0.1})"),
            std::string::npos)
      << jobs.front().params;
  const std::vector<Job> back =
      expandJobs(parseExperimentConfig(configToToml(c), "back.toml", "."));
  ASSERT_EQ(back.size(), jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) EXPECT_EQ(back[i].params, jobs[i].params);
  // Its keys on another planner, a bad value, and a model are refused by key.
  const auto errorOf = [&](const std::string& planner) {
    try {
      parseExperimentConfig(head + planner, "bad.toml", ".");
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(errorOf("[[planners]]\nname = \"cu\"\nplanner = \"cost-utility\"\n"
                    "gain_scale = 2\n")
                .find("planners[0].gain_scale: applies only"),
            std::string::npos);
  EXPECT_NE(errorOf("[[planners]]\nname = \"el\"\nplanner = \"explore-lite\"\n"
                    "resolution = 0\n")
                .find("planners[0].resolution"),
            std::string::npos);
}

// The library loads no model itself: without model files (the default) a
// config with a model is refused, and so is running one.
TEST(ConfigTest, ModelsNeedModelFiles) {
  const std::string text =
      "episodes = 1\n[[map_sets]]\nname = \"rect\"\ngenerator = \"rectangles\"\nsize = 24\n"
      "count = 1\nbase_seed = 7\n[[planners]]\nname = \"h3\"\nplanner = \"paper\"\n"
      "model = \"models/h3_d40_T1.pt\"\n";
  try {
    parseExperimentConfig(text, "exp.toml", fs::path(SCOUT_SOURCE_DIR));
    ADD_FAILURE() << "no ParseError for a model without model files";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("learnModelFiles"), std::string::npos) << e.what();
  }
  PlannerSpec p;
  p.label = "h3";
  p.model.path = "models/h3_d40_T1.pt";
  EXPECT_THROW((void)noModelFiles().load(p), Error);
  p.model.path.clear();
  EXPECT_EQ(noModelFiles().load(p), nullptr);
}

TEST(ConfigTest, ShippedConfigsParse) {
  const fs::path dir = fs::path(SCOUT_SOURCE_DIR) / "configs";
  const ExperimentConfig example = loadExperimentConfig(dir / "example.toml");
  EXPECT_FALSE(expandJobs(example).empty());
  // The paper's configs are the designs of scout::paper, checked in
  // tests/paper; the learned ones load H3 models (libtorch).
  const ExperimentConfig params = loadExperimentConfig(dir / "paper_params.toml");
  EXPECT_EQ(expandJobs(params).size(), 28u * 10u * 7u);
}

}  // namespace
}  // namespace scout::experiment

namespace scout::experiment {
namespace {

constexpr const char* kLookahead = R"(name = "la"
episodes = 2
[[map_sets]]
name = "big"
generator = "rectangles"
sizes = [20]
count = 3
base_seed = 5
[[map_sets]]
name = "small"
generator = "rectangles"
sizes = [20]
count = 1
base_seed = 5
episodes = 1
[[planners]]
name = "cu"
planner = "cost-utility"
[[planners]]
name = "b"
planner = "bound"
horizon = 40
rollout_seeds = 2
baseline = "cu"
map_sets = ["small"]
[[planners]]
name = "r"
planner = "rollout"
samples = 3
prior = "free"
baseline = "cu"
map_sets = ["small"]
)";

TEST(ConfigTest, PlannersRestrictedToMapSetsRunOnlyThere) {
  const ExperimentConfig c = parseExperimentConfig(kLookahead, "la.toml", ".");
  EXPECT_EQ(c.planners[1].config.lookahead.horizon, 40);
  EXPECT_EQ(c.planners[1].config.lookahead.seeds, 2);
  EXPECT_EQ(c.planners[2].config.lookahead.samples, 3);
  EXPECT_EQ(c.planners[2].config.lookahead.prior, "free");
  std::size_t small = 0, big = 0;
  for (const Job& j : expandJobs(c)) {
    if (j.planner != "cu") {
      EXPECT_EQ(j.map_set, "small") << j.key;
    }
    (j.map_set == "small" ? small : big) += 1;
  }
  EXPECT_EQ(big, 6U);    // 3 maps x 2 episodes, cu only
  EXPECT_EQ(small, 3U);  // 1 map x 1 episode, three planners
  // The same config read back from its TOML gives the same jobs.
  const ExperimentConfig again = parseExperimentConfig(configToToml(c), "again.toml", ".");
  EXPECT_EQ(expandJobs(again).size(), expandJobs(c).size());
  EXPECT_EQ(plannerParamsJson(again.planners[1]), plannerParamsJson(c.planners[1]));
}

TEST(ConfigTest, MapSetRestrictionsAreChecked) {
  std::string text = kLookahead;
  text.replace(text.find("map_sets = [\"small\"]\n[[planners]]"), 20, "map_sets = [\"tiny\"] ");
  EXPECT_THROW(parseExperimentConfig(text, "la.toml", "."), Error);
  // A baseline must run wherever its planner runs.
  std::string inverted = kLookahead;
  inverted.replace(inverted.find("name = \"cu\"\nplanner = \"cost-utility\"\n"),
                   std::string("name = \"cu\"\nplanner = \"cost-utility\"\n").size(),
                   "name = \"cu\"\nplanner = \"cost-utility\"\nmap_sets = [\"big\"]\n");
  EXPECT_THROW(parseExperimentConfig(inverted, "la.toml", "."), Error);
  std::string bad_prior = kLookahead;
  bad_prior.replace(bad_prior.find("prior = \"free\""), 14, "prior = \"lava\"");
  EXPECT_THROW(parseExperimentConfig(bad_prior, "la.toml", "."), ParseError);
}

TEST(ConfigTest, OptimumKeys) {
  const ExperimentConfig off = parseExperimentConfig(kValid, "exp.toml", ".");
  EXPECT_FALSE(off.optimum.enabled);
  const std::string on = std::string("optimum = true\noptimum_time_limit = 12.5\n") +
                         "optimum_perturbations = 7\n" + kValid;
  const ExperimentConfig c = parseExperimentConfig(on, "exp.toml", ".");
  EXPECT_TRUE(c.optimum.enabled);
  EXPECT_DOUBLE_EQ(c.optimum.time_limit_s, 12.5);
  EXPECT_EQ(c.optimum.perturbations, 7);
  // The round trip keeps them, and the optimum is no part of the jobs.
  const ExperimentConfig back = parseExperimentConfig(configToToml(c), "back.toml", ".");
  EXPECT_EQ(back.optimum, c.optimum);
  const std::vector<Job> with = expandJobs(c);
  const std::vector<Job> without = expandJobs(off);
  ASSERT_EQ(with.size(), without.size());
  for (std::size_t i = 0; i < with.size(); ++i) EXPECT_EQ(with[i].params, without[i].params);
  // Defaults.
  const ExperimentConfig d =
      parseExperimentConfig(std::string("optimum = true\n") + kValid, "exp.toml", ".");
  EXPECT_DOUBLE_EQ(d.optimum.time_limit_s, 60);
  EXPECT_EQ(d.optimum.perturbations, 300);
}

TEST(ConfigTest, OptimumKeysRefuseBadValues) {
  const auto message = [](const std::string& keys) { return parseFailure(keys + kValid); };
  for (const char* bad : {"0", "-1", "3601", "1e9"}) {
    const auto [line, what] =
        message(std::string("optimum = true\noptimum_time_limit = ") + bad + "\n");
    EXPECT_EQ(line, 2u) << bad;
    EXPECT_NE(what.find("optimum_time_limit"), std::string::npos) << what;
    EXPECT_NE(what.find("(0, 3600]"), std::string::npos) << what;
  }
  const auto [tl, type] = message("optimum = true\noptimum_time_limit = \"long\"\n");
  EXPECT_NE(type.find("optimum_time_limit"), std::string::npos) << type;
  const auto [pl, perturbations] = message("optimum = true\noptimum_perturbations = -1\n");
  EXPECT_NE(perturbations.find("optimum_perturbations"), std::string::npos) << perturbations;
  EXPECT_NE(perturbations.find("[0, 1000000]"), std::string::npos) << perturbations;
  const auto [ol, not_bool] = message("optimum = 1\n");
  EXPECT_NE(not_bool.find("optimum"), std::string::npos) << not_bool;
  EXPECT_NE(not_bool.find("boolean"), std::string::npos) << not_bool;
  const auto [nl, without] = message("optimum_time_limit = 30\n");
  EXPECT_NE(without.find("applies only with optimum = true"), std::string::npos) << without;
  // The struct's own check names the key too.
  OptimumSettings s;
  s.time_limit_s = 0;
  try {
    s.validate();
    ADD_FAILURE() << "no ParameterError";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("optimum_time_limit"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace scout::experiment
