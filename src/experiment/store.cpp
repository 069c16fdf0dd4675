#include "scout/experiment/store.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <type_traits>

#include "scout/core/error.hpp"
#include "scout/core/version.hpp"
#include "sqlite.hpp"

namespace scout::experiment {

std::string encodeCurve(const std::vector<std::uint32_t>& covered) {
  std::string out;
  out.reserve(covered.size() + 8);
  std::uint32_t previous = 0;
  for (std::size_t s = 0; s < covered.size(); ++s) {
    // The curve never decreases (explored cells stay explored), so the deltas
    // are small and mostly fit one byte.
    std::uint64_t v = s == 0 ? covered[0] : covered[s] - previous;
    previous = covered[s];
    do {
      const auto byte = static_cast<unsigned char>(v & 0x7F);
      v >>= 7;
      out.push_back(static_cast<char>(v != 0 ? byte | 0x80 : byte));
    } while (v != 0);
  }
  return out;
}

std::vector<std::uint32_t> decodeCurve(std::string_view bytes) {
  std::vector<std::uint32_t> covered;
  std::uint64_t total = 0;
  std::size_t i = 0;
  while (i < bytes.size()) {
    std::uint64_t v = 0;
    int shift = 0;
    while (true) {
      if (i >= bytes.size() || shift > 35) throw Error("corrupt coverage curve in the results");
      const auto byte = static_cast<unsigned char>(bytes[i++]);
      v |= static_cast<std::uint64_t>(byte & 0x7F) << shift;
      shift += 7;
      if ((byte & 0x80) == 0) break;
    }
    total += v;
    if (total > 0xFFFFFFFFULL) throw Error("corrupt coverage curve in the results");
    covered.push_back(static_cast<std::uint32_t>(total));
  }
  return covered;
}

namespace {

using Json = nlohmann::ordered_json;
using Role = ResultColumn::Role;

std::uint64_t parseSeed(const std::string& text) {
  try {
    std::size_t used = 0;
    const unsigned long long v = std::stoull(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  throw Error("corrupt seed \"" + text + "\" in the results");
}

// The results table, declared once: each column's name, SQL declaration and
// role, and how it is bound from and read into a ResultRow. CREATE TABLE,
// INSERT, SELECT, the merge and ResultRow::sameOutcome are all made from it.
struct ColumnSpec {
  ResultColumn column;
  void (*bind)(sql::Statement& s, int i, const ResultRow& row);
  void (*read)(const sql::Statement& s, int i, ResultRow& row);
  bool (*same)(const ResultRow& a, const ResultRow& b);
  // What INSERT stores instead of a bound value (finished_at); null: a parameter.
  const char* insert_value = nullptr;
  // What a database made before the column existed reads instead (status in a
  // version 1 database); null: the column is there from version 1 on.
  const char* before = nullptr;
};

template <auto Member>
ColumnSpec textColumn(const char* name, const char* declaration = "TEXT NOT NULL",
                      Role role = Role::Outcome) {
  return {{name, declaration, role},
          [](sql::Statement& s, int i, const ResultRow& r) { s.bind(i, r.*Member); },
          [](const sql::Statement& s, int i, ResultRow& r) { r.*Member = s.text(i); },
          [](const ResultRow& a, const ResultRow& b) { return a.*Member == b.*Member; }};
}

template <auto Member>
ColumnSpec integerColumn(const char* name) {
  return {{name, "INTEGER NOT NULL", Role::Outcome},
          [](sql::Statement& s, int i, const ResultRow& r) {
            s.bind(i, static_cast<std::int64_t>(r.*Member));
          },
          [](const sql::Statement& s, int i, ResultRow& r) {
            using T = std::remove_reference_t<decltype(r.*Member)>;
            r.*Member = static_cast<T>(s.integer(i));
          },
          [](const ResultRow& a, const ResultRow& b) { return a.*Member == b.*Member; }};
}

// Seeds are unsigned 64-bit, so they are stored as decimal TEXT.
template <auto Member>
ColumnSpec seedColumn(const char* name) {
  return {
      {name, "TEXT NOT NULL", Role::Outcome},
      [](sql::Statement& s, int i, const ResultRow& r) { s.bind(i, std::to_string(r.*Member)); },
      [](const sql::Statement& s, int i, ResultRow& r) { r.*Member = parseSeed(s.text(i)); },
      [](const ResultRow& a, const ResultRow& b) { return a.*Member == b.*Member; }};
}

template <auto Member>
ColumnSpec timingColumn(const char* name) {
  return {{name, "REAL NOT NULL", Role::Timing},
          [](sql::Statement& s, int i, const ResultRow& r) { s.bind(i, r.*Member); },
          [](const sql::Statement& s, int i, ResultRow& r) { r.*Member = s.real(i); },
          nullptr};
}

// One coordinate of the start cell: NULL when the map had none ({-1, -1}).
template <int Cell::*Coordinate>
ColumnSpec startColumn(const char* name) {
  return {{name, "INTEGER", Role::Outcome},
          [](sql::Statement& s, int i, const ResultRow& r) {
            if (r.start == Cell{-1, -1}) {
              s.bindNull(i);
            } else {
              s.bind(i, std::int64_t{r.start.*Coordinate});
            }
          },
          [](const sql::Statement& s, int i, ResultRow& r) {
            r.start.*Coordinate = s.isNull(i) ? -1 : static_cast<int>(s.integer(i));
          },
          [](const ResultRow& a, const ResultRow& b) {
            return a.start.*Coordinate == b.start.*Coordinate;
          }};
}

// First step reaching milestone M of kCoverageMilestones; NULL when never (-1).
template <std::size_t M>
ColumnSpec milestoneColumn(const char* name) {
  return {{name, "INTEGER", Role::Outcome},
          [](sql::Statement& s, int i, const ResultRow& r) {
            if (r.steps_to[M] < 0) {
              s.bindNull(i);
            } else {
              s.bind(i, r.steps_to[M]);
            }
          },
          [](const sql::Statement& s, int i, ResultRow& r) {
            r.steps_to[M] = s.isNull(i) ? -1 : s.integer(i);
          },
          [](const ResultRow& a, const ResultRow& b) { return a.steps_to[M] == b.steps_to[M]; }};
}

// How a version 1 row (no status column) reads: its failure text, as
// failAtStepCap, failWithoutFrontier and the runner's missing start wrote it.
constexpr const char* kStatusBeforeVersion2 =
    "CASE WHEN success = 1 THEN 'success' "
    "WHEN failure LIKE 'step cap of % reached' THEN 'step_cap' "
    "WHEN failure LIKE 'no reachable frontier with %' THEN 'no_reachable_frontier' "
    "WHEN failure = 'the map has no free cell to start from' THEN 'no_start_cell' "
    "ELSE NULL END";

// A version 1 or 2 row: its steps when the job's motion was 4-connected.
constexpr const char* kTravelBeforeVersion3 =
    "CASE WHEN (SELECT json_extract(jobs.params, '$.world.connectivity') FROM jobs "
    "WHERE jobs.job_key = results.job_key) = 4 THEN CAST(steps AS REAL) ELSE NULL END";

const std::vector<ColumnSpec>& columnSpecs() {
  static const std::vector<ColumnSpec> specs = [] {
    std::vector<ColumnSpec> c;
    c.push_back(textColumn<&ResultRow::job_key>(
        "job_key", "TEXT PRIMARY KEY NOT NULL REFERENCES jobs(job_key)", Role::Key));
    c.push_back(textColumn<&ResultRow::map_set>("map_set"));
    c.push_back(textColumn<&ResultRow::map_group>("map_group"));
    c.push_back(integerColumn<&ResultRow::map_index>("map_index"));
    c.push_back(textColumn<&ResultRow::planner>("planner"));
    c.push_back(integerColumn<&ResultRow::episode>("episode"));
    c.push_back(seedColumn<&ResultRow::map_seed>("map_seed"));
    c.push_back(seedColumn<&ResultRow::episode_seed>("episode_seed"));
    c.push_back(integerColumn<&ResultRow::width>("width"));
    c.push_back(integerColumn<&ResultRow::height>("height"));
    c.push_back(startColumn<&Cell::x>("start_x"));
    c.push_back(startColumn<&Cell::y>("start_y"));
    // success is status == Success, kept for readers of the table; the
    // status column is what a row reads back.
    c.push_back(
        {{"success", "INTEGER NOT NULL", Role::Outcome},
         [](sql::Statement& s, int i, const ResultRow& r) {
           s.bind(i, std::int64_t{r.success() ? 1 : 0});
         },
         [](const sql::Statement&, int, ResultRow&) {},
         [](const ResultRow& a, const ResultRow& b) { return a.success() == b.success(); }});
    c.push_back(textColumn<&ResultRow::failure>("failure"));
    c.push_back(integerColumn<&ResultRow::steps>("steps"));
    c.push_back(integerColumn<&ResultRow::decisions>("decisions"));
    c.push_back(integerColumn<&ResultRow::replans>("replans"));
    c.push_back(integerColumn<&ResultRow::fallbacks>("fallbacks"));
    c.push_back(integerColumn<&ResultRow::exhaustive>("exhaustive"));
    c.push_back(integerColumn<&ResultRow::expansions>("expansions"));
    c.push_back(integerColumn<&ResultRow::reachable>("reachable"));
    c.push_back(integerColumn<&ResultRow::coverable>("coverable"));
    c.push_back(milestoneColumn<0>("steps_to_90"));
    c.push_back(milestoneColumn<1>("steps_to_95"));
    c.push_back(milestoneColumn<2>("steps_to_99"));
    c.push_back(milestoneColumn<3>("steps_to_100"));
    c.push_back(
        {{"coverage_curve", "BLOB NOT NULL", Role::Outcome},
         [](sql::Statement& s, int i, const ResultRow& r) {
           s.bindBlob(i, encodeCurve(r.covered));
         },
         [](const sql::Statement& s, int i, ResultRow& r) { r.covered = decodeCurve(s.blob(i)); },
         [](const ResultRow& a, const ResultRow& b) { return a.covered == b.covered; }});
    c.push_back(timingColumn<&ResultRow::wall_time_s>("wall_time_s"));
    c.push_back(timingColumn<&ResultRow::decision_time_s>("decision_time_s"));
    ColumnSpec finished =
        textColumn<&ResultRow::finished_at>("finished_at", "TEXT NOT NULL", Role::Timing);
    finished.same = nullptr;
    finished.insert_value = "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')";
    c.push_back(finished);
    // Version 2. Nullable because ALTER TABLE ADD COLUMN cannot add NOT NULL
    // without a default; every row written or upgraded has one.
    c.push_back(
        {{"status", "TEXT", Role::Outcome},
         [](sql::Statement& s, int i, const ResultRow& r) { s.bind(i, toString(r.status)); },
         [](const sql::Statement& s, int i, ResultRow& r) {
           const std::string name = s.isNull(i) ? "" : s.text(i);
           const std::optional<EpisodeStatus> status = parseEpisodeStatus(name);
           if (!status || *status == EpisodeStatus::NotFinished) {
             throw Error("corrupt status \"" + name + "\" of job " + r.job_key + " in the results");
           }
           r.status = *status;
         },
         [](const ResultRow& a, const ResultRow& b) { return a.status == b.status; },
         nullptr,
         kStatusBeforeVersion2});
    // Version 3: the travel distance. Rows of earlier versions know it only
    // for 4-connected motion (every step straight); others read NULL (NaN).
    c.push_back({{"travel", "REAL", Role::Outcome},
                 [](sql::Statement& s, int i, const ResultRow& r) { s.bind(i, r.travel); },
                 [](const sql::Statement& s, int i, ResultRow& r) {
                   r.travel = s.isNull(i) ? std::numeric_limits<double>::quiet_NaN() : s.real(i);
                 },
                 [](const ResultRow& a, const ResultRow& b) {
                   return a.travel == b.travel || (std::isnan(a.travel) && std::isnan(b.travel));
                 },
                 nullptr,
                 kTravelBeforeVersion3});
    return c;
  }();
  return specs;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& c : items) out += (out.empty() ? "" : ", ") + c;
  return out;
}

std::vector<std::string> columnNames(Role role) {
  std::vector<std::string> out;
  for (const ColumnSpec& c : columnSpecs()) {
    if (c.column.role == role) out.emplace_back(c.column.name);
  }
  return out;
}

std::vector<std::string> allColumnNames() {
  std::vector<std::string> out;
  for (const ColumnSpec& c : columnSpecs()) out.emplace_back(c.column.name);
  return out;
}

std::string placeholders(std::size_t n) {
  std::string out;
  for (std::size_t i = 1; i <= n; ++i) out += (i == 1 ? "?" : ", ?") + std::to_string(i);
  return out;
}

std::string createResultsTable() {
  std::string sql = "CREATE TABLE IF NOT EXISTS results(";
  const auto& specs = columnSpecs();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    sql += std::string(i == 0 ? "\n  " : ",\n  ") + specs[i].column.name + " " +
           specs[i].column.declaration;
  }
  return sql + ") STRICT;\n";
}

std::string schemaSql() {
  return R"sql(
CREATE TABLE IF NOT EXISTS meta(
  key TEXT PRIMARY KEY NOT NULL,
  value TEXT NOT NULL) STRICT;
CREATE TABLE IF NOT EXISTS jobs(
  job_key TEXT PRIMARY KEY NOT NULL,
  map_set TEXT NOT NULL,
  map_group TEXT NOT NULL,
  map_index INTEGER NOT NULL,
  planner TEXT NOT NULL,
  episode INTEGER NOT NULL,
  params TEXT NOT NULL) STRICT;
)sql" + createResultsTable() +
         R"sql(CREATE VIEW IF NOT EXISTS episodes AS
  SELECT results.*, jobs.params FROM results JOIN jobs USING (job_key);
)sql";
}

