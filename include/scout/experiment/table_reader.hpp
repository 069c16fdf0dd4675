#pragma once
// How scout reads its TOML formats: one table's keys with their types, lines
// and unknown keys (TableReader), and the readers of the tables that
// experiment configs, dataset designs and the studies' designs share. The
// errors name the file, the line and the key.

#include <toml++/toml.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "scout/core/error.hpp"
#include "scout/experiment/config.hpp"

namespace scout::experiment::detail {

// TOML text as a table; a syntax error is a ParseError naming the line.
inline toml::table parseTomlText(const std::string& text, const std::string& source_name) {
  try {
    return toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    throw ParseError(source_name, static_cast<std::size_t>(e.source().begin.line),
                     "TOML syntax: " + std::string(e.description()));
  }
}

// The keys and expected types of one TOML table, read once each, so that any
// key left unread at the end is an unknown key.
class TableReader {
 public:
  TableReader(const toml::table& table, std::string path, const std::string& file)
      : table_(table), path_(std::move(path)), file_(file) {}

  [[nodiscard]] bool has(const std::string& key) const { return table_.contains(key); }

  std::optional<std::int64_t> integer(const std::string& key) {
    const toml::node* node = find(key);
    if (node == nullptr) return std::nullopt;
    if (const auto* v = node->as_integer()) return v->get();
    wrongType(key, *node, "an integer");
  }
  std::optional<double> number(const std::string& key) {
    const toml::node* node = find(key);
    if (node == nullptr) return std::nullopt;
    if (const auto* v = node->as_floating_point()) return v->get();
    if (const auto* v = node->as_integer()) return static_cast<double>(v->get());
    wrongType(key, *node, "a number");
  }
  std::optional<bool> boolean(const std::string& key) {
    const toml::node* node = find(key);
    if (node == nullptr) return std::nullopt;
    if (const auto* v = node->as_boolean()) return v->get();
    wrongType(key, *node, "a boolean (true or false)");
  }
  std::optional<std::string> string(const std::string& key) {
    const toml::node* node = find(key);
    if (node == nullptr) return std::nullopt;
    if (const auto* v = node->as_string()) return v->get();
    wrongType(key, *node, "a string");
  }
  const toml::array* array(const std::string& key) {
    const toml::node* node = find(key);
    if (node == nullptr) return nullptr;
    if (const auto* v = node->as_array()) return v;
    wrongType(key, *node, "an array");
  }
  const toml::table* table(const std::string& key) {
    const toml::node* node = find(key);
    if (node == nullptr) return nullptr;
    if (const auto* v = node->as_table()) return v;
    wrongType(key, *node, "a table");
  }

  std::int64_t requiredInteger(const std::string& key) {
    if (auto v = integer(key)) return *v;
    missing(key, "an integer");
  }
  std::string requiredString(const std::string& key) {
    if (auto v = string(key)) return *v;
    missing(key, "a string");
  }
  template <typename T>
  T integerIn(const std::string& key, T fallback, std::int64_t lo, std::int64_t hi) {
    const auto v = integer(key);
    if (!v) return fallback;
    if (*v < lo || *v > hi) {
      fail(key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                    "], got " + std::to_string(*v));
    }
    return static_cast<T>(*v);
  }
  std::string oneOf(const std::string& key, const std::string& fallback,
                    const std::vector<std::string>& allowed) {
    const auto v = string(key);
    if (!v) return fallback;
    if (std::find(allowed.begin(), allowed.end(), *v) == allowed.end()) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
      fail(key, "expected one of " + list + ", got \"" + *v + "\"");
    }
    return *v;
  }

  /// Throws for the first key (in file order) that no getter asked for.
  void finish() const {
    const toml::node* first = nullptr;
    std::string first_key;
    for (const auto& [key, node] : table_) {
      if (read_.count(std::string(key.str())) != 0) continue;
      if (first == nullptr || lineOf(node) < lineOf(*first)) {
        first = &node;
        first_key = std::string(key.str());
      }
    }
    if (first == nullptr) return;
    std::string list;
    for (const std::string& k : asked_) list += (list.empty() ? "" : ", ") + k;
    throw ParseError(file_, lineOf(*first),
                     "unknown key " + qualified(first_key) + " (known here: " + list + ")");
  }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    const toml::node* node = table_.get(key);
    throw ParseError(file_, node != nullptr ? lineOf(*node) : line(), qualified(key) + ": " + what);
  }
  [[noreturn]] void failHere(const std::string& what) const {
    throw ParseError(file_, line(), (path_.empty() ? "" : path_ + ": ") + what);
  }
  // A ParameterError from a core validate() is reported at the key it names
  // when the table has one, else at the table.
  [[noreturn]] void rethrow(const ParameterError& e,
                            const std::vector<std::pair<std::string, std::string>>& names) const {
    for (const auto& [core_name, key] : names) {
      if (e.name() == core_name && table_.contains(key)) fail(key, e.what());
    }
    if (table_.contains(e.name())) fail(e.name(), e.what());
    failHere(e.what());
  }

  [[nodiscard]] std::size_t line() const { return lineOf(table_); }
  [[nodiscard]] std::string qualified(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  [[nodiscard]] const std::string& file() const { return file_; }

  static std::size_t lineOf(const toml::node& node) {
    return static_cast<std::size_t>(node.source().begin.line);
  }

 private:
  const toml::node* find(const std::string& key) {
    read_.insert(key);
    if (std::find(asked_.begin(), asked_.end(), key) == asked_.end()) asked_.push_back(key);
    return table_.get(key);
  }
  [[noreturn]] void wrongType(const std::string& key, const toml::node& node,
                              const std::string& expected) const {
    std::ostringstream got;
    got << node.type();
    fail(key, "expected " + expected + ", got " + got.str());
  }
  [[noreturn]] void missing(const std::string& key, const std::string& expected) const {
    failHere("missing key " + qualified(key) + " (" + expected + ")");
  }

  const toml::table& table_;
  std::string path_;
  const std::string& file_;
  std::set<std::string> read_;
  std::vector<std::string> asked_;
};

/// "name[i]", the path of the i-th table of an array of tables.
inline std::string indexed(const std::string& name, std::size_t i) {
  return name + "[" + std::to_string(i) + "]";
}

/// The world keys of an experiment's [world] table (sensor, radius, occlusion,
/// the laser's range, fov, beams, range_noise, noise_seed, connectivity,
/// replan, max_steps, done_unexplored), validated. `finish`: also refuse the
/// table's other keys (false: the caller reads more keys of the table and
/// calls r.finish() itself).
WorldParams readWorld(TableReader& r, bool finish = true);

/// One map set of an experiment ([[map_sets]]: name, base_seed, episodes, a
/// generator with size or sizes and count, or files / a folder with split,
/// count, resolution, image_rule, downsample), validated; relative paths are
/// relative to `base_dir`. `finish` as for readWorld.
MapSetSpec readMapSet(TableReader& r, const std::filesystem::path& base_dir, bool finish = true);

}  // namespace scout::experiment::detail
