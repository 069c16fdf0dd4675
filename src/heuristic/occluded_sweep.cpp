#include "scout/heuristic/occluded_sweep.hpp"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <unordered_map>

#include "scout/core/error.hpp"

#if __has_include(<sys/mman.h>)
#include <sys/mman.h>
#endif

namespace scout {
namespace {

// The cache is dropped and rebuilt when its words pass this size [bytes].
constexpr std::size_t kCacheBytes = std::size_t{256} << 20;

std::vector<Cell> lineTo(Cell offset) {
  std::vector<Cell> crossed;
  Footprint::lineOfSight(Cell{0, 0}, offset, [&crossed](Cell c) {
    crossed.push_back(c);
    return false;
  });
  return crossed;
}

}  // namespace

OccludedSweep::OccludedSweep(const Footprint& footprint)
    : footprint_(footprint), laser_(footprint.model().shape == SensorShape::Laser) {
  if (!footprint_.model().castsRays()) {
    throw ParameterError("sensor occlusion", "false", "true (or the laser) for the occluded sweep");
  }
  for (const Cell o : footprint_.offsets())
    reach_ = std::max({reach_, std::abs(o.x), std::abs(o.y)});
  rows_ = 2 * reach_ + 1;
  row_words_ = (rows_ + 63) / 64;
  if (!laser_) {
    buildRayTree();
  } else if (footprint_.model().laser.range_noise == 0) {
    buildBeamTrees();
  }
}

void OccludedSweep::buildBeamTrees() {
  beam_trees_.resize(9);
  const auto side = static_cast<std::int64_t>(rows_);
  const double range = footprint_.model().laser.range;
  std::unordered_map<std::int64_t, std::int32_t> child;  // (parent, offset) -> node
  // Each heading's beams as cell sequences up to the range, sorted: headings
  // with the same ones see the same cells (360 degrees, beams a multiple of 8).
  std::vector<std::vector<std::vector<Cell>>> beam_cells(9);
  for (int hy = -1; hy <= 1; ++hy) {
    for (int hx = -1; hx <= 1; ++hx) {
      if (hx == 0 && hy == 0) continue;
      const auto h = static_cast<std::size_t>((hy + 1) * 3 + hx + 1);
      BeamTree& tree = beam_trees_[h];
      const Footprint::Rays& rays = footprint_.laserRays(Cell{hx, hy});
      child.clear();
      for (std::size_t b = 0; b + 1 < rays.begin.size(); ++b) {
        std::int32_t node = -1;
        std::vector<Cell>& cells = beam_cells[h].emplace_back();
        for (std::uint32_t i = rays.begin[b]; i < rays.begin[b + 1]; ++i) {
          const Footprint::RayCell& rc = rays.cells[i];
          // Entry distances grow along a beam: the rest of it is out of range
          // too, and a node no beam enters within range is never seen.
          if (rc.distance > range) break;
          cells.push_back(rc.offset);
          const std::int64_t key = (static_cast<std::int64_t>(node) + 1) * side * side +
                                   static_cast<std::int64_t>(rc.offset.y + reach_) * side +
                                   (rc.offset.x + reach_);
          const auto [it, fresh] =
              child.try_emplace(key, static_cast<std::int32_t>(tree.offset.size()));
          if (fresh) {
            tree.offset.push_back(rc.offset);
            tree.parent.push_back(node);
          }
          node = it->second;
        }
      }
      std::sort(beam_cells[h].begin(), beam_cells[h].end(),
                [](const std::vector<Cell>& a, const std::vector<Cell>& b) {
                  return std::lexicographical_compare(
                      a.begin(), a.end(), b.begin(), b.end(),
                      [](Cell p, Cell q) { return p.y != q.y ? p.y < q.y : p.x < q.x; });
                });
    }
  }
  // The initial heading (east, slot 5) for {0, 0}; others share east's slot
  // when their beams are the same.
  for (std::size_t h = 0; h < 9; ++h) {
    slot_of_[h] = h == 4 || beam_cells[h] == beam_cells[5] ? 5 : h;
  }
  for (std::size_t h = 0; h < 9; ++h) {
    if (h == 4) continue;
    if (slot_of_[h] == h) {
      toPreorder(beam_trees_[h]);
    } else {
      beam_trees_[h] = BeamTree{};  // never cast: its heading uses east's
    }
  }
}

// Renumbers the nodes in depth-first preorder and records each node's subtree
// end, so that a cast skips the whole subtree of a node that no beam gets past
// (blocked, beyond the range, or off the grid) in one jump.
void OccludedSweep::toPreorder(BeamTree& tree) const {
  const std::size_t nodes = tree.offset.size();
  std::vector<std::vector<std::int32_t>> children(nodes);
  std::vector<std::int32_t> roots;
  for (std::size_t i = 0; i < nodes; ++i) {
    const std::int32_t parent = tree.parent[i];
    (parent < 0 ? roots : children[static_cast<std::size_t>(parent)])
        .push_back(static_cast<std::int32_t>(i));
  }
  std::vector<std::int32_t> order;  // old index of each new node
  order.reserve(nodes);
  std::vector<std::int32_t> stack(roots.rbegin(), roots.rend());
  while (!stack.empty()) {
    const std::int32_t v = stack.back();
    stack.pop_back();
    order.push_back(v);
    const auto& kids = children[static_cast<std::size_t>(v)];
    stack.insert(stack.end(), kids.rbegin(), kids.rend());
  }
  std::vector<std::int32_t> new_of(nodes);
  for (std::size_t k = 0; k < nodes; ++k)
    new_of[static_cast<std::size_t>(order[k])] = static_cast<std::int32_t>(k);
  BeamTree out;
  out.offset.resize(nodes);
  out.parent.resize(nodes);
  for (std::size_t k = 0; k < nodes; ++k) {
    const auto old = static_cast<std::size_t>(order[k]);
    out.offset[k] = tree.offset[old];
    out.parent[k] = tree.parent[old] < 0 ? -1 : new_of[static_cast<std::size_t>(tree.parent[old])];
  }
  // A subtree is contiguous in preorder, so it ends one past its last
  // descendant: children come after their parent, hence bottom-up.
  out.subtree_end.resize(nodes);
  for (std::size_t k = 0; k < nodes; ++k) out.subtree_end[k] = static_cast<std::uint32_t>(k + 1);
  for (std::size_t k = nodes; k-- > 0;) {
    const std::int32_t parent = out.parent[k];
    if (parent >= 0) {
      auto& e = out.subtree_end[static_cast<std::size_t>(parent)];
      e = std::max(e, out.subtree_end[k]);
    }
  }
  out.box.resize(nodes);
  for (std::size_t k = 0; k < nodes; ++k) {
    const auto x = static_cast<std::int16_t>(out.offset[k].x);
    const auto y = static_cast<std::int16_t>(out.offset[k].y);
    out.box[k] = {x, y, x, y};
  }
  for (std::size_t k = nodes; k-- > 0;) {
    const std::int32_t parent = out.parent[k];
    if (parent < 0) continue;
    auto& b = out.box[static_cast<std::size_t>(parent)];
    const auto& c = out.box[k];
    b = {std::min(b[0], c[0]), std::min(b[1], c[1]), std::max(b[2], c[2]), std::max(b[3], c[3])};
  }
  // Where the box test pays: at a subtree of kPruneNodes nodes or more that
  // starts a branch, and every kPruneNodes nodes down a chain (most nodes lie
  // on single beams, whose boxes shrink slowly).
  out.prune_check.assign(nodes, 0);
  std::vector<std::uint32_t> depth(nodes, 0), child_count(nodes, 0);
  for (std::size_t k = 0; k < nodes; ++k) {
    const std::int32_t parent = out.parent[k];
    if (parent >= 0) {
      depth[k] = depth[static_cast<std::size_t>(parent)] + 1;
      ++child_count[static_cast<std::size_t>(parent)];
    }
  }
  // The boundary test needs beams that step from a cell to a neighbour.
  bool neighbours = true;
  for (std::size_t k = 0; k < nodes; ++k) {
    const std::int32_t parent = out.parent[k];
    const Cell from = parent < 0 ? Cell{0, 0} : out.offset[static_cast<std::size_t>(parent)];
    neighbours = neighbours && std::abs(out.offset[k].x - from.x) <= 1 &&
                 std::abs(out.offset[k].y - from.y) <= 1;
  }
  for (std::size_t k = 0; k < nodes && neighbours; ++k) {
    const std::int32_t parent = out.parent[k];
    const bool branch = parent < 0 || child_count[static_cast<std::size_t>(parent)] > 1;
    out.prune_check[k] =
        out.subtree_end[k] - k >= kPruneNodes && (branch || depth[k] % kPruneNodes == 0) ? 1 : 0;
  }
  // Each tested node's subtree as box words, merged (a cast that finds the
  // subtree's box all unknown marks them at once).
  out.bulk_begin.assign(nodes + 1, 0);
  std::vector<std::pair<std::uint32_t, std::uint64_t>> words;
  for (std::size_t k = 0; k < nodes; ++k) {
    out.bulk_begin[k] = static_cast<std::uint32_t>(out.bulk_word.size());
    if (out.prune_check[k] == 0) continue;
    words.clear();
    for (std::size_t d = k; d < out.subtree_end[k]; ++d) {
      std::uint64_t bit = 0;
      words.emplace_back(static_cast<std::uint32_t>(boxWord(out.offset[d], bit)), bit);
    }
    std::sort(words.begin(), words.end());
    for (std::size_t a = 0; a < words.size();) {
      std::uint64_t mask = 0;
      std::size_t b = a;
      for (; b < words.size() && words[b].first == words[a].first; ++b) mask |= words[b].second;
      out.bulk_word.push_back(words[a].first);
      out.bulk_mask.push_back(mask);
      a = b;
    }
  }
  out.bulk_begin[nodes] = static_cast<std::uint32_t>(out.bulk_word.size());
  tree = std::move(out);
}

void OccludedSweep::buildRayTree() {
  const std::vector<Cell>& offsets = footprint_.offsets();
  std::vector<std::int32_t> index_of(static_cast<std::size_t>(rows_) * rows_, -1);
  const auto slot = [this](Cell o) {
    return static_cast<std::size_t>(o.y + reach_) * rows_ + static_cast<std::size_t>(o.x + reach_);
  };
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    index_of[slot(offsets[i])] = static_cast<std::int32_t>(i);
  }
  // Nodes in order of line length, so that a parent comes before its children.
  std::vector<std::vector<Cell>> lines;
  for (const Cell o : offsets) lines.push_back(lineTo(o));
  std::vector<std::uint32_t> order(offsets.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
  std::stable_sort(order.begin(), order.end(), [&lines](std::uint32_t a, std::uint32_t b) {
    return lines[a].size() < lines[b].size();
  });
  node_of_.assign(offsets.size(), 0);
  for (std::size_t t = 0; t < order.size(); ++t) node_of_[order[t]] = static_cast<std::uint32_t>(t);
  ray_begin_.push_back(0);
  for (const std::uint32_t i : order) {
    const std::vector<Cell>& line = lines[i];
    // The longest prefix of the line that is itself the line to its last cell.
    std::size_t k = line.size();
    for (; k > 0; --k) {
      const std::vector<Cell>& prefix =
          lines[static_cast<std::size_t>(std::max(0, index_of[slot(line[k - 1])]))];
      if (index_of[slot(line[k - 1])] >= 0 && prefix.size() == k - 1 &&
          std::equal(prefix.begin(), prefix.end(), line.begin())) {
        break;
      }
    }
    const std::int32_t parent =
        k == 0 ? -1
               : static_cast<std::int32_t>(
                     node_of_[static_cast<std::size_t>(index_of[slot(line[k - 1])])]);
    ray_parent_.push_back(parent);
    parent_cell_.push_back(k == 0 ? Cell{0, 0} : line[k - 1]);
    ray_cells_.insert(ray_cells_.end(), line.begin() + static_cast<std::ptrdiff_t>(k), line.end());
    ray_begin_.push_back(static_cast<std::uint32_t>(ray_cells_.size()));
  }
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    if (i == 0 || offsets[i].y != offsets[i - 1].y || offsets[i].x != offsets[i - 1].x + 1) {
      row_dx_.push_back(offsets[i].x);
      row_dy_.push_back(offsets[i].y);
      row_first_.push_back(static_cast<std::uint32_t>(i));
    }
  }
  row_first_.push_back(static_cast<std::uint32_t>(offsets.size()));
  ray_visible_.assign(offsets.size(), 0);
  ray_stamp_.assign(offsets.size(), 0);
  // For every cell of the box, the offsets whose line crosses it (before the
  // offset's own cell): those an obstacle found there hides.
  std::vector<std::uint32_t> count(static_cast<std::size_t>(rows_) * rows_ + 1, 0);
  for (const std::vector<Cell>& line : lines) {
    for (const Cell c : line) ++count[slot(c) + 1];
  }
  for (std::size_t k = 1; k < count.size(); ++k) count[k] += count[k - 1];
  shadow_begin_ = count;
  shadowed_.assign(count.back(), 0);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    for (const Cell c : lines[i]) shadowed_[count[slot(c)]++] = static_cast<std::uint32_t>(i);
  }
}

