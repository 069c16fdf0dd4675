// Every input a fuzzer found (fuzz/regressions/TARGET/NAME) and every seed
// (fuzz/corpus/TARGET/NAME) goes through its target's reader as in the fuzz
// run: copied into a fresh folder with the fixtures beside it, read, and only
// scout::Error may come out (a crash or another exception fails the test).
#define SCOUT_FUZZ_IO
#define SCOUT_FUZZ_SEARCH
#define SCOUT_FUZZ_LEARN_CORE
#define SCOUT_FUZZ_LEARN
#define SCOUT_FUZZ_EXPERIMENT

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "readers.hpp"
#include "support/temp_dir.hpp"

namespace scout::fuzz {
namespace {

struct Target {
  const char* name;
  const char* input;  // the file name the fuzz target writes its input to
  void (*read)(const fs::path&);
};

const std::vector<Target>& targets() {
  static const std::vector<Target> all{
      {"pgm", "input.pgm", readImage},
      {"png", "input.png", readImage},
      {"ros_yaml", "input.yaml", readRosYaml},
      {"movingai_map", "input.map", readMovingAiMap},
      {"houseexpo", "input.json", readHouseExpo},
      {"scen", "input.scen", readScenarios},
      {"config", "input.toml", readConfig},
      {"npy", "input.npy", readNpy},
      {"model_card", "input.card.json", readModelCard},
      {"cost_to_go_model", "input.json", readCostToGoModel},
      {"results_db", "input.sqlite", readResultsDb},
  };
  return all;
}

// Reads every file of fuzz/SET/TARGET/; returns how many there were.
std::size_t replay(const std::string& set, const Target& target) {
  const fs::path dir = fs::path(SCOUT_FUZZ_DIR) / set / target.name;
  if (!fs::is_directory(dir)) return 0;
  std::size_t count = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
    SCOPED_TRACE(entry.path().string());
    const scout::testing::TempDir work("fuzz");
    writeFixtures(work.path());
    fs::copy_file(entry.path(), work / target.input);
    try {
      target.read(work / target.input);
    } catch (const Error&) {
      // Bad input is fine as long as it is reported as scout::Error.
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a scout::Error: " << e.what();
    }
    ++count;
  }
  return count;
}

TEST(FuzzRegression, FoundInputsReadOrThrowScoutError) {
  for (const Target& t : targets()) replay("regressions", t);
}

TEST(FuzzRegression, EverySeedReads) {
  for (const Target& t : targets()) {
    EXPECT_GT(replay("corpus", t), 0U) << "no seeds for " << t.name;
  }
}

}  // namespace
}  // namespace scout::fuzz