// INSERT of one row: every column a parameter ?i (its 1-based table position),
// except those with an insert_value.
std::string insertResultSql() {
  std::vector<std::string> values;
  const auto& specs = columnSpecs();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    values.push_back(specs[i].insert_value != nullptr ? specs[i].insert_value
                                                      : "?" + std::to_string(i + 1));
  }
  return "INSERT INTO results(" + joined(allColumnNames()) + ") VALUES (" + joined(values) +
         ") ON CONFLICT(job_key) DO NOTHING";
}

ResultRow rowOf(const Job& job, int width, int height, std::optional<Cell> start,
                const EpisodeRecord& r) {
  ResultRow row;
  row.job_key = job.key;
  row.map_set = job.map_set;
  row.map_group = job.map_group;
  row.map_index = job.map_index;
  row.planner = job.planner;
  row.episode = job.episode;
  row.map_seed = job.map_seed;
  row.episode_seed = job.episode_seed;
  row.width = width;
  row.height = height;
  row.start = start.value_or(Cell{-1, -1});
  row.status = r.status;
  row.failure = r.failure;
  row.steps = r.steps;
  row.travel = r.travel();
  row.decisions = r.decisions;
  row.replans = r.replans;
  row.fallbacks = r.fallbacks;
  row.exhaustive = r.exhaustive;
  row.expansions = r.expansions;
  row.reachable = static_cast<std::int64_t>(r.reachable);
  row.coverable = static_cast<std::int64_t>(r.coverable);
  row.steps_to = r.steps_to;
  row.covered = r.covered;
  row.wall_time_s = r.wall_time_s;
  row.decision_time_s = r.decision_time_s;
  return row;
}

}  // namespace

