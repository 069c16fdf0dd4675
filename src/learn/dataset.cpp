#include "scout/learn/dataset.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scout/core/data_split.hpp"
#include "scout/core/error.hpp"
#include "scout/core/random.hpp"
#include "scout/core/seed_rules.hpp"
#include "scout/core/worker_pool.hpp"
#include "scout/episode/episode.hpp"
#include "scout/grid/map_generator_json.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/learn/cost_to_go_features.hpp"
#include "scout/learn/cost_to_go_model.hpp"
#include "scout/learn/npy.hpp"
#include "scout/learn/state.hpp"
#include "scout/planner/planner_config_json.hpp"
#include "scout/rollout/planner_factory.hpp"
#include "scout/rollout/rollout.hpp"
#include "scout/world/sensor_json.hpp"

namespace scout::learn {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

constexpr const char* kFormat = "scout-h3-dataset";
constexpr const char* kCostToGoDatasetFormat = "scout-ctg-dataset";
constexpr int kFormatVersion = 1;

std::pair<int, int> mapSize(const MapGeneratorParams& g) {
  return std::visit([](const auto& p) { return std::pair<int, int>{p.width, p.height}; }, g);
}

std::uint64_t mapSeed(const DatasetParams& p, int j) {
  if (!p.files.empty()) return fileMapSeed(p.base_seed, j);
  const auto [w, h] = mapSize(p.generator);
  return generatedMapSeed(p.base_seed, w, h, j);
}

// Training map j: the true map and its start (none when it has no free cell).
struct TrainingMap {
  OccupancyGrid truth;
  std::optional<Cell> start;
};

TrainingMap trainingMap(const DatasetParams& p, int j, std::uint64_t map_seed) {
  TrainingMap m;
  if (p.files.empty()) {
    m.truth = generateMap(p.generator, map_seed);
  } else {
    const io::MapFile file = io::readMap(p.files[static_cast<std::size_t>(j)], p.read);
    m.truth = io::toTruth(file.cells);
    m.start = file.start;
  }
  if (!m.start) m.start = drawStartCell(m.truth, startCellSeed(map_seed));
  return m;
}

// The generator and the map size (one size per dataset), in the key order the
// dataset cards have always used.
Json generatorJson(const MapGeneratorParams& params) {
  Json j;
  j["generator"] = mapGeneratorName(params);
  const auto [w, h] = mapSize(params);
  j["width"] = w;
  j["height"] = h;
  j.update(mapGeneratorJson(params));
  return j;
}

std::string readText(const fs::path& path);

// Map files by name and content (not by folder, so a dataset does not depend
// on where the data lie), with how they were read.
Json filesJson(const DatasetParams& p) {
  Json j;
  j["source"] = "files";
  Json files = Json::array();
  for (const fs::path& f : p.files) {
    files.push_back({{"name", f.filename().string()}, {"fnv1a64", fnv1aHex(readText(f))}});
  }
  j["files"] = files;
  j["image_rule"] = io::toString(p.read.image_rule);
  j["downsample"] = p.read.downsample;
  if (p.read.resolution != io::MapReadOptions{}.resolution) j["resolution"] = p.read.resolution;
  return j;
}

// Everything the data depend on; a folder is resumed only when this matches.
// Keys that only newer options set appear only when set, so the cards of
// datasets made before them are unchanged.
Json paramsJson(const DatasetParams& p) {
  Json j;
  j["format"] = kFormat;
  j["format_version"] = kFormatVersion;
  j["maps"] = p.files.empty() ? generatorJson(p.generator) : filesJson(p);
  j["maps"]["count"] = p.maps;
  j["maps"]["base_seed"] = p.base_seed;
  if (p.files.empty()) {
    j["maps"]["seed_rule"] = seedRuleText().map_seed;
    j["maps"]["start_rule"] = seedRuleText().start_cell;
  } else {
    j["maps"]["seed_rule"] = seedRuleText().file_map_seed;
    j["maps"]["start_rule"] =
        std::string("the file's marked start, else ") + seedRuleText().start_cell;
  }
  j["episodes"] = p.episodes;
  j["episode_seed_rule"] = seedRuleText().episode_seed;
  j["oracle_seed_rule"] =
      "candidate i of decision q: deriveSeed(deriveSeed(deriveSeed(episode_seed, 0x4f52434c), q), "
      "i)";
  j["state"] = {{"d", p.d},
                {"side", kStateSide},
                {"channels", {"temp_mask (1 = explored)", "map (1 = known occupied)"}},
                {"out_of_grid", "explored and occupied"},
                {"window", "point + (u - d/2, v - d/2), u, v in [0, d)"},
                {"resize", kResizeMethod},
                {"storage", "numpy.packbits over [2, 50, 50] in C order, 625 bytes per state"}};
  const OracleParams& o = p.oracle;
  j["oracle"] = {{"T", o.horizon},      {"objective", toString(o.objective)},
                 {"alpha", o.alpha},    {"beta", o.beta},
                 {"N", o.sampling.n},   {"k", o.sampling.k},
                 {"samples", o.samples}};
  j["world"] = sensorJson(o.sensor);
  j["world"]["connectivity"] = static_cast<int>(o.connectivity);
  if (p.done_unexplored != 0) j["world"]["done_unexplored"] = p.done_unexplored;
  const HeuristicWeights& w = p.planner.frontier.evaluator.weights;
  j["planner"] = {{"name", p.planner.name},
                  {"alpha", w.alpha},
                  {"beta", w.beta},
                  {"gamma", w.gamma},
                  {"delta", w.delta},
                  {"N", p.planner.frontier.sampling.n},
                  {"k", p.planner.frontier.sampling.k}};
  if (p.planner.frontier.sampling.with_nearest) j["planner"]["with_nearest"] = true;
  if (p.planner.usesExploreLiteParams()) exploreLiteJson(p.planner.explore_lite, j["planner"]);
  j["subsample"] = {{"every", p.every}, {"rule", "decisions q with q % every == 0"}};
  if (p.label == DatasetLabel::CostToGo) {
    // Cost-to-go datasets have their own keys; future-return cards are unchanged.
    j["format"] = kCostToGoDatasetFormat;
    j.erase("state");
    j.erase("oracle");
    j.erase("oracle_seed_rule");
    j["label"] = toString(p.label);
    j["features"] = {{"count", kCostToGoFeatures}, {"definition", "learn/cost_to_go_features.hpp"}};
    const HeuristicWeights& b = p.rollout_base.frontier.evaluator.weights;
    j["rollout"] = {{"base", p.rollout_base.name},
                    {"alpha", b.alpha},
                    {"beta", b.beta},
                    {"N", p.rollout_base.frontier.sampling.n},
                    {"k", p.rollout_base.frontier.sampling.k},
                    {"horizon", p.rollout_horizon},
                    {"seeds", p.rollout_seeds},
                    {"seed_rule",
                     "decision q: deriveSeed(deriveSeed(episode_seed, 0x4f52434c), q); "
                     "rollout m: deriveSeed(that, m)"}};
    // Written only when it is not the default, so that the cards of earlier
    // datasets (and their resumption) stay as they were.
    if (p.rollout_terminal != RolloutTerminal::OwnRate) {
      j["rollout"]["terminal"] = rolloutTerminalName(p.rollout_terminal);
    }
    if (p.rollout_base.usesExploreLiteParams()) {
      j["rollout"]["explore_lite"] = Json::object();
      exploreLiteJson(p.rollout_base.explore_lite, j["rollout"]["explore_lite"]);
    }
    if (!p.planner_model.empty()) {
      j["planner"]["model"] = {{"file", p.planner_model.filename().string()},
                               {"fnv1a64", fnv1aHex(readText(p.planner_model))}};
    }
  }
  return j;
}

void writeTextAtomically(const fs::path& path, const std::string& text) {
  fs::path partial = path;
  partial += ".partial";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw Error(partial.string() + ": write failed");
  }
  fs::rename(partial, path);
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path.string(), "cannot open the file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Json readJson(const fs::path& path) {
  try {
    return Json::parse(readText(path));
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(path.string(), std::string("not valid JSON: ") + e.what());
  }
}

