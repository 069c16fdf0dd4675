#include "scout/heuristic/evaluator.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "scout/core/error.hpp"
#include "scout/grid/motion.hpp"
#include "scout/search/astar.hpp"
#include "scout/search/passability.hpp"

namespace scout {

void HeuristicWeights::validate() const {
  requireInRange("alpha", alpha, 0.0, 1e6);
  requireInRange("beta", beta, 0.0, 1e6);
  requireInRange("gamma", gamma, 0.0, 1e6);
  requireInRange("delta", delta, 0.0, 1e6);
}

void EvaluatorParams::validate() const {
  weights.validate();
  if (static_cast<int>(filter_mask) > static_cast<int>(PocketFilterMask::TempWithoutPoint)) {
    throw ParameterError("filter_mask", std::to_string(static_cast<int>(filter_mask)),
                         "one of: current, temp, temp-without-point");
  }
  if (weights.delta > 0) filters.validate();
}

int bestCandidate(std::span<const Candidate> candidates) {
  int best = -1;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (!candidates[i].reachable) continue;
    if (best < 0 || candidates[i].score > candidates[static_cast<std::size_t>(best)].score) {
      best = static_cast<int>(i);
    }
  }
  return best;
}

namespace {

double score(const HeuristicWeights& w, const Candidate& c) {
  return w.alpha * c.h1 - w.beta * c.h2 + w.gamma * c.h3 + w.delta * c.h4;
}

// H3 for all candidates in one batch, then the scores.
void finishScores(const EvaluatorParams& params, FutureReturnModel* h3, const Belief& belief,
                  std::vector<Candidate>& out, std::vector<double>& buffer) {
  if (params.weights.gamma != 0 && h3 != nullptr && !out.empty()) {
    buffer.assign(out.size(), 0.0);
    h3->predict(belief, out, buffer);
    for (std::size_t i = 0; i < out.size(); ++i) out[i].h3 = buffer[i];
  }
  for (Candidate& c : out) c.score = score(params.weights, c);
}

// Side of the square that bounds the footprint [cells]: 2r + 1.
int footprintSide(const Footprint& footprint) {
  int reach = 0;
  for (const Cell o : footprint.offsets()) reach = std::max({reach, std::abs(o.x), std::abs(o.y)});
  return 2 * reach + 1;
}

std::array<bool, 3> filtersInUse(const EvaluatorParams& params, const Footprint& footprint) {
  if (params.weights.delta == 0) return {true, true, true};
  return activeFilters(params.filters, footprintSide(footprint));
}

void checkModel(const EvaluatorParams& params, const FutureReturnModel* h3) {
  if (params.weights.gamma != 0 && h3 == nullptr) {
    throw ParameterError("gamma", std::to_string(params.weights.gamma),
                         "0 when no H3 model is given");
  }
}

}  // namespace

CandidateEvaluator::CandidateEvaluator(const EvaluatorParams& params, const Footprint& footprint,
                                       FutureReturnModel* h3)
    : params_(params),
      footprint_(footprint),
      h3_(h3),
      search_(search::SearchOptions{params.connectivity}) {
  params_.validate();
  checkModel(params_, h3_);
  active_filters_ = filtersInUse(params_, footprint_);
  reach_ = footprintSide(footprint_) / 2;
  if (!footprint_.model().castsRays()) {
    const auto& offsets = footprint_.offsets();
    const auto inFootprint = [&offsets](Cell o) {
      return std::find(offsets.begin(), offsets.end(), o) != offsets.end();
    };
    square_edges_ = footprint_.model().shape == SensorShape::Square;
    leading_edge_.resize(9);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        auto& edge = leading_edge_[static_cast<std::size_t>((dy + 1) * 3 + dx + 1)];
        for (const Cell o : offsets) {
          if (!inFootprint(o + Cell{dx, dy})) edge.push_back(o);
        }
        const bool allowed = (dx != 0 || dy != 0) &&
                             (params_.connectivity == Connectivity::Eight || dx == 0 || dy == 0);
        if (allowed) max_step_gain_ = std::max(max_step_gain_, edge.size());
      }
    }
  } else {
    occluded_.emplace(footprint_);
  }
}

