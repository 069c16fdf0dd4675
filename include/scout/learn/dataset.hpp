#pragma once
/// H3 training data: states and oracle labels recorded at the decisions of
/// planner runs on generated training maps.
///
/// Files in the dataset folder (all readable with numpy.load):
///   states.npy   uint8 [n, 625]  numpy.packbits of each [2, 50, 50] state
///                                (state.hpp); unpack with
///                                numpy.unpackbits(s, axis=1).reshape(-1, 2, 50, 50)
///   labels.npy   float32 [n]     the oracle's V_T (oracle.hpp)
///   map_ids.npy  int32 [n]       index j of the training map (0 .. maps - 1)
///   card.json    every parameter, the seeds, the map seeds, counts and
///                label statistics
/// While generating, each map is one shard under shards/ (written atomically,
/// its .json last), so an interrupted run resumes where it stopped; when every
/// map is done the shards are merged into the files above and removed.
///
/// Seeds (the rules of core/seed_rules.hpp, shared with experiments, so a base
/// seed names one set of maps everywhere). Training map j of size W x H has seed
///   map_seed = generatedMapSeed(base_seed, W, H, j),
/// map file j (DatasetParams::files) has seed fileMapSeed(base_seed, j);
/// its start cell is the file's marked start (io::MapFile::start) when it has
/// one, else drawStartCell(map, startCellSeed(map_seed)); episode e
/// runs with seed episodeSeed(map_seed, e); the
/// oracle's subtree of candidate i at the q-th decision of that episode is
/// rooted at deriveSeed(deriveSeed(deriveSeed(episode_seed, kOracleSalt), q), i).
/// The default base seed kTrainingBaseSeed is used by no evaluation config.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "scout/grid/map_generator.hpp"
#include "scout/io/map_file.hpp"
#include "scout/learn/oracle.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/rollout/rollout.hpp"

