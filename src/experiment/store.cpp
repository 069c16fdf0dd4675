#include "scout/experiment/store.hpp"

#include <cstring>
#include <nlohmann/json.hpp>

#include "scout/core/error.hpp"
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

bool ResultRow::sameOutcome(const ResultRow& o) const {
  return job_key == o.job_key && map_set == o.map_set && map_group == o.map_group &&
         map_index == o.map_index && planner == o.planner && episode == o.episode &&
         map_seed == o.map_seed && episode_seed == o.episode_seed && width == o.width &&
         height == o.height && start == o.start && success == o.success && failure == o.failure &&
         steps == o.steps && decisions == o.decisions && replans == o.replans &&
         fallbacks == o.fallbacks && exhaustive == o.exhaustive && expansions == o.expansions &&
         reachable == o.reachable && coverable == o.coverable && steps_to == o.steps_to &&
         covered == o.covered;
}

namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kSchema = R"sql(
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
CREATE TABLE IF NOT EXISTS results(
  job_key TEXT PRIMARY KEY NOT NULL REFERENCES jobs(job_key),
  map_set TEXT NOT NULL,
  map_group TEXT NOT NULL,
  map_index INTEGER NOT NULL,
  planner TEXT NOT NULL,
  episode INTEGER NOT NULL,
  map_seed TEXT NOT NULL,
  episode_seed TEXT NOT NULL,
  width INTEGER NOT NULL,
  height INTEGER NOT NULL,
  start_x INTEGER,
  start_y INTEGER,
  success INTEGER NOT NULL,
  failure TEXT NOT NULL,
  steps INTEGER NOT NULL,
  decisions INTEGER NOT NULL,
  replans INTEGER NOT NULL,
  fallbacks INTEGER NOT NULL,
  exhaustive INTEGER NOT NULL,
  expansions INTEGER NOT NULL,
  reachable INTEGER NOT NULL,
  coverable INTEGER NOT NULL,
  steps_to_90 INTEGER,
  steps_to_95 INTEGER,
  steps_to_99 INTEGER,
  steps_to_100 INTEGER,
  coverage_curve BLOB NOT NULL,
  wall_time_s REAL NOT NULL,
  decision_time_s REAL NOT NULL,
  finished_at TEXT NOT NULL) STRICT;
CREATE VIEW IF NOT EXISTS episodes AS
  SELECT results.*, jobs.params FROM results JOIN jobs USING (job_key);
)sql";

// Every results column that a rerun of the job must reproduce.
constexpr const char* kOutcomeColumns[] = {
    "map_set",      "map_group",     "map_index", "planner",     "episode",     "map_seed",
    "episode_seed", "width",         "height",    "start_x",     "start_y",     "success",
    "failure",      "steps",         "decisions", "replans",     "fallbacks",   "exhaustive",
    "expansions",   "reachable",     "coverable", "steps_to_90", "steps_to_95", "steps_to_99",
    "steps_to_100", "coverage_curve"};

constexpr const char* kSelectResults =
    "SELECT job_key, map_set, map_group, map_index, planner, episode, map_seed, episode_seed, "
    "width, height, start_x, start_y, success, failure, steps, decisions, replans, fallbacks, "
    "exhaustive, expansions, reachable, coverable, steps_to_90, steps_to_95, steps_to_99, "
    "steps_to_100, coverage_curve, wall_time_s, decision_time_s, finished_at FROM results "
    "ORDER BY job_key";

constexpr const char* kInsertResult =
    "INSERT INTO results VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, "
    "?15, ?16, ?17, ?18, ?19, ?20, ?21, ?22, ?23, ?24, ?25, ?26, ?27, ?28, ?29, "
    "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')) ON CONFLICT(job_key) DO NOTHING";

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