std::uint64_t* OccludedSweep::allocateWords(std::size_t count) {
  if (chunk_ < chunks_.size() && chunk_used_ + count > chunk_words_[chunk_]) {
    ++chunk_;
    chunk_used_ = 0;
  }
  while (chunk_ < chunks_.size() && count > chunk_words_[chunk_]) ++chunk_;  // too small
  if (chunk_ >= chunks_.size()) {
    allocateChunk(std::max(count, kChunkBytes / sizeof(std::uint64_t)));
    chunk_ = chunks_.size() - 1;
    chunk_used_ = 0;
  }
  std::uint64_t* words = chunks_[chunk_].get() + chunk_used_;
  chunk_used_ += count;
  words_used_ += count;
  return words;
}

// Chunks of whole huge pages, asked for as such: a range-80 laser caches tens
// of megabytes of sets in an episode, and faulting them in 4 KiB pages cost a
// sixth of a decision (perf, 640 x 480 DungeonMap).
void OccludedSweep::allocateChunk(std::size_t words) {
  constexpr std::size_t kPage = std::size_t{2} << 20;
  const std::size_t bytes = (words * sizeof(std::uint64_t) + kPage - 1) / kPage * kPage;
  void* memory = std::aligned_alloc(kPage, bytes);
  if (memory == nullptr) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
  madvise(memory, bytes, MADV_HUGEPAGE);  // advice only: without it, small pages
#endif
  chunks_.emplace_back(static_cast<std::uint64_t*>(memory));
  chunk_words_.push_back(bytes / sizeof(std::uint64_t));
}

