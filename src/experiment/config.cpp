#include "scout/experiment/config.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "scout/core/data_dir.hpp"
#include "scout/core/data_split.hpp"
#include "scout/core/error.hpp"
#include "scout/experiment/jobs.hpp"
#include "scout/experiment/table_reader.hpp"
#include "scout/planner/planner_config_json.hpp"

namespace scout::experiment {

const char* toString(StartPolicy policy) noexcept {
  switch (policy) {
    case StartPolicy::PerEpisode:
      return "per-episode";
    case StartPolicy::Marker:
      return "marker";
    case StartPolicy::PerMap:
      break;
  }
  return "per-map";
}

void WorldParams::validate() const {
  EpisodeParams params;
  params.sensor = sensor;
  params.connectivity = connectivity;
  params.mode = mode;
  params.max_steps = max_steps;
  params.done_unexplored = done_unexplored;
  params.validate();
}

void requireLabel(const std::string& what, const std::string& name) {
  const bool good_chars = std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '.' || c == ':' || c == '+' || c == '-';
  });
  if (name.empty() || name.size() > 64 || !good_chars) {
    throw ParameterError(what, "\"" + name + "\"",
                         "1 to 64 characters of letters, digits and _ . : + -");
  }
}

void MapSetSpec::validate() const {
  requireLabel("map set name", name);
  if (generator.has_value() == !files.empty()) {
    throw ParameterError("map set " + name, "generator and files",
                         "either a generator or a list of map files");
  }
  if (generator) {
    if (sizes.empty())
      throw ParameterError("map set " + name + " sizes", "[]", "at least one size");
    requireInRange("count", count, 1, 100000);
    for (const MapSize& size : sizes) {
      MapGeneratorParams params = *generator;
      std::visit(
          [&](auto& p) {
            p.width = size.width;
            p.height = size.height;
            p.validate();
          },
          params);
    }
  }
  if (episodes != 0) requireInRange("episodes", episodes, 1, 100000);
  read.validate();
  requireInRange<std::uint64_t>("base_seed", base_seed, 0,
                                std::numeric_limits<std::int64_t>::max());
}

void OptimumSettings::validate() const {
  if (!(time_limit_s > 0 && time_limit_s <= 3600)) {
    throw ParameterError("optimum_time_limit", formatNumber(time_limit_s),
                         "a number of seconds in (0, 3600]");
  }
  requireInRange("optimum_perturbations", perturbations, 0, 1000000);
}

int ExperimentConfig::plannerIndex(const std::string& label) const noexcept {
  for (std::size_t i = 0; i < planners.size(); ++i) {
    if (planners[i].label == label) return static_cast<int>(i);
  }
  return -1;
}

void ExperimentConfig::validate() const {
  requireInRange("episodes", episodes, 1, 100000);
  world.validate();
  optimum.validate();
  if (map_sets.empty()) throw ParameterError("map_sets", "none", "at least one map set");
  if (planners.empty()) throw ParameterError("planners", "none", "at least one planner");
  std::set<std::string> names;
  for (const MapSetSpec& set : map_sets) {
    set.validate();
    if (!names.insert(set.name).second) {
      throw ParameterError("map set name", set.name, "a name used by no other map set");
    }
  }
  names.clear();
  for (const PlannerSpec& p : planners) {
    requireLabel("planner label", p.label);
    p.config.validate();
    if (!names.insert(p.label).second) {
      throw ParameterError("planner label", p.label, "a label used by no other planner");
    }
    if (p.config.usesFrontierParams()) {
      if (p.config.frontier.evaluator.connectivity != world.connectivity) {
        throw ParameterError("planner " + p.label + " connectivity", "differs from world",
                             "the world's connectivity");
      }
      if (p.config.frontier.evaluator.weights.gamma != 0 && p.model.path.empty()) {
        throw ParameterError("planner " + p.label + " gamma",
                             std::to_string(p.config.frontier.evaluator.weights.gamma),
                             "0 without an H3 model (give the planner a model)");
      }
    } else if (!p.model.path.empty()) {
      throw ParameterError("planner " + p.label + " model", p.model.path.string(),
                           "none: the " + p.config.name + " planner has no H3");
    }
    if (!p.model.path.empty() && p.model.hash.empty()) {
      throw ParameterError("planner " + p.label + " model", p.model.path.string(),
                           "a model checked with ModelFiles::check() (its hash is unknown)");
    }
  }
  for (const PlannerSpec& p : planners) {
    if (p.baseline.empty()) continue;
    if (p.baseline == p.label) {
      throw ParameterError("planner " + p.label + " baseline", p.baseline,
                           "another planner's label");
    }
    if (plannerIndex(p.baseline) < 0) {
      throw ParameterError("planner " + p.label + " baseline", p.baseline,
                           "the label of a planner of this experiment");
    }
    const PlannerSpec& b = planners[static_cast<std::size_t>(plannerIndex(p.baseline))];
    for (const MapSetSpec& set : map_sets) {
      if (p.runsOn(set.name) && !b.runsOn(set.name)) {
        throw ParameterError(
            "planner " + p.label + " baseline", p.baseline,
            "a planner that runs on every map set this one runs on (" + set.name + ")");
      }
    }
  }
  for (const PlannerSpec& p : planners) {
    for (const std::string& set_name : p.map_sets) {
      const bool known = std::any_of(map_sets.begin(), map_sets.end(),
                                     [&](const MapSetSpec& s) { return s.name == set_name; });
      if (!known) {
        throw ParameterError("planner " + p.label + " map_sets", set_name,
                             "the name of a map set of this experiment");
      }
    }
  }
}