void CandidateEvaluator::updateExploredBits(const Belief& belief) {
  const auto& log = belief.exploredLog();
  const Mask& mask = belief.mask();
  const auto w = static_cast<std::size_t>(mask.width());
  const auto h = static_cast<std::size_t>(mask.height());
  row_words_ = (w + 63) / 64;
  const auto set = [&](std::uint32_t j) {
    const std::size_t y = j / w;
    const std::size_t x = j - y * w;
    const std::size_t t = x * h + y;
    explored_rows_[j >> 6] |= std::uint64_t{1} << (j & 63);
    explored_columns_[t >> 6] |= std::uint64_t{1} << (t & 63);
    explored_aligned_[y * row_words_ + (x >> 6)] |= std::uint64_t{1} << (x & 63);
  };
  if (belief.identity() != bits_identity_ || log.size() < bits_log_position_ ||
      explored_rows_.size() != seen_rows_.size() || explored_aligned_.size() != h * row_words_) {
    explored_rows_.assign(seen_rows_.size(), 0);
    explored_columns_.assign(seen_rows_.size(), 0);
    explored_aligned_.assign(h * row_words_, 0);
    for (std::size_t j = 0; j < mask.size(); ++j) {
      if (mask[j]) set(static_cast<std::uint32_t>(j));
    }
    bits_identity_ = belief.identity();
    bits_log_position_ = log.size();
    return;
  }
  for (; bits_log_position_ < log.size(); ++bits_log_position_) set(log[bits_log_position_]);
}

namespace {

// Marks in `seen` the bits [begin, end) that are in neither `explored` nor
// `seen`, calls on_new(bit) for each, low to high, and returns how many.
template <typename OnNew>
[[gnu::always_inline]] inline std::size_t markFresh(const std::uint64_t* explored,
                                                    std::uint64_t* seen, std::size_t begin,
                                                    std::size_t end, const OnNew& on_new) {
  std::size_t fresh = 0;
  while (begin < end) {
    const std::size_t word = begin >> 6;
    const auto shift = static_cast<unsigned>(begin & 63);
    const std::size_t n = std::min<std::size_t>(64 - shift, end - begin);
    const std::uint64_t range = (n == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1)
                                << shift;
    std::uint64_t bits = range & ~explored[word] & ~seen[word];
    if (bits != 0) {
      seen[word] |= bits;
      for (; bits != 0; bits &= bits - 1) {
        on_new(word * 64 + static_cast<std::size_t>(std::countr_zero(bits)));
        ++fresh;
      }
    }
    begin += n;
  }
  return fresh;
}

}  // namespace