std::vector<ResultColumn> resultColumns() {
  std::vector<ResultColumn> out;
  for (const ColumnSpec& c : columnSpecs()) out.push_back(c.column);
  return out;
}

bool ResultRow::sameOutcome(const ResultRow& o) const {
  for (const ColumnSpec& c : columnSpecs()) {
    if (c.column.role != Role::Timing && !c.same(*this, o)) return false;
  }
  return true;
}

namespace {

int openFlags(ResultStore::Mode mode) {
  switch (mode) {
    case ResultStore::Mode::Create:
      return SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX;
    case ResultStore::Mode::Existing:
      return SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOMUTEX;
    case ResultStore::Mode::ReadOnly:
      break;
  }
  return SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX;
}

std::string jsonList(const std::vector<std::string>& items) { return Json(items).dump(); }

}  // namespace

struct ResultStore::Impl {
  Impl(const std::filesystem::path& p, Mode m) : path(p), mode(m), db(p, openFlags(m)) {
    if (mode != Mode::ReadOnly) {
      // WAL: a commit appends to the log, so a killed writer never leaves a
      // half-written page in the database; synchronous=NORMAL skips the fsync
      // per commit (a power cut may lose the last commits, a crash loses none).
      db.exec("PRAGMA journal_mode=WAL");
      db.exec("PRAGMA synchronous=NORMAL");
    }
    db.exec("PRAGMA foreign_keys=ON");
  }