std::string shardName(int j) {
  char name[32];
  std::snprintf(name, sizeof name, "map_%06d", j);
  return name;
}

// Records every candidate of the sampled decisions with its oracle label.
class Recorder final : public EpisodeObserver {
 public:
  Recorder(const DatasetParams& params, Oracle& oracle, std::uint64_t episode_seed,
           std::vector<std::uint8_t>& states, std::vector<float>& labels, DatasetMapReport& report)
      : params_(params),
        oracle_(oracle),
        oracle_seed_(deriveSeed(episode_seed, kOracleSalt)),
        states_(states),
        labels_(labels),
        report_(report) {}

  void onDecision(const Decision& decision, const Belief& belief, Cell agent,
                  std::int64_t) override {
    const std::uint64_t q = decisions_++;
    ++report_.decisions;
    if (q % static_cast<std::uint64_t>(params_.every) != 0 || decision.candidates.empty()) return;
    ++report_.recorded;
    points_.clear();
    for (const Candidate& c : decision.candidates) points_.push_back(c.point);
    values_.resize(points_.size());
    oracle_.labelAll(belief.mask(), agent, points_, deriveSeed(oracle_seed_, q), values_);
    for (std::size_t i = 0; i < points_.size(); ++i) {
      if (std::isnan(values_[i])) {
        ++report_.unreachable;
        continue;
      }
      extractState(belief, decision.candidates[i], params_.d, state_);
      const std::size_t at = states_.size();
      states_.resize(at + kPackedStateBytes);
      packState(state_, std::span<std::uint8_t>(states_.data() + at, kPackedStateBytes));
      labels_.push_back(static_cast<float>(values_[i]));
    }
  }