// The square footprint's sweep with whole rows and columns of bits: the first
// step sees 2r + 1 row segments, a cardinal step one row or one column (its
// leading edge), a diagonal step one of each. Row segments are read from the
// row-major bits, columns from the column-major ones, and each new cell is set
// in both, so that either layout answers for every cell seen so far.
std::size_t CandidateEvaluator::sweepSquare(const std::vector<Cell>& path, Cell agent,
                                            std::uint32_t gen, bool mark_last, int x_begin,
                                            int x_end) {
  const int w = stamp_.width();
  const int h = stamp_.height();
  const auto uw = static_cast<std::size_t>(w);
  const auto uh = static_cast<std::size_t>(h);
  const int r = reach_;
  const bool stamps = params_.weights.delta != 0;
  std::uint32_t* stamp = stamp_.data();
  std::uint32_t* point_stamp = point_stamp_.data();
  bool last_step = false;
  const auto note = [&](std::size_t j) {
    if (stamps) stamp[j] = gen;
    if (last_step) point_stamp[j] = gen;
  };
  std::size_t fresh = 0;
  const auto row = [&](int y, int x0, int x1) {
    if (y < 0 || y >= h) return;
    x0 = std::max(x0, 0);
    x1 = std::min(x1, w - 1);
    if (x0 > x1) return;
    const std::size_t base = static_cast<std::size_t>(y) * uw;
    fresh +=
        markFresh(explored_rows_.data(), seen_rows_.data(), base + static_cast<std::size_t>(x0),
                  base + static_cast<std::size_t>(x1) + 1, [&](std::size_t j) {
                    const std::size_t t = (j - base) * uh + static_cast<std::size_t>(y);
                    seen_columns_[t >> 6] |= std::uint64_t{1} << (t & 63);
                    note(j);
                  });
  };
  const auto column = [&](int x, int y0, int y1) {
    if (x < 0 || x >= w) return;
    y0 = std::max(y0, 0);
    y1 = std::min(y1, h - 1);
    if (y0 > y1) return;
    const std::size_t base = static_cast<std::size_t>(x) * uh;
    fresh += markFresh(explored_columns_.data(), seen_columns_.data(),
                       base + static_cast<std::size_t>(y0), base + static_cast<std::size_t>(y1) + 1,
                       [&](std::size_t t) {
                         const std::size_t j = (t - base) * uw + static_cast<std::size_t>(x);
                         seen_rows_[j >> 6] |= std::uint64_t{1} << (j & 63);
                         note(j);
                       });
  };
  const std::size_t steps = path.size();
  for (std::size_t s = 0; s < steps; ++s) {
    const Cell step = path[s];
    last_step = mark_last && s + 1 == steps;
    if (s == 0 && !agent_square_explored_) {
      for (int y = step.y - r; y <= step.y + r; ++y) row(y, step.x - r, step.x + r);
      continue;
    }
    // With the agent's own square all explored, the first step too can see
    // only its leading edge.
    const Cell d = step - (s == 0 ? agent : path[s - 1]);
    if (d.y != 0) row(step.y + d.y * r, step.x - r, step.x + r);
    if (d.x != 0) column(step.x + d.x * r, step.y - r, step.y + r);
  }
  // The column-major words of the columns the path reached, cleared for the
  // next candidate (the row-major ones are cleared as they are read).
  const std::size_t word_begin = static_cast<std::size_t>(x_begin) * uh / 64;
  const std::size_t word_end = (static_cast<std::size_t>(x_end) * uh + 63) / 64;
  std::fill(seen_columns_.begin() + static_cast<std::ptrdiff_t>(word_begin),
            seen_columns_.begin() + static_cast<std::ptrdiff_t>(word_end), 0);
  return fresh;
}

// The square's sweep without H4 (no stamps to write), as a dilation: the
// cells the path's squares cover are, row by row, the union of the
// (2r + 1)-wide intervals around the path's cells on the rows within r. Each
// path cell ORs its interval into its own row, each row of the range ORs the
// 2r + 1 rows around it, and the words left after removing the explored cells
// are the new cells, already in index order. Rows are word aligned here
// (row_words_ words a row), unlike the row-major bits.
void CandidateEvaluator::sweepSquareDilated(const std::vector<Cell>& path,
                                            std::vector<std::uint32_t>& out) {
  const int w = stamp_.width();
  const int h = stamp_.height();
  const int r = reach_;
  const std::size_t words = row_words_;
  int y_min = path.front().y;
  int y_max = y_min;
  for (const Cell step : path) {
    y_min = std::min(y_min, step.y);
    y_max = std::max(y_max, step.y);
  }
  // Intervals of the path's rows y_min .. y_max.
  const auto path_rows = static_cast<std::size_t>(y_max - y_min + 1);
  intervals_.assign(path_rows * words, 0);
  for (const Cell step : path) {
    const int x0 = std::max(step.x - r, 0);
    const int x1 = std::min(step.x + r, w - 1);
    std::uint64_t* row = intervals_.data() + static_cast<std::size_t>(step.y - y_min) * words;
    for (int x = x0; x <= x1;) {
      const int word = x >> 6;
      const int last = std::min(x1, word * 64 + 63);
      const int n = last - x + 1;
      const std::uint64_t bits = (n == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1)
                                 << (x & 63);
      row[word] |= bits;
      x = last + 1;
    }
  }
  // Each row's new cells: the union of the intervals within r rows, less the
  // explored cells, listed low bit to high. (No popcount to size the list
  // first: without a popcount instruction in the target it is a library call.)
  out.clear();
  const int y_begin = std::max(y_min - r, 0);
  const int y_end = std::min(y_max + r, h - 1);
  const std::uint64_t* intervals = intervals_.data();
  for (int y = y_begin; y <= y_end; ++y) {
    const auto from = static_cast<std::size_t>(std::max(y - r, y_min) - y_min) * words;
    const auto to = static_cast<std::size_t>(std::min(y + r, y_max) - y_min) * words;
    const std::uint64_t* explored = explored_aligned_.data() + static_cast<std::size_t>(y) * words;
    const std::uint32_t row_base = static_cast<std::uint32_t>(y) * static_cast<std::uint32_t>(w);
    for (std::size_t word = 0; word < words; ++word) {
      std::uint64_t covered = 0;
      for (std::size_t q = from + word; q <= to + word; q += words) covered |= intervals[q];
      const std::uint32_t base = row_base + static_cast<std::uint32_t>(word * 64);
      for (std::uint64_t bits = covered & ~explored[word]; bits != 0; bits &= bits - 1) {
        out.push_back(base + static_cast<std::uint32_t>(std::countr_zero(bits)));
      }
    }
  }
}

