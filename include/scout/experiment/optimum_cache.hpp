#pragma once
/// The offline optimum in experiments (issue 24, `optimum = true`): LB and UB of
/// every map and start of an experiment, computed once with the world's sensor,
/// motion and end rule (optimum/optimum.hpp) and cached in the results database
/// (store.hpp's optimum table) under the map's fingerprint, the start and the
/// hash of the settings. A cached row is never computed again, so a resumed or
/// extended run, another map set holding the same map, or a second run compute
/// nothing; each optimum is committed as it finishes, so a killed run loses at
/// most those in progress.
///
/// Deterministic whatever the thread count: every optimum is a function of the
/// map, the start and the settings (the UB's perturbations are seeded), computed
/// by whichever worker takes it. The one exception is a time limit that binds
/// (OptimumSettings::time_limit_s); such a row is marked `limited`.

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "scout/experiment/config.hpp"
#include "scout/experiment/jobs.hpp"
#include "scout/experiment/store.hpp"
#include "scout/optimum/optimum.hpp"

namespace scout::experiment {

/// FNV-1a 64 of the map's size and cells, 16 hex digits: equal maps, wherever
/// they come from (a generator, a file, another map set), have equal ones.
std::string mapFingerprint(const OccupancyGrid& truth);

/// The optimum's parameters for the experiment's world and settings.
optimum::OptimumParams optimumParams(const ExperimentConfig& config);
/// The canonical JSON of what the optimum depends on (world sensor, motion and
/// end rule, the settings and the bounds' parameters), and its FNV-1a 64 hash.
std::string optimumParamsJson(const ExperimentConfig& config);
std::string optimumParamsHash(const ExperimentConfig& config);

/// An optimum as it is cached.
OptimumRow optimumRow(const optimum::OptimumResult& result, const std::string& map_fingerprint,
                      Cell start, const ExperimentConfig& config);

/// What computeOptima did.
struct OptimumSummary {
  std::size_t starts = 0;    ///< (map, start) pairs of the jobs in the shard
  std::size_t cached = 0;    ///< of which already in the database
  std::size_t computed = 0;  ///< computed and stored now
  std::size_t limited = 0;   ///< of which a time limit bound
  double wall_s = 0;         ///< [s]
};

/// Computes the optima the jobs need and the database lacks, on `threads`
/// workers, and records every map's fingerprint. A (map, start) pair belongs to
/// the shard of its "SET/GROUP/MAP/x,y" key (inShard), so shards merge into
/// one cache. Writes meta "optimum". Nothing to do unless config.optimum.enabled.
OptimumSummary computeOptima(const ExperimentConfig& config, const std::vector<Job>& jobs,
                             ResultStore& store, int threads, int shard_index = 1,
                             int shard_count = 1, std::ostream* log = nullptr);

}  // namespace scout::experiment