namespace scout::learn {

/// Base seed of the default training maps (evaluation configs use 20240501,
/// 77001 and up, and small example seeds).
inline constexpr std::uint64_t kTrainingBaseSeed = 91000001;
/// Salt of the oracle's seeds ("ORCL").
inline constexpr std::uint64_t kOracleSalt = 0x4f52434c;

/// What a dataset's labels are.
enum class DatasetLabel : std::uint8_t {
  FutureReturn,  ///< the paper's H3 label V_T (oracle.hpp); states.npy
  CostToGo,      ///< path steps plus the rollout's remaining steps (rollout.hpp); features.npy
};
const char* toString(DatasetLabel label) noexcept;
/// Parses "future-return" or "cost-to-go"; throws ParameterError otherwise.
DatasetLabel parseDatasetLabel(const std::string& name);

/// Cost-to-go datasets (label = CostToGo) hold, instead of states.npy:
///   features.npy     float32 [n, 402] CostToGoFeatures of each candidate
///   labels.npy       float32 [n]      the rollout cost on the true map [steps]
///   centred.npy      float32 [n]      label minus its decision's mean label
///   decision_ids.npy int32 [n]        the decision, unique in the dataset
///   map_ids.npy      int32 [n]
/// Only decisions with at least two reachable candidates are recorded. The
/// rollouts of decision q of an episode are seeded with
/// deriveSeed(deriveSeed(episode_seed, kOracleSalt), q).
struct DatasetParams {
  /// Map generator; its width and height are the training map size. Unused
  /// when `files` are given.
  MapGeneratorParams generator = RandomRectanglesParams{};
  /// Map files instead of generated maps (when not empty): map j is files[j],
  /// read with `read`; `maps` must equal their number. The card records each
  /// file's name and the FNV-1a 64 of its bytes. Files of the evaluation split
  /// (core/data_split.hpp: fileSplitOf) are refused.
  std::vector<std::filesystem::path> files;
  io::MapReadOptions read;  ///< how `files` are read (image rule, downsample)
  int maps = 240;           ///< training maps, 1 .. 1000000
  int episodes = 1;         ///< episodes per map, 1 .. 10000
  std::uint64_t base_seed = kTrainingBaseSeed;
  int d = 40;  ///< state size [cells]
  /// T, objective, tree sampling, sensor and motion. Future-return labels
  /// take a square or circle sensor (the oracle's sweeps know no heading);
  /// cost-to-go labels any sensor, the laser too, and use only the sensor and
  /// the connectivity.
  OracleParams oracle;
  /// The end rule [cells] (EpisodeParams::done_unexplored), 0 .. 2^40: the
  /// recorded episodes end, and the cost-to-go rollouts' coverage target
  /// (coverageTarget) is met, when at most this many free cells of C are
  /// unexplored; 0: all of C.
  std::int64_t done_unexplored = 0;
  /// The planner whose decisions are recorded (run with gamma = 0: no model).
  PlannerConfig planner = defaultPlannerConfig("paper");
  int every = 2;  ///< record decisions q with q % every == 0, 1 .. 1000000
  int jobs = 1;   ///< maps generated in parallel, 1 .. 256 (data do not depend on it)
  DatasetLabel label = DatasetLabel::FutureReturn;
  /// Cost-to-go labels: the rolled-out base policy (a classic planner without
  /// a model: nearest, explore-lite, cost-utility, ...), its horizon (0 = to
  /// the end rule) [steps] and seeds per candidate.
  PlannerConfig rollout_base = defaultPlannerConfig("cost-utility");
  int rollout_horizon = 0;
  int rollout_seeds = 1;
  /// How a horizon-cut rollout's remaining steps are estimated (rollout.hpp).
  RolloutTerminal rollout_terminal = RolloutTerminal::OwnRate;
  /// The cost-to-go model of a "learned" collecting planner (DAgger); its
  /// content hash goes into the card.
  std::filesystem::path planner_model;
  /// Shard I of K (1-based): only maps j with j % K == I - 1 are generated and
  /// the folder is left unfinished for mergeDatasetShards. Not part of the
  /// dataset's identity.
  int shard_index = 1;
  int shard_count = 1;
  void validate() const;
};

/// One finished map.
struct DatasetMapReport {
  int map = 0;  ///< j
  std::uint64_t map_seed = 0;
  std::size_t samples = 0;
  std::size_t decisions = 0;    ///< decisions made by the planner
  std::size_t recorded = 0;     ///< decisions whose candidates were recorded
  std::size_t unreachable = 0;  ///< candidates skipped: not reachable on the true map
  double seconds = 0;
  bool resumed = false;  ///< found done on disk
};

struct DatasetSummary {
  std::size_t maps_generated = 0;
  std::size_t maps_resumed = 0;
  std::size_t samples = 0;
  double seconds = 0;
  bool already_complete = false;  ///< the folder held the finished dataset
};

/// Progress callback: the map just finished, maps done so far and in all.
using DatasetProgress =
    std::function<void(const DatasetMapReport& map, std::size_t done, std::size_t total)>;

/// Generates (or resumes) the dataset in `dir`. Throws ParameterError for bad
/// parameters, Error when `dir` holds a dataset made with other parameters.
DatasetSummary generateDataset(const DatasetParams& params, const std::filesystem::path& dir,
                               const DatasetProgress& progress = {});

/// Generating maps elsewhere (other processes or machines) and finishing the
/// dataset here: pendingDatasetMaps prepares `dir` as generateDataset does
/// (refusing a folder made with other parameters) and lists the maps j of the
/// shard not yet done, in order (none when `dir` holds the finished dataset);
/// generateDatasetMap writes map j's files into the folder `shards` (its .json
/// last, as generateDataset keeps them under DIR/shards). With every map's
/// files copied into DIR/shards (each .json last), generateDataset(params, DIR)
/// finishes the dataset exactly as a local run would.
std::vector<int> pendingDatasetMaps(const DatasetParams& params, const std::filesystem::path& dir);
DatasetMapReport generateDatasetMap(const DatasetParams& params, int j,
                                    const std::filesystem::path& shards);

/// Merges the folders of the shards 1 .. K of one dataset (same parameters,
/// every map done) into the finished dataset in `dir`. Throws Error naming
/// the folder that is missing maps or was made with other parameters.
DatasetSummary mergeDatasetShards(const std::vector<std::filesystem::path>& shard_dirs,
                                  const std::filesystem::path& dir);

/// A finished dataset in memory.
struct Dataset {
  std::vector<std::uint8_t> states;   ///< n x kPackedStateBytes
  std::vector<float> labels;          ///< n
  std::vector<std::int32_t> map_ids;  ///< n
  int d = 0;
  int horizon = 0;
  std::string objective;
  std::string card_text;  ///< card.json as stored
  std::string card_hash;  ///< FNV-1a 64 of card.json, 16 hex digits
  [[nodiscard]] std::size_t size() const noexcept { return labels.size(); }
};

/// Reads a finished dataset. Throws ParseError naming the file for a missing
/// or unfinished dataset, inconsistent array shapes or a bad card.
Dataset loadDataset(const std::filesystem::path& dir);

/// FNV-1a 64 of bytes as 16 hex digits.
std::string fnv1aHex(const std::string& bytes);

}  // namespace scout::learn
