#include "studies/generalize/generalize.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "scout/core/data_dir.hpp"
#include "scout/core/error.hpp"
#include "scout/experiment/table_reader.hpp"

namespace scout::experiment {

std::filesystem::path defaultGeneralizeConfig() {
  return shippedFile("configs/generalize.toml").value_or("configs/generalize.toml");
}

namespace {

std::size_t lineOf(const toml::node& node) {
  return static_cast<std::size_t>(node.source().begin.line);
}

[[noreturn]] void fail(const std::string& file, const toml::node& node, const std::string& what) {
  throw ParseError(file, lineOf(node), what);
}

std::string requiredString(const std::string& file, const toml::table& t, const std::string& key,
                           const std::string& where) {
  const toml::node* node = t.get(key);
  if (node == nullptr) fail(file, t, where + ": missing key " + key + " (a string)");
  const auto* s = node->as_string();
  if (s == nullptr) fail(file, *node, where + "." + key + ": expected a string");
  return s->get();
}

std::vector<std::string> stringArray(const std::string& file, const toml::table& t,
                                     const std::string& key, const std::string& where) {
  const toml::node* node = t.get(key);
  if (node == nullptr) fail(file, t, where + ": missing key " + key + " (an array of strings)");
  const toml::array* array = node->as_array();
  if (array == nullptr) fail(file, *node, where + "." + key + ": expected an array of strings");
  std::vector<std::string> out;
  for (const toml::node& item : *array) {
    const auto* s = item.as_string();
    if (s == nullptr) fail(file, item, where + "." + key + ": expected an array of strings");
    out.push_back(s->get());
  }
  return out;
}

// The keys of `overrides` replace those of `t`.
void overlay(toml::table& t, const toml::table& overrides) {
  for (const auto& [key, value] : overrides) t.insert_or_assign(key.str(), value);
}

// A map set table of the design in this mode: its mode table's keys on top,
// then the quick keys; nullopt when the mode skips it.
std::optional<toml::table> setInMode(const std::string& file, toml::table set,
                                     const GeneralizeDesign& design, const std::string& where) {
  const auto take = [&](const char* key) -> std::optional<toml::table> {
    const toml::node* node = set.get(key);
    if (node == nullptr) return std::nullopt;
    const toml::table* table = node->as_table();
    if (table == nullptr) fail(file, *node, where + "." + key + ": expected a table");
    toml::table copy = *table;
    set.erase(key);
    return copy;
  };
  const std::optional<toml::table> development = take("development");
  const std::optional<toml::table> evaluation = take("evaluation");
  const std::optional<toml::table> quick = take("quick");
  std::optional<toml::table> mode = design.development ? development : evaluation;
  if (mode) {
    if (const toml::node* skip = mode->get("skip")) {
      const auto* flag = skip->as_boolean();
      if (flag == nullptr) fail(file, *skip, where + ".skip: expected true or false");
      if (flag->get()) return std::nullopt;
      mode->erase("skip");
    }
    overlay(set, *mode);
  }
  if (design.quick && quick) overlay(set, *quick);
  return set;
}

}  // namespace

std::vector<GeneralizeWorld> generalizeWorlds(const std::filesystem::path& toml_path,
                                              const GeneralizeDesign& design,
                                              const ModelFiles& models) {
  design.validate();
  const std::string file = toml_path.string();
  std::ifstream in(toml_path);
  if (!in) throw ParseError(file, "cannot open the design");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  const toml::table root = detail::parseTomlText(bytes.str(), file);
  const toml::array* worlds = root["worlds"].as_array();
  if (worlds == nullptr || worlds->empty()) {
    fail(file, root, "missing [[worlds]] tables (a [world] and the map sets it is played on)");
  }
  const toml::array* sets = root["map_sets"].as_array();
  if (sets == nullptr) fail(file, root, "missing [[map_sets]] tables");
  std::map<std::string, const toml::table*> set_by_name;
  for (std::size_t i = 0; i < sets->size(); ++i) {
    const toml::table* set = sets->get(i)->as_table();
    if (set == nullptr) fail(file, *sets->get(i), "map_sets: expected an array of tables");
    set_by_name[requiredString(file, *set, "name", "map_sets[" + std::to_string(i) + "]")] = set;
  }
  // The planners without `classic`, and which of them are classic candidates.
  toml::array planners;
  std::vector<std::string> classic;
  if (const toml::array* list = root["planners"].as_array()) {
    for (std::size_t i = 0; i < list->size(); ++i) {
      const toml::table* p = list->get(i)->as_table();
      const std::string where = "planners[" + std::to_string(i) + "]";
      if (p == nullptr) fail(file, *list->get(i), "planners: expected an array of tables");
      toml::table copy = *p;
      if (const toml::node* flag = copy.get("classic")) {
        const auto* b = flag->as_boolean();
        if (b == nullptr) fail(file, *flag, where + ".classic: expected true or false");
        if (b->get()) classic.push_back(requiredString(file, copy, "name", where));
        copy.erase("classic");
      }
      planners.push_back(std::move(copy));
    }
  }
  const std::string name = root["name"].value_or(std::string("generalize"));

  std::vector<GeneralizeWorld> out;
  for (std::size_t w = 0; w < worlds->size(); ++w) {
    const std::string where = "worlds[" + std::to_string(w) + "]";
    const toml::table* world_table = worlds->get(w)->as_table();
    if (world_table == nullptr) fail(file, *worlds->get(w), "worlds: expected an array of tables");
    GeneralizeWorld world;
    world.name = requiredString(file, *world_table, "name", where);
    world.classic = classic;
    toml::table config = root;
    config.erase("worlds");
    toml::table world_keys = *world_table;
    for (const char* key : {"name", "map_sets", "best_classic", "start", "episodes"}) {
      world_keys.erase(key);
    }
    for (const char* key : {"start", "episodes"}) {
      if (const toml::node* v = world_table->get(key)) config.insert_or_assign(key, *v);
    }
    if (const toml::node* best = world_table->get("best_classic")) {
      const toml::table* table = best->as_table();
      if (table == nullptr) fail(file, *best, where + ".best_classic: expected a table");
      for (const auto& [set, label] : *table) {
        const auto* s = label.as_string();
        if (s == nullptr)
          fail(file, label,
               where + ".best_classic." + std::string(set.str()) + ": expected a planner label");
        if (std::find(classic.begin(), classic.end(), s->get()) == classic.end()) {
          fail(file, label,
               where + ".best_classic." + std::string(set.str()) + ": \"" + s->get() +
                   "\" is not a planner marked classic = true");
        }
        world.best_classic[std::string(set.str())] = s->get();
      }
    }
    config.insert_or_assign("world", world_keys);
    config.insert_or_assign("name", name + " / " + world.name);
    toml::array world_sets;
    for (const std::string& set : stringArray(file, *world_table, "map_sets", where)) {
      const auto it = set_by_name.find(set);
      if (it == set_by_name.end()) {
        fail(file, *world_table->get("map_sets"),
             where + ".map_sets: no map set named \"" + set + "\" in the design");
      }
      if (auto in_mode = setInMode(file, *it->second, design, "map_sets." + set)) {
        world_sets.push_back(std::move(*in_mode));
      }
    }
    if (world_sets.empty()) continue;
    config.insert_or_assign("map_sets", world_sets);
    // A planner limited to some map sets (`map_sets`) keeps those of this
    // world, and sits the world out when it has none of them.
    std::set<std::string> here;
    for (const toml::node& set : world_sets) here.insert(set.as_table()->get("name")->value_or(""));
    toml::array world_planners;
    for (const toml::node& node : planners) {
      toml::table p = *node.as_table();
      if (const toml::array* only = p["map_sets"].as_array()) {
        toml::array kept;
        for (const toml::node& set : *only) {
          if (here.count(set.value_or(std::string()))) kept.push_back(set);
        }
        if (kept.empty()) continue;
        p.insert_or_assign("map_sets", kept);
      }
      world_planners.push_back(std::move(p));
    }
    config.insert_or_assign("planners", world_planners);
    std::ostringstream text;
    text << config;
    world.config =
        parseExperimentConfig(text.str(), file + " (world " + world.name + ", as expanded)",
                              toml_path.parent_path(), models);
    out.push_back(std::move(world));
  }
  return out;
}

std::string bestClassic(const Report& report, const std::string& map_set,
                        const std::vector<std::string>& classic) {
  std::string best;
  double best_mu = 0;
  for (const std::string& label : classic) {
    for (const GroupStats& g : report.rows) {
      if (g.map_set != map_set || g.planner != label) continue;
      if (g.failed > 0 || g.episodes < g.planned || g.maps == 0) continue;
      if (best.empty() || g.mu < best_mu) {
        best = label;
        best_mu = g.mu;
      }
    }
  }
  return best;
}

std::vector<GeneralizeCell> generalizeCells(const GeneralizeWorld& world, const Report& plain,
                                            const std::map<std::string, Report>& against) {
  std::vector<GeneralizeCell> cells;
  for (const MapSetSpec& set : world.config.map_sets) {
    GeneralizeCell cell;
    cell.world = world.name;
    cell.map_set = set.name;
    cell.classic = world.classic;
    const auto chosen = world.best_classic.find(set.name);
    cell.best_from_design = chosen != world.best_classic.end();
    cell.best =
        cell.best_from_design ? chosen->second : bestClassic(plain, set.name, world.classic);
    const Report* report = &plain;
    if (!cell.best.empty()) {
      const auto it = against.find(cell.best);
      if (it == against.end()) throw Error("no report against " + cell.best + " was built");
      report = &it->second;
    }
    for (const PlannerSpec& p : world.config.planners) {
      for (const GroupStats& g : report->rows) {
        if (g.map_set == set.name && g.planner == p.label) cell.rows.push_back(g);
      }
    }
    cells.push_back(std::move(cell));
  }
  return cells;
}

namespace {

std::string sText(const GroupStats& g) {
  char text[96];
  if (g.baseline.empty() || g.pairs < 2) return g.baseline.empty() ? "(best)" : "-";
  std::snprintf(text, sizeof text, "%+.2f [%+.2f, %+.2f]", g.improvement.s, g.improvement.lo,
                g.improvement.hi);
  return text;
}

std::string fixedText(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

std::string pText(double p) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2g", p);
  return text;
}

const GroupStats* rowOf(const GeneralizeCell& cell, const std::string& planner) {
  for (const GroupStats& g : cell.rows) {
    if (g.planner == planner) return &g;
  }
  return nullptr;
}

}  // namespace

std::string generalizeTables(const std::vector<GeneralizeCell>& cells, ReportMetric metric) {
  // Columns in config order: the headline's are the planners that are not
  // classic candidates (learned, the bound), the detail's the classic ones.
  std::vector<std::string> headline;
  std::vector<std::string> detail;
  for (const GeneralizeCell& c : cells) {
    for (const GroupStats& g : c.rows) {
      const bool classic =
          std::find(c.classic.begin(), c.classic.end(), g.planner) != c.classic.end();
      std::vector<std::string>& columns = classic ? detail : headline;
      if (std::find(columns.begin(), columns.end(), g.planner) == columns.end()) {
        columns.push_back(g.planner);
      }
    }
  }
  const char* unit = metric == ReportMetric::Travel ? "travel [cells]" : "steps";
  std::ostringstream out;
  out << "| world | map set | best classic | its mu, " << unit << " |";
  for (const std::string& p : headline) out << " " << p << ": S % [95 % CI] | p | maps |";
  out << "\n|---|---|---|---:|";
  for (std::size_t i = 0; i < headline.size(); ++i) out << "---|---:|---:|";
  out << "\n";
  for (const GeneralizeCell& c : cells) {
    const GroupStats* best = rowOf(c, c.best);
    out << "| " << c.world << " | " << c.map_set << " | "
        << (c.best.empty() ? "(none finished)" : c.best) << (c.best_from_design ? "" : " *")
        << " | " << (best != nullptr ? fixedText(best->mu) : "-") << " |";
    for (const std::string& p : headline) {
      const GroupStats* g = rowOf(c, p);
      if (g == nullptr) {
        out << " - | - | - |";
        continue;
      }
      out << " " << sText(*g)
          << (g->failed > 0 ? " (" + std::to_string(g->failed) + " failed)" : "") << " | "
          << (g->baseline.empty() ? "-" : pText(g->wilcoxon.p)) << " | " << g->pairs << " |";
    }
    out << "\n";
  }
  out << "\nS of the classic planners against the same best (the best itself: 0):\n\n"
      << "| world | map set |";
  for (const std::string& p : detail) out << " " << p << " |";
  out << "\n|---|---|";
  for (std::size_t i = 0; i < detail.size(); ++i) out << "---:|";
  out << "\n";
  for (const GeneralizeCell& c : cells) {
    out << "| " << c.world << " | " << c.map_set << " |";
    for (const std::string& p : detail) {
      const GroupStats* g = rowOf(c, p);
      if (g == nullptr) {
        out << " - |";
      } else if (g->planner == c.best) {
        out << " (best) |";
      } else {
        char text[64];
        std::snprintf(text, sizeof text, "%+.1f", g->improvement.s);
        out << " " << (g->pairs >= 1 ? text : "-")
            << (g->failed > 0 ? " (" + std::to_string(g->failed) + " failed)" : "") << " |";
      }
    }
    out << "\n";
  }
  if (std::any_of(cells.begin(), cells.end(), [](const auto& c) { return !c.best_from_design; })) {
    out << "\n* best classic chosen on these results (development maps), not taken from the "
           "design.\n";
  }
  return out.str();
}

GeneralizeResult runGeneralize(const std::vector<GeneralizeWorld>& worlds,
                               const std::filesystem::path& work, RunOptions options) {
  std::error_code ec;
  std::filesystem::create_directories(work, ec);
  if (ec) throw Error("cannot create the folder " + work.string() + ": " + ec.message());
  GeneralizeResult result;
  for (const GeneralizeWorld& world : worlds) {
    options.db = work / (world.name + ".sqlite");
    const RunSummary run = runExperiment(world.config, options);
    result.ran += run.ran;
    result.already_done += run.already_done;
    result.seconds += run.wall_s;
    result.databases.push_back(options.db);
    const ResultStore store(options.db, ResultStore::Mode::ReadOnly);
    for (const ReportMetric metric : {ReportMetric::Steps, ReportMetric::Travel}) {
      ReportOptions plain_options;
      plain_options.metric = metric;
      const Report plain = buildReport(store, plain_options);
      // One report per cell's best classic planner, so that every row is
      // compared with its own cell's best.
      std::map<std::string, Report> against;
      for (const MapSetSpec& set : world.config.map_sets) {
        const auto chosen = world.best_classic.find(set.name);
        const std::string best = chosen != world.best_classic.end()
                                     ? chosen->second
                                     : bestClassic(plain, set.name, world.classic);
        if (best.empty() || against.count(best) > 0) continue;
        ReportOptions o = plain_options;
        o.baseline = best;
        against.emplace(best, buildReport(store, o));
      }
      std::vector<GeneralizeCell> cells = generalizeCells(world, plain, against);
      auto& out = metric == ReportMetric::Steps ? result.steps : result.travel;
      out.insert(out.end(), cells.begin(), cells.end());
    }
  }
  return result;
}

std::string generalizeCsv(const std::vector<GeneralizeCell>& cells) {
  std::ostringstream out;
  out << "world,map_set,planner,baseline,mu,s,s_lo,s_hi,p,pairs,failed\n";
  for (const GeneralizeCell& c : cells) {
    for (const GroupStats& g : c.rows) {
      out << c.world << ',' << c.map_set << ',' << g.planner << ',' << g.baseline << ',' << g.mu
          << ',' << g.improvement.s << ',' << g.improvement.lo << ',' << g.improvement.hi << ','
          << g.wilcoxon.p << ',' << g.pairs << ',' << g.failed << '\n';
    }
  }
  return out.str();
}

}  // namespace scout::experiment
