// The report's links to replays (docs/viewer.md): two episodes of each row.
#include "report_replays.hpp"

#include <algorithm>
#include <sstream>
#include <tuple>

namespace scout::experiment {

void pickReplayJobs(GroupStats& g, const std::vector<const ResultRow*>& rows) {
  std::vector<const ResultRow*> succeeded;
  for (const ResultRow* row : rows) {
    if (row->success()) succeeded.push_back(row);
  }
  std::sort(succeeded.begin(), succeeded.end(), [](const ResultRow* a, const ResultRow* b) {
    return std::tie(a->steps, a->job_key) < std::tie(b->steps, b->job_key);
  });
  if (!succeeded.empty()) {
    g.median_job = succeeded[(succeeded.size() - 1) / 2]->job_key;
    g.longest_job = succeeded.back()->job_key;
  }
}

std::string replayFolder(const std::string& key) {
  std::string folder = key;
  std::replace(folder.begin(), folder.end(), '/', '_');
  return "replays/" + folder;
}

std::string replayLinksMarkdown(const Report& r) {
  std::ostringstream out;
  out << "\n## Replays\n\n"
      << "Two episodes of each row, decision by decision in the browser: the successful episode "
         "with the median steps and the one with the most. The links open once the replay is "
         "written: `scout experiment replay "
      << r.database
      << " --job KEY --out REPORT/replays/FOLDER` (REPORT: this report's folder; docs/viewer.md)."
         "\n\n| map set | size | planner | median episode | most steps |\n|---|---|---|---|---|\n";
  const auto link = [](const std::string& key) {
    return key.empty() ? std::string("-")
                       : "[`" + key + "`](" + replayFolder(key) + "/replay.html)";
  };
  for (const GroupStats& g : r.rows) {
    out << "| " << g.map_set << " | " << g.map_group << " | " << g.planner << " | "
        << link(g.median_job) << " | " << link(g.longest_job) << " |\n";
  }
  return out.str();
}

}  // namespace scout::experiment