// Stamps and lists, in index order, the cells the path explores for the first
// time, and with `mark_last` stamps in point_stamp_ those first seen from its
// last cell.
// Without rays the first step scans the whole footprint and later ones only
// the leading edge, since the rest was seen from the previous cell; with
// occlusion or the laser, OccludedSweep takes the union of the steps' cached
// visible sets.
void CandidateEvaluator::sweepPath(const Belief& belief, Cell agent, Candidate& c,
                                   std::uint32_t gen, bool mark_last) {
  if (occluded_) {
    last_only_.clear();
    occluded_->sweep(belief, agent, c.path, c.newly_explored, mark_last ? &last_only_ : nullptr);
    for (const std::uint32_t j : c.newly_explored) stamp_[j] = gen;
    for (const std::uint32_t j : last_only_) point_stamp_[j] = gen;
    return;
  }
  const Mask& mask = belief.mask();
  const int w = mask.width();
  const int h = mask.height();
  if (c.path.empty()) return;
  if (square_edges_ && !mark_last && params_.weights.delta == 0) {
    sweepSquareDilated(c.path, c.newly_explored);
    return;
  }
  // The rows and columns the footprint can reach along the path: a path moves
  // one row and one column at most per step, so each is one range.
  int x_begin = c.path.front().x;
  int x_end = x_begin;
  int y_begin = c.path.front().y;
  int y_end = y_begin;
  for (const Cell step : c.path) {
    x_begin = std::min(x_begin, step.x);
    x_end = std::max(x_end, step.x);
    y_begin = std::min(y_begin, step.y);
    y_end = std::max(y_end, step.y);
  }
  x_begin = std::max(x_begin - reach_, 0);
  x_end = std::min(x_end + reach_ + 1, w);
  y_begin = std::max(y_begin - reach_, 0);
  y_end = std::min(y_end + reach_ + 1, h);
  std::size_t count = 0;
  if (square_edges_) {
    count = sweepSquare(c.path, agent, gen, mark_last, x_begin, x_end);
  } else {
    count = sweepEdges(belief, agent, c.path, gen, mark_last);
  }
  // The cells in index order, read off the words of the rows the path reached
  // (set bits low to high), which are cleared on the way for the next
  // candidate. This replaced a per-row scan of stamps between each row's first
  // and last cell, which itself had replaced a std::sort of the list.
  c.newly_explored.resize(count);
  std::uint32_t* out = c.newly_explored.data();
  std::uint64_t* bits = seen_rows_.data();
  const std::size_t word_begin =
      static_cast<std::size_t>(y_begin) * static_cast<std::size_t>(w) / 64;
  const std::size_t word_end =
      (static_cast<std::size_t>(y_end) * static_cast<std::size_t>(w) + 63) / 64;
  std::size_t k = 0;
  for (std::size_t i = word_begin; i < word_end && k < count; ++i) {
    std::uint64_t word = bits[i];
    bits[i] = 0;
    while (word != 0) {
      out[k++] =
          static_cast<std::uint32_t>(i * 64 + static_cast<std::size_t>(std::countr_zero(word)));
      word &= word - 1;
    }
  }
}