using detail::indexed;
using detail::TableReader;

WorldParams detail::readWorld(TableReader& r, bool finish) {
  WorldParams w;
  w.sensor.shape = parseSensorShape(r.oneOf("sensor", "square", {"square", "circle", "laser"}));
  w.sensor.radius = r.integerIn("radius", w.sensor.radius, 1, 64);
  if (auto v = r.boolean("occlusion")) w.sensor.occlusion = *v;
  LaserParams& laser = w.sensor.laser;
  const bool is_laser = w.sensor.shape == SensorShape::Laser;
  for (const char* key : {"range", "fov", "beams", "range_noise", "noise_seed"}) {
    if (!is_laser && r.has(key)) r.fail(key, "applies only to sensor = \"laser\"");
  }
  if (auto v = r.number("range")) laser.range = *v;
  if (auto v = r.number("fov")) laser.fov = *v;
  laser.beams = r.integerIn("beams", laser.beams, 1, 8192);
  if (auto v = r.number("range_noise")) laser.range_noise = *v;
  laser.noise_seed =
      r.integerIn<std::uint64_t>("noise_seed", 0, 0, std::numeric_limits<std::int64_t>::max());
  const int connectivity = r.integerIn("connectivity", 4, 4, 8);
  if (connectivity != 4 && connectivity != 8) {
    r.fail("connectivity", "expected 4 or 8, got " + std::to_string(connectivity));
  }
  w.connectivity = connectivity == 8 ? Connectivity::Eight : Connectivity::Four;
  w.mode = parseExecutionMode(r.oneOf("replan", "follow", {"follow", "receding"}));
  w.max_steps = r.integerIn<std::int64_t>("max_steps", 0, 0, std::int64_t{1} << 40);
  w.done_unexplored = r.integerIn<std::int64_t>("done_unexplored", 0, 0, std::int64_t{1} << 40);
  if (finish) r.finish();
  try {
    w.validate();
  } catch (const ParameterError& e) {
    r.rethrow(e, {{"sensor radius r", "radius"},
                  {"laser range", "range"},
                  {"laser fov", "fov"},
                  {"laser beams", "beams"},
                  {"laser range_noise", "range_noise"}});
  }
  return w;
}

