#pragma once
// The fingerprint of a config's job list, as a results database records it:
// what the golden tests freeze.

#include <string>
#include <utility>
#include <vector>

#include "scout/experiment/config.hpp"
#include "scout/experiment/jobs.hpp"

namespace scout::testing {

inline std::string fingerprintOf(const experiment::ExperimentConfig& c) {
  std::vector<std::pair<std::string, std::string>> kp;
  for (const experiment::Job& j : experiment::expandJobs(c)) kp.emplace_back(j.key, j.params);
  return experiment::jobListFingerprint(kp);
}

}  // namespace scout::testing