 private:
  const DatasetParams& params_;
  Oracle& oracle_;
  std::uint64_t oracle_seed_;
  std::vector<std::uint8_t>& states_;
  std::vector<float>& labels_;
  DatasetMapReport& report_;
  std::uint64_t decisions_ = 0;
  std::vector<Cell> points_;
  std::vector<double> values_;
  std::vector<std::uint8_t> state_ = std::vector<std::uint8_t>(kStateValues);
};

// Records every reachable candidate of the sampled decisions with its rollout
// cost on the true map (cost-to-go labels).
class CostToGoRecorder final : public EpisodeObserver {
 public:
  struct Arrays {
    std::vector<float> features, labels, centred;
    std::vector<std::int32_t> decisions;
  };
  CostToGoRecorder(const DatasetParams& params, RolloutEvaluator& rollouts, const RolloutMap& truth,
                   std::uint64_t episode_seed, Arrays& out, DatasetMapReport& report)
      : params_(params),
        rollouts_(rollouts),
        truth_(truth),
        seed_(deriveSeed(episode_seed, kOracleSalt)),
        out_(out),
        report_(report) {
    // The features the learned planner computes with this sensor
    // (CostToGoModel::setSensor): gains in units of the 7 x 7 footprint.
    extractor_.setGainScale(1.0 / footprintBetaScale(params.oracle.sensor));
  }

  void onDecision(const Decision& decision, const Belief& belief, Cell agent,
                  std::int64_t) override {
    const std::uint64_t q = decisions_++;
    ++report_.decisions;
    if (q % static_cast<std::uint64_t>(params_.every) != 0) return;
    candidates_.clear();
    for (const Candidate& c : decision.candidates) {
      if (c.reachable) candidates_.push_back(c);
    }
    if (candidates_.size() < 2) return;
    ++report_.recorded;
    costs_.resize(candidates_.size());
    rollouts_.evaluate(truth_, belief, agent, candidates_, deriveSeed(seed_, q), costs_);
    features_.resize(candidates_.size() * kCostToGoFeatures);
    extractor_.compute(belief, candidates_, features_);
    double mean = 0;
    for (const RolloutCost& c : costs_) mean += c.cost;
    mean /= static_cast<double>(costs_.size());
    const auto id = static_cast<std::int32_t>(report_.recorded - 1);
    out_.features.insert(out_.features.end(), features_.begin(), features_.end());
    for (const RolloutCost& c : costs_) {
      out_.labels.push_back(static_cast<float>(c.cost));
      out_.centred.push_back(static_cast<float>(c.cost - mean));
      out_.decisions.push_back(id);
    }
  }

 private:
  const DatasetParams& params_;
  RolloutEvaluator& rollouts_;
  const RolloutMap& truth_;
  std::uint64_t seed_;
  Arrays& out_;
  DatasetMapReport& report_;
  std::uint64_t decisions_ = 0;
  std::vector<Candidate> candidates_;
  std::vector<RolloutCost> costs_;
  std::vector<float> features_;
  CostToGoFeatures extractor_;
};