namespace {

std::vector<MapSize> readSizes(TableReader& r) {
  std::vector<MapSize> sizes;
  const auto readOne = [&](const toml::node& node) {
    if (const auto* v = node.as_integer()) {
      const int side = static_cast<int>(std::clamp<std::int64_t>(v->get(), -1, 1 << 20));
      sizes.push_back({side, side});
      return;
    }
    if (const auto* a = node.as_array();
        a != nullptr && a->size() == 2 && a->get(0)->is_integer() && a->get(1)->is_integer()) {
      sizes.push_back(
          {static_cast<int>(std::clamp<std::int64_t>(**a->get_as<std::int64_t>(0), -1, 1 << 20)),
           static_cast<int>(std::clamp<std::int64_t>(**a->get_as<std::int64_t>(1), -1, 1 << 20))});
      return;
    }
    throw ParseError(r.file(), TableReader::lineOf(node),
                     r.qualified("sizes") +
                         ": expected a side L (an integer) or a [width, height] pair of integers");
  };
  if (auto side = r.integer("size")) {
    if (r.has("sizes")) r.fail("size", "give either size or sizes, not both");
    sizes.push_back({static_cast<int>(std::clamp<std::int64_t>(*side, -1, 1 << 20)),
                     static_cast<int>(std::clamp<std::int64_t>(*side, -1, 1 << 20))});
  } else if (const toml::array* list = r.array("sizes")) {
    for (const toml::node& node : *list) readOne(node);
    if (sizes.empty()) r.fail("sizes", "expected at least one size");
  } else {
    r.failHere("missing key " + r.qualified("size") + " or " + r.qualified("sizes") +
               " (an integer side L, or an array of sides or [width, height] pairs)");
  }
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (sizes[i] == sizes[j]) r.fail(r.has("sizes") ? "sizes" : "size", "a size appears twice");
    }
  }
  return sizes;
}

MapGeneratorParams readGenerator(TableReader& r, const std::string& name) {
  MapGeneratorParams params = defaultMapGeneratorParams(name);
  if (auto* p = std::get_if<RandomRectanglesParams>(&params)) {
    if (auto d = r.number("density")) {
      if (r.has("density_min") || r.has("density_max")) {
        r.fail("density", "give either density or density_min and density_max");
      }
      p->density_min = p->density_max = *d;
    }
    if (auto v = r.number("density_min")) p->density_min = *v;
    if (auto v = r.number("density_max")) p->density_max = *v;
    p->max_obstacle_size = r.integerIn("max_obstacle_size", p->max_obstacle_size, 1, 4096);
  } else if (auto* rooms = std::get_if<RoomsParams>(&params)) {
    rooms->min_room_size = r.integerIn("min_room_size", rooms->min_room_size, 2, 1024);
    rooms->max_room_size = r.integerIn("max_room_size", rooms->max_room_size, 2, 4096);
    rooms->door_width = r.integerIn("door_width", rooms->door_width, 1, 1024);
  } else if (auto* maze = std::get_if<MazeParams>(&params)) {
    maze->corridor_width = r.integerIn("corridor_width", maze->corridor_width, 1, 64);
    maze->wall_thickness = r.integerIn("wall_thickness", maze->wall_thickness, 1, 64);
    if (auto v = r.number("loop_fraction")) maze->loop_fraction = *v;
  } else if (auto* plan = std::get_if<FloorplanParams>(&params)) {
    plan->corridor_width = r.integerIn("corridor_width", plan->corridor_width, 1, 64);
    plan->min_room_size = r.integerIn("min_room_size", plan->min_room_size, 2, 1024);
    plan->max_room_size = r.integerIn("max_room_size", plan->max_room_size, 2, 4096);
    plan->door_width = r.integerIn("door_width", plan->door_width, 1, 1024);
    plan->notches = r.integerIn("notches", plan->notches, 0, 16);
    if (auto v = r.number("notch_size")) plan->notch_size = *v;
    if (auto v = r.number("furniture")) plan->furniture = *v;
  }
  return params;
}

}  // namespace

