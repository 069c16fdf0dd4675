#include "scout/viewer/replay_document.hpp"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

#include "scout/core/error.hpp"
#include "scout/io/atomic_file.hpp"
#include "scout/viewer/viewer_bundle.hpp"

namespace scout::viewer {

namespace {

constexpr std::string_view kAlphabet =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

std::string base64(const std::string& bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const auto v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16 |
                   static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8 |
                   static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 2]));
    for (int k = 3; k >= 0; --k) out += kAlphabet[(v >> (6 * k)) & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    std::uint32_t v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
    if (rest == 2) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string unbase64(std::string_view text) {
  std::array<int, 256> value{};
  value.fill(-1);
  for (std::size_t k = 0; k < kAlphabet.size(); ++k) {
    value[static_cast<unsigned char>(kAlphabet[k])] = static_cast<int>(k);
  }
  std::string out;
  std::uint32_t buffer = 0;
  int bits = 0;
  for (const char ch : text) {
    if (ch == '=') break;
    const int v = value[static_cast<unsigned char>(ch)];
    if (v < 0) throw Error("replay data: '" + std::string(1, ch) + "' is not base64");
    buffer = buffer << 6 | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((buffer >> bits) & 0xff);
    }
  }
  return out;
}

// Runs of equal values of a row-major grid as varints: value, length, ...
template <typename T>
std::string runLengths(const Grid<T>& grid) {
  std::vector<std::uint64_t> runs;
  const std::size_t n = grid.size();
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && grid[j] == grid[i]) ++j;
    runs.push_back(static_cast<std::uint64_t>(grid[i]));
    runs.push_back(j - i);
    i = j;
  }
  return encodeVarints(runs);
}

// A number column as text, comma separated: integers as integers, other
// values at 9 significant digits (a float's precision: H3 comes from a float
// model; the page shows 3 decimals), "NaN" for what is not finite.
void appendNumber(std::string& to, double v) {
  if (!to.empty()) to += ',';
  std::array<char, 32> text{};
  std::to_chars_result r{};
  if (!std::isfinite(v)) {
    to += "NaN";
    return;
  }
  if (v == std::trunc(v) && std::fabs(v) < 9.0e15) {
    r = std::to_chars(text.data(), text.data() + text.size(), static_cast<std::int64_t>(v));
  } else {
    r = std::to_chars(text.data(), text.data() + text.size(), v, std::chars_format::general, 9);
  }
  to.append(text.data(), r.ptr);
}

nlohmann::ordered_json cellPair(Cell c) { return nlohmann::ordered_json::array({c.x, c.y}); }

const char* meaningName(ScoreMeaning m) {
  switch (m) {
    case ScoreMeaning::RolloutCost:
      return "rollout_cost";
    case ScoreMeaning::CostToGo:
      return "cost_to_go";
    case ScoreMeaning::Heuristic:
      break;
  }
  return "heuristic";
}