// The leading-edge sweep cell by cell (any footprint without rays): marks the
// cells seen in seen_rows_ and returns how many.
std::size_t CandidateEvaluator::sweepEdges(const Belief& belief, Cell agent,
                                           const std::vector<Cell>& path, std::uint32_t gen,
                                           bool mark_last) {
  const Mask& mask = belief.mask();
  const int w = mask.width();
  const int h = mask.height();
  // The cells seen are marked in seen_rows_ (all clear between candidates);
  // the stamps are written only where H4 reads them.
  const bool stamps = params_.weights.delta != 0;
  const std::uint8_t* explored = mask.data();
  std::uint64_t* bits = seen_rows_.data();
  std::uint32_t* stamp = stamp_.data();
  std::uint32_t* point_stamp = point_stamp_.data();
  std::size_t count = 0;
  bool last_step = false;
  const auto visitIndex = [&](std::size_t j) {
    const std::uint64_t bit = std::uint64_t{1} << (j & 63);
    std::uint64_t& word = bits[j >> 6];
    if (explored[j] || (word & bit) != 0) return;
    word |= bit;
    ++count;
    if (stamps) stamp[j] = gen;
    if (last_step) point_stamp[j] = gen;
  };
  const auto never_blocked = [](Cell) { return false; };  // no rays here
  const auto visit = [&](Cell v) { visitIndex(mask.index(v)); };
  const std::size_t steps = path.size();
  for (std::size_t s = 0; s < steps; ++s) {
    const Cell step = path[s];
    last_step = mark_last && s + 1 == steps;
    const Cell d = step - (s == 0 ? agent : path[s - 1]);
    if (s == 0) {
      footprint_.forEachVisible(w, h, step, d, never_blocked, visit);
      continue;
    }
    const auto edge = static_cast<std::size_t>((d.y + 1) * 3 + d.x + 1);
    if (step.x >= reach_ && step.y >= reach_ && step.x + reach_ < w && step.y + reach_ < h) {
      // The whole footprint lies inside: the edge as index offsets, no bounds.
      const std::size_t centre = mask.index(step);
      for (const std::ptrdiff_t o : leading_edge_index_[edge]) {
        visitIndex(static_cast<std::size_t>(static_cast<std::ptrdiff_t>(centre) + o));
      }
      continue;
    }
    for (const Cell o : leading_edge_[edge]) {
      const Cell v = step + o;
      if (v.x >= 0 && v.y >= 0 && v.x < w && v.y < h) visit(v);
    }
  }
  return count;
}

void CandidateEvaluator::prepare(const Belief& belief) {
  const Mask& mask = belief.mask();
  passable_.update(belief);
  if (stamp_.width() != mask.width() || stamp_.height() != mask.height()) {
    stamp_ = Grid<std::uint32_t>(mask.width(), mask.height(), 0);
    point_stamp_ = stamp_;
    generation_ = 0;
    seen_rows_.assign((stamp_.size() + 63) / 64, 0);
    seen_columns_.assign(seen_rows_.size(), 0);
    leading_edge_index_.assign(leading_edge_.size(), {});
    for (std::size_t e = 0; e < leading_edge_.size(); ++e) {
      for (const Cell o : leading_edge_[e]) {
        leading_edge_index_[e].push_back(static_cast<std::ptrdiff_t>(o.y) * mask.width() + o.x);
      }
    }
  }
  if (occluded_) occluded_->update(belief);
  if (square_edges_) updateExploredBits(belief);
}

std::size_t CandidateEvaluator::unexploredSeenFrom(const Mask& mask, Cell agent) const {
  std::size_t unexplored = 0;
  footprint_.forEachVisible(
      mask.width(), mask.height(), agent, kInitialHeading, [](Cell) { return false; },
      [&](Cell v) { unexplored += mask(v) == 0; });
  return unexplored;
}

