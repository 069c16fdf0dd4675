#include "scout/experiment/run_session.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "scout/core/error.hpp"
#include "scout/experiment/optimum_cache.hpp"
#include "scout/experiment/store.hpp"

namespace scout::experiment {

namespace {

StoreMeta metaOf(const ExperimentConfig& config, const ModelFiles& models) {
  StoreMeta meta;
  meta.behaviour = plannerBehaviour(config, models);
  meta.config_name = config.name;
  meta.config_text = config.source_text;
  for (const PlannerSpec& p : config.planners) {
    meta.planners.push_back(p.label);
    if (!p.baseline.empty()) meta.baselines[p.label] = p.baseline;
  }
  for (const MapSetSpec& s : config.map_sets) meta.map_sets.push_back(s.name);
  return meta;
}

// The config's meta first, then whatever only the database knew.
StoreMeta unionMeta(const StoreMeta& stored, const StoreMeta& fresh) {
  StoreMeta out = fresh;
  for (const std::string& p : stored.planners) {
    if (std::find(out.planners.begin(), out.planners.end(), p) == out.planners.end()) {
      out.planners.push_back(p);
    }
  }
  for (const std::string& s : stored.map_sets) {
    if (std::find(out.map_sets.begin(), out.map_sets.end(), s) == out.map_sets.end()) {
      out.map_sets.push_back(s);
    }
  }
  for (const auto& [label, baseline] : stored.baselines) out.baselines.emplace(label, baseline);
  for (const auto& [label, hash] : stored.behaviour) out.behaviour.emplace(label, hash);
  return out;
}

// The first top-level key path where two JSON documents differ, for messages.
std::string firstDifference(const nlohmann::json& a, const nlohmann::json& b,
                            const std::string& path) {
  if (a.is_object() && b.is_object()) {
    std::set<std::string> keys;
    for (const auto& [k, v] : a.items()) keys.insert(k);
    for (const auto& [k, v] : b.items()) keys.insert(k);
    for (const std::string& k : keys) {
      const std::string sub = path.empty() ? k : path + "." + k;
      if (!a.contains(k)) return sub + " (new)";
      if (!b.contains(k)) return sub + " (gone)";
      if (a[k] != b[k]) return firstDifference(a[k], b[k], sub);
    }
    return path;
  }
  return path + ": " + a.dump() + " -> " + b.dump();
}

// Behaviour entries are "PARAMS:PROBE" (two hashes): a probe that changed
// while the planner's parameters did not means another build.
void checkBehaviour(const StoreMeta& stored, const StoreMeta& fresh, const RunOptions& options) {
  if (options.allow_other_build) return;
  for (const auto& [label, value] : fresh.behaviour) {
    const auto it = stored.behaviour.find(label);
    if (it == stored.behaviour.end() || it->second == value) continue;
    const std::string& old = it->second;
    if (old.substr(0, old.find(':')) != value.substr(0, value.find(':'))) continue;
    throw Error(options.db.string() + " was made by a build whose planner " + label +
                " behaves differently from this one (probe episode " + old + " then, " + value +
                " now): its results would not match what this build computes. Use a new "
                "database, or --allow-other-build to mix them anyway.");
  }
}

// Checks the config's jobs against the database's job list; returns the jobs
// to add to the list.
std::vector<Job> reconcile(const ResultStore& store, const std::vector<Job>& jobs,
                           const RunOptions& options) {
  const std::map<std::string, std::string> stored = store.jobs();
  std::vector<Job> added;
  std::size_t changed = 0;
  std::string example;
  std::set<std::string> in_config;
  for (const Job& job : jobs) {
    in_config.insert(job.key);
    const auto it = stored.find(job.key);
    if (it == stored.end()) {
      added.push_back(job);
    } else if (it->second != job.params) {
      if (changed++ == 0) {
        example = "job " + job.key + ": " +
                  firstDifference(nlohmann::json::parse(it->second),
                                  nlohmann::json::parse(job.params), "");
      }
    }
  }
  const std::size_t removed = std::count_if(
      stored.begin(), stored.end(), [&](const auto& kv) { return in_config.count(kv.first) == 0; });
  const std::string db = options.db.string();
  if (changed > 0) {
    throw Error(
        db + " was made by a config whose jobs differ from this one: " + std::to_string(changed) +
        " job(s) have other parameters under the same name, " + "e.g. " + example +
        ". Results made with other parameters cannot be mixed; use a new database "
        "(or give the changed planner / map set a new name and run with --extend).");
  }
  if ((!added.empty() || removed > 0) && !options.extend) {
    throw Error(db + " was made by a config with another job list: this config adds " +
                std::to_string(added.size()) + " job(s) and lacks " + std::to_string(removed) +
                " of the database's " + std::to_string(stored.size()) +
                ". Run with --extend to add the new jobs (the database keeps all its jobs and "
                "results), or use a new database.");
  }
  return added;
}

}  // namespace

struct RunSession::Impl {
  const ExperimentConfig& config;
  RunOptions options;
  std::vector<Job> jobs;
  std::vector<const Job*> todo;
  std::unordered_map<std::string, const Job*> by_key;
  std::string fingerprint;
  // Absent on a dry run of a database that does not exist yet (it creates nothing).
  std::optional<ResultStore> store;
  RunSummary summary;
};

RunSession::RunSession(const ExperimentConfig& config, const RunOptions& options)
    : impl_(std::make_unique<Impl>(Impl{config, options, {}, {}, {}, {}, std::nullopt, {}})) {
  options.validate();
  Impl& m = *impl_;
  m.jobs = expandJobs(config);
  std::vector<std::pair<std::string, std::string>> key_params;
  for (const Job& job : m.jobs) {
    m.by_key.emplace(job.key, &job);
    key_params.emplace_back(job.key, job.params);
  }
  m.fingerprint = jobListFingerprint(std::move(key_params));
  RunSummary& summary = m.summary;
  summary.jobs_total = m.jobs.size();
  const ModelFiles& files = options.models != nullptr ? *options.models : noModelFiles();

  if (!options.dry_run || std::filesystem::exists(options.db)) {
    m.store.emplace(options.db, ResultStore::Mode::Create);
  }
  const StoreMeta meta = metaOf(config, files);
  if (!m.store || !m.store->initialized()) {
    summary.jobs_added = m.jobs.size();
    if (!options.dry_run) m.store->initialize(m.jobs, meta);
  } else {
    m.store->requireInitialized();
    const StoreMeta stored = m.store->storeMeta();
    checkBehaviour(stored, meta, options);
    const std::vector<Job> added = reconcile(*m.store, m.jobs, options);
    summary.jobs_added = added.size();
    if (!added.empty() && !options.dry_run) m.store->addJobs(added, unionMeta(stored, meta));
  }

  if (config.optimum.enabled && !options.dry_run) {
    const OptimumSummary optima =
        computeOptima(config, m.jobs, *m.store, options.jobs, options.shard_index,
                      options.shard_count, options.log);
    summary.optima_computed = optima.computed;
    summary.optima_cached = optima.cached;
    summary.optimum_s = optima.wall_s;
  }

  const std::unordered_set<std::string> finished = m.store && m.store->initialized()
                                                       ? m.store->finishedKeys()
                                                       : std::unordered_set<std::string>{};
  std::vector<const Job*> todo;
  for (const Job& job : m.jobs) {
    if (finished.count(job.key) != 0) {
      ++summary.already_done;
    } else if (inShard(job.key, options.shard_index, options.shard_count)) {
      todo.push_back(&job);
    }
  }
  summary.in_shard = todo.size();
  if (!options.dry_run) m.todo = std::move(todo);
}

RunSession::~RunSession() = default;

const ExperimentConfig& RunSession::config() const noexcept { return impl_->config; }
const RunOptions& RunSession::options() const noexcept { return impl_->options; }
const std::vector<Job>& RunSession::jobs() const noexcept { return impl_->jobs; }
const std::vector<const Job*>& RunSession::todo() const noexcept { return impl_->todo; }
const std::string& RunSession::fingerprint() const noexcept { return impl_->fingerprint; }
RunSummary& RunSession::summary() noexcept { return impl_->summary; }

bool RunSession::store(const JobOutcome& outcome) {
  Impl& m = *impl_;
  const auto it = m.by_key.find(outcome.job_key);
  if (it == m.by_key.end()) {
    throw Error("job " + outcome.job_key + " is not a job of experiment " + m.config.name);
  }
  if (!m.store) throw Error("a dry run stores nothing");
  const auto t0 = std::chrono::steady_clock::now();
  const bool added =
      m.store->insert(*it->second, outcome.width, outcome.height, outcome.start, outcome.record);
  m.summary.write_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (added) {
    ++m.summary.ran;
    m.summary.failed += outcome.record.success() ? 0 : 1;
    m.summary.episode_s += outcome.record.wall_time_s;
  }
  return added;
}

}  // namespace scout::experiment