  [[nodiscard]] bool hasTable(const std::string& name) const {
    sql::Statement s(const_cast<sql::Database&>(db),
                     "SELECT 1 FROM sqlite_master WHERE type='table' AND name=?1");
    s.bind(1, name);
    return s.step();
  }

  void setMeta(const std::string& key, const std::string& value) {
    sql::Statement s(db,
                     "INSERT INTO meta(key, value) VALUES (?1, ?2) "
                     "ON CONFLICT(key) DO UPDATE SET value = excluded.value");
    s.bind(1, key).bind(2, value).run();
  }

  void writeMeta(const StoreMeta& meta) {
    setMeta("config_name", meta.config_name);
    setMeta("config_text", meta.config_text);
    setMeta("planners", jsonList(meta.planners));
    setMeta("baselines", Json(meta.baselines).dump());
    setMeta("behaviour", Json(meta.behaviour).dump());
    setMeta("map_sets", jsonList(meta.map_sets));
    setMeta("scout_version", kVersion);
    sql::Statement now(db, "SELECT strftime('%Y-%m-%dT%H:%M:%fZ', 'now')");
    now.step();
    setMeta("updated_at", now.text(0));
  }

  void insertJobs(const std::vector<Job>& jobs) {
    sql::Statement s(db,
                     "INSERT INTO jobs VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7) "
                     "ON CONFLICT(job_key) DO NOTHING");
    for (const Job& job : jobs) {
      s.bind(1, job.key)
          .bind(2, job.map_set)
          .bind(3, job.map_group)
          .bind(4, std::int64_t{job.map_index})
          .bind(5, job.planner)
          .bind(6, std::int64_t{job.episode})
          .bind(7, job.params);
      s.run();
      s.reset();
    }
  }

  [[nodiscard]] bool hasResultColumn(const std::string& name) const {
    sql::Statement s(const_cast<sql::Database&>(db),
                     "SELECT 1 FROM pragma_table_info('results') WHERE name=?1");
    s.bind(1, name);
    return s.step();
  }

  // The results columns to SELECT, in table order: a column this database was
  // made without reads as its `before` expression.
  [[nodiscard]] std::string selectList() const {
    std::string out;
    for (const ColumnSpec& c : columnSpecs()) {
      const std::string name = c.column.name;
      const std::string item = c.before != nullptr && !hasResultColumn(name)
                                   ? "(" + std::string(c.before) + ") AS " + name
                                   : name;
      out += (out.empty() ? "" : ", ") + item;
    }
    return out;
  }

