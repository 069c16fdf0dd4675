#include "scout/optimum/upper_bound.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <unordered_map>

#include "scout/core/error.hpp"
#include "scout/episode/episode.hpp"
#include "scout/optimum/walk_replay.hpp"

namespace scout::optimum {

void UpperBoundParams::validate() const {
  if (exponents.empty()) throw ParameterError("exponents", "[]", "at least one exponent");
  for (const double a : exponents) requireInRange("exponents", a, 0.0, 8.0);
  if (!(time_limit_s > 0 && time_limit_s <= 86400)) {
    throw ParameterError("time_limit_s", formatNumber(time_limit_s), "a value in (0, 86400]");
  }
  requireInRange("max_rounds", max_rounds, 0, 10000);
  requireInRange("perturbations", perturbations, 0, 10'000'000);
}

const char* toString(BoundStatus status) noexcept {
  return status == BoundStatus::Found ? "found" : "infeasible";
}

namespace {

using Clock = std::chrono::steady_clock;

// What the walk so far has explored, with the same scan sets the problem took
// from the episode's footprint; the reported walk is checked with replayWalk.
class Sim {
 public:
  explicit Sim(const CoverageProblem& problem) : p_(problem), explored_(problem.targetCount(), 0) {
    reset();
  }
  void reset() {
    std::fill(explored_.begin(), explored_.end(), 0);
    covered_ = 0;
    covered_free_ = 0;
    at_ = p_.startVertex();
    scan(at_, kInitialHeadingSlot);
  }
  void step(std::uint32_t to) {
    const int slot = headingSlot(p_.vertexCell(to) - p_.vertexCell(at_));
    at_ = to;
    scan(to, slot);
  }
  [[nodiscard]] bool done() const noexcept { return p_.done(covered_, covered_free_); }
  [[nodiscard]] std::uint32_t at() const noexcept { return at_; }
  [[nodiscard]] std::size_t covered() const noexcept { return covered_; }
  [[nodiscard]] std::size_t unexploredIn(std::span<const std::uint32_t> cells) const noexcept {
    std::size_t n = 0;
    for (const std::uint32_t t : cells) n += explored_[t] == 0;
    return n;
  }

 private:
  void scan(std::uint32_t v, int slot) {
    for (const std::uint32_t t : p_.seen(v, slot)) {
      if (explored_[t] != 0) continue;
      explored_[t] = 1;
      ++covered_;
      covered_free_ += p_.targetFree(t) ? 1 : 0;
    }
  }

  const CoverageProblem& p_;
  std::vector<std::uint8_t> explored_;
  std::size_t covered_ = 0;
  std::size_t covered_free_ = 0;
  std::uint32_t at_ = 0;
};

class Improver {
 public:
  explicit Improver(const CoverageProblem& problem) : p_(problem), sim_(problem) {}

  const std::vector<std::int32_t>& distancesTo(std::uint32_t v) {
    auto it = cache_.find(v);
    if (it == cache_.end()) {
      const std::uint32_t source[] = {v};
      it = cache_.emplace(v, p_.stepDistances(source)).first;
    }
    return it->second;
  }
  std::int64_t d(std::uint32_t a, std::uint32_t b) { return distancesTo(b)[a]; }

  // Appends viewpoints greedily until the end rule is met; false when no
  // vertex adds anything.
  bool extend(Sim& sim, double exponent, std::vector<std::uint32_t>& seq,
              std::vector<std::uint32_t>* walk) {
    std::vector<double> weight;
    std::vector<std::uint8_t> tried(p_.vertexCount(), 0);
    while (!sim.done()) {
      const std::uint32_t from[] = {sim.at()};
      const std::vector<std::int32_t> dist = p_.stepDistances(from);
      std::int64_t best = -1;
      double best_score = -1;
      for (std::size_t u = 0; u < p_.vertexCount(); ++u) {
        const std::int32_t du = dist[u];
        if (du <= 0 || tried[u] != 0) continue;
        const std::size_t gain = sim.unexploredIn(p_.seenAny(u));
        if (gain == 0) continue;
        const double score =
            static_cast<double>(gain) / std::pow(static_cast<double>(du), exponent);
        if (score > best_score) {
          best_score = score;
          best = static_cast<std::int64_t>(u);
        }
      }
      if (best < 0) return false;
      const auto target = static_cast<std::uint32_t>(best);
      const std::size_t before = sim.covered();
      path_.clear();
      p_.appendShortestPath(sim.at(), distancesTo(target), path_);
      for (const std::uint32_t v : path_) {
        sim.step(v);
        if (walk != nullptr) walk->push_back(v);
        if (sim.done()) break;
      }
      seq.push_back(target);
      if (sim.covered() == before) {
        tried[target] = 1;  // a heading-dependent scan saw nothing new on arrival
      } else {
        std::fill(tried.begin(), tried.end(), 0);
      }
    }
    return true;
  }

