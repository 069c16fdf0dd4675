#pragma once
// The reader each fuzz target drives, one function per target, shared by the
// fuzz targets (fuzz/fuzz_*.cpp) and by the regression test that replays
// fuzz/regressions/ in the normal test suite (tests/fuzz/). Each takes the
// path of one input file and reads it as scout's tools would; bad input must
// end in a scout::Error and nothing else (no crash, no other exception, no hang).
//
// The functions are inline and each fuzz target calls one, so a target links
// only the library its reader lives in.

#include <filesystem>
#include <string>

#include "scout/core/error.hpp"

#ifdef SCOUT_FUZZ_IO
#include "scout/io/houseexpo_map.hpp"
#include "scout/io/map_file.hpp"
#endif
#ifdef SCOUT_FUZZ_SEARCH
#include "scout/search/scenario.hpp"
#endif
#ifdef SCOUT_FUZZ_LEARN_CORE
#include "scout/learn/cost_to_go_model.hpp"
#include "scout/learn/npy.hpp"
#endif
#ifdef SCOUT_FUZZ_LEARN
#include "scout/learn/model.hpp"
#endif
#ifdef SCOUT_FUZZ_EXPERIMENT
#include <fstream>
#include <sstream>

#include "scout/experiment/config.hpp"
#include "scout/experiment/merge.hpp"
#include "scout/experiment/report.hpp"
#include "scout/experiment/store.hpp"
#endif

namespace scout::fuzz {

namespace fs = std::filesystem;

#ifdef SCOUT_FUZZ_IO
/// A grey image through both entry points (readGreyImage, readMap).
inline void readImage(const fs::path& path) {
  (void)io::readGreyImage(path);
  (void)io::readMap(path);
}
/// The files that inputs may name beside them: map.pgm, map.png (a ROS YAML's
/// image) and map.map (a config's map file). All 8 x 6, a wall round free cells.
inline void writeFixtures(const fs::path& dir) {
  Grid<CellState> cells(8, 6, CellState::Free);
  for (int x = 0; x < 8; ++x) cells({x, 0}) = cells({x, 5}) = CellState::Occupied;
  for (int y = 0; y < 6; ++y) cells({0, y}) = cells({7, y}) = CellState::Occupied;
  cells({3, 3}) = CellState::Unknown;
  io::writeGreyImage(dir / "map.pgm", io::toGreyLevels(cells));
  io::writeGreyImage(dir / "map.png", io::toGreyLevels(cells));
  io::writeMap(dir / "map.map", cells);
}
/// A ROS map: the YAML, and the image it names (beside it).
inline void readRosYaml(const fs::path& path) { (void)io::readRosMap(path); }
inline void readMovingAiMap(const fs::path& path) {
  (void)io::readMovingAiMap(path);
  (void)io::readMap(path);
}
/// A HouseExpo plan at 0.1 m (the default) and, coarser, at 0.5 m.
inline void readHouseExpo(const fs::path& path) {
  (void)io::readHouseExpoMap(path);
  (void)io::readMap(path, io::MapReadOptions{0.5});
}
#endif

#ifdef SCOUT_FUZZ_SEARCH
inline void readScenarios(const fs::path& path) { (void)search::readScenarios(path); }
#endif

#ifdef SCOUT_FUZZ_LEARN_CORE
inline void readNpy(const fs::path& path) { (void)learn::readNpy(path); }
inline void readCostToGoModel(const fs::path& path) {
  (void)learn::isCostToGoModelFile(path);  // must not throw
  (void)learn::CostToGoModel::load(path);
}
#endif

#ifdef SCOUT_FUZZ_LEARN
inline void readModelCard(const fs::path& path) { (void)learn::readModelCard(path); }
#endif

#ifdef SCOUT_FUZZ_EXPERIMENT
/// A TOML experiment, parsed as `scout experiment run` does (maps and models
/// named relative to the file's folder), but with noModelFiles(): the
/// experiment library loads no model, so a config with one is a ParseError.
inline void readConfig(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  (void)experiment::parseExperimentConfig(text.str(), path.string(), path.parent_path());
}
/// A results database, opened for `scout experiment report` and for merge.
inline void readResultsDb(const fs::path& path) {
  {
    const experiment::ResultStore store(path, experiment::ResultStore::Mode::ReadOnly);
    store.requireInitialized();
    const experiment::Report report = experiment::buildReport(store);
    (void)experiment::reportMarkdown(report);
    (void)experiment::reportCsv(report);
    (void)experiment::reportJson(report);
    (void)experiment::bandsCsv(report);
  }
  const fs::path merged = path.parent_path() / "merged.sqlite";
  fs::remove(merged);
  (void)experiment::mergeDatabases(merged, {path});
  fs::remove(merged);
}
#endif

}  // namespace scout::fuzz