void CandidateEvaluator::fill(const Belief& belief, Cell agent, Cell point, Candidate& c) {
  const Mask& mask = belief.mask();
  const Grid<CellState>& known = belief.map();
  const PocketFilterMask filter_mask = params_.filter_mask;
  const bool free_only = params_.filters.counts == PocketFilterCounts::ExploredFree;
  c.path.clear();
  c.newly_explored.clear();
  c.h3 = 0;
  c.h4 = 0;
  c.point = point;
  c.reachable = true;
  search_.appendPath(c.point, c.path);
  // 4-connected paths are all cardinal steps: the length is the step count
  // (the double pathLength() sums to).
  c.h2 = params_.connectivity == Connectivity::Four ? static_cast<double>(c.path.size())
                                                    : search::pathLength(agent, c.path);
  if (++generation_ == 0) {  // wrapped: clear the stamps once every 2^32 candidates
    stamp_.fill(0);
    point_stamp_.fill(0);
    generation_ = 1;
  }
  const std::uint32_t gen = generation_;
  sweepPath(belief, agent, c, gen,
            params_.weights.delta != 0 && filter_mask == PocketFilterMask::TempWithoutPoint);
  c.h1 = static_cast<double>(c.newly_explored.size());
  if (params_.weights.delta != 0) {
    // Explored in the chosen mask: the current one, temp_mask (the stamps of
    // this candidate), or temp_mask less what only the point itself sees.
    const auto counts = [&](Cell v) {
      const std::size_t j = mask.index(v);
      const bool explored =
          mask[j] != 0 || (filter_mask != PocketFilterMask::Current && stamp_[j] == gen &&
                           (filter_mask == PocketFilterMask::Temp || point_stamp_[j] != gen));
      return explored && (!free_only || known[j] != CellState::Occupied);
    };
    c.h4 = pocketFilter(params_.filters, active_filters_, mask.width(), mask.height(), c.point,
                        counts, !free_only);
  }
}

int CandidateEvaluator::evaluate(const Belief& belief, Cell agent, std::span<const Cell> points,
                                 std::vector<Candidate>& out) {
  // Candidates left in `out` by the last decision are overwritten in place, so
  // their path buffers are reused rather than reallocated.
  std::size_t used = 0;
  prepare(belief);
  agent_square_explored_ = square_edges_ && belief.mask().contains(agent) &&
                           unexploredSeenFrom(belief.mask(), agent) == 0;
  search_.run(passable_.grid(), agent, points);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (search_.length(i) < 0) continue;
    if (used == out.size()) out.emplace_back();
    fill(belief, agent, points[i], out[used++]);
  }
  out.resize(used);
  finishScores(params_, h3_, belief, out, h3_buffer_);
  return bestCandidate(out);
}

namespace {

// An upper bound of H for a path of `length` (evaluateBest's comment) and
// whether H cannot rise beyond it: H1's bound is concave in the length, so
// once the bound falls below a score and does not rise, no longer path beats
// that score.
struct ScoreBound {
  HeuristicWeights weights;
  double first_gain;  // u0
  double step_gain;   // e
  double unexplored;  // the cells left
  [[nodiscard]] double at(double length) const {
    return weights.alpha * std::min(first_gain + step_gain * length, unexplored) -
           weights.beta * length;
  }
  // Whether a path of `length` cannot reach `best` (kept with a margin for
  // the rounding of octile lengths).
  [[nodiscard]] static bool below(double bound, double best) {
    return bound < best - 1e-9 * std::max(1.0, std::abs(best));
  }
};

}  // namespace