MapSetSpec detail::readMapSet(TableReader& r, const std::filesystem::path& base_dir, bool finish) {
  MapSetSpec set;
  set.name = r.requiredString("name");
  const std::int64_t seed = r.requiredInteger("base_seed");
  if (seed < 0) r.fail("base_seed", "expected an integer >= 0, got " + std::to_string(seed));
  set.base_seed = static_cast<std::uint64_t>(seed);
  set.episodes = r.integerIn("episodes", 0, 1, 100000);
  const bool has_files = r.has("files") || r.has("folder");
  if (auto generator = r.string("generator")) {
    if (has_files) r.fail("generator", "give either a generator or files / folder, not both");
    try {
      set.generator = readGenerator(r, *generator);
    } catch (const ParameterError& e) {
      r.fail("generator", e.what());
    }
    set.sizes = readSizes(r);
    r.requiredInteger("count");
    set.count = r.integerIn("count", 0, 1, 100000);
  } else if (has_files) {
    if (const toml::array* files = r.array("files")) {
      for (const toml::node& node : *files) {
        const auto* s = node.as_string();
        if (s == nullptr) {
          throw ParseError(r.file(), TableReader::lineOf(node),
                           r.qualified("files") + ": expected an array of strings (file paths)");
        }
        std::filesystem::path path(s->get());
        if (path.is_relative()) path = base_dir / path;
        if (!std::filesystem::is_regular_file(path)) {
          throw ParseError(r.file(), TableReader::lineOf(node),
                           r.qualified("files") + ": no such map file: " + path.string());
        }
        set.files.push_back(path.lexically_normal());
      }
      if (set.files.empty()) r.fail("files", "expected at least one map file");
    }
    if (auto folder = r.string("folder")) {
      if (!set.files.empty()) r.fail("folder", "give either files or folder, not both");
      std::filesystem::path dir(*folder);
      if (dir.is_relative()) dir = base_dir / dir;
      if (!std::filesystem::is_directory(dir)) {
        r.fail("folder", "expected a folder of map files; no such folder: " + dir.string());
      }
      const std::string split_name = r.string("split").value_or("all");
      FileSplit split = FileSplit::All;
      try {
        split = parseFileSplit(split_name);
      } catch (const ParameterError& e) {
        r.fail("split", e.what());
      }
      // The first `count` files by name (a quick run on part of a folder),
      // after the first `offset` (another part).
      const int count = r.integerIn("count", 0, 1, 1000000);
      const int offset = r.integerIn("offset", 0, 0, 1000000);
      set.files = io::listMapFiles(dir, split, count, offset);
      if (set.files.empty()) {
        r.fail(offset > 0 ? "offset" : "folder",
               std::string("expected map files (") + io::readableMapExtensions() + ") in " +
                   dir.string() + (split == FileSplit::All ? "" : " of split " + split_name) +
                   (offset > 0 ? " after the first " + std::to_string(offset) : ""));
      }
    }
    if (auto v = r.number("resolution")) set.read.resolution = *v;
    if (auto v = r.string("image_rule")) {
      try {
        set.read.image_rule = io::parseImageRule(*v);
      } catch (const ParameterError& e) {
        r.fail("image_rule", e.what());
      }
    }
    set.read.downsample = r.integerIn("downsample", set.read.downsample, 1, 64);
  } else {
    r.failHere("missing key " + r.qualified("generator") + " (a string) or " +
               r.qualified("files") + " / " + r.qualified("folder"));
  }
  if (finish) r.finish();
  try {
    set.validate();
  } catch (const ParameterError& e) {
    r.rethrow(e, {});
  }
  return set;
}

