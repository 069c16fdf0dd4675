#pragma once
// The report's replay links (docs/viewer.md), apart from the statistics.
#include <string>
#include <vector>

#include "scout/experiment/report.hpp"

namespace scout::experiment {

/// Sets g.median_job and g.longest_job from the group's rows.
void pickReplayJobs(GroupStats& g, const std::vector<const ResultRow*>& rows);
/// report.md's "Replays" section: the links of every row's two episodes.
std::string replayLinksMarkdown(const Report& report);

}  // namespace scout::experiment
