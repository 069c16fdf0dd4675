#include "scout/experiment/dataset_design.hpp"

#include <toml++/toml.h>

#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "scout/core/data_split.hpp"
#include "scout/core/error.hpp"
#include "scout/experiment/table_reader.hpp"
#include "scout/planner/planner_registry.hpp"

namespace scout::experiment {

namespace fs = std::filesystem;
using detail::TableReader;

namespace {

// What a row inherits from the top level, key by key (a row that names
// another planner keeps the defaults' with_nearest, say).
struct Recipe {
  std::string planner = "cost-utility";
  fs::path model;  ///< the learned collecting planner's cost-to-go model (DAgger)
  std::optional<double> alpha, beta;
  std::optional<int> n, k;
  std::optional<bool> with_nearest;
  std::string rollout_base = "nearest";
  int rollout_horizon = 0;
  int rollout_seeds = 1;
  RolloutTerminal rollout_terminal = RolloutTerminal::OwnRate;
  int every = 2;
  int episodes = 1;
};

Recipe readRecipe(TableReader& r, Recipe out, const fs::path& base_dir) {
  if (auto v = r.string("model")) out.model = base_dir / *v;
  if (auto v = r.string("planner")) {
    try {
      (void)defaultPlannerConfig(*v);
    } catch (const ParameterError& e) {
      r.fail("planner", e.what());
    }
    out.planner = *v;
  }
  const PlannerTraits& traits = plannerTraits(out.planner);
  if ((traits.model == PlannerModel::CostToGo) != !out.model.empty()) {
    r.failHere(out.model.empty()
                   ? "planner = \"" + out.planner +
                         "\" collects with a cost-to-go model: give its file as model = \"" +
                         traits.shipped_model + "\" (the shipped one) or another"
                   : "model = \"" + out.model.string() +
                         "\" is for a planner that takes a cost-to-go model (the planner is " +
                         out.planner + ")");
  }
  if (auto v = r.number("alpha")) out.alpha = *v;
  if (auto v = r.number("beta")) out.beta = *v;
  if (r.has("N")) out.n = r.integerIn("N", 0, 1, 4096);
  if (r.has("k")) out.k = r.integerIn("k", 0, 0, 4096);
  if (auto v = r.boolean("with_nearest")) out.with_nearest = *v;
  if (auto v = r.string("rollout_base")) {
    try {
      if (plannerKind(*v) != PlannerKind::Classic) {
        r.fail("rollout_base", "expected a classic planner (" + *v + " is not one)");
      }
    } catch (const ParameterError& e) {
      r.fail("rollout_base", e.what());
    }
    out.rollout_base = *v;
  }
  out.rollout_horizon = r.integerIn("rollout_horizon", out.rollout_horizon, 0, 1 << 30);
  out.rollout_seeds = r.integerIn("rollout_seeds", out.rollout_seeds, 1, 64);
  if (auto v = r.string("rollout_terminal")) {
    try {
      out.rollout_terminal = parseRolloutTerminal(*v, "rollout_terminal");
    } catch (const ParameterError& e) {
      r.fail("rollout_terminal", e.what());
    }
  }
  out.every = r.integerIn("every", out.every, 1, 1000000);
  return out;
}

PlannerConfig recordingPlanner(TableReader& r, const Recipe& recipe) {
  PlannerConfig c = defaultPlannerConfig(recipe.planner);
  const bool tuned = recipe.alpha || recipe.beta || recipe.n || recipe.k || recipe.with_nearest;
  if (tuned && !c.usesFrontierParams()) {
    r.failHere("the " + recipe.planner +
               " planner takes none of alpha, beta, N, k, with_nearest (set by this row or the "
               "top level)");
  }
  HeuristicWeights& w = c.frontier.evaluator.weights;
  if (recipe.alpha) w.alpha = *recipe.alpha;
  if (recipe.beta) w.beta = *recipe.beta;
  SamplingParams& s = c.frontier.sampling;
  if (recipe.n) s.n = *recipe.n;
  if (recipe.k) s.k = *recipe.k;
  if (recipe.with_nearest) s.with_nearest = *recipe.with_nearest;
  return c;
}

DatasetDesignRow readRow(TableReader& r, const Recipe& defaults, const fs::path& base_dir,
                         const BaseSeedCheck& check_seed) {
  const bool folder = r.has("folder") || r.has("files");
  if (folder) {
    if (auto split = r.string("split"); split && *split == "eval") {
      r.fail("split",
             "expected \"train\" or \"dev\": evaluation files are never labelled "
             "(configs/README.md, seed ranges)");
    }
  }
  for (const char* key : {"replan", "max_steps"}) {
    if (r.has(key)) {
      r.fail(key,
             "not a key of a design row (a dataset's episodes follow each path until the "
             "end rule, done_unexplored)");
    }
  }
  const MapSetSpec set = detail::readMapSet(r, base_dir, false);
  if (check_seed) {
    try {
      check_seed(set.base_seed);
    } catch (const ParameterError& e) {
      r.fail("base_seed", e.what());
    }
  }
  const WorldParams world = detail::readWorld(r, false);
  Recipe recipe = readRecipe(r, defaults, base_dir);
  recipe.episodes = set.episodes != 0 ? set.episodes : defaults.episodes;
  r.finish();

  DatasetDesignRow row;
  row.name = set.name;
  learn::DatasetParams& p = row.params;
  p.label = learn::DatasetLabel::CostToGo;
  if (set.generator) {
    if (set.sizes.size() != 1) {
      r.fail(r.has("sizes") ? "sizes" : "size", "expected one size (a row is one dataset)");
    }
    MapGeneratorParams g = *set.generator;
    std::visit(
        [&](auto& params) {
          params.width = set.sizes.front().width;
          params.height = set.sizes.front().height;
        },
        g);
    p.generator = g;
    p.maps = set.count;
  } else {
    for (const fs::path& f : set.files) {
      if (fileSplitOf(f.filename().string()) == FileSplit::Evaluation) {
        r.fail(r.has("split") ? "split" : (r.has("folder") ? "folder" : "files"),
               "holds " + f.string() +
                   ", a file of the evaluation split (core/data_split.hpp); use split = "
                   "\"train\" or \"dev\"");
      }
    }
    p.files = set.files;
    p.read = set.read;
    p.maps = static_cast<int>(set.files.size());
  }
  p.base_seed = set.base_seed;
  p.episodes = recipe.episodes;
  p.oracle.sensor = world.sensor;
  p.oracle.connectivity = world.connectivity;
  p.done_unexplored = world.done_unexplored;
  p.planner = recordingPlanner(r, recipe);
  p.planner_model = recipe.model;
  p.rollout_base = defaultPlannerConfig(recipe.rollout_base);
  p.rollout_horizon = recipe.rollout_horizon;
  p.rollout_seeds = recipe.rollout_seeds;
  p.rollout_terminal = recipe.rollout_terminal;
  p.every = recipe.every;
  try {
    p.validate();
  } catch (const ParameterError& e) {
    r.rethrow(e, {{"rollout base", "rollout_base"},
                  {"planner model", "model"},
                  {"planner", "planner"},
                  {"maps", "count"},
                  {"episodes", "episodes"},
                  {"every", "every"}});
  }
  return row;
}

// Shards may write the same file at once: each through its own partial file.
void writeText(const fs::path& path, const std::string& text, int writer) {
  fs::path partial = path;
  partial += "." + std::to_string(writer) + ".partial";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw Error(partial.string() + ": write failed");
  }
  fs::rename(partial, path);
}

}  // namespace

