#include "scout/heuristic/evaluator.hpp"

#include <algorithm>
#include <cstdlib>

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
    leading_edge_.resize(9);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        auto& edge = leading_edge_[static_cast<std::size_t>((dy + 1) * 3 + dx + 1)];
        for (const Cell o : offsets) {
          if (!inFootprint(o + Cell{dx, dy})) edge.push_back(o);
        }
      }
    }
  } else {
    occluded_.emplace(footprint_);
  }
}

void CandidateEvaluator::updatePassability(const Belief& belief) {
  const auto& log = belief.exploredLog();
  if (belief.identity() != passable_identity_ || log.size() < passable_log_position_ ||
      passable_.width() != belief.width() || passable_.height() != belief.height()) {
    passable_ = search::makePassability(belief.map(), search::UnknownPolicy::Free);
    passable_identity_ = belief.identity();
    passable_log_position_ = log.size();
    return;
  }
  const Grid<CellState>& known = belief.map();
  for (; passable_log_position_ < log.size(); ++passable_log_position_) {
    const std::uint32_t i = log[passable_log_position_];
    passable_[i] = known[i] != CellState::Occupied;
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
  // The rows the footprint can reach along the path: a path moves one row at
  // most per step, so they are one range.
  int y_begin = c.path.front().y;
  int y_end = y_begin;
  for (const Cell step : c.path) {
    y_begin = std::min(y_begin, step.y);
    y_end = std::max(y_end, step.y);
  }
  y_begin = std::max(y_begin - reach_, 0);
  y_end = std::min(y_end + reach_ + 1, h);
  row_first_.resize(static_cast<std::size_t>(h));
  row_last_.resize(static_cast<std::size_t>(h));
  std::fill(row_first_.begin() + y_begin, row_first_.begin() + y_end, w);
  std::fill(row_last_.begin() + y_begin, row_last_.begin() + y_end, -1);
  const auto visit = [&](Cell v) {
    const std::size_t j = mask.index(v);
    if (mask[j] || stamp_[j] == gen) return;
    stamp_[j] = gen;
    c.newly_explored.push_back(static_cast<std::uint32_t>(j));
    auto& first = row_first_[static_cast<std::size_t>(v.y)];
    auto& last = row_last_[static_cast<std::size_t>(v.y)];
    first = std::min(first, v.x);
    last = std::max(last, v.x);
  };
  const auto never_blocked = [](Cell) { return false; };  // no rays here
  std::size_t last_begin = 0;
  for (std::size_t s = 0; s < c.path.size(); ++s) {
    const Cell step = c.path[s];
    last_begin = c.newly_explored.size();
    const Cell d = step - (s == 0 ? agent : c.path[s - 1]);
    if (s == 0) {
      footprint_.forEachVisible(w, h, step, d, never_blocked, visit);
      continue;
    }
    for (const Cell o : leading_edge_[static_cast<std::size_t>((d.y + 1) * 3 + d.x + 1)]) {
      const Cell v = step + o;
      if (v.x >= 0 && v.y >= 0 && v.x < w && v.y < h) visit(v);
    }
  }
  if (mark_last) {
    for (std::size_t k = last_begin; k < c.newly_explored.size(); ++k) {
      point_stamp_[c.newly_explored[k]] = gen;
    }
  }
  // The cells in index order: each row's stamped cells between its first and
  // last one, read without a branch. This replaced a std::sort of the list:
  // 9 % of a learned decision's time for 4 % of its instructions.
  const std::size_t count = c.newly_explored.size();
  c.newly_explored.resize(count + 1);  // the slot a last non-match writes
  std::uint32_t* out = c.newly_explored.data();
  std::size_t k = 0;
  for (int y = y_begin; y < y_end; ++y) {
    const auto row = static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    const std::uint32_t* stamps = stamp_.data() + row;
    for (int x = row_first_[static_cast<std::size_t>(y)];
         x <= row_last_[static_cast<std::size_t>(y)]; ++x) {
      out[k] = static_cast<std::uint32_t>(row + static_cast<std::size_t>(x));
      k += stamps[x] == gen;
    }
  }
  c.newly_explored.resize(count);
}

int CandidateEvaluator::evaluate(const Belief& belief, Cell agent, std::span<const Cell> points,
                                 std::vector<Candidate>& out) {
  // Candidates left in `out` by the last decision are overwritten in place, so
  // their path buffers are reused rather than reallocated.
  std::size_t used = 0;
  const Mask& mask = belief.mask();
  updatePassability(belief);
  if (stamp_.width() != mask.width() || stamp_.height() != mask.height()) {
    stamp_ = Grid<std::uint32_t>(mask.width(), mask.height(), 0);
    point_stamp_ = stamp_;
    generation_ = 0;
  }
  if (occluded_) occluded_->update(belief);
  const Grid<CellState>& known = belief.map();
  const PocketFilterMask filter_mask = params_.filter_mask;
  const bool free_only = params_.filters.counts == PocketFilterCounts::ExploredFree;
  search_.run(passable_, agent, points);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (search_.length(i) < 0) continue;
    if (used == out.size()) out.emplace_back();
    Candidate& c = out[used++];
    c.path.clear();
    c.newly_explored.clear();
    c.h3 = 0;
    c.h4 = 0;
    c.point = points[i];
    c.reachable = true;
    search_.appendPath(c.point, c.path);
    c.h2 = search::pathLength(agent, c.path);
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
  out.resize(used);
  finishScores(params_, h3_, belief, out, h3_buffer_);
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