void OccludedSweep::prepareWidth(int width) {
  if (width_ == width) return;
  for (BeamTree& tree : beam_trees_) {
    tree.cast.resize(tree.offset.size());
    for (std::size_t i = 0; i < tree.offset.size(); ++i) {
      CastNode& node = tree.cast[i];
      node.index = tree.offset[i].y * width + tree.offset[i].x;
      node.subtree_end = tree.subtree_end[i];
      std::uint64_t bit = 0;
      node.word = static_cast<std::uint32_t>(boxWord(tree.offset[i], bit));
      node.bit = static_cast<std::uint8_t>(std::countr_zero(bit));
      node.prune = tree.prune_check[i];
      node.parent_explored_at =
          tree.parent[i] < 0 ? 0
                             : tree.offset[static_cast<std::size_t>(tree.parent[i])].y * width +
                                   tree.offset[static_cast<std::size_t>(tree.parent[i])].x;
    }
  }
  ray_index_.resize(ray_cells_.size());
  for (std::size_t i = 0; i < ray_cells_.size(); ++i) {
    ray_index_[i] = static_cast<std::ptrdiff_t>(ray_cells_[i].y) * width + ray_cells_[i].x;
  }
  parent_index_.resize(parent_cell_.size());
  for (std::size_t t = 0; t < parent_cell_.size(); ++t) {
    parent_index_[t] = static_cast<std::ptrdiff_t>(parent_cell_[t].y) * width + parent_cell_[t].x;
  }
  width_ = width;
}