nlohmann::ordered_json episodeJson(const OccupancyGrid& truth, const ReplayEpisode& e) {
  const EpisodeRecord& r = e.record;
  const auto width = static_cast<std::uint64_t>(truth.width());
  if (r.trajectory.empty()) throw Error("replay: episode '" + e.name + "' has no trajectory");
  if (e.explored.size() != r.trajectory.size()) {
    throw Error("replay: episode '" + e.name + "' has " + std::to_string(e.explored.size()) +
                " explored counts for " + std::to_string(r.trajectory.size()) +
                " trajectory cells (one per step expected)");
  }
  if (e.explored.back() > e.explored_log.size()) {
    throw Error("replay: episode '" + e.name + "' counts more explored cells than its log holds");
  }
  std::vector<std::uint64_t> counts;
  std::vector<std::uint64_t> cells;
  counts.reserve(e.explored.size());
  cells.reserve(e.explored.back());
  std::size_t before = 0;
  for (const std::size_t after : e.explored) {
    if (after < before) throw Error("replay: episode '" + e.name + "' explored counts decrease");
    counts.push_back(after - before);
    std::vector<std::uint64_t> fresh(e.explored_log.begin() + static_cast<long>(before),
                                     e.explored_log.begin() + static_cast<long>(after));
    std::sort(fresh.begin(), fresh.end());
    for (std::size_t k = fresh.size(); k-- > 1;) fresh[k] -= fresh[k - 1];
    cells.insert(cells.end(), fresh.begin(), fresh.end());
    before = after;
  }

  // The decisions column by column (a long episode makes hundreds of
  // thousands): integer columns as varints, one entry per decision or per
  // candidate, lists (sampled points, frontier changes) as a count per decision
  // and their values one after the other.
  std::vector<std::uint64_t> steps, agents, chosen, flags, sampled_counts, sampled, added_counts,
      added, removed_counts, removed, candidate_counts, points;
  std::string h1, h2, h3, h4, score;
  std::string paths;
  const auto index = [width](Cell c) {
    return static_cast<std::uint64_t>(c.y) * width + static_cast<std::uint64_t>(c.x);
  };
  const auto appendGaps = [](std::vector<std::uint64_t>& to, const std::vector<std::uint32_t>& v) {
    for (std::size_t k = 0; k < v.size(); ++k) to.push_back(k == 0 ? v[0] : v[k] - v[k - 1]);
  };
  std::int64_t last_step = 0;
  for (const DecisionRecord& d : e.decisions) {
    if (d.step < last_step)
      throw Error("replay: episode '" + e.name + "' decisions go back in time");
    steps.push_back(static_cast<std::uint64_t>(d.step - last_step));
    last_step = d.step;
    agents.push_back(index(d.agent));
    chosen.push_back(static_cast<std::uint64_t>(d.chosen + 1));
    flags.push_back((d.fallback ? 1U : 0U) | (d.exhaustive ? 2U : 0U));
    sampled_counts.push_back(d.sampled.size());
    for (const Cell c : d.sampled) sampled.push_back(index(c));
    added_counts.push_back(d.frontier_added.size());
    appendGaps(added, d.frontier_added);
    removed_counts.push_back(d.frontier_removed.size());
    appendGaps(removed, d.frontier_removed);
    candidate_counts.push_back(d.candidates.size());
    for (const CandidateRecord& c : d.candidates) {
      points.push_back(index(c.point));
      appendNumber(h1, c.h1);
      appendNumber(h2, c.h2);
      appendNumber(h3, c.h3);
      appendNumber(h4, c.h4);
      appendNumber(score, c.score);
      if (!paths.empty() || points.size() > 1) paths += ' ';
      paths += c.moves;
    }
  }
  nlohmann::ordered_json decisions;
  decisions["count"] = e.decisions.size();
  decisions["step"] = encodeVarints(steps);
  decisions["agent"] = encodeVarints(agents);
  decisions["chosen"] = encodeVarints(chosen);
  decisions["flags"] = encodeVarints(flags);
  decisions["sampled_counts"] = encodeVarints(sampled_counts);
  decisions["sampled"] = encodeVarints(sampled);
  decisions["frontier_added_counts"] = encodeVarints(added_counts);
  decisions["frontier_added"] = encodeVarints(added);
  decisions["frontier_removed_counts"] = encodeVarints(removed_counts);
  decisions["frontier_removed"] = encodeVarints(removed);
  decisions["candidate_counts"] = encodeVarints(candidate_counts);
  decisions["point"] = encodeVarints(points);
  decisions["h1"] = std::move(h1);
  decisions["h2"] = std::move(h2);
  decisions["h3"] = std::move(h3);
  decisions["h4"] = std::move(h4);
  decisions["score"] = std::move(score);
  decisions["paths"] = std::move(paths);

  nlohmann::ordered_json j;
  j["name"] = e.name;
  j["score_meaning"] = meaningName(e.meaning);
  j["start"] = cellPair(r.trajectory.front());
  j["moves"] = encodeMoves(r.trajectory.front(),
                           std::span<const Cell>(r.trajectory.data() + 1, r.trajectory.size() - 1));
  j["explored_counts"] = encodeVarints(counts);
  j["explored_cells"] = encodeVarints(cells);
  j["decisions"] = std::move(decisions);
  // The page counts the coverage curve from the explored cells itself, and
  // leaves out the timings so that the same episode gives the same bytes.
  j["summary"] = e.summary;
  if (j["summary"].contains("result")) {
    for (const char* key :
         {"coverage_curve", "wall_time_s", "decision_time_s", "mean_decision_us"}) {
      j["summary"]["result"].erase(key);
    }
  }
  return j;
}

}  // namespace

