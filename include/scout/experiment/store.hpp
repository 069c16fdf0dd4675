#pragma once
/// The results database (SQLite, WAL mode). Tables:
///
///   meta(key PRIMARY KEY, value)     schema_version, fingerprint, config_name,
///                                    config_text, planners, baselines, map_sets,
///                                    behaviour, scout_version, created_at,
///                                    updated_at
///   jobs(job_key PRIMARY KEY, map_set, map_group, map_index, planner, episode,
///        params)                     the planned job list; params is canonical JSON
///   results(job_key PRIMARY KEY REFERENCES jobs, ...)
///                                    one row per finished episode; its columns
///                                    are declared once, in store.cpp, and listed
///                                    by resultColumns()
///   episodes                         a view: results joined with jobs.params
///   optimum(map_fingerprint, start_x, start_y, params_hash, ...)
///                                    the offline optimum's bracket LB <= OPT <= UB
///                                    of a map and start (experiment/optimum_cache.hpp),
///                                    a cache keyed by the map's content, not its job
///   map_fingerprints(map_set, map_group, map_index, map_fingerprint)
///                                    which map content each map of the jobs is
/// The last two are made when an experiment with `optimum = true` first runs
/// (no schema version: a build that does not know them reads the rest as
/// before); meta key "optimum" then holds the settings' params_hash and JSON.
///
/// Every finished episode is one INSERT in its own transaction and job_key is
/// the primary key, so a crash (SIGKILL included) loses at most the episodes
/// not yet committed and never leaves a duplicate or a partial row. Seeds are
/// stored as decimal TEXT (they are unsigned 64-bit). steps_to_* are NULL when
/// never reached. coverage_curve is a BLOB: covered[0], then covered[s] -
/// covered[s-1] for s = 1 .. steps, each as an unsigned LEB128 varint (explored
/// cells of C after each step; see encodeCurve). wall_time_s, decision_time_s
/// and finished_at are the only columns that differ between runs of one job.
///
/// Schema versions: 1 had no status column (the failure's kind was only in the
/// failure text); 2 adds status, the EpisodeStatus name, as the last column.
/// Version 1 databases are read as they are (status derived from success and
/// failure) and are upgraded in place when opened for writing.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "scout/episode/episode.hpp"
#include "scout/experiment/jobs.hpp"

namespace scout::experiment {

inline constexpr int kSchemaVersion = 3;
/// The oldest schema version this build still reads.
inline constexpr int kOldestSchemaVersion = 1;

/// One column of the results table.
struct ResultColumn {
  enum class Role : std::uint8_t {
    Key,      ///< job_key
    Outcome,  ///< what a rerun of the job reproduces (merge compares these)
    Timing,   ///< differs between runs of one job (wall times, finished_at)
  };
  const char* name;
  const char* declaration;  ///< SQL type and constraints, as in CREATE TABLE
  Role role;
};
/// The results table's columns, in table order.
std::vector<ResultColumn> resultColumns();

/// Coverage-curve BLOB codec (format in the file comment).
std::string encodeCurve(const std::vector<std::uint32_t>& covered);
/// Throws scout::Error for a truncated or overlong encoding.
std::vector<std::uint32_t> decodeCurve(std::string_view bytes);

/// One row of the results table.
struct ResultRow {
  std::string job_key;
  std::string map_set;
  std::string map_group;
  int map_index = 0;
  std::string planner;
  int episode = 0;
  std::uint64_t map_seed = 0;
  std::uint64_t episode_seed = 0;
  int width = 0;   ///< [cells]
  int height = 0;  ///< [cells]
  Cell start;      ///< {-1, -1} in a stored row when the map had no start cell
  EpisodeStatus status = EpisodeStatus::NotFinished;
  std::string failure;     ///< the failure's detail
  std::int64_t steps = 0;  ///< [steps]
  /// Travel distance [cells] (EpisodeRecord::travel); NaN in rows of a
  /// version 1 or 2 database with 8-connected motion, which did not keep it.
  double travel = 0;
  std::int64_t decisions = 0;
  std::int64_t replans = 0;
  std::int64_t fallbacks = 0;
  std::int64_t exhaustive = 0;
  std::int64_t expansions = 0;
  std::int64_t reachable = 0;                            ///< |R| [cells]
  std::int64_t coverable = 0;                            ///< |C| [cells]
  std::array<std::int64_t, 4> steps_to{-1, -1, -1, -1};  ///< 90/95/99/100 %, -1 never
  std::vector<std::uint32_t> covered;                    ///< explored cells of C after each step
  double wall_time_s = 0;                                ///< [s]
  double decision_time_s = 0;                            ///< [s]
  std::string finished_at;                               ///< UTC, ISO 8601