namespace {

std::filesystem::path resolveModel(TableReader& r, const std::string& planner,
                                   const std::string& text, const std::filesystem::path& base_dir,
                                   const ModelFiles& models) {
  try {
    return models.resolve(planner, text, base_dir);
  } catch (const Error& e) {
    r.fail("model", e.what());
  }
}

PlannerSpec readPlanner(TableReader& r, Connectivity connectivity,
                        const std::filesystem::path& base_dir, const ModelFiles& models) {
  PlannerSpec spec;
  spec.label = r.requiredString("name");
  try {
    requireLabel("planner name", spec.label);
  } catch (const ParameterError& e) {
    r.fail("name", e.what());
  }
  const std::string planner = r.requiredString("planner");
  const std::optional<std::string> model = r.string("model");
  try {
    // A model without an explicit gamma takes the registry's gamma for it.
    spec.config = defaultPlannerConfig(planner, model.has_value() && !r.has("gamma"));
  } catch (const ParameterError& e) {
    r.fail("planner", e.what());
  }
  FrontierPlannerParams& f = spec.config.frontier;
  HeuristicWeights& w = f.evaluator.weights;
  if (auto v = r.number("alpha")) w.alpha = *v;
  if (auto v = r.number("beta")) w.beta = *v;
  if (auto v = r.number("gamma")) w.gamma = *v;
  if (auto v = r.number("delta")) w.delta = *v;
  if (model) {
    spec.model.path = resolveModel(r, spec.label, *model, base_dir, models);
    // An explicit gamma (also 0) wins; a planner that the registry gives no
    // H3 weight for a model would silently ignore it.
    if (!r.has("gamma") && !spec.config.needsModel()) {
      r.fail("model", "the \"" + planner + "\" planner reads no model by default; give gamma" +
                          " (> 0 to use it) or leave the model out");
    }
  }
  spec.model.d = r.integerIn("d", 0, 1, 4096);
  if (spec.model.d != 0 && spec.model.path.empty()) {
    r.fail("d", "the H3 state size needs a model (model = \"path\")");
  }
  f.sampling.n = r.integerIn("N", f.sampling.n, 1, 4096);
  f.sampling.k = r.integerIn("k", f.sampling.k, 0, 4096);
  if (auto v = r.boolean("with_nearest")) f.sampling.with_nearest = *v;
  // H4 readings: one key each, or all five at once as filter_reading.
  PocketFilterParams& filters = f.evaluator.filters;
  if (auto reading = r.string("filter_reading")) {
    for (const char* key :
         {"filter_mask", "filter_combine", "filter_set", "filter_counts", "filter_compare"}) {
      if (r.has(key)) r.fail(key, "give either filter_reading or the single filter_* keys");
    }
    try {
      const PocketFilterReading parsed = parseReading(*reading);
      f.evaluator.filter_mask = parsed.mask;
      filters.combine = parsed.combine;
      filters.set = parsed.set;
      filters.counts = parsed.counts;
      filters.compare = parsed.compare;
    } catch (const ParameterError& e) {
      r.fail("filter_reading", e.what());
    }
  }
  f.evaluator.filter_mask = parsePocketFilterMask(r.oneOf(
      "filter_mask", toString(f.evaluator.filter_mask), {"current", "temp", "temp-without-point"}));
  filters.combine = parsePocketFilterCombine(
      r.oneOf("filter_combine", toString(filters.combine), {"any", "all", "count", "fraction"}));
  filters.set =
      parsePocketFilterSet(r.oneOf("filter_set", toString(filters.set), {"all", "larger"}));
  filters.counts = parsePocketFilterCounts(
      r.oneOf("filter_counts", toString(filters.counts), {"explored", "free"}));
  filters.compare =
      parsePocketFilterCompare(r.oneOf("filter_compare", toString(filters.compare), {"ge", "gt"}));
  const auto readTriple = [&](const std::string& key, std::array<int, 3>& out) {
    const toml::array* a = r.array(key);
    if (a == nullptr) return;
    if (a->size() != 3 || !a->is_homogeneous(toml::node_type::integer)) {
      r.fail(key, "expected an array of 3 integers");
    }
    for (std::size_t i = 0; i < 3; ++i) {
      out[i] =
          static_cast<int>(std::clamp<std::int64_t>(**a->get_as<std::int64_t>(i), -1, 1 << 20));
    }
  };
  readTriple("filter_sizes", f.evaluator.filters.sizes);
  readTriple("filter_thresholds", f.evaluator.filters.thresholds);
  if (auto v = r.boolean("reference")) f.reference = *v;
  LookaheadParams& l = spec.config.lookahead;
  if (auto v = r.string("base")) l.base = *v;
  l.horizon = r.integerIn("horizon", l.horizon, 0, 1 << 30);
  l.seeds = r.integerIn("rollout_seeds", l.seeds, 1, 64);
  l.samples = r.integerIn("samples", l.samples, 1, 64);
  if (auto v = r.string("prior")) l.prior = *v;
  if (auto v = r.number("budget_ms")) l.budget_ms = *v;
  l.threads = r.integerIn("rollout_threads", l.threads, 1, 256);
  ExploreLiteParams& el = spec.config.explore_lite;
  const bool explore_lite = spec.config.usesExploreLiteParams();
  for (const char* key : {"potential_scale", "gain_scale", "min_frontier_size", "resolution"}) {
    if (!explore_lite && r.has(key)) {
      r.fail(key, "applies only to planner = \"explore-lite\" (or base = \"explore-lite\")");
    }
  }
  if (auto v = r.number("potential_scale")) el.potential_scale = *v;
  if (auto v = r.number("gain_scale")) el.gain_scale = *v;
  if (auto v = r.number("min_frontier_size")) el.min_frontier_size = *v;
  if (auto v = r.number("resolution")) el.resolution = *v;
  f.evaluator.connectivity = connectivity;
  if (auto b = r.string("baseline")) spec.baseline = *b;
  if (const toml::array* sets = r.array("map_sets")) {
    for (const toml::node& n : *sets) {
      const auto name = n.value<std::string>();
      if (!name) r.fail("map_sets", "expected an array of map set names");
      spec.map_sets.push_back(*name);
    }
  }
  r.finish();
  try {
    spec.config.validate();
  } catch (const ParameterError& e) {
    r.rethrow(e, {});
  }
  if (!spec.config.takesModel() && !spec.model.path.empty()) {
    r.fail("model", "the \"" + planner + "\" planner has no H3, so no model");
  }
  const PlannerTraits& traits = spec.config.traits();
  if (traits.model == PlannerModel::CostToGo && spec.model.path.empty()) {
    // As the CLI does: the shipped model unless one is named.
    const std::optional<std::filesystem::path> shipped = shippedFile(traits.shipped_model);
    if (!shipped) {
      r.fail("model", "the \"" + planner + "\" planner needs a cost-to-go model, and the shipped " +
                          traits.shipped_model + " is not there (name one: model = \"...\")");
    }
    spec.model.path = shipped->lexically_normal();
  }
  if (spec.config.usesFrontierParams() && w.gamma != 0 && spec.model.path.empty()) {
    r.fail("gamma", "expected 0 without an H3 model (add model = \"models/h3_d40_T1.pt\")");
  }
  if (!spec.model.path.empty()) {
    const int wanted = spec.model.d;
    try {
      spec.model.d = 0;
      models.check(spec);
    } catch (const Error& e) {
      r.fail("model", e.what());
    }
    if (wanted != 0 && wanted != spec.model.d) {
      r.fail("d", "expected the state size of the model " + spec.model.path.string() +
                      " (d = " + std::to_string(spec.model.d) + "), got " + std::to_string(wanted));
    }
  }
  return spec;
}

}  // namespace