DatasetMapReport generateShard(const DatasetParams& p, int j, const fs::path& shards) {
  const auto t0 = std::chrono::steady_clock::now();
  DatasetMapReport report;
  report.map = j;
  report.map_seed = mapSeed(p, j);
  const TrainingMap map = trainingMap(p, j, report.map_seed);
  const OccupancyGrid& truth = map.truth;
  const std::optional<Cell>& start = map.start;
  const std::string base = shardName(j);
  Json episodes = Json::array();
  EpisodeParams ep;
  ep.sensor = p.oracle.sensor;
  ep.connectivity = p.oracle.connectivity;
  ep.done_unexplored = p.done_unexplored;
  const auto episodeSeedOf = [&](int e) { return episodeSeed(report.map_seed, e); };
  PlannerConfig config = p.planner;
  config.frontier.evaluator.connectivity = p.oracle.connectivity;
  if (p.label == DatasetLabel::CostToGo) {
    CostToGoRecorder::Arrays arrays;
    if (start) {
      const CoverageTarget target = coverageTarget(truth, *start, p.oracle.connectivity,
                                                   static_cast<std::size_t>(p.done_unexplored));
      const RolloutMap world{truth, target};
      PlannerConfig rollout_base = p.rollout_base;
      rollout_base.frontier.evaluator.connectivity = p.oracle.connectivity;
      RolloutEvaluator rollouts(rollout_base, p.oracle.sensor, p.rollout_horizon, p.rollout_seeds,
                                1);
      rollouts.setTerminal(p.rollout_terminal);
      const std::unique_ptr<CostToGoModel> model =
          p.planner_model.empty() ? nullptr : CostToGoModel::load(p.planner_model);
      for (int e = 0; e < p.episodes; ++e) {
        auto planner = makePlanner(config, ep.sensor,
                                   PlannerResources{model.get(), &truth, p.done_unexplored});
        ep.seed = episodeSeedOf(e);
        CostToGoRecorder recorder(p, rollouts, world, ep.seed, arrays, report);
        const EpisodeRecord r = runEpisode(truth, *start, *planner, ep, &recorder);
        episodes.push_back(
            {{"episode_seed", ep.seed}, {"steps", r.steps}, {"success", r.success()}});
      }
    }
    const std::size_t n = arrays.labels.size();
    report.samples = n;
    writeNpy(shards / (base + ".features.npy"), NpyType::Float32,
             {n, static_cast<std::size_t>(kCostToGoFeatures)}, arrays.features.data());
    writeNpy(shards / (base + ".labels.npy"), NpyType::Float32, {n}, arrays.labels.data());
    writeNpy(shards / (base + ".centred.npy"), NpyType::Float32, {n}, arrays.centred.data());
    writeNpy(shards / (base + ".decision_ids.npy"), NpyType::Int32, {n}, arrays.decisions.data());
  } else {
    std::vector<std::uint8_t> states;
    std::vector<float> labels;
    if (start) {
      OracleParams op = p.oracle;
      op.threads = 1;  // maps run in parallel instead
      Oracle oracle(truth, *start, op);
      config.frontier.evaluator.weights.gamma = 0;
      for (int e = 0; e < p.episodes; ++e) {
        auto planner = makePlanner(config, op.sensor);
        ep.seed = episodeSeedOf(e);
        Recorder recorder(p, oracle, ep.seed, states, labels, report);
        const EpisodeRecord r = runEpisode(truth, *start, *planner, ep, &recorder);
        episodes.push_back(
            {{"episode_seed", ep.seed}, {"steps", r.steps}, {"success", r.success()}});
      }
    }
    report.samples = labels.size();
    writeNpy(shards / (base + ".states.npy"), NpyType::UInt8, {labels.size(), kPackedStateBytes},
             states.data());
    writeNpy(shards / (base + ".labels.npy"), NpyType::Float32, {labels.size()}, labels.data());
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Json info;
  info["map"] = j;
  info["map_seed"] = report.map_seed;
  info["samples"] = report.samples;
  info["decisions"] = report.decisions;
  info["recorded_decisions"] = report.recorded;
  info["unreachable_candidates"] = report.unreachable;
  info["seconds"] = report.seconds;
  info["episodes"] = episodes;
  writeTextAtomically(shards / (base + ".json"), info.dump(1) + "\n");
  return report;
}

DatasetMapReport readShardReport(const Json& info) {
  DatasetMapReport r;
  r.map = info.at("map").get<int>();
  r.map_seed = info.at("map_seed").get<std::uint64_t>();
  r.samples = info.at("samples").get<std::size_t>();
  r.decisions = info.at("decisions").get<std::size_t>();
  r.recorded = info.at("recorded_decisions").get<std::size_t>();
  r.unreachable = info.at("unreachable_candidates").get<std::size_t>();
  r.seconds = info.at("seconds").get<double>();
  r.resumed = true;
  return r;
}

Json labelStats(const std::vector<float>& all) {
  Json j;
  j["count"] = all.size();
  if (all.empty()) return j;
  double sum = 0;
  double sq = 0;
  for (const float v : all) {
    sum += v;
    sq += static_cast<double>(v) * v;
  }
  const double n = static_cast<double>(all.size());
  const double mean = sum / n;
  std::vector<float> sorted = all;
  std::sort(sorted.begin(), sorted.end());
  const auto quantile = [&sorted](double q) {
    return sorted[static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1))];
  };
  j["mean"] = mean;
  j["std"] = std::sqrt(std::max(0.0, sq / n - mean * mean));
  j["min"] = sorted.front();
  j["p10"] = quantile(0.1);
  j["median"] = quantile(0.5);
  j["p90"] = quantile(0.9);
  j["max"] = sorted.back();
  return j;
}

