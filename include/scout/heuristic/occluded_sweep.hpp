#pragma once
/// H1 with an occluded footprint or the laser, fast and exact: the cells a
/// path would see for the first time, as Footprint::forEachVisible and
/// predictScan define them (Bresenham lines of sight or the laser's beams,
/// known occupied cells block, the blocking cell itself is seen).
///
/// Why it is fast:
/// - Lines of sight form a tree over the footprint's offsets (the line to an
///   offset runs along the line to its parent, then crosses a few more cells),
///   so visibility from a cell is settled once per offset, and only for offsets
///   whose cell is unknown: known cells add nothing to H1.
/// - The unknown cells visible from a cell are kept as a bitset over the
///   footprint's box, across decisions: blockers are only ever added, so the
///   set stays a superset of the visible unknown cells (intersected with the
///   mask when used). An occupied cell discovered within the box (blocks of
///   8 x 8 cells record when and where) hides exactly the offsets whose line
///   of sight crosses it (listed once per box cell), which leave the set, so a
///   set is computed once per cache. For the laser, the set is recomputed when one is
///   discovered that the set holds: one it does not hold was reached by no
///   beam, so its being occupied cuts none.
/// - A path's cells are the union of those bitsets, taken word by word, and
///   read out in increasing cell order.
/// - The laser's scan also depends on the heading (the step's direction), so
///   its sets are kept per cell and heading. Without range noise its beams
///   form a tree per heading as well (beams share their first cells: at range
///   25, 360 beams cross about 9000 cells, the tree has far fewer nodes), cut
///   where the beams pass the range; with noise every beam has its own range,
///   so they are cast one by one (Footprint::forEachVisible).
/// - The beam tree is walked in depth-first preorder, so a cast skips the
///   whole subtree of a node that blocks or lies off the grid in one jump, and
///   also a subtree that cannot reach an unknown cell: one entered from an
///   explored cell whose bounding box holds no boundary cell (an unknown cell
///   next to an explored free one), counted in O(1) from prefix sums kept per
///   update(). On a 640 x 480 DungeonMap with a range-80 laser this halves
///   the nodes a cast visits.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "scout/grid/grid.hpp"
#include "scout/world/belief.hpp"
#include "scout/world/sensor.hpp"

namespace scout {

class OccludedSweep {
 public:
  /// Throws ParameterError when the footprint casts no rays (neither occluded
  /// nor a laser).
  explicit OccludedSweep(const Footprint& footprint);

  /// Brings the cache up to date with `belief`; call before the sweeps of a
  /// decision. A belief with another identity, size, or a shorter explored log
  /// than last time starts the cache over.
  void update(const Belief& belief);

  /// Appends the unknown cells seen from `path` (every step of it, the agent
  /// at `agent` before the first, which sets the first step's heading) to
  /// `newly`, in increasing index order. When `last_only` is given, it gets
  /// those not seen from any step before the last (in increasing order).
  void sweep(const Belief& belief, Cell agent, std::span<const Cell> path,
             std::vector<std::uint32_t>& newly, std::vector<std::uint32_t>* last_only = nullptr);

  /// Visibility computations since construction (cache misses); for benchmarks.
  [[nodiscard]] std::size_t computations() const noexcept { return computations_; }

 private:
  /// A cell's set: the rows row0 .. row0 + rows of its box, and in each the
  /// words word0 .. word0 + row_words, that hold bits (none: rows = 0).
  struct CachedSet {
    std::uint64_t* words = nullptr;  ///< rows x row_words, in a chunk that never moves
    std::uint32_t version = 0;       ///< the update() it was computed at
    std::uint16_t row0 = 0, rows = 0, word0 = 0, row_words = 0;
  };
  struct SetView {
    const std::uint64_t* words;
    int row0, rows, word0, row_words;
  };
  [[nodiscard]] static SetView view(const CachedSet& s) noexcept {
    return {s.words, s.row0, s.rows, s.word0, s.row_words};
  }
  /// The word of `set` holding offset o, with `bit` its bit; null when the
  /// set keeps no word there (the bit is clear).
  [[nodiscard]] std::uint64_t* setWord(const CachedSet& set, Cell o,
                                       std::uint64_t& bit) const noexcept {
    const int r = o.y + reach_ - set.row0;
    const int b = o.x + reach_;
    const int k = (b >> 6) - set.word0;
    if (r < 0 || r >= set.rows || k < 0 || k >= set.row_words) return nullptr;
    bit = std::uint64_t{1} << (b & 63);
    return set.words + static_cast<std::size_t>(r) * set.row_words + static_cast<std::size_t>(k);
  }
  static constexpr int kBlock = 8;  ///< side of the blocks that record discoveries [cells]