void OccludedSweep::resetCache(const Belief& belief) {
  const Mask& mask = belief.mask();
  set_of_.assign(laser_ ? 9 : 1, Grid<std::uint32_t>());
  map_width_ = mask.width();
  map_height_ = mask.height();
  sets_.clear();
  // The chunks stay: their pages are already mapped (see allocateChunk).
  words_used_ = 0;
  chunk_ = 0;
  chunk_used_ = 0;
  blocks_x_ = (mask.width() + kBlock - 1) / kBlock;
  const int blocks_y = (mask.height() + kBlock - 1) / kBlock;
  blocker_version_.assign(static_cast<std::size_t>(blocks_x_) * blocks_y, 0);
  block_blockers_.assign(blocker_version_.size(), {});
  version_ = 1;
  identity_ = belief.identity();
  log_position_ = belief.exploredLog().size();
  boundary_position_ = log_position_;
  union_words_ = (mask.width() + 128) / 64 + row_words_ + 1;
  union_.assign(static_cast<std::size_t>(mask.height()) * union_words_, 0);
  if (!beam_trees_.empty()) {
    boundary_.assign(mask.size(), 0);
    for (const std::uint32_t i : belief.exploredLog()) markBoundary(belief, i);
    countPrefixes(mask);
  }
}

void OccludedSweep::markBoundary(const Belief& belief, std::uint32_t i) {
  const Mask& mask = belief.mask();
  const int w = mask.width();
  const int h = mask.height();
  boundary_[i] = 0;
  if (belief.map()[i] == CellState::Occupied) return;
  const int x = static_cast<int>(i % static_cast<std::uint32_t>(w));
  const int y = static_cast<int>(i / static_cast<std::uint32_t>(w));
  for (int ny = std::max(0, y - 1); ny <= std::min(h - 1, y + 1); ++ny) {
    for (int nx = std::max(0, x - 1); nx <= std::min(w - 1, x + 1); ++nx) {
      const std::size_t n = static_cast<std::size_t>(ny) * w + nx;
      if (mask[n] == 0) boundary_[n] = 1;
    }
  }
}

