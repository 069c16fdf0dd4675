#include "scout/experiment/jobs.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scout/core/error.hpp"
#include "scout/core/random.hpp"
#include "scout/core/seed_rules.hpp"
#include "scout/grid/map_generator_json.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/io/map_file.hpp"
#include "scout/planner/planner_config_json.hpp"
#include "scout/world/sensor_json.hpp"

namespace scout::experiment {

namespace {

std::string hex64(std::uint64_t v) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(v));
  return buffer;
}

std::string fileHash(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path.string(), "cannot open the map file");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return hex64(fnv1a64(bytes.str()));
}

using Json = nlohmann::ordered_json;

Json worldJson(const WorldParams& w) {
  Json j = sensorJson(w.sensor);
  j["connectivity"] = w.connectivity == Connectivity::Eight ? 8 : 4;
  j["replan"] = toString(w.mode);
  j["max_steps"] = w.max_steps;
  // Only when set, so that the jobs of worlds made before the key keep their
  // fingerprints.
  if (w.done_unexplored != 0) j["done_unexplored"] = w.done_unexplored;
  j["start"] = toString(w.start);
  return j;
}

Json plannerJson(const PlannerSpec& p) {
  Json j;
  j["label"] = p.label;
  j.update(plannerConfigJson(p.config));
  // The file's name and content hash, not its folder: moving a checkout
  // keeps the jobs, retraining the model changes them.
  if (p.config.takesModel() && !p.model.path.empty()) {
    j["h3_model"] = {
        {"file", p.model.path.filename().string()}, {"d", p.model.d}, {"fnv1a64", p.model.hash}};
  }
  return j;
}

}  // namespace

std::string plannerParamsJson(const PlannerSpec& planner) { return plannerJson(planner).dump(); }
std::string worldParamsJson(const WorldParams& world) { return worldJson(world).dump(); }

std::vector<Job> expandJobs(const ExperimentConfig& config) {
  config.validate();
  std::vector<Json> planner_json;
  for (const PlannerSpec& p : config.planners) planner_json.push_back(plannerJson(p));
  const Json world = worldJson(config.world);

  std::vector<Job> jobs;
  for (std::size_t s = 0; s < config.map_sets.size(); ++s) {
    const MapSetSpec& set = config.map_sets[s];
    const int episodes = config.episodesFor(set);
    // One entry per map: group, index, size, seed and the map's JSON.
    struct MapEntry {
      std::string group;
      int index;
      MapSize size;
      std::uint64_t seed;
      Json json;
    };
    std::vector<MapEntry> maps;
    if (set.generator) {
      for (const MapSize size : set.sizes) {
        const std::string group = std::to_string(size.width) + "x" + std::to_string(size.height);
        for (int j = 0; j < set.count; ++j) {
          MapEntry m{group, j, size, generatedMapSeed(set.base_seed, size.width, size.height, j),
                     Json{}};
          m.json["set"] = set.name;
          m.json.update(mapGeneratorJson(*set.generator));
          m.json["width"] = size.width;
          m.json["height"] = size.height;
          m.json["index"] = j;
          m.json["seed"] = std::to_string(m.seed);
          maps.push_back(std::move(m));
        }
      }
    } else {
      for (std::size_t j = 0; j < set.files.size(); ++j) {
        const int index = static_cast<int>(j);
        MapEntry m{"files", index, MapSize{0, 0}, fileMapSeed(set.base_seed, index), Json{}};
        m.json["set"] = set.name;
        m.json["file"] = set.files[j].filename().string();
        m.json["file_fnv1a64"] = fileHash(set.files[j]);
        // Only where it matters (floor plans) or was changed, so the jobs of
        // file sets made before the key keep their fingerprints.
        std::string ext = set.files[j].extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (ext == ".json" || set.read.resolution != io::MapReadOptions{}.resolution) {
          m.json["resolution"] = set.read.resolution;
        }
        if (set.read.image_rule != io::ImageRule::Automatic) {
          m.json["image_rule"] = io::toString(set.read.image_rule);
        }
        if (set.read.downsample != 1) m.json["downsample"] = set.read.downsample;
        m.json["index"] = index;
        m.json["seed"] = std::to_string(m.seed);
        maps.push_back(std::move(m));
      }
    }
    for (const MapEntry& m : maps) {
      for (std::size_t p = 0; p < config.planners.size(); ++p) {
        if (!config.planners[p].runsOn(set.name)) continue;
        for (int e = 0; e < episodes; ++e) {
          Job job;
          job.set_index = s;
          job.map_set = set.name;
          job.map_group = m.group;
          job.map_index = m.index;
          job.width = m.size.width;
          job.height = m.size.height;
          job.planner_index = p;
          job.planner = config.planners[p].label;
          job.episode = e;
          job.map_seed = m.seed;
          job.episode_seed = episodeSeed(m.seed, e);
          job.key = set.name + "/" + m.group + "/" + std::to_string(m.index) + "/" + job.planner +
                    "/" + std::to_string(e);
          Json params;
          params["map"] = m.json;
          params["world"] = world;
          params["planner"] = planner_json[p];
          params["episode"] = {{"index", e}, {"seed", std::to_string(job.episode_seed)}};
          job.params = params.dump();
          jobs.push_back(std::move(job));
        }
      }
    }
  }
  return jobs;
}