// One array of the final dataset: the same array of every shard, in map order.
struct Column {
  const char* name;  // "labels" -> labels.npy, map_NNNNNN.labels.npy
  NpyType type;
  std::vector<std::size_t> row_shape;
};

// Merges the shards into the final arrays and writes the card.
void finalize(const Json& params, const fs::path& dir, const fs::path& shards,
              const std::vector<DatasetMapReport>& reports, double seconds) {
  const bool cost_to_go = params.value("format", "") == kCostToGoDatasetFormat;
  std::vector<Column> columns;
  if (cost_to_go) {
    columns = {{"features", NpyType::Float32, {static_cast<std::size_t>(kCostToGoFeatures)}},
               {"labels", NpyType::Float32, {}},
               {"centred", NpyType::Float32, {}},
               {"decision_ids", NpyType::Int32, {}}};
  } else {
    columns = {{"states", NpyType::UInt8, {kPackedStateBytes}}, {"labels", NpyType::Float32, {}}};
  }
  std::vector<std::unique_ptr<NpyWriter>> writers;
  for (const Column& c : columns) {
    writers.push_back(
        std::make_unique<NpyWriter>(dir / (std::string(c.name) + ".npy"), c.type, c.row_shape));
  }
  NpyWriter ids(dir / "map_ids.npy", NpyType::Int32, {});
  std::vector<float> all;
  Json per_map = Json::array();
  std::size_t decisions = 0, recorded = 0, unreachable = 0;
  std::int32_t decision_offset = 0;
  for (const DatasetMapReport& r : reports) {
    const std::string base = shardName(r.map);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const NpyArray a = readNpy(shards / (base + "." + columns[c].name + ".npy"));
      if (a.rows() != r.samples) {
        throw ParseError((shards / base).string(), "shard arrays disagree with its .json");
      }
      if (std::string(columns[c].name) == "labels") {
        const auto values = a.as<float>();
        all.insert(all.end(), values.begin(), values.end());
      }
      if (std::string(columns[c].name) == "decision_ids") {
        // Shard decision ids count from 0; the dataset's are unique.
        const auto local = a.as<std::int32_t>();
        std::vector<std::int32_t> global(local.begin(), local.end());
        for (std::int32_t& d : global) d += decision_offset;
        writers[c]->append(global.data(), global.size());
      } else {
        writers[c]->append(a.bytes.data(), a.rows());
      }
    }
    const std::vector<std::int32_t> map_ids(r.samples, r.map);
    ids.append(map_ids.data(), map_ids.size());
    per_map.push_back({{"map", r.map}, {"map_seed", r.map_seed}, {"samples", r.samples}});
    decisions += r.decisions;
    recorded += r.recorded;
    unreachable += r.unreachable;
    if (cost_to_go) decision_offset += static_cast<std::int32_t>(r.recorded);
  }
  for (auto& w : writers) w->finish();
  ids.finish();
  Json card = params;
  card["status"] = "complete";
  if (cost_to_go) {
    card["files"] = {
        {"features", "features.npy: float32 [n, " + std::to_string(kCostToGoFeatures) + "]"},
        {"labels", "labels.npy: float32 [n], rollout cost [steps]"},
        {"centred", "centred.npy: float32 [n], label minus its decision's mean"},
        {"decision_ids", "decision_ids.npy: int32 [n], unique per decision"},
        {"map_ids", "map_ids.npy: int32 [n], the map index j"}};
  } else {
    card["files"] = {{"states", "states.npy: uint8 [n, 625]"},
                     {"labels", "labels.npy: float32 [n]"},
                     {"map_ids", "map_ids.npy: int32 [n], the map index j"}};
  }
  card["counts"] = {{"samples", all.size()},
                    {"decisions", decisions},
                    {"recorded_decisions", recorded},
                    {"unreachable_candidates_skipped", unreachable}};
  card["labels"] = labelStats(all);
  card["maps_detail"] = per_map;
  card["generation_seconds"] = seconds;
  writeTextAtomically(dir / "card.json", card.dump(1) + "\n");
  fs::remove_all(shards);
  fs::remove(dir / "params.json");
}

