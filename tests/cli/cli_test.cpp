// Runs the scout binary as a user would and checks what it prints and writes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

Result scout(const std::string& args) {
  const std::string command = std::string(SCOUT_EXECUTABLE) + " " + args + " 2>&1";
  Result result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_ = std::make_unique<scout::testing::TempDir>("cli");
    dir_ = tmp_->path();
  }
  void TearDown() override { tmp_.reset(); }
  std::unique_ptr<scout::testing::TempDir> tmp_;
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(Cli, MapGenerateIsByteIdenticalForASeed) {
  for (const std::string ext : {"png", "pgm", "map", "yaml"}) {
    ASSERT_EQ(
        scout("map generate --size 40 --density 0.3 --seed 7 --out " + path("a." + ext)).exit_code,
        0);
    ASSERT_EQ(
        scout("map generate --size 40 --density 0.3 --seed 7 --out " + path("b." + ext)).exit_code,
        0);
    ASSERT_EQ(
        scout("map generate --size 40 --density 0.3 --seed 8 --out " + path("c." + ext)).exit_code,
        0);
    const std::string data_ext = ext == "yaml" ? "pgm" : ext;
    const std::string a = slurp(path("a." + data_ext));
    ASSERT_FALSE(a.empty());
    EXPECT_EQ(a, slurp(path("b." + data_ext))) << ext;
    EXPECT_NE(a, slurp(path("c." + data_ext))) << ext;
  }
}

TEST_F(Cli, MapGenerateStructuredFamilies) {
  EXPECT_EQ(
      scout("map generate --generator rooms --size 60 --seed 2 --out " + path("r.png")).exit_code,
      0);
  EXPECT_EQ(
      scout("map generate --generator maze --size 41 --seed 2 --out " + path("m.map")).exit_code,
      0);
  const Result bad = scout("map generate --generator caves --out " + path("x.png"));
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("generator"), std::string::npos) << bad.output;
}

TEST_F(Cli, MapInfoReportsCountsAndSets) {
  ASSERT_EQ(scout("map generate --size 30 --density 0.2 --seed 3 --out " + path("m.map")).exit_code,
            0);
  const Result info = scout("map info " + path("m.map"));
  ASSERT_EQ(info.exit_code, 0) << info.output;
  for (const char* key :
       {"size: 30 x 30", "free:", "occupied:", "components:", "R (reachable):", "C (coverable):"}) {
    EXPECT_NE(info.output.find(key), std::string::npos) << key << "\n" << info.output;
  }
}

TEST_F(Cli, MapInfoNamesFileAndLineOfABadMap) {
  {
    std::ofstream f(path("bad.map"));
    f << "type octile\nheight 3\nwidth 4\nmap\n....\n..\n....\n";
  }
  const Result r = scout("map info " + path("bad.map"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("bad.map:6"), std::string::npos) << r.output;
}

TEST_F(Cli, RunWritesEveryFileAndIsDeterministic) {
  const Result a = scout("run --size 30 --seed 4 --out " + path("a") + " --gif-every 10");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const Result b = scout("run --size 30 --seed 4 --quiet --no-gif --out " + path("b"));
  ASSERT_EQ(b.exit_code, 0) << b.output;
  for (const char* f : {"summary.json", "trajectory.csv", "episode.gif", "snapshot_0_step0.png"}) {
    EXPECT_TRUE(fs::exists(dir_ / "a" / f)) << f;
  }
  EXPECT_EQ(slurp(dir_ / "a" / "trajectory.csv"), slurp(dir_ / "b" / "trajectory.csv"));
  const auto summary = nlohmann::json::parse(slurp(dir_ / "a" / "summary.json"));
  EXPECT_TRUE(summary["result"]["success"].get<bool>());
  EXPECT_EQ(summary["planner"]["name"], "paper");
  EXPECT_EQ(summary["map"]["seed"], 4);
  const auto steps = summary["result"]["steps"].get<long>();
  std::istringstream csv(slurp(dir_ / "a" / "trajectory.csv"));
  std::string line;
  long rows = -1;  // header
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, steps + 1);
}