  // Before the first write: adds the columns of later schema versions to a
  // database made by an earlier one, filling them for the rows already there.
  void upgrade() {
    if (upgraded) return;
    sql::Transaction t(db);
    for (const ColumnSpec& c : columnSpecs()) {
      const std::string name = c.column.name;
      if (c.before == nullptr || hasResultColumn(name)) continue;
      db.exec("ALTER TABLE results ADD COLUMN " + name + " " + c.column.declaration);
      db.exec("UPDATE results SET " + name + " = (" + c.before + ")");
    }
    setMeta("schema_version", std::to_string(kSchemaVersion));
    t.commit();
    upgraded = true;
  }

  // The optimum cache (experiment/optimum_cache.hpp), made on first use.
  void ensureOptimumTables() {
    if (optimum_tables) return;
    db.exec(R"sql(
CREATE TABLE IF NOT EXISTS optimum(
  map_fingerprint TEXT NOT NULL,
  start_x INTEGER NOT NULL,
  start_y INTEGER NOT NULL,
  params_hash TEXT NOT NULL,
  params TEXT NOT NULL,
  feasible INTEGER NOT NULL,
  coverable INTEGER NOT NULL,
  lb INTEGER NOT NULL,
  ub INTEGER NOT NULL,
  lp_status TEXT NOT NULL,
  greedy INTEGER NOT NULL,
  limited INTEGER NOT NULL,
  lb_seconds REAL NOT NULL,
  ub_seconds REAL NOT NULL,
  seconds REAL NOT NULL,
  computed_at TEXT NOT NULL,
  PRIMARY KEY (map_fingerprint, start_x, start_y, params_hash)) STRICT;
CREATE TABLE IF NOT EXISTS map_fingerprints(
  map_set TEXT NOT NULL,
  map_group TEXT NOT NULL,
  map_index INTEGER NOT NULL,
  map_fingerprint TEXT NOT NULL,
  PRIMARY KEY (map_set, map_group, map_index)) STRICT;
)sql");
    optimum_tables = true;
  }

  std::string computeFingerprint() {
    std::vector<std::pair<std::string, std::string>> all;
    sql::Statement s(db, "SELECT job_key, params FROM jobs");
    while (s.step()) all.emplace_back(s.text(0), s.text(1));
    return jobListFingerprint(std::move(all));
  }

  std::filesystem::path path;
  Mode mode;
  sql::Database db;
  std::unique_ptr<sql::Statement> insert;
  bool upgraded = false;
  bool optimum_tables = false;
};

namespace {

constexpr const char* kOptimumColumns =
    "map_fingerprint, start_x, start_y, params_hash, params, feasible, coverable, lb, ub, "
    "lp_status, greedy, limited, lb_seconds, ub_seconds, seconds";

// Reads kOptimumColumns from column `first` on.
OptimumRow readOptimum(const sql::Statement& s, int first) {
  OptimumRow r;
  r.map_fingerprint = s.text(first);
  r.start = {static_cast<int>(s.integer(first + 1)), static_cast<int>(s.integer(first + 2))};
  r.params_hash = s.text(first + 3);
  r.params = s.text(first + 4);
  r.feasible = s.integer(first + 5) != 0;
  r.coverable = s.integer(first + 6);
  r.lb = s.integer(first + 7);
  r.ub = s.integer(first + 8);
  r.lp_status = s.text(first + 9);
  r.greedy = s.integer(first + 10);
  r.limited = s.integer(first + 11) != 0;
  r.lb_seconds = s.real(first + 12);
  r.ub_seconds = s.real(first + 13);
  r.seconds = s.real(first + 14);
  return r;
}

}  // namespace

ResultStore::ResultStore(const std::filesystem::path& path, Mode mode) {
  if (mode != Mode::Create && !std::filesystem::is_regular_file(path)) {
    throw Error(path.string() + ": no such results database");
  }
  impl_ = std::make_unique<Impl>(path, mode);
}

ResultStore::~ResultStore() = default;
ResultStore::ResultStore(ResultStore&&) noexcept = default;
ResultStore& ResultStore::operator=(ResultStore&&) noexcept = default;

const std::filesystem::path& ResultStore::path() const noexcept { return impl_->path; }

bool ResultStore::initialized() const {
  return impl_->hasTable("meta") && impl_->hasTable("results") && meta("fingerprint").has_value();
}

void ResultStore::requireInitialized() const {
  if (!initialized()) {
    throw Error(path().string() + ": not a scout results database (no job list in it)");
  }
  const auto version = meta("schema_version");
  for (int v = kOldestSchemaVersion; v <= kSchemaVersion; ++v) {
    if (version == std::to_string(v)) return;
  }
  throw Error(path().string() + ": results schema version " + version.value_or("?") +
              ", this scout reads versions " + std::to_string(kOldestSchemaVersion) + " to " +
              std::to_string(kSchemaVersion));
}

std::optional<std::string> ResultStore::meta(const std::string& key) const {
  if (!impl_->hasTable("meta")) return std::nullopt;
  sql::Statement s(impl_->db, "SELECT value FROM meta WHERE key=?1");
  s.bind(1, key);
  if (!s.step()) return std::nullopt;
  return s.text(0);
}