  [[nodiscard]] bool success() const noexcept { return status == EpisodeStatus::Success; }
  /// Equal in every column except the timings and finished_at.
  [[nodiscard]] bool sameOutcome(const ResultRow& other) const;
};

/// One cached optimum (the table optimum).
struct OptimumRow {
  std::string map_fingerprint;  ///< mapFingerprint of the truth map
  Cell start;
  std::string params_hash;     ///< optimumParamsHash of the settings and world
  std::string params;          ///< their canonical JSON
  bool feasible = false;       ///< some walk meets the end rule
  std::int64_t coverable = 0;  ///< |C| [cells]
  std::int64_t lb = 0;         ///< lower bound [steps]
  std::int64_t ub = 0;         ///< feasible walk [steps]
  std::string lp_status;       ///< LpStatus of the LB's LP
  std::int64_t greedy = 0;     ///< the greedy walk before local search [steps]
  /// A time limit bound (the LP's or the UB's): the row may differ on a
  /// faster or less loaded machine.
  bool limited = false;
  double lb_seconds = 0;  ///< [s]
  double ub_seconds = 0;  ///< [s]
  double seconds = 0;     ///< everything [s]
};

/// A map of the jobs with its optimum (map_fingerprints joined with optimum).
struct MapOptimum {
  std::string map_set;
  std::string map_group;
  int map_index = 0;
  OptimumRow optimum;
};

/// What the store knows about the experiment beyond its jobs.
struct StoreMeta {
  std::string config_name;
  std::string config_text;
  std::vector<std::string> planners;             ///< labels, config order
  std::map<std::string, std::string> baselines;  ///< label -> baseline label
  std::vector<std::string> map_sets;             ///< names, config order
  /// label -> hash of a probe episode of the planner (see runner.hpp): shows
  /// whether a build still gives the stored results.
  std::map<std::string, std::string> behaviour;
};

class ResultStore {
 public:
  enum class Mode {
    Create,    ///< read-write, create the file if missing
    Existing,  ///< read-write, the file must exist
    ReadOnly,
  };
  ResultStore(const std::filesystem::path& path, Mode mode);
  ~ResultStore();
  ResultStore(ResultStore&&) noexcept;
  ResultStore& operator=(ResultStore&&) noexcept;

  [[nodiscard]] const std::filesystem::path& path() const noexcept;
  /// Whether the schema and a job list are in place.
  [[nodiscard]] bool initialized() const;
  /// Throws scout::Error unless initialized() with this schema version.
  void requireInitialized() const;
  [[nodiscard]] std::optional<std::string> meta(const std::string& key) const;
  [[nodiscard]] StoreMeta storeMeta() const;
  [[nodiscard]] std::string fingerprint() const;

  /// Creates the schema and stores the job list and meta, in one transaction.
  void initialize(const std::vector<Job>& jobs, const StoreMeta& meta);
  /// Adds jobs (keys not yet stored) and replaces the meta, in one
  /// transaction; the fingerprint becomes that of the union.
  void addJobs(const std::vector<Job>& jobs, const StoreMeta& meta);
  /// The stored job list: key -> params.
  [[nodiscard]] std::map<std::string, std::string> jobs() const;
  [[nodiscard]] std::unordered_set<std::string> finishedKeys() const;
  [[nodiscard]] std::size_t resultCount() const;

  /// Writes one finished episode in its own transaction. Returns false (and
  /// writes nothing) when the job already has a row.
  bool insert(const Job& job, int width, int height, std::optional<Cell> start,
              const EpisodeRecord& record);
  /// All rows, ordered by job key.
  [[nodiscard]] std::vector<ResultRow> results() const;

  /// Sets one meta value (e.g. "optimum") in its own transaction.
  void setMeta(const std::string& key, const std::string& value);
  /// The cached optimum of a map content, start and settings, if any.
  [[nodiscard]] std::optional<OptimumRow> optimum(const std::string& map_fingerprint, Cell start,
                                                  const std::string& params_hash) const;
  /// Stores an optimum (one transaction; an existing row is kept). Returns
  /// whether it was new.
  bool insertOptimum(const OptimumRow& row);
  /// Records the content of a map of the jobs (kept when already recorded).
  void recordMapFingerprint(const std::string& map_set, const std::string& map_group, int map_index,
                            const std::string& map_fingerprint);
  /// The maps of the jobs with every optimum of theirs under `params_hash`,
  /// ordered by map set, group, index and start; empty without the tables.
  [[nodiscard]] std::vector<MapOptimum> mapOptima(const std::string& params_hash) const;
  /// Rows of the optimum table.
  [[nodiscard]] std::size_t optimumCount() const;

  /// Outcome of mergeFrom.
  struct MergeCounts {
    std::size_t added = 0;      ///< rows copied
    std::size_t identical = 0;  ///< rows already present with the same outcome
  };
  /// Copies the rows of other results databases with the same fingerprint
  /// into this one, all in one transaction. Throws scout::Error naming the
  /// first conflicting job (same key, different outcome); then nothing is
  /// copied.
  MergeCounts mergeFrom(const std::vector<std::filesystem::path>& inputs);
  /// Initializes this (empty) store with the schema, jobs and meta of another.
  void initializeFrom(const std::filesystem::path& other);

 private:
  void copyTable(const ResultStore& from, const std::string& table,
                 const std::vector<std::string>& columns);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scout::experiment
