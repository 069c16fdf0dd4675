#include "scout/heuristic/evaluator.hpp"

#include <algorithm>

#include "scout/core/error.hpp"
#include "scout/search/astar.hpp"
#include "scout/search/passability.hpp"

namespace scout {

void HeuristicWeights::validate() const {
  requireInRange("alpha", alpha, 0.0, 1e6);
  requireInRange("beta", beta, 0.0, 1e6);
  requireInRange("gamma", gamma, 0.0, 1e6);
  requireInRange("delta", delta, 0.0, 1e6);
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
}

void EvaluatorParams::validate() const {
  weights.validate();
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

void checkModel(const EvaluatorParams& params, const FutureReturnModel* h3) {
  if (params.weights.gamma != 0 && h3 == nullptr) {
    throw ParameterError("gamma", std::to_string(params.weights.gamma),
                         "0 when no H3 model is given");
  }
}

}  // namespace

CandidateEvaluator::CandidateEvaluator(const EvaluatorParams& params, const Footprint& footprint,
                                       FutureReturnModel* h3)
    : params_(params), footprint_(footprint), h3_(h3), search_(search::SearchOptions{params.connectivity}) {
  params_.validate();
  checkModel(params_, h3_);
}

int CandidateEvaluator::evaluate(const Belief& belief, Cell agent, std::span<const Cell> points,
                                 std::vector<Candidate>& out) {
  out.clear();
  const Mask& mask = belief.mask();
  const Grid<CellState>& known = belief.map();
  passable_ = search::makePassability(known, search::UnknownPolicy::Free);
  if (stamp_.width() != mask.width() || stamp_.height() != mask.height()) {
    stamp_ = Grid<std::uint32_t>(mask.width(), mask.height(), 0);
    generation_ = 0;
  }
  search_.run(passable_, agent, points);
  const auto blocked = [&known](Cell c) { return known(c) == CellState::Occupied; };
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (search_.length(i) < 0) continue;
    Candidate& c = out.emplace_back();
    c.point = points[i];
    c.reachable = true;
    c.h2 = search_.length(i);
    search_.appendPath(c.point, c.path);
    if (++generation_ == 0) {  // wrapped: clear the stamps once every 2^32 candidates
      stamp_.fill(0);
      generation_ = 1;
    }
    const std::uint32_t gen = generation_;
    for (const Cell step : c.path) {
      footprint_.forEachVisible(mask.width(), mask.height(), step, blocked, [&](Cell v) {
        const std::size_t j = mask.index(v);
        if (mask[j] || stamp_[j] == gen) return;
        stamp_[j] = gen;
        c.newly_explored.push_back(static_cast<std::uint32_t>(j));
      });
    }
    std::sort(c.newly_explored.begin(), c.newly_explored.end());
    c.h1 = static_cast<double>(c.newly_explored.size());
    if (params_.weights.delta != 0) {
      const bool temp = params_.filter_mask == PocketFilterMask::Temp;
      c.h4 = pocketFilter(params_.filters, mask.width(), mask.height(), c.point, [&](Cell v) {
        const std::size_t j = mask.index(v);
        return mask[j] != 0 || (temp && stamp_[j] == gen);
      });
    }
  }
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
  for (const Cell point : points) {
    search::PathResult found = astar.find(passable, agent, point);
    if (!found.found()) continue;
    Candidate& c = out.emplace_back();
    c.point = point;
    c.reachable = true;
    c.path = std::move(found.path);
    c.h2 = found.length;
    Mask temp = mask;
    for (const Cell step : c.path) predictScan(temp, belief.map(), step, footprint);
    for (std::size_t j = 0; j < temp.size(); ++j) {
      if (temp[j] && !mask[j]) c.newly_explored.push_back(static_cast<std::uint32_t>(j));
    }
    c.h1 = static_cast<double>(c.newly_explored.size());
    if (params.weights.delta != 0) {
      const Mask& filtered = params.filter_mask == PocketFilterMask::Temp ? temp : mask;
      c.h4 = pocketFilter(params.filters, mask.width(), mask.height(), point,
                          [&filtered](Cell v) { return filtered(v) != 0; });
    }
  }
  std::vector<double> buffer;
  finishScores(params, h3, belief, out, buffer);
  return bestCandidate(out);
}

}  // namespace scout