ExperimentConfig parseExperimentConfig(const std::string& text, const std::string& source_name,
                                       const std::filesystem::path& base_dir,
                                       const ModelFiles& models) {
  const toml::table root = detail::parseTomlText(text, source_name);
  ExperimentConfig config;
  config.source_name = source_name;
  config.source_text = text;
  TableReader top(root, "", source_name);
  if (auto v = top.string("name")) config.name = *v;
  config.episodes = top.integerIn("episodes", config.episodes, 1, 100000);
  const std::string start = top.oneOf("start", "per-map", {"per-map", "per-episode", "marker"});
  const std::string default_baseline = top.string("baseline").value_or("");
  if (auto v = top.boolean("optimum")) config.optimum.enabled = *v;
  for (const char* key : {"optimum_time_limit", "optimum_perturbations"}) {
    if (top.has(key) && !config.optimum.enabled) top.fail(key, "applies only with optimum = true");
  }
  if (auto v = top.number("optimum_time_limit")) {
    if (!(*v > 0 && *v <= 3600)) {
      top.fail("optimum_time_limit",
               "expected a number of seconds in (0, 3600], got " + formatNumber(*v));
    }
    config.optimum.time_limit_s = *v;
  }
  config.optimum.perturbations =
      top.integerIn("optimum_perturbations", config.optimum.perturbations, 0, 1000000);

  if (const toml::table* world = top.table("world")) {
    TableReader r(*world, "world", source_name);
    config.world = detail::readWorld(r);
  }
  config.world.start = start == "per-map"       ? StartPolicy::PerMap
                       : start == "per-episode" ? StartPolicy::PerEpisode
                                                : StartPolicy::Marker;

  const auto arrayOfTables = [&](const std::string& key) {
    const toml::array* list = top.array(key);
    if (list == nullptr) top.failHere("missing [[" + key + "]] tables");
    for (const toml::node& node : *list) {
      if (!node.is_table()) top.fail(key, "expected an array of tables ([[" + key + "]])");
    }
    if (list->empty()) top.fail(key, "expected at least one [[" + key + "]] table");
    return list;
  };
  const toml::array* sets = arrayOfTables("map_sets");
  const toml::array* planners = arrayOfTables("planners");
  top.finish();

  for (std::size_t i = 0; i < sets->size(); ++i) {
    TableReader r(*sets->get(i)->as_table(), indexed("map_sets", i), source_name);
    config.map_sets.push_back(detail::readMapSet(r, base_dir));
    for (std::size_t j = 0; j < i; ++j) {
      if (config.map_sets[j].name == config.map_sets[i].name) {
        r.fail("name", "the map set name \"" + config.map_sets[i].name + "\" is used twice");
      }
    }
  }
  for (std::size_t i = 0; i < planners->size(); ++i) {
    TableReader r(*planners->get(i)->as_table(), indexed("planners", i), source_name);
    config.planners.push_back(readPlanner(r, config.world.connectivity, base_dir, models));
    for (std::size_t j = 0; j < i; ++j) {
      if (config.planners[j].label == config.planners[i].label) {
        r.fail("name", "the planner name \"" + config.planners[i].label + "\" is used twice");
      }
    }
  }
  // Baselines are checked once every label is known.
  for (std::size_t i = 0; i < planners->size(); ++i) {
    PlannerSpec& p = config.planners[i];
    TableReader r(*planners->get(i)->as_table(), indexed("planners", i), source_name);
    if (p.baseline.empty() && p.label != default_baseline) p.baseline = default_baseline;
    if (p.baseline.empty()) continue;
    const bool own = r.has("baseline");
    if (config.plannerIndex(p.baseline) < 0) {
      const std::string what = "no planner is named \"" + p.baseline + "\"";
      if (own) r.fail("baseline", what);
      top.fail("baseline", what);
    }
    if (p.baseline == p.label) r.fail("baseline", "a planner cannot be its own baseline");
  }
  try {
    config.validate();
  } catch (const ParameterError& e) {
    throw ParseError(source_name, 1, e.what());
  }
  return config;
}