std::string jobListFingerprint(std::vector<std::pair<std::string, std::string>> key_params) {
  std::sort(key_params.begin(), key_params.end());
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const auto& [key, params] : key_params) {
    hash = fnv1a64(key, hash);
    hash = fnv1a64("\t", hash);
    hash = fnv1a64(params, hash);
    hash = fnv1a64("\n", hash);
  }
  return hex64(hash);
}

bool inShard(const std::string& key, int index, int count) {
  requireInRange("shard count", count, 1, 1 << 20);
  requireInRange("shard index", index, 1, count);
  return static_cast<int>(fnv1a64(key) % static_cast<std::uint64_t>(count)) == index - 1;
}

JobMap buildJobMap(const ExperimentConfig& config, const Job& job) {
  const MapSetSpec& set = config.map_sets.at(job.set_index);
  if (!set.generator) {
    io::MapFile file = io::readMap(set.files.at(static_cast<std::size_t>(job.map_index)), set.read);
    return JobMap{io::toTruth(file.cells), file.start};
  }
  return JobMap{buildMap(config, job), std::nullopt};
}

OccupancyGrid buildMap(const ExperimentConfig& config, const Job& job) {
  const MapSetSpec& set = config.map_sets.at(job.set_index);
  if (!set.generator)
    return io::readTruthMap(set.files.at(static_cast<std::size_t>(job.map_index)), set.read);
  MapGeneratorParams params = *set.generator;
  std::visit(
      [&](auto& p) {
        p.width = job.width;
        p.height = job.height;
      },
      params);
  return generateMap(params, job.map_seed);
}

std::optional<Cell> jobStart(const ExperimentConfig& config, const Job& job,
                             const OccupancyGrid& map, std::optional<Cell> marked) {
  if (config.world.start == StartPolicy::Marker && marked) return marked;
  const std::uint64_t seed =
      config.world.start == StartPolicy::PerEpisode ? job.episode_seed : job.map_seed;
  return drawStartCell(map, startCellSeed(seed));
}

EpisodeParams jobEpisodeParams(const ExperimentConfig& config, const Job& job) {
  EpisodeParams params;
  params.sensor = config.world.sensor;
  params.connectivity = config.world.connectivity;
  params.mode = config.world.mode;
  params.max_steps = config.world.max_steps;
  params.done_unexplored = config.world.done_unexplored;
  params.seed = job.episode_seed;
  return params;
}

}  // namespace scout::experiment