// --filter-reading sets all five H4 options, and summary.json records them.
TEST_F(Cli, RunFilterReadingSetsEveryOption) {
  const Result r = scout("run --size 24 --seed 3 --no-model --quiet --no-gif --out " + path("h4") +
                         " --filter-reading temp-without-point.fraction.larger.free.gt");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto planner = nlohmann::json::parse(slurp(dir_ / "h4" / "summary.json"))["planner"];
  EXPECT_EQ(planner["filter_mask"], "temp-without-point");
  EXPECT_EQ(planner["filter_combine"], "fraction");
  EXPECT_EQ(planner["filter_set"], "larger");
  EXPECT_EQ(planner["filter_counts"], "free");
  EXPECT_EQ(planner["filter_compare"], "gt");
}

TEST_F(Cli, RunCompareWritesTheSideBySideFigure) {
  const Result r =
      scout("run --size 24 --seed 5 --compare paper nearest --no-gif --quiet --out " + path("c"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "c" / "compare.png"));
  EXPECT_TRUE(fs::exists(dir_ / "c" / "nearest" / "summary.json"));
}

// replay.html: written by run and by run --compare (one for all planners),
// the same bytes for the same seed, and left out with --no-replay.
TEST_F(Cli, RunWritesADeterministicReplay) {
  const std::string args = "run --size 30 --seed 4 --quiet --no-gif --snapshots end --out ";
  ASSERT_EQ(scout(args + path("a")).exit_code, 0);
  ASSERT_EQ(scout(args + path("b")).exit_code, 0);
  const std::string a = slurp(dir_ / "a" / "replay.html");
  EXPECT_NE(a.find("id=\"scout-replay\""), std::string::npos);
  EXPECT_EQ(a, slurp(dir_ / "b" / "replay.html"));
  ASSERT_EQ(scout(args + path("n") + " --no-replay").exit_code, 0);
  EXPECT_FALSE(fs::exists(dir_ / "n" / "replay.html"));
  const Result c =
      scout("run --size 24 --seed 5 --compare paper nearest --no-gif --quiet --out " + path("c"));
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const std::string both = slurp(dir_ / "c" / "replay.html");
  EXPECT_NE(both.find("\"name\":\"paper\""), std::string::npos);
  EXPECT_NE(both.find("\"name\":\"nearest\""), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "c" / "nearest" / "replay.html"));
}

// scout view refuses what it cannot serve, naming the file.
TEST_F(Cli, ViewRefusesAMissingOrForeignFile) {
  const Result missing = scout("view " + path("nothing"));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("replay.html"), std::string::npos) << missing.output;
  std::ofstream(dir_ / "page.html") << "<html></html>";
  const Result foreign = scout("view " + path("page.html"));
  EXPECT_EQ(foreign.exit_code, 2) << foreign.output;
  EXPECT_NE(foreign.output.find("page.html: no replay data"), std::string::npos) << foreign.output;
  ASSERT_EQ(
      scout("run --size 20 --seed 2 --quiet --no-gif --snapshots end --out " + path("r")).exit_code,
      0);
  const Result port = scout("view " + path("r") + " --port 0");
  EXPECT_EQ(port.exit_code, 2) << port.output;
  EXPECT_NE(port.output.find("--port"), std::string::npos) << port.output;
}