namespace {

// A JSON value of plannerConfigJson as TOML (numbers keep integer or float).
toml::array tomlArray(const nlohmann::ordered_json& array);
void insertJson(toml::table& t, const std::string& key, const nlohmann::ordered_json& v) {
  if (v.is_boolean()) {
    t.insert(key, v.get<bool>());
  } else if (v.is_number_integer()) {
    t.insert(key, v.get<std::int64_t>());
  } else if (v.is_number_float()) {
    t.insert(key, v.get<double>());
  } else if (v.is_string()) {
    t.insert(key, v.get<std::string>());
  } else if (v.is_array()) {
    t.insert(key, tomlArray(v));
  } else {
    throw std::logic_error("configToToml: no TOML form for key " + key);
  }
}
toml::array tomlArray(const nlohmann::ordered_json& array) {
  toml::array out;
  for (const auto& v : array) {
    if (v.is_number_integer()) {
      out.push_back(v.get<std::int64_t>());
    } else if (v.is_number_float()) {
      out.push_back(v.get<double>());
    } else {
      throw std::logic_error("configToToml: an array of numbers expected");
    }
  }
  return out;
}

}  // namespace

std::string configToToml(const ExperimentConfig& c) {
  toml::table root;
  if (!c.name.empty()) root.insert("name", c.name);
  root.insert("episodes", c.episodes);
  root.insert("start", toString(c.world.start));
  if (c.optimum.enabled) {
    root.insert("optimum", true);
    root.insert("optimum_time_limit", c.optimum.time_limit_s);
    root.insert("optimum_perturbations", c.optimum.perturbations);
  }
  // The world's one serializer (its job params); the start policy is a
  // top-level key in TOML, and a noise seed a TOML integer, not a string.
  toml::table world;
  const nlohmann::ordered_json world_json = nlohmann::ordered_json::parse(worldParamsJson(c.world));
  for (const auto& [key, value] : world_json.items()) {
    if (key == "start") continue;
    if (key == "noise_seed") {
      world.insert(key, static_cast<std::int64_t>(c.world.sensor.laser.noise_seed));
    } else {
      insertJson(world, key, value);
    }
  }
  root.insert("world", world);
  toml::array sets;
  for (const MapSetSpec& set : c.map_sets) {
    toml::table t;
    t.insert("name", set.name);
    t.insert("base_seed", static_cast<std::int64_t>(set.base_seed));
    if (set.episodes != 0) t.insert("episodes", set.episodes);
    if (set.generator) {
      t.insert("generator", mapGeneratorName(*set.generator));
      toml::array sizes;
      for (const MapSize& size : set.sizes) sizes.push_back(toml::array{size.width, size.height});
      t.insert("sizes", sizes);
      t.insert("count", set.count);
      if (const auto* p = std::get_if<RandomRectanglesParams>(&*set.generator)) {
        t.insert("density_min", p->density_min);
        t.insert("density_max", p->density_max);
        t.insert("max_obstacle_size", p->max_obstacle_size);
      } else if (const auto* r = std::get_if<RoomsParams>(&*set.generator)) {
        t.insert("min_room_size", r->min_room_size);
        t.insert("max_room_size", r->max_room_size);
        t.insert("door_width", r->door_width);
      } else if (const auto* m = std::get_if<MazeParams>(&*set.generator)) {
        t.insert("corridor_width", m->corridor_width);
        t.insert("wall_thickness", m->wall_thickness);
        t.insert("loop_fraction", m->loop_fraction);
      } else if (const auto* f = std::get_if<FloorplanParams>(&*set.generator)) {
        t.insert("corridor_width", f->corridor_width);
        t.insert("min_room_size", f->min_room_size);
        t.insert("max_room_size", f->max_room_size);
        t.insert("door_width", f->door_width);
        t.insert("notches", f->notches);
        t.insert("notch_size", f->notch_size);
        t.insert("furniture", f->furniture);
      }
    } else {
      toml::array files;
      for (const auto& f : set.files) files.push_back(std::filesystem::absolute(f).string());
      t.insert("files", files);
      if (set.read.resolution != io::MapReadOptions{}.resolution) {
        t.insert("resolution", set.read.resolution);
      }
      if (set.read.image_rule != io::ImageRule::Automatic) {
        t.insert("image_rule", io::toString(set.read.image_rule));
      }
      if (set.read.downsample != 1) t.insert("downsample", set.read.downsample);
    }
    sets.push_back(t);
  }
  root.insert("map_sets", sets);
  toml::array planners;
  for (const PlannerSpec& p : c.planners) {
    toml::table t;
    t.insert("name", p.label);
    t.insert("planner", p.config.name);
    // The planner's one serializer; TOML spells two look-ahead keys its own way.
    const nlohmann::ordered_json j = plannerConfigJson(p.config);
    for (const auto& [key, value] : j.items()) {
      if (key == "name" || key == "lookahead") continue;
      insertJson(t, key, value);
    }
    if (j.contains("lookahead")) {
      for (const auto& [key, value] : j["lookahead"].items()) {
        insertJson(t, key == "seeds" ? "rollout_seeds" : key, value);
      }
      t.insert("rollout_threads", p.config.lookahead.threads);
    }
    if (p.config.usesFrontierParams() && !p.model.path.empty()) {
      t.insert("model", std::filesystem::absolute(p.model.path).string());
      if (p.model.d != 0) t.insert("d", p.model.d);
    }
    if (!p.baseline.empty()) t.insert("baseline", p.baseline);
    if (!p.map_sets.empty()) {
      toml::array names;
      for (const std::string& set_name : p.map_sets) names.push_back(set_name);
      t.insert("map_sets", names);
    }
    planners.push_back(t);
  }
  root.insert("planners", planners);
  std::ostringstream out;
  out << toml::toml_formatter(root) << '\n';
  return out.str();
}

ExperimentConfig loadExperimentConfig(const std::filesystem::path& path, const ModelFiles& models) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path.string(), "cannot open the experiment config");
  std::ostringstream text;
  text << in.rdbuf();
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  return parseExperimentConfig(text.str(), path.string(), dir, models);
}

}  // namespace scout::experiment