std::string encodeVarints(std::span<const std::uint64_t> values) {
  std::string bytes;
  bytes.reserve(values.size() * 2);
  for (std::uint64_t v : values) {
    while (v >= 0x80) {
      bytes += static_cast<char>((v & 0x7f) | 0x80);
      v >>= 7;
    }
    bytes += static_cast<char>(v);
  }
  return base64(bytes);
}

std::vector<std::uint64_t> decodeVarints(std::string_view text) {
  const std::string bytes = unbase64(text);
  std::vector<std::uint64_t> values;
  std::uint64_t v = 0;
  int shift = 0;
  for (const char ch : bytes) {
    const auto b = static_cast<unsigned char>(ch);
    if (shift > 63) throw Error("replay data: a varint longer than 64 bits");
    v |= static_cast<std::uint64_t>(b & 0x7f) << shift;
    shift += 7;
    if ((b & 0x80) == 0) {
      values.push_back(v);
      v = 0;
      shift = 0;
    }
  }
  if (shift != 0) throw Error("replay data: the last varint is cut off");
  return values;
}

std::string encodeMoves(Cell from, std::span<const Cell> path) {
  std::string moves;
  moves.reserve(path.size());
  for (const Cell c : path) {
    const int dx = c.x - from.x;
    const int dy = c.y - from.y;
    if (dx >= -1 && dx <= 1 && dy >= -1 && dy <= 1 && (dx != 0 || dy != 0)) {
      moves += static_cast<char>('0' + (dy + 1) * 3 + (dx + 1));
    } else {
      moves += 'a' + std::to_string(c.x) + ',' + std::to_string(c.y) + ';';
    }
    from = c;
  }
  return moves;
}

std::vector<Cell> decodeMoves(Cell from, std::string_view moves) {
  std::vector<Cell> path;
  for (std::size_t i = 0; i < moves.size(); ++i) {
    const char ch = moves[i];
    if (ch == 'a') {
      const std::size_t end = moves.find(';', i);
      if (end == std::string_view::npos) throw Error("replay data: an absolute move without ';'");
      std::istringstream in(std::string(moves.substr(i + 1, end - i - 1)));
      char comma = 0;
      if (!(in >> from.x >> comma >> from.y) || comma != ',') {
        throw Error("replay data: a bad absolute move");
      }
      i = end;
    } else if (ch >= '0' && ch <= '8' && ch != '4') {
      const int code = ch - '0';
      from = Cell{from.x + code % 3 - 1, from.y + code / 3 - 1};
    } else {
      throw Error("replay data: '" + std::string(1, ch) + "' is not a move");
    }
    path.push_back(from);
  }
  return path;
}

nlohmann::ordered_json replayData(const OccupancyGrid& truth, const Mask& coverable,
                                  std::span<const ReplayEpisode> episodes) {
  if (coverable.width() != truth.width() || coverable.height() != truth.height()) {
    throw Error("replay: the coverable set is " + std::to_string(coverable.width()) + " x " +
                std::to_string(coverable.height()) + ", the map " + std::to_string(truth.width()) +
                " x " + std::to_string(truth.height()) + " (the same size expected)");
  }
  if (episodes.empty()) throw Error("replay: no episode to show");
  nlohmann::ordered_json j;
  j["format"] = "scout-replay";
  j["version"] = 1;
  j["width"] = truth.width();
  j["height"] = truth.height();
  j["truth"] = runLengths(truth);
  j["coverable"] = runLengths(coverable);
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const ReplayEpisode& e : episodes) list.push_back(episodeJson(truth, e));
  j["episodes"] = std::move(list);
  return j;
}

