// `scout reproduce h4`: the shipped sweep config is the target's job list, and
// both quick variants run, exit 0 and print the tables they promise.
#include "studies/paper/h4.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <set>
#include <sstream>

#include "scout/experiment/jobs.hpp"
#include "scout/experiment/learn_model_files.hpp"
#include "support/job_fingerprint.hpp"

namespace scout::paper {
namespace {

using namespace experiment;

namespace fs = std::filesystem;
const fs::path kModel = fs::path(SCOUT_SOURCE_DIR) / "models" / "h3_d40_T1.pt";

using scout::testing::fingerprintOf;

TEST(H4Sweep, ShippedConfigIsTheDevelopmentSweep) {
  const ExperimentConfig shipped = loadExperimentConfig(
      fs::path(SCOUT_SOURCE_DIR) / "configs" / "h4_readings.toml", learnModelFiles());
  const ExperimentConfig built = h4SweepConfig({}, kModel);
  EXPECT_EQ(built.planners.size(), 2u + 48u * 5u * 2u);
  EXPECT_EQ(fingerprintOf(shipped), fingerprintOf(built));
  EXPECT_EQ(shipped.map_sets.at(0).base_seed, kH4DevelopmentSeed);
  for (const PlannerSpec& p : built.planners) {
    if (p.label == "1:12") continue;
    EXPECT_FALSE(p.baseline.empty()) << p.label;
  }
}

TEST(H4Sweep, FinalConfigHoldsThePaperDeltaJobs) {
  const ExperimentConfig paper = loadExperimentConfig(
      fs::path(SCOUT_SOURCE_DIR) / "configs" / "paper_delta.toml", learnModelFiles());
  DesignOverrides maps;
  maps.model = kModel;
  const ExperimentConfig final_config = h4FinalConfig(maps, chosenReading());
  std::set<std::string> final_jobs;
  for (const Job& j : expandJobs(final_config)) final_jobs.insert(j.key + "\t" + j.params);
  for (const Job& j : expandJobs(paper)) {
    EXPECT_EQ(final_jobs.count(j.key + "\t" + j.params), 1u) << j.key;
  }
}

#ifdef SCOUT_EXECUTABLE
struct CliRun {
  int exit_code = -1;
  std::string out;
};

CliRun scout(const std::string& args) {
  const std::string command = std::string(SCOUT_EXECUTABLE) + " " + args + " 2>/dev/null";
  CliRun r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// The cells of the markdown rows (lines starting with "| ") of each table, in order.
std::vector<std::vector<std::vector<std::string>>> tables(const std::string& text) {
  std::vector<std::vector<std::vector<std::string>>> out;
  std::istringstream in(text);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("| ", 0) != 0 && line.rfind("|---", 0) != 0) {
      inside = false;
      continue;
    }
    if (!inside) out.emplace_back();
    inside = true;
    if (line.rfind("|---", 0) == 0) continue;
    std::vector<std::string> cells;
    std::istringstream row(line.substr(1));
    std::string cell;
    while (std::getline(row, cell, '|')) {
      const auto a = cell.find_first_not_of(' ');
      const auto b = cell.find_last_not_of(' ');
      cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    }
    out.back().push_back(cells);
  }
  return out;
}

double number(const std::string& cell) {
  std::size_t used = 0;
  const double v = std::stod(cell, &used);
  return v;
}

TEST(H4Sweep, QuickDevelopmentSweepPrintsEveryReadingOnce) {
  const CliRun r = scout("reproduce h4 --development --quick -q -j 2");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto t = tables(r.out);
  ASSERT_EQ(t.size(), 2u) << r.out;  // with H3, without
  std::set<std::string> expected;
  for (const PocketFilterReading& reading : sweptReadings()) {
    expected.insert(readingName(reading));
  }
  for (const auto& table : t) {
    ASSERT_EQ(table.size(), 1u + 48u);  // header + one row per swept reading
    EXPECT_EQ(table[0].size(), 6u);     // reading, 3 fire columns, delta 20, mean S
    std::set<std::string> seen;
    double previous = 1e9;
    for (std::size_t i = 1; i < table.size(); ++i) {
      const auto& row = table[i];
      std::string name = row[0];
      const auto today = name.find(" (today)");
      if (today != std::string::npos) {
        name = name.substr(0, today);
        EXPECT_EQ(name, readingName(PocketFilterReading{}));
      }
      seen.insert(name);
      for (std::size_t c = 1; c <= 3; ++c) {
        EXPECT_GE(number(row[c]), 0) << row[0];
        EXPECT_LE(number(row[c]), 100) << row[0];
      }
      EXPECT_GT(number(row[4]), 100) << row[4];  // mu [steps] of a 50 x 50 map
      const double s = number(row[5]);
      EXPECT_LE(s, previous) << "rows are sorted by mean S";
      previous = s;
    }
    EXPECT_EQ(seen, expected);
  }
  // The chosen line names the first row of the with-H3 table.
  const auto at = r.out.find("Best reading (highest mean S over the deltas at 1:12:1): ");
  ASSERT_NE(at, std::string::npos);
  std::string best = t[0][1][0];
  best = best.substr(0, best.find(" (today)"));
  EXPECT_EQ(r.out.compare(at + 57, best.size(), best), 0) << r.out.substr(at, 120);
  EXPECT_NE(r.out.find("NOT the development design"), std::string::npos);
}

TEST(H4Sweep, QuickFinalTablePrintsEveryPlanner) {
  const CliRun r = scout("reproduce h4 --quick -q -j 2");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto t = tables(r.out);
  ASSERT_EQ(t.size(), 2u) << r.out;  // the comparison, the fire rates
  const std::vector<LearnedRow> rows = h4FinalRows(chosenReading());
  ASSERT_EQ(t[0].size(), 1u + rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& row = t[0][i + 1];
    EXPECT_EQ(row[0], rows[i].setting);
    EXPECT_EQ(row[1], rows[i].planner);
    EXPECT_GT(number(row[2]), 100) << row[1];
    EXPECT_EQ(row.back(), "0") << "failed episodes of " << row[1];
  }
  // Fire rates for the 20 planners with H4.
  ASSERT_EQ(t[1].size(), 1u + 20u);
  for (std::size_t i = 1; i < t[1].size(); ++i) {
    EXPECT_LE(number(t[1][i][3]), number(t[1][i][2]) + 1e-9)
        << "a decision H4 changes is one where it varies: " << t[1][i][0];
  }
}
#endif

}  // namespace
}  // namespace scout::paper
