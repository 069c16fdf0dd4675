#pragma once
/// replay.html: one or more episodes on one map, with every decision, as one
/// self-contained page (the data as JSON in a script element, the viewer script
/// beside it). docs/viewer.md describes the format and the viewer.
///
/// The data is compact: the truth and the coverable set C run-length coded,
/// the belief as the cells newly explored at each step (the explored cells'
/// states are the truth's), each decision's frontier as the cells added to and
/// removed from the previous one's, the trajectory and every path as one
/// character per step, candidate terms as comma-separated text at 9 significant
/// digits. Integer lists
/// are LEB128 varints in base64. The same episode gives the same bytes.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "scout/episode/episode.hpp"
#include "scout/viewer/decision_record.hpp"

namespace scout::viewer {

/// What a score column means beside the heuristic terms.
enum class ScoreMeaning : std::uint8_t {
  Heuristic,    ///< alpha*H1 - beta*H2 + gamma*H3 + delta*H4 (frontier planners)
  RolloutCost,  ///< score = -(simulated steps to the end) ("bound", "rollout")
  CostToGo,     ///< H3 = -(predicted cost-to-go) ("learned")
};

/// One episode of a replay.
struct ReplayEpisode {
  std::string name;  ///< the pane's title, usually the planner
  ScoreMeaning meaning = ScoreMeaning::Heuristic;
  const EpisodeRecord& record;
  const std::vector<DecisionRecord>& decisions;
  /// Explored cells (row-major indices) in the order explored (Belief::exploredLog).
  const std::vector<std::uint32_t>& explored_log;
  /// Explored cells after each step (explored[s] cells of explored_log are known at s).
  const std::vector<std::size_t>& explored;
  nlohmann::ordered_json summary;  ///< summary.json's content
};

/// The replay's data (validated: throws scout::Error naming what does not fit).
/// `coverable` is C (Grid of 0 / 1, the truth's size). All episodes share the map.
nlohmann::ordered_json replayData(const OccupancyGrid& truth, const Mask& coverable,
                                  std::span<const ReplayEpisode> episodes);

/// Replays whose JSON is larger than this [bytes] store it deflated (zlib, in
/// base64; the page inflates it with the browser's DecompressionStream): a
/// Levine episode's 46 MB page becomes 9 MB, which the browser reads faster.
inline constexpr std::size_t kDeflateAbove = std::size_t{1} << 20;

/// The page: `data` and the viewer script (viewerBundle()) in one HTML file;
/// the data deflated when its JSON exceeds `deflate_above` [bytes].
std::string replayHtml(const nlohmann::ordered_json& data, std::string_view title,
                       std::size_t deflate_above = kDeflateAbove);

/// Writes replayHtml(replayData(...)) to `path` atomically.
void writeReplayHtml(const std::filesystem::path& path, const OccupancyGrid& truth,
                     const Mask& coverable, std::span<const ReplayEpisode> episodes);

/// The JSON inside a replay.html, inflated if need be (for tools and tests);
/// throws scout::Error naming the file when it holds none or it is damaged.
nlohmann::ordered_json readReplayData(const std::filesystem::path& path);

/// The encodings (docs/viewer.md), public for tests and tools.
std::string encodeVarints(std::span<const std::uint64_t> values);
/// Throws scout::Error for text that is not base64 varints.
std::vector<std::uint64_t> decodeVarints(std::string_view text);
/// One character per step ('0'..'8' = (dy + 1) * 3 + (dx + 1)); a step that is
/// not to a neighbour is written "a<x>,<y>;".
std::string encodeMoves(Cell from, std::span<const Cell> path);
std::vector<Cell> decodeMoves(Cell from, std::string_view moves);

}  // namespace scout::viewer