// experiment replay runs a stored job again: the same steps as stored, and the
// files of scout run with replay.html.
TEST_F(Cli, ExperimentReplayRerunsAStoredJob) {
  std::ofstream(dir_ / "e.toml")
      << "episodes = 2\n[[map_sets]]\nname = \"rect\"\ngenerator = \"rectangles\"\nsize = 24\n"
         "count = 2\nbase_seed = 3\n[[planners]]\nname = \"cu\"\nplanner = \"cost-utility\"\n";
  const Result run =
      scout("experiment run " + path("e.toml") + " --db " + path("e.sqlite") + " -j 1 -q");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Result replay = scout("experiment replay " + path("e.sqlite") +
                              " --job rect/24x24/1/cu/1 --no-gif --out " + path("job"));
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  EXPECT_NE(replay.output.find("(as stored)"), std::string::npos) << replay.output;
  EXPECT_TRUE(fs::exists(dir_ / "job" / "replay.html"));
  const auto summary = nlohmann::json::parse(slurp(dir_ / "job" / "summary.json"));
  EXPECT_EQ(summary["experiment"]["job"], "rect/24x24/1/cu/1");
  EXPECT_TRUE(summary["result"]["success"].get<bool>());
  const Result unknown = scout("experiment replay " + path("e.sqlite") +
                               " --job rect/24x24/9/cu/1 --out " + path("none"));
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("no job 'rect/24x24/9/cu/1'"), std::string::npos) << unknown.output;
}

struct BadRun {
  const char* args;
  const char* expected;
};

class CliBadParameters : public ::testing::TestWithParam<BadRun> {};

TEST_P(CliBadParameters, ClearErrorAndNonZeroExit) {
  const Result r = scout(std::string("run --size 20 --quiet ") + GetParam().args);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(GetParam().expected), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadParameters,
    ::testing::Values(BadRun{"-N 5 -k 8", "k"}, BadRun{"-r 0", "sensor radius r"},
                      BadRun{"--beta -1", "beta"}, BadRun{"--planner teleport", "planner"},
                      BadRun{"--density-max 0.95", "density_max"},
                      BadRun{"--snapshots c150", "--snapshots"}, BadRun{"--gamma 1", "gamma"},
                      BadRun{"--sensor circle -r 1 --connectivity 8", "sensor radius r"},
                      BadRun{"--map /nonexistent/map.png", "map"},
                      BadRun{"--filter-combine most", "--filter-combine"},
                      BadRun{"--filter-reading temp.any.larger", "--filter-reading"},
                      BadRun{"--filter-reading temp.any.all.explored.ge --filter-set larger",
                             "excludes"},
                      BadRun{"-r 4 --filter-set larger", "filter_set"}),
    [](const ::testing::TestParamInfo<BadRun>& param_info) {
      std::string name;
      for (const char* c = param_info.param.args; *c != 0; ++c) {
        if (std::isalnum(static_cast<unsigned char>(*c))) name += *c;
      }
      return name + "_" + std::to_string(param_info.index);
    });

// Datasets are never drawn from evaluation or development maps, the retired
// evaluation seeds of the learned planner included; training seeds pass.
TEST_F(Cli, DatasetRefusesEvaluationAndDevelopmentSeeds) {
  for (const char* seed :
       {"20241201", "20241203", "20241211", "20241213", "20241222", "62000002"}) {
    const Result r = scout("dataset --label cost-to-go --size 12 --maps 1 --base-seed " +
                           std::string(seed) + " --out " + path(seed) + " -q");
    EXPECT_NE(r.exit_code, 0) << seed << ": " << r.output;
    EXPECT_NE(r.output.find("--base-seed"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path(seed))) << seed;
  }
  const Result ok = scout(
      "dataset --label cost-to-go --size 12 --maps 1 --base-seed 92000101 "
      "--out " +
      path("train") + " -q");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_TRUE(fs::exists(dir_ / "train" / "card.json"));
}

// Map files are labelled from the training or development split only; the
// card names each file.
TEST_F(Cli, DatasetLabelsMapFilesButNoEvaluationSplit) {
  const std::string folder = (fs::path(SCOUT_DATA_DIR) / "dungeon/train").string();
  const std::string common = "dataset --label cost-to-go --planner cost-utility --map-folder " +
                             folder + " --image-rule dungeon --downsample 8 " +
                             "--base-seed 93999701 --sensor laser --range 10 -q --out ";
  // The first 40 files by name hold evaluation files (144.png).
  for (const char* split : {"eval", "all"}) {
    const Result r = scout(common + path(split) + " --count 40 --split " + split);
    EXPECT_NE(r.exit_code, 0) << split << ": " << r.output;
    EXPECT_NE(r.output.find("--split"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path(split))) << split;
  }
  const Result ok = scout(common + path("dev") + " --count 1 --split dev --planner-with-nearest " +
                          "--done-unexplored 4 --rollout-base explore-lite");
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  std::ifstream card(dir_ / "dev" / "card.json");
  std::ostringstream text;
  text << card.rdbuf();
  EXPECT_NE(text.str().find("\"name\": \"103.png\""), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("\"sensor\": \"laser\""), std::string::npos) << text.str();
  // --count belongs to --map-folder.
  EXPECT_NE(scout("dataset --size 12 --maps 1 --count 2 -q --out " + path("gen")).exit_code, 0);
}