  void buildRayTree();
  /// The word of a box bitset holding offset o (relative to the box's centre
  /// cell), with `bit` set to o's bit in it.
  [[nodiscard]] std::size_t boxWord(Cell o, std::uint64_t& bit) const noexcept {
    const int b = o.x + reach_;
    bit = std::uint64_t{1} << (b & 63);
    return static_cast<std::size_t>(o.y + reach_) * row_words_ + static_cast<std::size_t>(b >> 6);
  }
  void prepareWidth(int width);
  /// The bitset of unknown cells visible from `at` (rows_ x row_words_ words),
  /// heading along `heading` (the laser only).
  SetView visibleFrom(const Belief& belief, Cell at, Cell heading);
  /// Computes the set into `bits` (the whole box, zero on entry).
  void computeSet(const Belief& belief, Cell at, Cell heading, std::size_t slot,
                  std::uint64_t* bits);
  /// Moves scratch_'s set into `set`'s own words, leaving scratch_ zero.
  void store(CachedSet& set);
  std::vector<std::uint64_t> scratch_;  ///< one box, all zero between computations
  /// The same, computed by casting the laser's beams into `bits`.
  void castLaser(const Belief& belief, Cell at, Cell heading, std::uint64_t* bits) const;
  /// The same through the beam tree of heading slot `slot` (no range noise).
  void castBeamTree(const Belief& belief, Cell at, std::size_t slot, std::uint64_t* bits);
  void buildBeamTrees();
  /// Brings the set forward to the current update() when it can: for lines
  /// of sight always, taking out the offsets that obstacles discovered since
  /// hide; for the laser when no such obstacle is in the set (see the file
  /// comment). Returns false when the set must be computed again.
  [[nodiscard]] bool current(CachedSet& set, Cell at);
  void resetCache(const Belief& belief);