StoreMeta ResultStore::storeMeta() const {
  StoreMeta m;
  m.config_name = meta("config_name").value_or("");
  m.config_text = meta("config_text").value_or("");
  try {
    m.planners = Json::parse(meta("planners").value_or("[]")).get<std::vector<std::string>>();
    m.map_sets = Json::parse(meta("map_sets").value_or("[]")).get<std::vector<std::string>>();
    m.baselines =
        Json::parse(meta("baselines").value_or("{}")).get<std::map<std::string, std::string>>();
    m.behaviour =
        Json::parse(meta("behaviour").value_or("{}")).get<std::map<std::string, std::string>>();
  } catch (const nlohmann::json::exception& e) {
    throw Error(path().string() + ": corrupt meta table: " + e.what());
  }
  return m;
}

std::string ResultStore::fingerprint() const { return meta("fingerprint").value_or(""); }

void ResultStore::initialize(const std::vector<Job>& jobs, const StoreMeta& meta) {
  sql::Transaction t(impl_->db);
  impl_->db.exec(schemaSql());
  impl_->insertJobs(jobs);
  impl_->setMeta("schema_version", std::to_string(kSchemaVersion));
  sql::Statement now(impl_->db, "SELECT strftime('%Y-%m-%dT%H:%M:%fZ', 'now')");
  now.step();
  impl_->setMeta("created_at", now.text(0));
  impl_->writeMeta(meta);
  impl_->setMeta("fingerprint", impl_->computeFingerprint());
  t.commit();
}

void ResultStore::addJobs(const std::vector<Job>& jobs, const StoreMeta& meta) {
  impl_->upgrade();
  sql::Transaction t(impl_->db);
  impl_->insertJobs(jobs);
  impl_->writeMeta(meta);
  impl_->setMeta("fingerprint", impl_->computeFingerprint());
  t.commit();
}

std::map<std::string, std::string> ResultStore::jobs() const {
  std::map<std::string, std::string> out;
  sql::Statement s(impl_->db, "SELECT job_key, params FROM jobs");
  while (s.step()) out.emplace(s.text(0), s.text(1));
  return out;
}

std::unordered_set<std::string> ResultStore::finishedKeys() const {
  std::unordered_set<std::string> out;
  sql::Statement s(impl_->db, "SELECT job_key FROM results");
  while (s.step()) out.insert(s.text(0));
  return out;
}

std::size_t ResultStore::resultCount() const {
  sql::Statement s(impl_->db, "SELECT count(*) FROM results");
  s.step();
  return static_cast<std::size_t>(s.integer(0));
}

bool ResultStore::insert(const Job& job, int width, int height, std::optional<Cell> start,
                         const EpisodeRecord& record) {
  if (!impl_->insert) {
    impl_->upgrade();
    impl_->insert = std::make_unique<sql::Statement>(impl_->db, insertResultSql());
  }
  sql::Statement& s = *impl_->insert;
  const ResultRow row = rowOf(job, width, height, start, record);
  const auto& specs = columnSpecs();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].insert_value == nullptr) specs[i].bind(s, static_cast<int>(i) + 1, row);
  }
  // One statement outside BEGIN ... COMMIT is one transaction.
  s.run();
  s.reset();
  return sqlite3_changes(impl_->db.handle()) == 1;
}

std::vector<ResultRow> ResultStore::results() const {
  std::vector<ResultRow> rows;
  sql::Statement s(impl_->db, "SELECT " + impl_->selectList() + " FROM results ORDER BY job_key");
  const auto& specs = columnSpecs();
  while (s.step()) {
    ResultRow r;
    for (std::size_t i = 0; i < specs.size(); ++i) specs[i].read(s, static_cast<int>(i), r);
    rows.push_back(std::move(r));
  }
  return rows;
}

void ResultStore::setMeta(const std::string& key, const std::string& value) {
  impl_->setMeta(key, value);
}

std::optional<OptimumRow> ResultStore::optimum(const std::string& map_fingerprint, Cell start,
                                               const std::string& params_hash) const {
  if (!impl_->hasTable("optimum")) return std::nullopt;
  sql::Statement s(impl_->db, std::string("SELECT ") + kOptimumColumns +
                                  " FROM optimum WHERE map_fingerprint = ?1 AND start_x = ?2 "
                                  "AND start_y = ?3 AND params_hash = ?4");
  s.bind(1, map_fingerprint)
      .bind(2, std::int64_t{start.x})
      .bind(3, std::int64_t{start.y})
      .bind(4, params_hash);
  if (!s.step()) return std::nullopt;
  return readOptimum(s, 0);
}