bool inDatasetShard(int j, int index, int count) { return j % count == index - 1; }

}  // namespace

const char* toString(DatasetLabel label) noexcept {
  return label == DatasetLabel::FutureReturn ? "future-return" : "cost-to-go";
}

DatasetLabel parseDatasetLabel(const std::string& name) {
  if (name == "future-return") return DatasetLabel::FutureReturn;
  if (name == "cost-to-go") return DatasetLabel::CostToGo;
  throw ParameterError("label", name, "one of: future-return, cost-to-go");
}

void DatasetParams::validate() const {
  requireInRange("maps", maps, 1, 1000000);
  requireInRange("episodes", episodes, 1, 10000);
  validateStateSize(d);
  if (label == DatasetLabel::FutureReturn) {
    oracle.validate();
  } else {
    oracle.sensor.validate(oracle.connectivity);  // the rest of the oracle is unused
  }
  planner.validate();
  requireInRange<std::int64_t>("done unexplored", done_unexplored, 0, std::int64_t{1} << 40);
  if (label == DatasetLabel::FutureReturn &&
      (plannerKind(planner.name) != PlannerKind::Classic || !planner.usesFrontierParams())) {
    throw ParameterError("planner", planner.name,
                         "a frontier planner (paper, cost-utility, max-gain)");
  }
  if (label == DatasetLabel::CostToGo) {
    rollout_base.validate();
    if (plannerKind(rollout_base.name) != PlannerKind::Classic || rollout_base.needsModel()) {
      throw ParameterError("rollout base", rollout_base.name, "a classic planner without a model");
    }
    requireInRange("rollout horizon", rollout_horizon, 0, 1 << 30);
    requireInRange("rollout seeds", rollout_seeds, 1, 64);
    if ((planner.traits().model == PlannerModel::CostToGo) != !planner_model.empty()) {
      throw ParameterError("planner model", planner_model.empty() ? "none" : planner_model.string(),
                           "a cost-to-go model exactly when the collecting planner is learned");
    }
  } else if (!planner_model.empty()) {
    throw ParameterError("planner model", planner_model.string(),
                         "none for future-return labels (the planner runs with gamma = 0)");
  }
  requireInRange("shard count", shard_count, 1, 1000000);
  requireInRange("shard index", shard_index, 1, shard_count);
  requireInRange("every", every, 1, 1000000);
  requireInRange("jobs", jobs, 1, 256);
  if (files.empty()) {
    std::visit([](const auto& g) { g.validate(); }, generator);
    return;
  }
  read.validate();
  if (static_cast<std::size_t>(maps) != files.size()) {
    throw ParameterError("maps", std::to_string(maps),
                         "the number of map files (" + std::to_string(files.size()) + ")");
  }
  for (const fs::path& f : files) {
    const std::string name = f.filename().string();
    if (fileSplitOf(name) == FileSplit::Evaluation) {
      throw ParameterError("map files", f.string(),
                           "files of the training or development split only (" + name +
                               " is an evaluation file, core/data_split.hpp)");
    }
  }
}