std::uint64_t parseSeed(const std::string& text) {
  try {
    std::size_t used = 0;
    const unsigned long long v = std::stoull(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  throw Error("corrupt seed \"" + text + "\" in the results");
}

void bindOptional(sql::Statement& s, int i, std::int64_t value) {
  if (value < 0) {
    s.bindNull(i);
  } else {
    s.bind(i, value);
  }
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
    setMeta("scout_version", "0.1.0");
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
};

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
  if (version != std::to_string(kSchemaVersion)) {
    throw Error(path().string() + ": results schema version " + version.value_or("?") +
                ", this scout reads version " + std::to_string(kSchemaVersion));
  }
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
  impl_->db.exec(kSchema);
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
                         const EpisodeRecord& r) {
  if (!impl_->insert) impl_->insert = std::make_unique<sql::Statement>(impl_->db, kInsertResult);
  sql::Statement& s = *impl_->insert;
  s.bind(1, job.key)
      .bind(2, job.map_set)
      .bind(3, job.map_group)
      .bind(4, std::int64_t{job.map_index})
      .bind(5, job.planner)
      .bind(6, std::int64_t{job.episode})
      .bind(7, std::to_string(job.map_seed))
      .bind(8, std::to_string(job.episode_seed))
      .bind(9, std::int64_t{width})
      .bind(10, std::int64_t{height});
  if (start) {
    s.bind(11, std::int64_t{start->x}).bind(12, std::int64_t{start->y});
  } else {
    s.bindNull(11).bindNull(12);
  }
  s.bind(13, std::int64_t{r.success ? 1 : 0})
      .bind(14, r.failure)
      .bind(15, r.steps)
      .bind(16, r.decisions)
      .bind(17, r.replans)
      .bind(18, r.fallbacks)
      .bind(19, r.exhaustive)
      .bind(20, r.expansions)
      .bind(21, static_cast<std::int64_t>(r.reachable))
      .bind(22, static_cast<std::int64_t>(r.coverable));
  for (int m = 0; m < 4; ++m) bindOptional(s, 23 + m, r.steps_to[static_cast<std::size_t>(m)]);
  s.bindBlob(27, encodeCurve(r.covered)).bind(28, r.wall_time_s).bind(29, r.decision_time_s);
  // One statement outside BEGIN ... COMMIT is one transaction.
  s.run();
  s.reset();
  return sqlite3_changes(impl_->db.handle()) == 1;
}

std::vector<ResultRow> ResultStore::results() const {
  std::vector<ResultRow> rows;
  sql::Statement s(impl_->db, kSelectResults);
  while (s.step()) {
    ResultRow r;
    r.job_key = s.text(0);
    r.map_set = s.text(1);
    r.map_group = s.text(2);
    r.map_index = static_cast<int>(s.integer(3));
    r.planner = s.text(4);
    r.episode = static_cast<int>(s.integer(5));
    r.map_seed = parseSeed(s.text(6));
    r.episode_seed = parseSeed(s.text(7));
    r.width = static_cast<int>(s.integer(8));
    r.height = static_cast<int>(s.integer(9));
    r.start = s.isNull(10) ? Cell{-1, -1}
                           : Cell{static_cast<int>(s.integer(10)), static_cast<int>(s.integer(11))};
    r.success = s.integer(12) != 0;
    r.failure = s.text(13);
    r.steps = s.integer(14);
    r.decisions = s.integer(15);
    r.replans = s.integer(16);
    r.fallbacks = s.integer(17);
    r.exhaustive = s.integer(18);
    r.expansions = s.integer(19);
    r.reachable = s.integer(20);
    r.coverable = s.integer(21);
    for (int m = 0; m < 4; ++m) {
      r.steps_to[static_cast<std::size_t>(m)] = s.isNull(22 + m) ? -1 : s.integer(22 + m);
    }
    r.covered = decodeCurve(s.blob(26));
    r.wall_time_s = s.real(27);
    r.decision_time_s = s.real(28);
    r.finished_at = s.text(29);
    rows.push_back(std::move(r));
  }
  return rows;
}

namespace {

std::string joined(const std::vector<std::string>& columns, const std::string& prefix = "") {
  std::string out;
  for (const std::string& c : columns) out += (out.empty() ? "" : ", ") + prefix + c;
  return out;
}

std::string placeholders(std::size_t n) {
  std::string out;
  for (std::size_t i = 1; i <= n; ++i) out += (i == 1 ? "?" : ", ?") + std::to_string(i);
  return out;
}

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

// Column lists of the results table: the key, what a rerun reproduces, the rest.
std::vector<std::string> outcomeColumns() {
  return {std::begin(kOutcomeColumns), std::end(kOutcomeColumns)};
}
std::vector<std::string> allResultColumns() {
  std::vector<std::string> all{"job_key"};
  for (const char* c : kOutcomeColumns) all.emplace_back(c);
  for (const char* c : {"wall_time_s", "decision_time_s", "finished_at"}) all.emplace_back(c);
  return all;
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
  const std::vector<std::string> all = allResultColumns();
  const std::vector<std::string> outcome = outcomeColumns();
  const int n = static_cast<int>(all.size());
  MergeCounts counts;
  // One transaction over every input: a conflict anywhere leaves this
  // database as it was.
  sql::Transaction t(impl_->db);
  sql::Statement insert(impl_->db, "INSERT INTO results(" + joined(all) + ") VALUES (" +
                                       placeholders(all.size()) +
                                       ") ON CONFLICT(job_key) DO NOTHING");
  sql::Statement existing(impl_->db,
                          "SELECT " + joined(outcome) + " FROM results WHERE job_key = ?1");
  for (std::size_t i = 0; i < sources.size(); ++i) {
    sql::Statement read(sources[i].impl_->db, "SELECT " + joined(all) + " FROM results");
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
                       sqlite3_column_value(read.raw(), static_cast<int>(c) + 1))) {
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
  }
  t.commit();
  return counts;
}

void ResultStore::initializeFrom(const std::filesystem::path& other) {
  const ResultStore src(other, Mode::ReadOnly);
  src.requireInitialized();
  sql::Transaction t(impl_->db);
  impl_->db.exec(kSchema);
  copyTable(src, "jobs",
            {"job_key", "map_set", "map_group", "map_index", "planner", "episode", "params"});
  copyTable(src, "meta", {"key", "value"});
  t.commit();
}

}  // namespace scout::experiment