bool ResultStore::insertOptimum(const OptimumRow& r) {
  impl_->ensureOptimumTables();
  sql::Statement s(impl_->db, std::string("INSERT INTO optimum(") + kOptimumColumns +
                                  ", computed_at) VALUES (" + placeholders(15) +
                                  ", strftime('%Y-%m-%dT%H:%M:%fZ', 'now')) ON CONFLICT DO "
                                  "NOTHING");
  s.bind(1, r.map_fingerprint)
      .bind(2, std::int64_t{r.start.x})
      .bind(3, std::int64_t{r.start.y})
      .bind(4, r.params_hash)
      .bind(5, r.params)
      .bind(6, std::int64_t{r.feasible ? 1 : 0})
      .bind(7, r.coverable)
      .bind(8, r.lb)
      .bind(9, r.ub)
      .bind(10, r.lp_status)
      .bind(11, r.greedy)
      .bind(12, std::int64_t{r.limited ? 1 : 0})
      .bind(13, r.lb_seconds)
      .bind(14, r.ub_seconds)
      .bind(15, r.seconds);
  s.run();
  return sqlite3_changes(impl_->db.handle()) == 1;
}

void ResultStore::recordMapFingerprint(const std::string& map_set, const std::string& map_group,
                                       int map_index, const std::string& map_fingerprint) {
  impl_->ensureOptimumTables();
  sql::Statement s(impl_->db,
                   "INSERT INTO map_fingerprints VALUES (?1, ?2, ?3, ?4) ON CONFLICT DO NOTHING");
  s.bind(1, map_set).bind(2, map_group).bind(3, std::int64_t{map_index}).bind(4, map_fingerprint);
  s.run();
}

std::vector<MapOptimum> ResultStore::mapOptima(const std::string& params_hash) const {
  std::vector<MapOptimum> out;
  if (!impl_->hasTable("optimum") || !impl_->hasTable("map_fingerprints")) return out;
  std::string columns;
  for (const std::string c :
       {"map_fingerprint", "start_x", "start_y", "params_hash", "params", "feasible", "coverable",
        "lb", "ub", "lp_status", "greedy", "limited", "lb_seconds", "ub_seconds", "seconds"}) {
    columns += ", o." + c;
  }
  sql::Statement s(impl_->db,
                   "SELECT m.map_set, m.map_group, m.map_index" + columns +
                       " FROM map_fingerprints m JOIN optimum o USING (map_fingerprint) "
                       "WHERE o.params_hash = ?1 ORDER BY m.map_set, m.map_group, m.map_index, "
                       "o.start_x, o.start_y");
  s.bind(1, params_hash);
  while (s.step()) {
    MapOptimum m;
    m.map_set = s.text(0);
    m.map_group = s.text(1);
    m.map_index = static_cast<int>(s.integer(2));
    m.optimum = readOptimum(s, 3);
    out.push_back(std::move(m));
  }
  return out;
}

std::size_t ResultStore::optimumCount() const {
  if (!impl_->hasTable("optimum")) return 0;
  sql::Statement s(impl_->db, "SELECT count(*) FROM optimum");
  s.step();
  return static_cast<std::size_t>(s.integer(0));
}

namespace {

bool sameValue(sqlite3_value* a, sqlite3_value* b) {
  const int type = sqlite3_value_type(a);
  if (type != sqlite3_value_type(b)) return false;
  switch (type) {
    case SQLITE_NULL:
      return true;
    case SQLITE_INTEGER:
      return sqlite3_value_int64(a) == sqlite3_value_int64(b);
    case SQLITE_FLOAT:
      return sqlite3_value_double(a) == sqlite3_value_double(b);
    default: {
      const bool blob = type == SQLITE_BLOB;
      const void* pa =
          blob ? sqlite3_value_blob(a) : static_cast<const void*>(sqlite3_value_text(a));
      const void* pb =
          blob ? sqlite3_value_blob(b) : static_cast<const void*>(sqlite3_value_text(b));
      const int na = sqlite3_value_bytes(a);
      return na == sqlite3_value_bytes(b) &&
             (na == 0 || std::memcmp(pa, pb, static_cast<std::size_t>(na)) == 0);
    }
  }
}

}  // namespace

void ResultStore::copyTable(const ResultStore& from, const std::string& table,
                            const std::vector<std::string>& columns) {
  sql::Statement read(from.impl_->db, "SELECT " + joined(columns) + " FROM " + table);
  sql::Statement write(impl_->db, "INSERT INTO " + table + "(" + joined(columns) + ") VALUES (" +
                                      placeholders(columns.size()) + ")");
  const int n = static_cast<int>(columns.size());
  while (read.step()) {
    for (int c = 0; c < n; ++c) {
      if (sqlite3_bind_value(write.raw(), c + 1, sqlite3_column_value(read.raw(), c)) !=
          SQLITE_OK) {
        impl_->db.fail("copy " + table);
      }
    }
    write.run();
    write.reset();
  }
}