DatasetDesign parseDatasetDesign(const std::string& text, const std::string& source_name,
                                 const fs::path& base_dir, const BaseSeedCheck& check_seed) {
  const toml::table root = detail::parseTomlText(text, source_name);
  DatasetDesign design;
  design.source_name = source_name;
  design.source_text = text;
  TableReader top(root, "", source_name);
  design.name = top.string("name").value_or("");
  Recipe defaults;
  defaults.episodes = top.integerIn("episodes", defaults.episodes, 1, 10000);
  defaults = readRecipe(top, defaults, base_dir);
  const toml::array* rows = top.array("rows");
  if (rows == nullptr) top.failHere("missing [[rows]] tables");
  for (const toml::node& node : *rows) {
    if (!node.is_table()) top.fail("rows", "expected an array of tables ([[rows]])");
  }
  if (rows->empty()) top.fail("rows", "expected at least one [[rows]] table");
  top.finish();
  std::set<std::string> names;
  std::set<std::uint64_t> seeds;
  for (std::size_t i = 0; i < rows->size(); ++i) {
    TableReader r(*rows->get(i)->as_table(), detail::indexed("rows", i), source_name);
    DatasetDesignRow row = readRow(r, defaults, base_dir, check_seed);
    if (!names.insert(row.name).second) {
      r.fail("name", "the row name \"" + row.name + "\" is used twice");
    }
    if (!seeds.insert(row.params.base_seed).second) {
      r.fail("base_seed", "the base seed " + std::to_string(row.params.base_seed) +
                              " is used by another row (each row its own maps)");
    }
    design.rows.push_back(std::move(row));
  }
  return design;
}

DatasetDesign loadDatasetDesign(const fs::path& path, const BaseSeedCheck& check_seed) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path.string(), "cannot open the dataset design");
  std::ostringstream text;
  text << in.rdbuf();
  const fs::path dir = path.has_parent_path() ? path.parent_path() : ".";
  return parseDatasetDesign(text.str(), path.string(), dir, check_seed);
}

DatasetDesign quickDesign(DatasetDesign design) {
  for (DatasetDesignRow& row : design.rows) {
    row.params.maps = 1;
    if (!row.params.files.empty()) row.params.files.resize(1);
  }
  return design;
}

std::vector<DesignRowSummary> generateDesign(const DatasetDesign& design, const fs::path& out,
                                             int jobs, int shard_index, int shard_count,
                                             const DesignProgress& progress) {
  // Every row is checked before the first map is labelled.
  std::vector<learn::DatasetParams> params;
  for (const DatasetDesignRow& row : design.rows) {
    learn::DatasetParams p = row.params;
    p.jobs = jobs;
    p.shard_index = shard_index;
    p.shard_count = shard_count;
    p.validate();
    params.push_back(std::move(p));
  }
  fs::create_directories(out);
  writeText(out / "design.toml", design.source_text, shard_index);
  std::vector<DesignRowSummary> summaries;
  for (std::size_t i = 0; i < design.rows.size(); ++i) {
    const std::string& name = design.rows[i].name;
    learn::DatasetProgress row_progress;
    if (progress) {
      row_progress = [&](const learn::DatasetMapReport& map, std::size_t done, std::size_t total) {
        progress(name, map, done, total);
      };
    }
    summaries.push_back({name, learn::generateDataset(params[i], out / name, row_progress)});
  }
  return summaries;
}

}  // namespace scout::experiment
