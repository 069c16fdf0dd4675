#include "scout/experiment/seed_ranges.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <utility>

#include "scout/core/data_dir.hpp"
#include "scout/core/error.hpp"
#include "scout/experiment/table_reader.hpp"

namespace scout::experiment {

namespace {

constexpr std::array<std::pair<SeedRole, const char*>, 4> kRoleNames{{
    {SeedRole::Training, "training"},
    {SeedRole::Development, "development"},
    {SeedRole::Evaluation, "evaluation"},
    {SeedRole::Retired, "retired"},
}};

std::string rangeText(const SeedRange& r) {
  std::string text = std::to_string(r.first);
  if (r.count > 1) text += " .. " + std::to_string(r.first + r.count - 1);
  return text;
}

}  // namespace

const char* toString(SeedRole role) noexcept {
  for (const auto& [r, name] : kRoleNames) {
    if (r == role) return name;
  }
  return "unknown";
}

std::vector<SeedRange> loadSeedRanges(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw ParseError(file, "cannot open the seed-range file");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  const toml::table root = detail::parseTomlText(bytes.str(), file);
  detail::TableReader top(root, "", file);
  const toml::array* ranges = top.array("ranges");
  top.finish();
  if (ranges == nullptr || ranges->empty()) {
    throw ParseError(file, "expected [[ranges]] tables (name, role, first, count)");
  }
  std::vector<std::string> roles;
  for (const auto& [role, name] : kRoleNames) roles.emplace_back(name);
  std::vector<SeedRange> out;
  std::vector<std::size_t> lines;
  for (std::size_t i = 0; i < ranges->size(); ++i) {
    const toml::table* t = (*ranges)[i].as_table();
    if (t == nullptr) throw ParseError(file, "ranges[" + std::to_string(i) + "]: expected a table");
    detail::TableReader r(*t, "ranges[" + std::to_string(i) + "]", file);
    SeedRange range;
    range.name = r.requiredString("name");
    const std::string role = r.oneOf("role", "", roles);
    if (role.empty()) r.fail("role", "missing (one of training, development, evaluation, retired)");
    for (const auto& [value, name] : kRoleNames) {
      if (role == name) range.role = value;
    }
    range.first = r.integerIn<std::uint64_t>("first", 0, 0, std::int64_t{1} << 62);
    if (!r.has("first")) r.fail("first", "missing (the range's first base seed)");
    range.count = r.integerIn<std::uint64_t>("count", 1, 1, 1 << 30);
    r.finish();
    for (std::size_t j = 0; j < out.size(); ++j) {
      const SeedRange& o = out[j];
      if (range.first < o.first + o.count && o.first < range.first + range.count) {
        r.fail("first", rangeText(range) + " overlaps ranges[" + std::to_string(j) + "] (" +
                            rangeText(o) + ", " + o.name + ")");
      }
    }
    out.push_back(std::move(range));
  }
  return out;
}

const std::vector<SeedRange>& shippedSeedRanges() {
  static const std::vector<SeedRange> ranges = [] {
    const std::optional<std::filesystem::path> file = shippedFile("configs/seed_ranges.toml");
    if (!file) {
      throw Error("the shipped configs/seed_ranges.toml is not there (set SCOUT_SHARE_DIR)");
    }
    return loadSeedRanges(*file);
  }();
  return ranges;
}

void refuseUntrainableSeed(std::uint64_t base_seed, const std::vector<SeedRange>& ranges,
                           const std::string& parameter) {
  const auto hit = std::find_if(ranges.begin(), ranges.end(), [base_seed](const SeedRange& r) {
    return !r.trainable() && r.contains(base_seed);
  });
  if (hit == ranges.end()) return;
  std::string taken;
  for (const SeedRange& r : ranges) {
    if (!r.trainable()) taken += (taken.empty() ? "" : ", ") + rangeText(r);
  }
  throw ParameterError(parameter, std::to_string(base_seed),
                       "a seed no evaluation or development config uses (it is in the " +
                           std::string(toString(hit->role)) + " range of " + hit->name + "; " +
                           taken + " are taken: configs/seed_ranges.toml)");
}

}  // namespace scout::experiment