  struct Eval {
    bool complete = false;
    std::int64_t steps = 0;
    std::size_t used = 0;  ///< viewpoints reached before the end rule was met
  };
  Eval evaluate(const std::vector<std::uint32_t>& seq, std::vector<std::uint32_t>* walk = nullptr) {
    sim_.reset();
    Eval e;
    if (walk != nullptr) walk->assign(1, p_.startVertex());
    if (sim_.done()) {
      e.complete = true;
      return e;
    }
    for (const std::uint32_t vp : seq) {
      ++e.used;
      path_.clear();
      p_.appendShortestPath(sim_.at(), distancesTo(vp), path_);
      for (const std::uint32_t v : path_) {
        sim_.step(v);
        ++e.steps;
        if (walk != nullptr) walk->push_back(v);
        if (sim_.done()) {
          e.complete = true;
          return e;
        }
      }
    }
    return e;
  }

  // Local search on the viewpoint order; keeps seq complete.
  std::int64_t improve(std::vector<std::uint32_t>& seq, int max_rounds,
                       Clock::time_point deadline) {
    Eval cur = evaluate(seq);
    seq.resize(cur.used);
    const auto better = [&](const std::vector<std::uint32_t>& cand, bool allow_equal) {
      const Eval e = evaluate(cand);
      if (!e.complete || e.steps > cur.steps || (!allow_equal && e.steps == cur.steps)) {
        return false;
      }
      cur = e;
      seq = cand;
      seq.resize(e.used);
      return true;
    };
    std::vector<std::uint32_t> cand;
    for (int round = 0; round < max_rounds && Clock::now() < deadline; ++round) {
      const std::int64_t at_start = cur.steps;
      // Drop viewpoints the walk's other scans make redundant.
      for (std::size_t i = seq.size(); i-- > 0;) {
        if (i >= seq.size()) continue;
        cand = seq;
        cand.erase(cand.begin() + static_cast<std::ptrdiff_t>(i));
        better(cand, true);
      }
      // 2-opt on the open path start, seq[0], ..., seq[n - 1].
      for (std::size_t i = 0; i < seq.size() && Clock::now() < deadline; ++i) {
        for (std::size_t j = i + 1; j < seq.size(); ++j) {
          const std::uint32_t prev = i == 0 ? p_.startVertex() : seq[i - 1];
          std::int64_t delta = d(prev, seq[j]) - d(prev, seq[i]);
          if (j + 1 < seq.size()) delta += d(seq[i], seq[j + 1]) - d(seq[j], seq[j + 1]);
          if (delta >= 0) continue;
          cand = seq;
          std::reverse(cand.begin() + static_cast<std::ptrdiff_t>(i),
                       cand.begin() + static_cast<std::ptrdiff_t>(j) + 1);
          better(cand, false);
          if (j >= seq.size()) break;
        }
      }
      // Or-opt: move one viewpoint elsewhere in the order.
      for (std::size_t i = 0; i < seq.size() && Clock::now() < deadline; ++i) {
        const std::uint32_t prev = i == 0 ? p_.startVertex() : seq[i - 1];
        const std::int64_t removed =
            d(prev, seq[i]) +
            (i + 1 < seq.size() ? d(seq[i], seq[i + 1]) - d(prev, seq[i + 1]) : 0);
        for (std::size_t j = 0; j <= seq.size() && i < seq.size(); ++j) {
          if (j == i || j == i + 1) continue;
          // Insert between position j - 1 and j of the original order.
          const std::uint32_t a = j == 0 ? p_.startVertex() : seq[j - 1];
          const std::int64_t added =
              d(a, seq[i]) + (j < seq.size() ? d(seq[i], seq[j]) - d(a, seq[j]) : 0);
          if (added - removed >= 0) continue;
          cand = seq;
          const std::uint32_t moved = cand[i];
          cand.erase(cand.begin() + static_cast<std::ptrdiff_t>(i));
          cand.insert(cand.begin() + static_cast<std::ptrdiff_t>(j > i ? j - 1 : j), moved);
          if (better(cand, false)) break;
        }
      }
      if (cur.steps >= at_start) break;
    }
    return cur.steps;
  }