void OccludedSweep::countPrefixes(const Mask& mask) {
  const auto width = static_cast<std::size_t>(mask.width());
  const auto height = static_cast<std::size_t>(mask.height());
  const std::size_t stride = width + 1;
  // Interleaved per corner: [boundary, unknown], read together by a cast.
  prefixes_.resize(2 * stride * (height + 1));
  std::fill(prefixes_.begin(), prefixes_.begin() + static_cast<std::ptrdiff_t>(2 * stride), 0);
  for (std::size_t y = 0; y < height; ++y) {
    const std::uint32_t* above = prefixes_.data() + 2 * y * stride;
    std::uint32_t* row = prefixes_.data() + 2 * (y + 1) * stride;
    const std::uint8_t* flags = boundary_.data() + y * width;
    const std::uint8_t* explored = mask.data() + y * width;
    std::uint32_t boundary_run = 0;
    std::uint32_t unknown_run = 0;
    row[0] = row[1] = 0;
    for (std::size_t x = 0; x < width; ++x) {
      boundary_run += flags[x];
      unknown_run += explored[x] == 0 ? 1 : 0;
      row[2 * (x + 1)] = above[2 * (x + 1)] + boundary_run;
      row[2 * (x + 1) + 1] = above[2 * (x + 1) + 1] + unknown_run;
    }
  }
}

void OccludedSweep::update(const Belief& belief) {
  const Mask& mask = belief.mask();
  const auto& log = belief.exploredLog();
  if (map_width_ != mask.width() || map_height_ != mask.height() ||
      belief.identity() != identity_ || log.size() < log_position_ ||
      version_ == std::numeric_limits<std::uint32_t>::max() ||
      words_used_ * sizeof(std::uint64_t) > kCacheBytes) {
    resetCache(belief);
    return;
  }
  ++version_;
  const Grid<CellState>& known = belief.map();
  const auto w = static_cast<std::uint32_t>(mask.width());
  for (; log_position_ < log.size(); ++log_position_) {
    const std::uint32_t i = log[log_position_];
    if (known[i] != CellState::Occupied) continue;
    const auto x = static_cast<int>(i % w);
    const auto y = static_cast<int>(i / w);
    const std::size_t block = static_cast<std::size_t>(y / kBlock) * blocks_x_ + x / kBlock;
    blocker_version_[block] = version_;
    block_blockers_[block].emplace_back(i, version_);
  }
  if (!beam_trees_.empty() && boundary_position_ < log.size()) {
    // The final mask decides, so the order of the log does not matter.
    for (; boundary_position_ < log.size(); ++boundary_position_) {
      markBoundary(belief, log[boundary_position_]);
    }
    countPrefixes(mask);
  }
}

bool OccludedSweep::current(CachedSet& set, Cell at) {
  const int bx0 = std::max(0, at.x - reach_) / kBlock;
  const int by0 = std::max(0, at.y - reach_) / kBlock;
  const int bx1 = std::min(map_width_ - 1, at.x + reach_) / kBlock;
  const int by1 = std::min(map_height_ - 1, at.y + reach_) / kBlock;
  const auto w = static_cast<std::uint32_t>(map_width_);
  const std::vector<Cell>& offsets = footprint_.offsets();
  for (int by = by0; by <= by1; ++by) {
    const std::size_t row = static_cast<std::size_t>(by) * blocks_x_;
    for (int bx = bx0; bx <= bx1; ++bx) {
      if (blocker_version_[row + bx] <= set.version) continue;
      const auto& found = block_blockers_[row + bx];
      for (auto it = found.rbegin(); it != found.rend() && it->second > set.version; ++it) {
        const int dx = static_cast<int>(it->first % w) - at.x;
        const int dy = static_cast<int>(it->first / w) - at.y;
        if (std::abs(dx) > reach_ || std::abs(dy) > reach_) continue;
        std::uint64_t bit = 0;
        if (laser_) {
          const std::uint64_t* word = setWord(set, {dx, dy}, bit);
          if (word != nullptr && (*word & bit) != 0) return false;
          continue;
        }
        // Lines of sight: the obstacle hides exactly the offsets whose line
        // crosses it; they leave the set, and the rest of it stays exact.
        const std::size_t cell =
            static_cast<std::size_t>(dy + reach_) * rows_ + static_cast<std::size_t>(dx + reach_);
        for (std::uint32_t k = shadow_begin_[cell]; k < shadow_begin_[cell + 1]; ++k) {
          if (std::uint64_t* word = setWord(set, offsets[shadowed_[k]], bit)) *word &= ~bit;
        }
      }
    }
  }
  set.version = version_;
  return true;
}

void OccludedSweep::castLaser(const Belief& belief, Cell at, Cell heading,
                              std::uint64_t* bits) const {
  const Mask& mask = belief.mask();
  const Grid<CellState>& known = belief.map();
  footprint_.forEachVisible(
      mask.width(), mask.height(), at, heading,
      [&known](Cell c) { return known(c) == CellState::Occupied; },
      [&](Cell c) {
        std::uint64_t bit = 0;
        bits[boxWord(c - at, bit)] |= bit;
      },
      [&mask](Cell c) { return mask(c) != 0; });
}