int CandidateEvaluator::evaluateBest(const Belief& belief, Cell agent, std::span<const Cell> points,
                                     std::vector<Candidate>& out) {
  const bool bounded =
      max_step_gain_ > 0 && params_.weights.gamma == 0 && params_.weights.delta == 0;
  if (!bounded || !belief.mask().contains(agent)) return evaluate(belief, agent, points, out);
  prepare(belief);
  const Mask& mask = belief.mask();
  const std::size_t first_gain = unexploredSeenFrom(mask, agent);
  agent_square_explored_ = square_edges_ && first_gain == 0;
  const ScoreBound bound{params_.weights, static_cast<double>(first_gain),
                         static_cast<double>(max_step_gain_),
                         static_cast<double>(mask.size() - belief.exploredCount())};
  std::size_t used = 0;
  scored_points_.clear();
  double best = -std::numeric_limits<double>::infinity();
  // Scores the points at `cell_index` (a point may repeat) settled at `length`.
  const auto scoreAt = [&](std::size_t cell_index, double length) {
    if (ScoreBound::below(bound.at(length), best)) return;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (mask.index(points[i]) != cell_index) continue;
      if (used == out.size()) out.emplace_back();
      Candidate& c = out[used++];
      fill(belief, agent, points[i], c);
      c.score = score(params_.weights, c);
      best = std::max(best, c.score);
      scored_points_.push_back(static_cast<std::uint32_t>(i));
    }
  };
  if (params_.connectivity == Connectivity::Four) {
    struct Listener final : search::GoalListener {
      const ScoreBound& bound;
      const double& best;
      const decltype(scoreAt)& score_at;
      Listener(const ScoreBound& b, const double& s, const decltype(scoreAt)& f)
          : bound(b), best(s), score_at(f) {}
      void goalSettled(std::size_t index, std::uint32_t distance) override {
        score_at(index, distance);
      }
      bool wantsDistance(std::uint32_t distance) override {
        const double here = bound.at(distance);
        return !(ScoreBound::below(here, best) && bound.at(distance + 1.0) <= here);
      }
    } listener(bound, best, scoreAt);
    search_.run(passable_.grid(), agent, points, listener);
  } else {
    // The whole search, then the points by decreasing bound (ties by index)
    // until the bound falls below the best score.
    search_.run(passable_.grid(), agent, points);
    std::vector<std::pair<double, std::size_t>>& order = bound_order_;
    order.clear();
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double length = search_.length(i);
      if (length >= 0) order.emplace_back(-bound.at(length), i);
    }
    std::stable_sort(order.begin(), order.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [negative_bound, i] : order) {
      if (ScoreBound::below(-negative_bound, best)) break;
      if (used == out.size()) out.emplace_back();
      Candidate& c = out[used++];
      fill(belief, agent, points[i], c);
      c.score = score(params_.weights, c);
      best = std::max(best, c.score);
      scored_points_.push_back(static_cast<std::uint32_t>(i));
    }
  }
  out.resize(used);
  // Back into the order of the points, so that ties go to the earlier point
  // as in evaluate() (a handful of candidates: insertion sort).
  for (std::size_t a = 1; a < used; ++a) {
    for (std::size_t b = a; b > 0 && scored_points_[b - 1] > scored_points_[b]; --b) {
      std::swap(scored_points_[b - 1], scored_points_[b]);
      std::swap(out[b - 1], out[b]);
    }
  }
  return bestCandidate(out);
}

int evaluateReference(const EvaluatorParams& params, const Footprint& footprint,
                      FutureReturnModel* h3, const Belief& belief, Cell agent,
                      std::span<const Cell> points, std::vector<Candidate>& out) {
  params.validate();
  checkModel(params, h3);
  out.clear();
  const Mask& mask = belief.mask();
  const search::PassabilityGrid passable =
      search::makePassability(belief.map(), search::UnknownPolicy::Free);
  search::AStar astar(search::SearchOptions{params.connectivity});
  const std::array<bool, 3> active = filtersInUse(params, footprint);
  const bool free_only = params.filters.counts == PocketFilterCounts::ExploredFree;
  for (const Cell point : points) {
    search::PathResult found = astar.find(passable, agent, point);
    if (!found.found()) continue;
    Candidate& c = out.emplace_back();
    c.point = point;
    c.reachable = true;
    c.path = std::move(found.path);
    c.h2 = search::pathLength(agent, c.path);
    Mask temp = mask;
    Cell from = agent;
    for (const Cell step : c.path) {
      predictScan(temp, belief.map(), step, step - from, footprint);
      from = step;
    }
    for (std::size_t j = 0; j < temp.size(); ++j) {
      if (temp[j] && !mask[j]) c.newly_explored.push_back(static_cast<std::uint32_t>(j));
    }
    c.h1 = static_cast<double>(c.newly_explored.size());
    if (params.weights.delta != 0) {
      // temp_mask without the point's own scan: every step of the path but the last.
      Mask before;
      const Mask* filtered = &mask;
      if (params.filter_mask == PocketFilterMask::Temp) filtered = &temp;
      if (params.filter_mask == PocketFilterMask::TempWithoutPoint) {
        before = mask;
        for (std::size_t s = 0; s + 1 < c.path.size(); ++s) {
          predictScan(before, belief.map(), c.path[s], c.path[s] - (s == 0 ? agent : c.path[s - 1]),
                      footprint);
        }
        filtered = &before;
      }
      c.h4 = pocketFilter(
          params.filters, active, mask.width(), mask.height(), point,
          [&](Cell v) {
            return (*filtered)(v) != 0 && (!free_only || belief.map()(v) != CellState::Occupied);
          },
          !free_only);
    }
  }
  std::vector<double> buffer;
  finishScores(params, h3, belief, out, buffer);
  return bestCandidate(out);
}

}  // namespace scout
