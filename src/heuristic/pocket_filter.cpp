#include "scout/heuristic/pocket_filter.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include "scout/core/error.hpp"

namespace scout {

namespace {

// The names of an enum's values, in the enum's order.
template <typename Enum>
struct Names;
template <>
struct Names<PocketFilterCombine> {
  static constexpr std::array<const char*, 4> values{"any", "all", "count", "fraction"};
};
template <>
struct Names<PocketFilterSet> {
  static constexpr std::array<const char*, 2> values{"all", "larger"};
};
template <>
struct Names<PocketFilterCounts> {
  static constexpr std::array<const char*, 2> values{"explored", "free"};
};
template <>
struct Names<PocketFilterCompare> {
  static constexpr std::array<const char*, 2> values{"ge", "gt"};
};
template <>
struct Names<PocketFilterMask> {
  static constexpr std::array<const char*, 3> values{"current", "temp", "temp-without-point"};
};

template <typename Enum>
std::string allowedList() {
  std::string list = "one of: ";
  bool first = true;
  for (const char* name : Names<Enum>::values) {
    list += (first ? "" : ", ") + std::string(name);
    first = false;
  }
  return list;
}

template <typename Enum>
const char* nameOf(Enum v) noexcept {
  const auto i = static_cast<std::size_t>(v);
  return i < Names<Enum>::values.size() ? Names<Enum>::values[i] : "?";
}

template <typename Enum>
Enum parseEnum(const std::string& text, const std::string& parameter) {
  const auto& values = Names<Enum>::values;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (text == values[i]) return static_cast<Enum>(i);
  }
  throw ParameterError(parameter, "\"" + text + "\"", allowedList<Enum>());
}

template <typename Enum>
void requireKnown(const std::string& parameter, Enum v) {
  if (static_cast<std::size_t>(v) >= Names<Enum>::values.size()) {
    throw ParameterError(parameter, std::to_string(static_cast<int>(v)), allowedList<Enum>());
  }
}

}  // namespace

const char* toString(PocketFilterCombine v) noexcept { return nameOf(v); }
const char* toString(PocketFilterSet v) noexcept { return nameOf(v); }
const char* toString(PocketFilterCounts v) noexcept { return nameOf(v); }
const char* toString(PocketFilterCompare v) noexcept { return nameOf(v); }
const char* toString(PocketFilterMask v) noexcept { return nameOf(v); }

PocketFilterCombine parsePocketFilterCombine(const std::string& text,
                                             const std::string& parameter) {
  return parseEnum<PocketFilterCombine>(text, parameter);
}
PocketFilterSet parsePocketFilterSet(const std::string& text, const std::string& parameter) {
  return parseEnum<PocketFilterSet>(text, parameter);
}
PocketFilterCounts parsePocketFilterCounts(const std::string& text, const std::string& parameter) {
  return parseEnum<PocketFilterCounts>(text, parameter);
}
PocketFilterCompare parsePocketFilterCompare(const std::string& text,
                                             const std::string& parameter) {
  return parseEnum<PocketFilterCompare>(text, parameter);
}
PocketFilterMask parsePocketFilterMask(const std::string& text, const std::string& parameter) {
  return parseEnum<PocketFilterMask>(text, parameter);
}

void PocketFilterParams::validate() const {
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    const std::string n = std::to_string(i + 1);
    requireInRange("filter " + n + " size", sizes[i], 1, 63);
    if (sizes[i] % 2 == 0) {
      throw ParameterError("filter " + n + " size", std::to_string(sizes[i]), "an odd number");
    }
    requireInRange("filter " + n + " threshold", thresholds[i], 0, sizes[i] * sizes[i] - 1);
  }
  requireKnown("filter_combine", combine);
  requireKnown("filter_set", set);
  requireKnown("filter_counts", counts);
  requireKnown("filter_compare", compare);
}

std::string readingName(const PocketFilterReading& r) {
  return std::string(toString(r.mask)) + "." + toString(r.combine) + "." + toString(r.set) + "." +
         toString(r.counts) + "." + toString(r.compare);
}

PocketFilterReading parseReading(const std::string& text, const std::string& parameter) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, '.')) parts.push_back(part);
  if (parts.size() != 5) {
    throw ParameterError(parameter, "\"" + text + "\"",
                         "MASK.COMBINE.SET.COUNTS.COMPARE, e.g. current.any.all.explored.ge");
  }
  PocketFilterReading r;
  r.mask = parsePocketFilterMask(parts[0], parameter + " mask");
  r.combine = parsePocketFilterCombine(parts[1], parameter + " combine");
  r.set = parsePocketFilterSet(parts[2], parameter + " set");
  r.counts = parsePocketFilterCounts(parts[3], parameter + " counts");
  r.compare = parsePocketFilterCompare(parts[4], parameter + " compare");
  return r;
}

std::array<bool, 3> activeFilters(const PocketFilterParams& params, int footprint_side) {
  std::array<bool, 3> active{true, true, true};
  if (params.set == PocketFilterSet::All) return active;
  for (std::size_t f = 0; f < active.size(); ++f) active[f] = params.sizes[f] > footprint_side;
  if (std::none_of(active.begin(), active.end(), [](bool a) { return a; })) {
    throw ParameterError("filter_set", "\"larger\"",
                         "a filter larger than the sensor footprint (side " +
                             std::to_string(footprint_side) + "), or filter_set = \"all\"");
  }
  return active;
}

}  // namespace scout