// A node is seen when the beams through it enter its cell within the range,
// its parent is seen and does not block, and it is in the grid; that is the
// union of the beams Footprint::forEachVisible casts one by one.
void OccludedSweep::castBeamTree(const Belief& belief, Cell at, std::size_t slot,
                                 std::uint64_t* bits) {
  const Mask& mask = belief.mask();
  const int w = mask.width();
  const int h = mask.height();
  prepareWidth(w);
  const std::uint8_t* explored = mask.data() + mask.index(at);
  const CellState* known = belief.map().data() + mask.index(at);
  const auto mark = [&](Cell o) {
    std::uint64_t bit = 0;
    bits[boxWord(o, bit)] |= bit;
  };
  for (int dy = -1; dy <= 1; ++dy) {  // the contact ring
    for (int dx = -1; dx <= 1; ++dx) {
      const Cell c = at + Cell{dx, dy};
      if (c.x >= 0 && c.y >= 0 && c.x < w && c.y < h && mask(c) == 0) mark({dx, dy});
    }
  }
  const BeamTree& tree = beam_trees_[slot];
  const auto nodes = static_cast<std::uint32_t>(tree.cast.size());
  const CastNode* node = tree.cast.data();
  const bool inside = at.x >= reach_ && at.y >= reach_ && at.x + reach_ < w && at.y + reach_ < h;
  const auto stride = static_cast<std::size_t>(w) + 1;
  const std::uint32_t* prefix = prefixes_.data();
  const std::uint32_t* bulk_begin = tree.bulk_begin.data();
  const std::uint32_t* bulk_word = tree.bulk_word.data();
  const std::uint64_t* bulk_mask = tree.bulk_mask.data();
  // Preorder: a node is reached only when every ancestor was seen and does not
  // block; one that is not seen (off the grid), or blocks, takes its subtree
  // with it. So does a subtree entered from an explored cell whose box holds
  // no boundary cell (see boundary_): its beams never leave the explored
  // cells, so it would mark nothing (tested where prune says it pays).
  for (std::uint32_t i = 0; i < nodes;) {
    const CastNode& n = node[i];
    if (n.prune != 0) {
      const auto& b = tree.box[i];
      const int bx0 = at.x + b[0], by0 = at.y + b[1], bx1 = at.x + b[2] + 1, by1 = at.y + b[3] + 1;
      const auto x0 = static_cast<std::size_t>(std::max(0, bx0));
      const auto y0 = static_cast<std::size_t>(std::max(0, by0));
      const auto x1 = static_cast<std::size_t>(std::min(w, bx1));
      const auto y1 = static_cast<std::size_t>(std::min(h, by1));
      if (x0 >= x1 || y0 >= y1) {  // all off the grid
        i = n.subtree_end;
        continue;
      }
      const std::uint32_t* c00 = prefix + 2 * (y0 * stride + x0);
      const std::uint32_t* c01 = prefix + 2 * (y0 * stride + x1);
      const std::uint32_t* c10 = prefix + 2 * (y1 * stride + x0);
      const std::uint32_t* c11 = prefix + 2 * (y1 * stride + x1);
      if (explored[n.parent_explored_at] != 0 && c11[0] + c00[0] == c01[0] + c10[0]) {
        i = n.subtree_end;  // no boundary cell: the beams stay on explored cells
        continue;
      }
      // A box on the grid and all unknown: no cell blocks, every one is seen.
      if (x0 == static_cast<std::size_t>(bx0) && y0 == static_cast<std::size_t>(by0) &&
          x1 == static_cast<std::size_t>(bx1) && y1 == static_cast<std::size_t>(by1) &&
          c11[1] + c00[1] - c01[1] - c10[1] == (x1 - x0) * (y1 - y0)) {
        for (std::uint32_t k = bulk_begin[i]; k < bulk_begin[i + 1]; ++k) {
          bits[bulk_word[k]] |= bulk_mask[k];
        }
        i = n.subtree_end;
        continue;
      }
    }
    if (!inside) {
      const Cell c = at + tree.offset[i];
      if (c.x < 0 || c.y < 0 || c.x >= w || c.y >= h) {
        i = n.subtree_end;
        continue;
      }
    }
    if (explored[n.index] == 0) bits[n.word] |= std::uint64_t{1} << n.bit;
    i = known[n.index] == CellState::Occupied ? n.subtree_end : i + 1;
  }
}

OccludedSweep::SetView OccludedSweep::visibleFrom(const Belief& belief, Cell at, Cell heading) {
  const Mask& mask = belief.mask();
  const std::size_t here = mask.index(at);
  const std::size_t slot =
      laser_ ? slot_of_[static_cast<std::size_t>((heading.y + 1) * 3 + heading.x + 1)] : 0;
  Grid<std::uint32_t>& sets = set_of_[slot];
  if (sets.width() != mask.width() || sets.height() != mask.height()) {
    sets = Grid<std::uint32_t>(mask.width(), mask.height(), 0);
  }
  std::uint32_t& entry = sets[here];
  if (entry != 0 && current(sets_[entry - 1], at)) return view(sets_[entry - 1]);
  ++computations_;
  if (entry == 0) {
    sets_.emplace_back();
    entry = static_cast<std::uint32_t>(sets_.size());
  }
  const std::size_t set_words = static_cast<std::size_t>(rows_) * row_words_;
  if (scratch_.size() != set_words) scratch_.assign(set_words, 0);
  computeSet(belief, at, heading, slot, scratch_.data());
  CachedSet& set = sets_[entry - 1];
  store(set);
  set.version = version_;
  return view(set);
}