ResultStore::MergeCounts ResultStore::mergeFrom(const std::vector<std::filesystem::path>& inputs) {
  requireInitialized();
  const std::string ours = fingerprint();
  const StoreMeta our_meta = storeMeta();
  std::vector<ResultStore> sources;
  for (const auto& in : inputs) {
    ResultStore& src = sources.emplace_back(in, Mode::ReadOnly);
    src.requireInitialized();
    for (const auto& [label, hash] : src.storeMeta().behaviour) {
      const auto it = our_meta.behaviour.find(label);
      if (it != our_meta.behaviour.end() && it->second != hash) {
        throw Error(in.string() + " was made by a build whose planner " + label +
                    " behaves differently from the one that made " + path().string() +
                    " (probe episode " + hash + " vs " + it->second +
                    "): their results do not mix. Nothing was merged.");
      }
    }
    if (src.fingerprint() != ours) {
      throw Error(in.string() + " was made from another job list (fingerprint " +
                  src.fingerprint() + ") than " + path().string() + " (fingerprint " + ours +
                  "): only databases of the same config, extended the same way, merge");
    }
  }
  const std::vector<std::string> all = allColumnNames();
  const std::vector<std::string> outcome = columnNames(Role::Outcome);
  // Where each outcome column is in `all` (the order rows are read in).
  std::vector<int> outcome_at;
  for (const std::string& name : outcome) {
    outcome_at.push_back(static_cast<int>(std::find(all.begin(), all.end(), name) - all.begin()));
  }
  const int n = static_cast<int>(all.size());
  MergeCounts counts;
  impl_->upgrade();
  // One transaction over every input: a conflict anywhere leaves this
  // database as it was.
  sql::Transaction t(impl_->db);
  sql::Statement insert(impl_->db, "INSERT INTO results(" + joined(all) + ") VALUES (" +
                                       placeholders(all.size()) +
                                       ") ON CONFLICT(job_key) DO NOTHING");
  sql::Statement existing(impl_->db,
                          "SELECT " + joined(outcome) + " FROM results WHERE job_key = ?1");
  for (std::size_t i = 0; i < sources.size(); ++i) {
    sql::Statement read(sources[i].impl_->db,
                        "SELECT " + sources[i].impl_->selectList() + " FROM results");
    while (read.step()) {
      for (int c = 0; c < n; ++c) {
        if (sqlite3_bind_value(insert.raw(), c + 1, sqlite3_column_value(read.raw(), c)) !=
            SQLITE_OK) {
          impl_->db.fail("merge");
        }
      }
      insert.run();
      insert.reset();
      if (sqlite3_changes(impl_->db.handle()) == 1) {
        ++counts.added;
        continue;
      }
      const std::string key = read.text(0);
      existing.bind(1, key);
      if (!existing.step()) impl_->db.fail("merge: row of " + key + " vanished");
      for (std::size_t c = 0; c < outcome.size(); ++c) {
        if (!sameValue(sqlite3_column_value(existing.raw(), static_cast<int>(c)),
                       sqlite3_column_value(read.raw(), outcome_at[c]))) {
          throw Error("conflicting results for job " + key + " (column " + outcome[c] +
                      "): " + inputs[i].string() +
                      " and the rows merged before it disagree; a job is "
                      "deterministic, so one of them was made by another scout version or "
                      "build. Nothing was merged.");
        }
      }
      existing.reset();
      ++counts.identical;
    }
    // The optimum cache: rows of a key already here are kept (they differ at
    // most in their timings, or where a time limit bound).
    if (sources[i].impl_->hasTable("optimum") && sources[i].impl_->hasTable("map_fingerprints")) {
      impl_->ensureOptimumTables();
      for (const char* table : {"optimum", "map_fingerprints"}) {
        sql::Statement read_all(sources[i].impl_->db, std::string("SELECT * FROM ") + table);
        const int columns = sqlite3_column_count(read_all.raw());
        sql::Statement write(impl_->db, std::string("INSERT INTO ") + table + " VALUES (" +
                                            placeholders(static_cast<std::size_t>(columns)) +
                                            ") ON CONFLICT DO NOTHING");
        while (read_all.step()) {
          for (int c = 0; c < columns; ++c) {
            if (sqlite3_bind_value(write.raw(), c + 1, sqlite3_column_value(read_all.raw(), c)) !=
                SQLITE_OK) {
              impl_->db.fail("merge " + std::string(table));
            }
          }
          write.run();
          write.reset();
        }
      }
      if (const auto settings = sources[i].meta("optimum"); settings && !meta("optimum")) {
        impl_->setMeta("optimum", *settings);
      }
    }
  }
  t.commit();
  return counts;
}

void ResultStore::initializeFrom(const std::filesystem::path& other) {
  const ResultStore src(other, Mode::ReadOnly);
  src.requireInitialized();
  sql::Transaction t(impl_->db);
  impl_->db.exec(schemaSql());
  copyTable(src, "jobs",
            {"job_key", "map_set", "map_group", "map_index", "planner", "episode", "params"});
  copyTable(src, "meta", {"key", "value"});
  // The tables are this build's, whichever version the other one was.
  impl_->setMeta("schema_version", std::to_string(kSchemaVersion));
  impl_->upgraded = true;
  t.commit();
}

}  // namespace scout::experiment