  Footprint footprint_;
  bool laser_ = false;
  int reach_ = 0;      ///< footprint's half side [cells]
  int rows_ = 0;       ///< 2 reach + 1
  int row_words_ = 0;  ///< 64-bit words per box row
  // The line-of-sight tree (see the file comment), its nodes numbered parents
  // first: node_of_[i] is footprint offset i's node. Node t's parent node
  // (-1: none) is the cell parent_cell_[t], and its line crosses
  // ray_cells_[ray_begin_[t] .. ray_begin_[t + 1]) after the parent; as index
  // offsets (parent_index_, ray_index_) for a grid width_ wide.
  std::vector<std::uint32_t> node_of_;
  std::vector<std::int32_t> ray_parent_;
  std::vector<Cell> parent_cell_;
  std::vector<Cell> ray_cells_;
  std::vector<std::uint32_t> ray_begin_;
  std::vector<std::ptrdiff_t> parent_index_;
  std::vector<std::ptrdiff_t> ray_index_;
  int width_ = -1;
  // The laser's beam trees (no noise), one per heading slot, nodes in
  // depth-first preorder: the cell, the parent node (-1: the agent's cell).
  /// What a cast reads of a node, in one place: the cell as an index offset
  /// for a grid width_ wide, one past its subtree, its bit in the box bitset,
  /// whether to test the subtree's box, and its parent's index offset.
  struct CastNode {
    std::int32_t index = 0;
    std::uint32_t subtree_end = 0;
    std::uint32_t word = 0;
    std::uint8_t bit = 0;
    std::uint8_t prune = 0;
    std::int32_t parent_explored_at = 0;
  };
  struct BeamTree {
    std::vector<Cell> offset;
    std::vector<std::int32_t> parent;
    std::vector<std::uint32_t> subtree_end;  ///< one past the node's last descendant
    /// The box of the node's subtree's offsets: min x, min y, max x, max y.
    std::vector<std::array<std::int16_t, 4>> box;
    std::vector<std::uint8_t> prune_check;  ///< whether a cast tests the box at the node
    std::vector<CastNode> cast;             ///< for the grid width of prepareWidth()
    /// Tested node k's subtree as box words and masks:
    /// bulk_word/mask[bulk_begin[k] .. bulk_begin[k + 1]).
    std::vector<std::uint32_t> bulk_begin;
    std::vector<std::uint32_t> bulk_word;
    std::vector<std::uint64_t> bulk_mask;
  };
  static constexpr std::uint32_t kPruneNodes = 16;
  /// Boundary cells: unknown cells next to (8-neighbours of) an explored cell
  /// that is not occupied. A beam steps from cell to neighbouring cell, so the
  /// first unknown cell it enters from explored ones is a boundary cell.
  /// markBoundary brings the flags around newly explored cell i up to date;
  /// countPrefixes makes prefixes_, per corner of a (W + 1) x (H + 1) grid the
  /// counts of boundary cells and of unknown cells above and left of it, so
  /// that a box's counts take four reads.
  void markBoundary(const Belief& belief, std::uint32_t i);
  void countPrefixes(const Mask& mask);
  std::vector<std::uint8_t> boundary_;
  std::vector<std::uint32_t> prefixes_;
  std::size_t boundary_position_ = 0;  ///< explored log entries boundary_ has seen
  void toPreorder(BeamTree& tree) const;
  std::vector<BeamTree> beam_trees_;
  /// Cache slot and tree of each heading slot: its own, or east's when its
  /// beams are the same cells (identity with noise, where each beam's range
  /// depends on the heading).
  std::array<std::size_t, 9> slot_of_{0, 1, 2, 3, 5, 5, 6, 7, 8};
  // The footprint's rows: offsets row_first_[r] .. row_first_[r + 1] are
  // (row_dx_[r] + k, row_dy_[r]) for k = 0, 1, ...
  std::vector<int> row_dx_, row_dy_;
  std::vector<std::uint32_t> row_first_;
  // Lines of sight: offsets shadowed_[shadow_begin_[c] .. shadow_begin_[c + 1])
  // cross box cell c ((dy + reach) rows_ + dx + reach) before their own cell.
  std::vector<std::uint32_t> shadow_begin_;
  std::vector<std::uint32_t> shadowed_;
  // While one cell's set is computed: its box's unknown offsets, and the
  // nodes' visibility (near the border, only nodes stamped ray_generation_).
  std::vector<std::uint32_t> unknown_;
  std::vector<std::uint8_t> ray_visible_;
  std::vector<std::uint32_t> ray_stamp_;
  std::vector<std::uint32_t> ray_stack_;
  std::uint32_t ray_generation_ = 0;
  // The cache: per heading slot ((dy + 1) * 3 + dx + 1 for the laser, 0
  // otherwise) and cell, index + 1 into sets_ (0: none; a slot's grid is
  // allocated when first used); the sets' words.
  std::vector<Grid<std::uint32_t>> set_of_;
  int map_width_ = -1, map_height_ = -1;
  std::vector<CachedSet> sets_;
  static constexpr std::size_t kChunkBytes = std::size_t{4} << 20;
  struct FreeChunk {
    void operator()(std::uint64_t* words) const noexcept { std::free(words); }
  };
  /// The sets' words, in chunks (about kChunkBytes each) that never move, so a
  /// new set does not copy the cached ones; allocateWords hands them out in
  /// order (a recomputed set gets new words: the old ones wait for the reset).
  std::vector<std::unique_ptr<std::uint64_t[], FreeChunk>> chunks_;
  std::vector<std::size_t> chunk_words_;  ///< each chunk's size [words]
  std::size_t chunk_ = 0;                 ///< the chunk handed out from
  std::size_t chunk_used_ = 0;            ///< its words handed out
  std::size_t words_used_ = 0;            ///< all words handed out since the reset
  std::uint64_t* allocateWords(std::size_t count);
  void allocateChunk(std::size_t words);
  std::vector<std::uint32_t>
      blocker_version_;  ///< per block: update() of its last discovered obstacle
  /// Per block: the obstacles discovered in it (cell index, update()), in order.
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> block_blockers_;
  int blocks_x_ = 0;
  std::uint32_t version_ = 0;
  std::uint64_t identity_ = 0;
  std::size_t log_position_ = 0;
  std::size_t computations_ = 0;
  // The union of a path's sets, on rows with one word of margin on each side.
  std::vector<std::uint64_t> union_;
  std::vector<std::uint64_t> last_;  ///< same rows: cells first seen from the last step
  int union_words_ = 0;              ///< words per union row
};

}  // namespace scout