  // Iterated local search: drop 1 .. 5 consecutive viewpoints, complete the
  // walk greedily, search again; keep the result when it is shorter.
  std::int64_t perturb(std::vector<std::uint32_t>& seq, std::int64_t steps, double exponent,
                       const UpperBoundParams& params, std::mt19937_64& rng,
                       Clock::time_point deadline) {
    for (int i = 0; i < params.perturbations && Clock::now() < deadline && seq.size() > 1; ++i) {
      std::vector<std::uint32_t> cand = seq;
      const std::size_t len = 1 + rng() % std::min<std::size_t>(5, cand.size() - 1);
      const std::size_t pos = rng() % (cand.size() - len + 1);
      cand.erase(cand.begin() + static_cast<std::ptrdiff_t>(pos),
                 cand.begin() + static_cast<std::ptrdiff_t>(pos + len));
      const Eval e = evaluate(cand);
      cand.resize(e.used);
      if (!e.complete && !extend(sim_, exponent, cand, nullptr)) continue;
      const std::int64_t s = improve(cand, params.max_rounds, deadline);
      if (s < steps) {
        steps = s;
        seq = cand;
      }
    }
    return steps;
  }

 private:
  const CoverageProblem& p_;
  Sim sim_;
  std::unordered_map<std::uint32_t, std::vector<std::int32_t>> cache_;
  std::vector<std::uint32_t> path_;
};

}  // namespace

UpperBound upperBound(const CoverageProblem& problem, const UpperBoundParams& params) {
  params.validate();
  const auto t0 = Clock::now();
  UpperBound ub;
  if (!problem.feasible()) {
    ub.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return ub;
  }
  Improver improver(problem);
  std::vector<std::uint32_t> best_seq;
  std::int64_t best_steps = -1;
  const auto budget = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(params.time_limit_s));
  for (std::size_t r = 0; r < params.exponents.size(); ++r) {
    const double a = params.exponents[r];
    Sim sim(problem);
    std::vector<std::uint32_t> seq;
    if (!improver.extend(sim, a, seq, nullptr)) continue;
    const std::int64_t greedy = improver.evaluate(seq).steps;
    if (ub.greedy_steps == 0 || greedy < ub.greedy_steps) ub.greedy_steps = greedy;
    const Clock::time_point deadline =
        t0 +
        std::chrono::duration_cast<Clock::duration>(
            budget * (static_cast<double>(r + 1) / static_cast<double>(params.exponents.size())));
    std::int64_t steps = improver.improve(seq, params.max_rounds, deadline);
    std::mt19937_64 rng(params.seed + r);
    steps = improver.perturb(seq, steps, a, params, rng, deadline);
    if (best_steps < 0 || steps < best_steps) {
      best_steps = steps;
      best_seq = seq;
      ub.best_exponent = a;
    }
  }
  if (best_steps < 0) {
    ub.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return ub;
  }
  std::vector<std::uint32_t> vertices;
  improver.evaluate(best_seq, &vertices);
  const auto toCells = [&problem](const std::vector<std::uint32_t>& vs) {
    std::vector<Cell> cells;
    cells.reserve(vs.size());
    for (const std::uint32_t v : vs) cells.push_back(problem.vertexCell(v));
    return cells;
  };
  // The replay through the episode's scan decides; should it disagree, the
  // walk is extended greedily from where it ends.
  WalkReplay replay = replayWalk(problem, toCells(vertices));
  while (!replay.complete) {
    Sim sim(problem);
    for (std::size_t i = 1; i < vertices.size(); ++i) sim.step(vertices[i]);
    std::vector<std::uint32_t> extra;
    const std::size_t before = vertices.size();
    if (!improver.extend(sim, params.exponents.front(), extra, &vertices) ||
        vertices.size() == before) {
      throw Error("upperBound: the replayed walk misses cells no viewpoint adds");
    }
    ub.fixes += static_cast<std::int64_t>(extra.size());
    best_seq.insert(best_seq.end(), extra.begin(), extra.end());
    replay = replayWalk(problem, toCells(vertices));
  }
  vertices.resize(static_cast<std::size_t>(replay.steps_to_done) + 1);
  ub.walk = toCells(vertices);
  ub.status = BoundStatus::Found;
  ub.steps = replay.steps_to_done;
  ub.travel = travelDistance(replay.steps_to_done, replay.diagonal_steps);
  ub.viewpoints = best_seq.size();
  ub.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return ub;
}

}  // namespace scout::optimum
