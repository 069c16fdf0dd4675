#include "scout/optimum/lp_bound.hpp"

#include <glpk.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

#include "scout/core/error.hpp"

namespace scout::optimum {

void LpBoundParams::validate() const {
  if (!(time_limit_s > 0 && time_limit_s <= 86400)) {
    throw ParameterError("lp_time_limit_s", formatNumber(time_limit_s), "a value in (0, 86400]");
  }
  requireInRange<std::int64_t>("lp_max_nonzeros", max_nonzeros, 1, std::int64_t{1} << 31);
}

const char* toString(LpStatus status) noexcept {
  switch (status) {
    case LpStatus::Off:
      return "off";
    case LpStatus::Optimal:
      return "optimal";
    case LpStatus::TimeLimit:
      return "time_limit";
    case LpStatus::TooLarge:
      return "too_large";
    case LpStatus::Failed:
      return "failed";
  }
  return "unknown";
}

LpBound lpBound(const CoverageProblem& problem, const LpBoundParams& params) {
  params.validate();
  const auto t0 = std::chrono::steady_clock::now();
  LpBound result;
  const auto finish = [&](LpStatus status) {
    result.status = status;
    result.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
  };
  const std::size_t n = problem.vertexCount();
  const std::size_t k = problem.target().done_unexplored;

  // Rows: one flow row per vertex, then one row per target that must be newly
  // explored (not seen by the start's scan; only free ones when k > 0), then
  // with k > 0 the budget of targets left unexplored.
  std::vector<std::uint8_t> start_sees(problem.targetCount(), 0);
  for (const std::uint32_t t : problem.seen(problem.startVertex(), kInitialHeadingSlot)) {
    start_sees[t] = 1;
  }
  std::vector<std::int32_t> row_of(problem.targetCount(), -1);
  int rows = static_cast<int>(n);
  std::vector<std::uint32_t> required;
  for (std::size_t t = 0; t < problem.targetCount(); ++t) {
    if (start_sees[t] != 0 || (k > 0 && !problem.targetFree(t))) continue;
    row_of[t] = ++rows;  // GLPK rows are 1-based
    required.push_back(static_cast<std::uint32_t>(t));
  }
  if (required.empty()) {
    result.value = 0;
    return finish(LpStatus::Optimal);
  }
  const int budget_row = k > 0 ? ++rows : 0;

  // Columns: x_e per move (1-based), then t_v (the walk ends at v), then y_c.
  std::vector<int> ia{0};
  std::vector<int> ja{0};
  std::vector<double> ar{0};
  const auto add = [&](int r, int c, double v) {
    ia.push_back(r);
    ja.push_back(c);
    ar.push_back(v);
  };
  std::vector<std::uint8_t> before(problem.targetCount(), 0);
  int col = 0;
  for (std::size_t v = 0; v < n; ++v) {
    for (const std::uint32_t t : problem.seenAlways(v)) before[t] = 1;
    for (const CoverageProblem::Move m : problem.moves(v)) {
      ++col;
      add(static_cast<int>(v) + 1, col, 1.0);
      add(static_cast<int>(m.to) + 1, col, -1.0);
      for (const std::uint32_t t : problem.seen(m.to, m.slot)) {
        if (before[t] == 0 && row_of[t] > 0) add(row_of[t], col, 1.0);
      }
    }
    for (const std::uint32_t t : problem.seenAlways(v)) before[t] = 0;
    if (static_cast<std::int64_t>(ar.size()) > params.max_nonzeros) {
      result.nonzeros = ar.size() - 1;
      return finish(LpStatus::TooLarge);
    }
  }
  const int moves = col;
  for (std::size_t v = 0; v < n; ++v) add(static_cast<int>(v) + 1, ++col, 1.0);
  if (k > 0) {
    for (const std::uint32_t t : required) {
      ++col;
      add(row_of[t], col, 1.0);
      add(budget_row, col, 1.0);
    }
  }
  result.rows = static_cast<std::size_t>(rows);
  result.columns = static_cast<std::size_t>(col);
  result.nonzeros = ar.size() - 1;

  // GLPK keeps an environment per thread and frees it only when asked: a
  // worker thread that solved an LP would leak it when it exits. Declared
  // before the problem, so freed after it.
  struct GlpkEnvironment {
    GlpkEnvironment() = default;
    GlpkEnvironment(const GlpkEnvironment&) = delete;
    GlpkEnvironment& operator=(const GlpkEnvironment&) = delete;
    ~GlpkEnvironment() { glp_free_env(); }
  } environment;
  std::unique_ptr<glp_prob, decltype(&glp_delete_prob)> lp(glp_create_prob(), &glp_delete_prob);
  glp_set_obj_dir(lp.get(), GLP_MIN);
  glp_add_rows(lp.get(), rows);
  glp_add_cols(lp.get(), col);
  for (std::size_t v = 0; v < n; ++v) {
    const double b = v == problem.startVertex() ? 1.0 : 0.0;
    glp_set_row_bnds(lp.get(), static_cast<int>(v) + 1, GLP_FX, b, b);
  }
  for (const std::uint32_t t : required) glp_set_row_bnds(lp.get(), row_of[t], GLP_LO, 1.0, 0.0);
  if (k > 0) glp_set_row_bnds(lp.get(), budget_row, GLP_UP, 0.0, static_cast<double>(k));
  for (int c = 1; c <= col; ++c) {
    if (c <= moves) {
      glp_set_col_bnds(lp.get(), c, GLP_LO, 0.0, 0.0);
      glp_set_obj_coef(lp.get(), c, 1.0);
    } else if (c <= moves + static_cast<int>(n)) {
      glp_set_col_bnds(lp.get(), c, GLP_LO, 0.0, 0.0);
    } else {
      glp_set_col_bnds(lp.get(), c, GLP_DB, 0.0, 1.0);
    }
  }
  glp_load_matrix(lp.get(), static_cast<int>(ar.size()) - 1, ia.data(), ja.data(), ar.data());

  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.meth = GLP_DUALP;
  parm.presolve = GLP_ON;
  parm.tm_lim = static_cast<int>(std::min(params.time_limit_s * 1000.0, 2.0e9));
  const int ret = glp_simplex(lp.get(), &parm);
  if (ret == GLP_ETMLIM) return finish(LpStatus::TimeLimit);
  if (ret != 0 || glp_get_status(lp.get()) != GLP_OPT) return finish(LpStatus::Failed);
  result.value = glp_get_obj_val(lp.get());
  result.steps = static_cast<std::int64_t>(std::ceil(result.value - 1e-6));
  return finish(LpStatus::Optimal);
}

}  // namespace scout::optimum
