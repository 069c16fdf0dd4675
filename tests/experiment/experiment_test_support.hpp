#pragma once
// Shared fixtures of the experiment tests: a temporary folder per test, small
// configs, and database comparisons.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "scout/experiment/config.hpp"
#include "scout/experiment/store.hpp"
#include "support/temp_dir.hpp"

namespace scout::experiment::testing {

namespace fs = std::filesystem;

// A fresh folder, removed afterwards.
using TempFolder = scout::testing::TempDir;

inline void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// A small experiment: two 30 x 30 rectangle sizes would double the time, so
// one size, `maps` maps, two planners, `episodes` episodes.
inline std::string smallConfigText(int maps = 4, int episodes = 2, double beta = 12,
                                   int size = 30) {
  return "name = \"small\"\nepisodes = " + std::to_string(episodes) +
         "\nbaseline = \"cu\"\n"
         "[[map_sets]]\nname = \"rect\"\ngenerator = \"rectangles\"\nsize = " +
         std::to_string(size) + "\ncount = " + std::to_string(maps) +
         "\nbase_seed = 7\n"
         "[[planners]]\nname = \"cu\"\nplanner = \"cost-utility\"\nbeta = 15\n"
         "[[planners]]\nname = \"var\"\nplanner = \"cost-utility\"\nbeta = " +
         std::to_string(beta) + "\n";
}

inline ExperimentConfig smallConfig(int maps = 4, int episodes = 2, double beta = 12,
                                    int size = 30) {
  return parseExperimentConfig(smallConfigText(maps, episodes, beta, size), "small.toml", ".");
}

// Same job list and the same outcome for every job.
inline void expectSameDatabase(const fs::path& a, const fs::path& b) {
  const ResultStore sa(a, ResultStore::Mode::ReadOnly);
  const ResultStore sb(b, ResultStore::Mode::ReadOnly);
  EXPECT_EQ(sa.fingerprint(), sb.fingerprint());
  EXPECT_EQ(sa.jobs(), sb.jobs());
  const std::vector<ResultRow> ra = sa.results();
  const std::vector<ResultRow> rb = sb.results();
  ASSERT_EQ(ra.size(), rb.size());
  for (std::size_t i = 0; i < ra.size(); ++i) {
    EXPECT_TRUE(ra[i].sameOutcome(rb[i])) << ra[i].job_key << " vs " << rb[i].job_key;
  }
}

}  // namespace scout::experiment::testing