// The network layout and its channel list are checked before any data is read
// or anything is written.
TEST_F(Cli, TrainRefusesAnUnknownLayoutAndAWrongChannelCount) {
  const std::string common = "train --data " + dir_.string() + " --out " + path("m.pt");
  Result r = scout(common + " --arch scout-cnn-v9");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("architecture"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("scout-cnn-v2"), std::string::npos) << r.output;
  r = scout(common + " --channels 8 16 16");  // three convolutions are the strided layout's
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("channels"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("m.pt")));
}

TEST_F(Cli, RunRefusesAStartInsideAnObstacle) {
  {
    std::ofstream f(path("walls.map"));
    f << "type octile\nheight 3\nwidth 3\nmap\n@..\n...\n...\n";
  }
  const Result r = scout("run --quiet --map " + path("walls.map") + " --start 0,0");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("start"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("obstacle"), std::string::npos) << r.output;
}

TEST(CliPath, MatchesOnlyUnderTheBenchmarksMotionModel) {
  const std::string dir = std::string(SCOUT_DATA_DIR) + "/movingai/";
  const std::string args = "path --map " + dir + "arena.map --scen " + dir + "arena.map.scen";
  const Result eight = scout(args);
  EXPECT_EQ(eight.exit_code, 0) << eight.output;
  EXPECT_NE(eight.output.find("scenarios: 160, matched: 160"), std::string::npos) << eight.output;
  // 4-connected lengths are longer: the check must notice.
  const Result four = scout(args + " --connectivity 4");
  EXPECT_EQ(four.exit_code, 1);
  EXPECT_EQ(scout("path --map " + dir + "arena.map --scen /nonexistent.scen").exit_code, 2);
}

}  // namespace

namespace {

// `scout optimum` writes the bracket LB <= OPT <= UB and the UB walk.
TEST_F(Cli, OptimumWritesTheBracketAndTheWalk) {
  const Result r = scout("optimum --size 12 --seed 3 -r 2 --exact --out " + path("opt"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"optimum.json", "walk.csv", "walk.png"}) {
    EXPECT_TRUE(fs::exists(dir_ / "opt" / f)) << f;
  }
  const auto j = nlohmann::json::parse(slurp(dir_ / "opt" / "optimum.json"));
  const auto& result = j["result"];
  EXPECT_TRUE(result["feasible"].get<bool>());
  const long lb = result["lb"].get<long>();
  const long ub = result["ub"].get<long>();
  EXPECT_LE(lb, ub);
  EXPECT_EQ(result["upper"]["walk"].size(), static_cast<std::size_t>(ub) + 1);
  EXPECT_EQ(j["params"]["sensor"]["radius"], 2);
  if (result["exact"]["status"] == "solved") {
    EXPECT_LE(lb, result["exact"]["steps"].get<long>());
    EXPECT_LE(result["exact"]["steps"].get<long>(), ub);
  }
}

TEST_F(Cli, OptimumRefusesBadParameters) {
  for (const auto& [args, expected] :
       std::vector<std::pair<std::string, std::string>>{{"-r 0", "sensor radius r"},
                                                        {"--time-limit 0", "time_limit_s"},
                                                        {"--max-states 0", "max_states"},
                                                        {"--start 99,99", "start"}}) {
    const Result r = scout("optimum --size 12 --quiet " + args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << args << ": " << r.output;
  }
}

}  // namespace