// Keeps only the rows and words of the box that hold bits (a cell in a room
// sees far less than the range's square), and clears the scratch box.
void OccludedSweep::store(CachedSet& set) {
  std::uint64_t* bits = scratch_.data();
  const auto row_words = static_cast<std::size_t>(row_words_);
  int r0 = rows_, r1 = -1, k0 = row_words_, k1 = -1;
  for (int r = 0; r < rows_; ++r) {
    const std::uint64_t* row = bits + static_cast<std::size_t>(r) * row_words;
    for (int k = 0; k < row_words_; ++k) {
      if (row[k] == 0) continue;
      r0 = std::min(r0, r);
      r1 = r;
      k0 = std::min(k0, k);
      k1 = std::max(k1, k);
    }
  }
  set = CachedSet{};
  if (r1 < 0) return;  // sees no unknown cell
  set.row0 = static_cast<std::uint16_t>(r0);
  set.rows = static_cast<std::uint16_t>(r1 - r0 + 1);
  set.word0 = static_cast<std::uint16_t>(k0);
  set.row_words = static_cast<std::uint16_t>(k1 - k0 + 1);
  set.words = allocateWords(static_cast<std::size_t>(set.rows) * set.row_words);
  for (int r = r0; r <= r1; ++r) {
    std::uint64_t* row = bits + static_cast<std::size_t>(r) * row_words;
    std::copy(row + k0, row + k1 + 1, set.words + static_cast<std::size_t>(r - r0) * set.row_words);
    std::fill(row + k0, row + k1 + 1, std::uint64_t{0});
  }
}

void OccludedSweep::computeSet(const Belief& belief, Cell at, Cell heading, std::size_t slot,
                               std::uint64_t* bits) {
  const Mask& mask = belief.mask();
  const std::size_t here = mask.index(at);
  if (laser_) {
    if (beam_trees_.empty()) {
      castLaser(belief, at, heading, bits);
    } else {
      castBeamTree(belief, at, slot, bits);
    }
    return;
  }

  const int w = mask.width();
  const int h = mask.height();
  prepareWidth(w);
  // The unknown cells of the box (found a row at a time by memchr): known ones
  // add nothing to H1 and need no line of sight.
  unknown_.clear();
  const std::uint8_t* explored = mask.data();
  for (std::size_t r = 0; r + 1 < row_first_.size(); ++r) {
    const int y = at.y + row_dy_[r];
    if (y < 0 || y >= h) continue;
    const int row_begin = at.x + row_dx_[r];
    const int length = static_cast<int>(row_first_[r + 1] - row_first_[r]);
    const int x0 = std::max(0, row_begin);
    const int x1 = std::min(w, row_begin + length);
    const std::uint8_t* row = explored + static_cast<std::size_t>(y) * w;
    const std::uint8_t* p = row + x0;
    const std::uint8_t* end = row + std::max(x0, x1);
    while (p < end) {
      const void* found = std::memchr(p, 0, static_cast<std::size_t>(end - p));
      if (found == nullptr) break;
      p = static_cast<const std::uint8_t*>(found);
      unknown_.push_back(row_first_[r] + static_cast<std::uint32_t>(p - row - row_begin));
      ++p;
    }
  }
  if (unknown_.empty()) return;
  const CellState* known = belief.map().data() + here;
  const std::int32_t* parent = ray_parent_.data();
  const std::ptrdiff_t* parent_index = parent_index_.data();
  const std::uint32_t* ray_begin = ray_begin_.data();
  const std::ptrdiff_t* ray_index = ray_index_.data();
  std::uint8_t* vis = ray_visible_.data();
  // Node t is visible when its parent is, the parent does not block, and
  // neither do the cells after it.
  const auto settle = [&](std::size_t t) {
    bool clear =
        parent[t] < 0 || (vis[parent[t]] != 0 && known[parent_index[t]] != CellState::Occupied);
    for (std::uint32_t r = ray_begin[t]; clear && r < ray_begin[t + 1]; ++r) {
      clear = known[ray_index[r]] != CellState::Occupied;
    }
    vis[t] = clear ? 1 : 0;
  };
  if (at.x >= reach_ && at.y >= reach_ && at.x + reach_ < w && at.y + reach_ < h) {
    // The whole box is in the grid: settle every node, parents first.
    for (std::size_t t = 0; t < ray_parent_.size(); ++t) settle(t);
  } else {
    // Near the border only the unknown cells' lines, which stay in the grid:
    // up each one's chain to a node already settled, then down.
    if (++ray_generation_ == 0) {
      std::fill(ray_stamp_.begin(), ray_stamp_.end(), 0);
      ray_generation_ = 1;
    }
    for (const std::uint32_t i : unknown_) {
      ray_stack_.clear();
      for (auto v = static_cast<std::int32_t>(node_of_[i]);
           v >= 0 && ray_stamp_[static_cast<std::size_t>(v)] != ray_generation_; v = parent[v]) {
        ray_stack_.push_back(static_cast<std::uint32_t>(v));
      }
      for (auto it = ray_stack_.rbegin(); it != ray_stack_.rend(); ++it) {
        settle(*it);
        ray_stamp_[*it] = ray_generation_;
      }
    }
  }
  const std::vector<Cell>& offsets = footprint_.offsets();
  for (const std::uint32_t i : unknown_) {
    if (vis[node_of_[i]] == 0) continue;
    std::uint64_t bit = 0;
    bits[boxWord(offsets[i], bit)] |= bit;
  }
}