namespace {

// "</" inside a script element would end it; JSON and JavaScript both read
// "<\/" as "</".
std::string scriptSafe(std::string text) {
  for (std::size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3)) {
    text.replace(at, 2, "<\\/");
  }
  return text;
}

std::string htmlEscape(std::string_view text) {
  std::string out;
  for (const char ch : text) {
    switch (ch) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

constexpr std::string_view kDataOpen = "<script type=\"application/json\" id=\"scout-replay\">";
constexpr std::string_view kDeflatedOpen =
    "<script type=\"application/octet-stream\" id=\"scout-replay\" data-encoding=\"deflate\">";

std::string deflateText(const std::string& text) {
  uLongf size = compressBound(static_cast<uLong>(text.size()));
  std::string out(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &size,
                reinterpret_cast<const Bytef*>(text.data()), static_cast<uLong>(text.size()),
                6) != Z_OK) {
    throw Error("replay: zlib could not compress the data");
  }
  out.resize(size);
  return out;
}

std::string inflateText(const std::string& bytes, const std::string& what) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) throw Error("replay: zlib could not start");
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = static_cast<uInt>(bytes.size());
  std::string out;
  std::array<char, 1 << 16> chunk{};
  int rc = Z_OK;
  while (rc == Z_OK) {
    z.next_out = reinterpret_cast<Bytef*>(chunk.data());
    z.avail_out = static_cast<uInt>(chunk.size());
    rc = inflate(&z, Z_NO_FLUSH);
    out.append(chunk.data(), chunk.size() - z.avail_out);
  }
  inflateEnd(&z);
  if (rc != Z_STREAM_END) throw Error(what + ": the deflated replay data is damaged");
  return out;
}

}  // namespace

std::string replayHtml(const nlohmann::ordered_json& data, std::string_view title,
                       std::size_t deflate_above) {
  std::string html;
  html += "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<link rel=\"icon\" href=\"data:,\">\n";
  html += "<title>scout replay: " + htmlEscape(title) + "</title></head>\n<body>\n";
  html += "<div id=\"scout-app\">Loading the replay&hellip;</div>\n";
  std::string json = data.dump();
  if (json.size() > deflate_above) {
    html += kDeflatedOpen;
    html += base64(deflateText(json));
  } else {
    html += kDataOpen;
    html += scriptSafe(std::move(json));
  }
  html += "</script>\n<script>";
  html += scriptSafe(std::string(viewerBundle()));
  html += "</script>\n</body></html>\n";
  return html;
}

void writeReplayHtml(const std::filesystem::path& path, const OccupancyGrid& truth,
                     const Mask& coverable, std::span<const ReplayEpisode> episodes) {
  std::string title;
  for (const ReplayEpisode& e : episodes) title += (title.empty() ? "" : " vs ") + e.name;
  io::writeFileAtomically(path, replayHtml(replayData(truth, coverable, episodes), title));
}

nlohmann::ordered_json readReplayData(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open " + path.string());
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string html = buffer.str();
  std::size_t open = html.find(kDataOpen);
  const bool deflated = open == std::string::npos;
  if (deflated) open = html.find(kDeflatedOpen);
  const std::size_t begin =
      open == std::string::npos ? open : open + (deflated ? kDeflatedOpen : kDataOpen).size();
  const std::size_t end = open == std::string::npos ? open : html.find("</script>", begin);
  if (end == std::string::npos) {
    throw Error(path.string() + ": no replay data (expected a scout replay.html with a " +
                std::string(kDataOpen) + " element)");
  }
  try {
    const std::string text = html.substr(begin, end - begin);
    return nlohmann::ordered_json::parse(deflated ? inflateText(unbase64(text), path.string())
                                                  : text);
  } catch (const nlohmann::json::exception& e) {
    throw Error(path.string() + ": the replay data is not JSON: " + e.what());
  }
}

}  // namespace scout::viewer
