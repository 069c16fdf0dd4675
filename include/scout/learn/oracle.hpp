#pragma once
/// The clairvoyant oracle that labels H3 training data (SPEC "Learned H3").
///
/// It knows the true map. The label of a candidate frontier point p, seen from
/// a state s = (mask, agent), is V_T(s'), where s' is the state after the agent
/// really travels to p (the shortest path on the true map, scanning the truth
/// after every step) and
///   V_0(s) = 0,
///   V_t(s) = max over the frontier points f sampled in s of [r(s, f) + V_{t-1}(s_f)],
/// with s_f the state after travelling to f the same way. The reward r is the
/// true H1 of that travel (objective Gain, the paper's) or alpha H1 - beta H2
/// (objective Full). Frontier and sampling are the planner's: the Sobel
/// frontier of the mask (the plain one when it is empty), N / k sampling, and
/// every frontier point when no sampled one can be reached. A state whose
/// coverable set C is complete, or that has no reachable frontier point, is
/// terminal: V = 0.
///
/// Seeds: the node of a subtree rooted at seed s draws its sample with Rng(s);
/// its i-th reachable child is rooted at deriveSeed(s, i). Labels therefore
/// depend only on the root seed, never on threads or order of work.
///
/// Speed: the true map never changes, so one passability grid serves every
/// search; a node runs one multi-goal search for all of its children; child
/// masks are made by setting the child's newly explored cells in one shared
/// mask and clearing them afterwards (an undo log), not by copying.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "scout/frontier/sampling.hpp"
#include "scout/grid/grid.hpp"
#include "scout/world/sensor.hpp"

namespace scout::learn {

enum class OracleObjective : std::uint8_t {
  Gain,  ///< r = true H1 (SPEC default)
  Full,  ///< r = alpha H1 - beta H2, the planner's objective without H3 and H4
};
const char* toString(OracleObjective objective) noexcept;
/// Parses "gain" or "full"; throws ParameterError otherwise.
OracleObjective parseOracleObjective(const std::string& name);

struct OracleParams {
  int horizon = 1;  ///< look-ahead T [decisions], 1 .. 8
  OracleObjective objective = OracleObjective::Gain;
  double alpha = 1;         ///< Full objective: weight of H1, 0 .. 1e6
  double beta = 12;         ///< Full objective: weight of H2, 0 .. 1e6
  SamplingParams sampling;  ///< N and k of every node of the tree
  SensorModel sensor;
  Connectivity connectivity = Connectivity::Four;
  /// Draws of the tree's sampling averaged into one label, 1 .. 1024. With 1
  /// (SPEC default) the label is V_T of the subtree rooted at the label's seed;
  /// with M > 1 it is the mean of the M subtrees rooted at deriveSeed(seed, m),
  /// an estimate of E[V_T] over the planner's sampling with less label noise.
  int samples = 1;
  int threads = 1;  ///< workers for labelAll, 1 .. 256 (labels do not depend on it)
  void validate() const;
};

/// What one travel to a frontier point gives (on the true map).
struct OracleStep {
  bool reachable = false;
  double h1 = 0;  ///< cells newly explored [cells]
  double h2 = 0;  ///< path length [steps] (octile length when 8-connected)
};

class Oracle {
 public:
  /// `truth` must outlive the oracle. C is computed from `start` (the episode's
  /// start cell). Throws ParameterError for bad parameters or a start that is
  /// not a free cell.
  Oracle(const OccupancyGrid& truth, Cell start, const OracleParams& params);
  ~Oracle();
  Oracle(const Oracle&) = delete;
  Oracle& operator=(const Oracle&) = delete;

  /// V_T(s') for travelling from `agent` with `mask` to `point`; NaN when the
  /// point cannot be reached on the true map. `seed` roots the subtree.
  double label(const Mask& mask, Cell agent, Cell point, std::uint64_t seed);
  /// Labels of several points of one decision; point i is rooted at
  /// deriveSeed(seed, i). Runs on params.threads workers.
  void labelAll(const Mask& mask, Cell agent, std::span<const Cell> points, std::uint64_t seed,
                std::span<double> labels);
  /// V_t(s) of the state (mask, agent) itself, t in 0 .. 8.
  double value(const Mask& mask, Cell agent, int t, std::uint64_t seed);

  [[nodiscard]] const OracleParams& params() const noexcept { return params_; }
  /// Nodes expanded (frontier + sample + search) since construction, all workers.
  [[nodiscard]] std::uint64_t nodes() const noexcept;

  struct Workspace;

 private:
  Workspace& workspace(std::size_t worker);
  double labelOne(Workspace& ws, const Mask& mask, Cell agent, Cell point, std::uint64_t seed);

  const OccupancyGrid& truth_;
  OracleParams params_;
  struct World;
  std::unique_ptr<World> world_;
  std::vector<std::unique_ptr<Workspace>> workspaces_;
};

/// The plain, obviously correct oracle that tests compare Oracle with: per-child
/// A* on the true map, a full mask copy per node, every path cell scanned with
/// the whole footprint. Same contract and seeds as Oracle::label.
double referenceLabel(const OccupancyGrid& truth, Cell start, const OracleParams& params,
                      const Mask& mask, Cell agent, Cell point, std::uint64_t seed);

/// One travel on the true map with the reference method (for tests).
OracleStep referenceStep(const OccupancyGrid& truth, const OracleParams& params, Mask& mask,
                         Cell agent, Cell point);

}  // namespace scout::learn