void OccludedSweep::sweep(const Belief& belief, Cell agent, std::span<const Cell> path,
                          std::vector<std::uint32_t>& newly,
                          std::vector<std::uint32_t>* last_only) {
  if (path.empty()) return;
  const Mask& mask = belief.mask();
  const int w = mask.width();
  const int h = mask.height();
  const auto words = static_cast<std::size_t>(union_words_);
  int min_x = path[0].x, max_x = path[0].x, min_y = path[0].y, max_y = path[0].y;
  for (const Cell c : path) {
    min_x = std::min(min_x, c.x);
    max_x = std::max(max_x, c.x);
    min_y = std::min(min_y, c.y);
    max_y = std::max(max_y, c.y);
  }
  if (last_only != nullptr && last_.size() != union_.size()) last_.assign(union_.size(), 0);
  // Bit x + 64 of a union row is cell x: one word of margin on the left.
  for (std::size_t s = 0; s < path.size(); ++s) {
    const Cell at = path[s];
    // The heading at a step is the step's direction, as in the real scan.
    const SetView set = visibleFrom(belief, at, at - (s == 0 ? agent : path[s - 1]));
    const bool last = last_only != nullptr && s + 1 == path.size();
    for (int r = 0; r < set.rows; ++r) {
      const int y = at.y + set.row0 + r - reach_;
      if (y < 0 || y >= h) continue;
      std::uint64_t* row = union_.data() + static_cast<std::size_t>(y) * words;
      std::uint64_t* last_row = last ? last_.data() + static_cast<std::size_t>(y) * words : nullptr;
      const std::uint64_t* box_row = set.words + static_cast<std::size_t>(r) * set.row_words;
      for (int k = 0; k < set.row_words; ++k) {
        const std::uint64_t v = box_row[k];
        if (v == 0) continue;
        const int bit = at.x - reach_ + 64 + 64 * (set.word0 + k);
        const auto g = static_cast<std::size_t>(bit >> 6);
        const int shift = bit & 63;
        const std::uint64_t lo = v << shift;
        const std::uint64_t hi = shift == 0 ? 0 : v >> (64 - shift);
        if (last_row != nullptr) {
          last_row[g] |= lo & ~row[g];
          last_row[g + 1] |= hi & ~row[g + 1];
        }
        row[g] |= lo;
        row[g + 1] |= hi;
      }
    }
  }
  // Read out (and clear) the rows and words the path can have touched.
  const int y0 = std::max(0, min_y - reach_);
  const int y1 = std::min(h - 1, max_y + reach_);
  const auto g0 = static_cast<std::size_t>(std::max(0, min_x - reach_ + 64) >> 6);
  const auto g1 = std::min(words - 1, static_cast<std::size_t>((max_x + reach_ + 64) >> 6) + 1);
  const std::uint8_t* explored = mask.data();
  const auto readOut = [&](std::vector<std::uint64_t>& rows, std::vector<std::uint32_t>& out) {
    for (int y = y0; y <= y1; ++y) {
      std::uint64_t* row = rows.data() + static_cast<std::size_t>(y) * words;
      for (std::size_t g = g0; g <= g1; ++g) {
        std::uint64_t v = row[g];
        row[g] = 0;
        while (v != 0) {
          const int b = std::countr_zero(v);
          v &= v - 1;
          const int x = static_cast<int>(g) * 64 + b - 64;
          const std::size_t j = static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x);
          if (explored[j] == 0) out.push_back(static_cast<std::uint32_t>(j));
        }
      }
    }
  };
  readOut(union_, newly);
  if (last_only != nullptr) readOut(last_, *last_only);
}

}  // namespace scout