std::string fnv1aHex(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

namespace {

// Checks `dir` against the parameters and prepares it for generating: true
// when it holds the finished dataset (its sample count in `samples`).
bool prepareFolder(const Json& wanted, const fs::path& dir, std::size_t& samples) {
  const fs::path card_path = dir / "card.json";
  if (fs::exists(card_path)) {
    Json card = readJson(card_path);
    Json stored = card;
    for (const char* key :
         {"status", "files", "counts", "labels", "maps_detail", "generation_seconds"}) {
      stored.erase(key);
    }
    if (stored != wanted) {
      throw Error(dir.string() + " holds a finished dataset made with other parameters (" +
                  card_path.string() + "); use another --out folder");
    }
    samples = card["counts"]["samples"].get<std::size_t>();
    return true;
  }
  fs::create_directories(dir / "shards");
  const fs::path params_path = dir / "params.json";
  if (fs::exists(params_path)) {
    if (readJson(params_path) != wanted) {
      throw Error(dir.string() + " holds an unfinished dataset made with other parameters (" +
                  params_path.string() + "); use another --out folder or delete it");
    }
  } else {
    writeTextAtomically(params_path, wanted.dump(1) + "\n");
  }
  return false;
}

}  // namespace

std::vector<int> pendingDatasetMaps(const DatasetParams& params, const fs::path& dir) {
  params.validate();
  std::size_t samples = 0;
  if (prepareFolder(paramsJson(params), dir, samples)) return {};
  std::vector<int> todo;
  for (int j = 0; j < params.maps; ++j) {
    if (!inDatasetShard(j, params.shard_index, params.shard_count)) continue;
    if (!fs::exists(dir / "shards" / (shardName(j) + ".json"))) todo.push_back(j);
  }
  return todo;
}

DatasetMapReport generateDatasetMap(const DatasetParams& params, int j, const fs::path& shards) {
  params.validate();
  requireInRange("map j", j, 0, params.maps - 1);
  fs::create_directories(shards);
  return generateShard(params, j, shards);
}

DatasetSummary generateDataset(const DatasetParams& params, const fs::path& dir,
                               const DatasetProgress& progress) {
  params.validate();
  const auto t0 = std::chrono::steady_clock::now();
  DatasetSummary summary;
  const Json wanted = paramsJson(params);
  if (prepareFolder(wanted, dir, summary.samples)) {
    summary.already_complete = true;
    return summary;
  }
  const fs::path shards = dir / "shards";
  std::vector<DatasetMapReport> reports(static_cast<std::size_t>(params.maps));
  std::vector<int> todo;
  for (int j = 0; j < params.maps; ++j) {
    if (!inDatasetShard(j, params.shard_index, params.shard_count)) continue;
    const fs::path info = shards / (shardName(j) + ".json");
    if (fs::exists(info)) {
      reports[static_cast<std::size_t>(j)] = readShardReport(readJson(info));
      ++summary.maps_resumed;
    } else {
      todo.push_back(j);
    }
  }
  std::mutex mutex;
  std::size_t done = summary.maps_resumed;
  const std::size_t total = summary.maps_resumed + todo.size();
  parallelFor(todo.size(), static_cast<std::size_t>(params.jobs),
              [&](std::size_t /*worker*/, std::size_t t) {
                const DatasetMapReport r = generateShard(params, todo[t], shards);
                const std::lock_guard lock(mutex);
                reports[static_cast<std::size_t>(r.map)] = r;
                ++done;
                if (progress) progress(r, done, total);
              });
  summary.maps_generated = todo.size();
  double seconds = 0;
  for (const DatasetMapReport& r : reports) {
    summary.samples += r.samples;
    seconds += r.seconds;
  }
  if (params.shard_count > 1) {
    // One shard of K: its maps are done; mergeDatasetShards finishes the dataset.
    summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return summary;
  }
  finalize(wanted, dir, shards, reports, seconds);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

DatasetSummary mergeDatasetShards(const std::vector<fs::path>& shard_dirs, const fs::path& dir) {
  const auto t0 = std::chrono::steady_clock::now();
  if (shard_dirs.empty()) throw ParameterError("shards", "none", "at least one shard folder");
  if (fs::exists(dir / "card.json")) {
    throw Error(dir.string() + " already holds a finished dataset; merge into a new folder");
  }
  const Json params = readJson(shard_dirs.front() / "params.json");
  const fs::path shards = dir / "shards";
  fs::create_directories(shards);
  std::map<int, DatasetMapReport> found;
  for (const fs::path& from : shard_dirs) {
    if (readJson(from / "params.json") != params) {
      throw Error((from / "params.json").string() + ": made with other parameters than " +
                  (shard_dirs.front() / "params.json").string());
    }
    for (const auto& entry : fs::directory_iterator(from / "shards")) {
      const fs::path file = entry.path();
      if (file.extension() != ".json") continue;
      const DatasetMapReport r = readShardReport(readJson(file));
      const std::string base = shardName(r.map);
      for (const auto& part : fs::directory_iterator(from / "shards")) {
        const std::string name = part.path().filename().string();
        if (name.rfind(base + ".", 0) == 0 && name != base + ".json") {
          fs::copy_file(part.path(), shards / name, fs::copy_options::overwrite_existing);
        }
      }
      // The .json last: a map counts as present only with all of its arrays.
      fs::copy_file(file, shards / file.filename(), fs::copy_options::overwrite_existing);
      found[r.map] = r;
    }
  }
  const int maps = params.at("maps").at("count").get<int>();
  std::vector<DatasetMapReport> reports;
  DatasetSummary summary;
  double seconds = 0;
  for (int j = 0; j < maps; ++j) {
    const auto it = found.find(j);
    if (it == found.end()) {
      throw Error("map " + std::to_string(j) + " of " + std::to_string(maps) +
                  " is in none of the shard folders; run its shard first");
    }
    reports.push_back(it->second);
    summary.samples += it->second.samples;
    seconds += it->second.seconds;
  }
  writeTextAtomically(dir / "params.json", params.dump(1) + "\n");
  finalize(params, dir, shards, reports, seconds);
  summary.maps_resumed = reports.size();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

Dataset loadDataset(const fs::path& dir) {
  const fs::path card_path = dir / "card.json";
  if (!fs::exists(card_path)) {
    throw ParseError(card_path.string(),
                     fs::exists(dir / "params.json")
                         ? "the dataset is unfinished: rerun `scout dataset` to complete it"
                         : "no dataset card: expected a folder written by `scout dataset`");
  }
  Dataset data;
  data.card_text = readText(card_path);
  data.card_hash = fnv1aHex(data.card_text);
  Json card;
  try {
    card = Json::parse(data.card_text);
    if (card.at("format").get<std::string>() == kCostToGoDatasetFormat) {
      throw ParseError(card_path.string(),
                       "a cost-to-go dataset: train it with scripts/train_cost_to_go.py");
    }
    if (card.at("format").get<std::string>() != kFormat)
      throw ParseError(card_path.string(), "not a scout H3 dataset card");
    data.d = card.at("state").at("d").get<int>();
    data.horizon = card.at("oracle").at("T").get<int>();
    data.objective = card.at("oracle").at("objective").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(card_path.string(), std::string("bad dataset card: ") + e.what());
  }
  const NpyArray states = readNpy(dir / "states.npy");
  const NpyArray labels = readNpy(dir / "labels.npy");
  const NpyArray ids = readNpy(dir / "map_ids.npy");
  if (states.type != NpyType::UInt8 || states.shape.size() != 2 ||
      states.shape[1] != kPackedStateBytes) {
    throw ParseError((dir / "states.npy").string(), "expected uint8 [n, 625]");
  }
  if (labels.type != NpyType::Float32 || labels.shape.size() != 1 ||
      labels.rows() != states.rows()) {
    throw ParseError((dir / "labels.npy").string(), "expected float32 [n] with n = states rows");
  }
  if (ids.type != NpyType::Int32 || ids.shape.size() != 1 || ids.rows() != states.rows()) {
    throw ParseError((dir / "map_ids.npy").string(), "expected int32 [n] with n = states rows");
  }
  data.states = states.bytes;
  const auto l = labels.as<float>();
  data.labels.assign(l.begin(), l.end());
  const auto m = ids.as<std::int32_t>();
  data.map_ids.assign(m.begin(), m.end());
  return data;
}

}  // namespace scout::learn
