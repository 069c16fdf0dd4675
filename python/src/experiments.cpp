// Experiments from Python: run a config into a results database, read the
// database as columns, and the report's statistics.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstring>
#include <iostream>
#include <sstream>

#include "common.hpp"
#include "experiment_run.hpp"
#include "scout/core/error.hpp"
#include "scout/experiment/config.hpp"
#include "scout/experiment/learn_model_files.hpp"
#include "scout/experiment/report.hpp"
#include "scout/experiment/runner.hpp"
#include "scout/experiment/statistics.hpp"
#include "scout/experiment/store.hpp"

namespace scout::python {

namespace {

namespace ex = scout::experiment;

template <typename T, typename Fn>
py::array_t<T> column(const std::vector<ex::ResultRow>& rows, const Fn& get) {
  py::array_t<T> out(static_cast<py::ssize_t>(rows.size()));
  T* data = out.mutable_data();
  for (std::size_t i = 0; i < rows.size(); ++i) data[i] = static_cast<T>(get(rows[i]));
  return out;
}

template <typename Fn>
py::list strings(const std::vector<ex::ResultRow>& rows, const Fn& get) {
  py::list out;
  for (const ex::ResultRow& r : rows) out.append(py::str(get(r)));
  return out;
}

std::vector<double> values(const py::handle& object, const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(object);
  if (!a || a.ndim() != 1) {
    PyErr_Clear();
    throw py::value_error(std::string(what) + ": expected a 1-D sequence of numbers");
  }
  return {a.data(), a.data() + a.size()};
}

}  // namespace

void initExperiments(py::module_& m) {
  m.def(
      "_experiment_run",
      [](const std::filesystem::path& config_path, const std::filesystem::path& db, int jobs,
         bool extend, bool allow_other_build, bool dry_run, bool progress) {
        ex::ExperimentConfig config;
        ex::RunSummary summary;
        std::ostringstream log;
        {
          py::gil_scoped_release release;
          config = ex::loadExperimentConfig(config_path, ex::learnModelFiles());
          ex::RunOptions options = runOptions(db, jobs, extend, allow_other_build, dry_run);
          options.progress = progress ? ex::ProgressStyle::Lines : ex::ProgressStyle::None;
          options.log = progress ? &std::cerr : nullptr;
          InterruptWatch watch(std::chrono::milliseconds(100));
          options.poll = [&watch] { watch.poll(); };
          options.validate();
          summary = ex::runExperiment(config, options);
        }
        return runSummaryDict(summary);
      },
      py::arg("config_path"), py::arg("db"), py::arg("jobs") = 1, py::arg("extend") = false,
      py::arg("allow_other_build") = false, py::arg("dry_run") = false,
      py::arg("progress") = false);

  m.def(
      "_read_results",
      [](const std::filesystem::path& db) {
        std::vector<ex::ResultRow> rows;
        std::vector<std::string> planners;
        {
          py::gil_scoped_release release;
          if (!std::filesystem::exists(db)) throw ParseError(db.string(), "no such file");
          const ex::ResultStore store(db, ex::ResultStore::Mode::ReadOnly);
          store.requireInitialized();
          rows = store.results();
          planners = store.storeMeta().planners;
        }
        using R = ex::ResultRow;
        py::dict c;
        c["job_key"] = strings(rows, [](const R& r) { return r.job_key; });
        c["map_set"] = strings(rows, [](const R& r) { return r.map_set; });
        c["map_group"] = strings(rows, [](const R& r) { return r.map_group; });
        c["map_index"] = column<std::int32_t>(rows, [](const R& r) { return r.map_index; });
        c["planner"] = strings(rows, [](const R& r) { return r.planner; });
        c["episode"] = column<std::int32_t>(rows, [](const R& r) { return r.episode; });
        c["map_seed"] = column<std::uint64_t>(rows, [](const R& r) { return r.map_seed; });
        c["episode_seed"] = column<std::uint64_t>(rows, [](const R& r) { return r.episode_seed; });
        c["width"] = column<std::int32_t>(rows, [](const R& r) { return r.width; });
        c["height"] = column<std::int32_t>(rows, [](const R& r) { return r.height; });
        c["start_x"] = column<std::int32_t>(rows, [](const R& r) { return r.start.x; });
        c["start_y"] = column<std::int32_t>(rows, [](const R& r) { return r.start.y; });
        c["success"] = column<bool>(rows, [](const R& r) { return r.success(); });
        c["failure"] = strings(rows, [](const R& r) { return r.failure; });
        c["steps"] = column<std::int64_t>(rows, [](const R& r) { return r.steps; });
        c["travel"] = column<double>(rows, [](const R& r) { return r.travel; });
        c["decisions"] = column<std::int64_t>(rows, [](const R& r) { return r.decisions; });
        c["replans"] = column<std::int64_t>(rows, [](const R& r) { return r.replans; });
        c["fallbacks"] = column<std::int64_t>(rows, [](const R& r) { return r.fallbacks; });
        c["exhaustive"] = column<std::int64_t>(rows, [](const R& r) { return r.exhaustive; });
        c["expansions"] = column<std::int64_t>(rows, [](const R& r) { return r.expansions; });
        c["reachable"] = column<std::int64_t>(rows, [](const R& r) { return r.reachable; });
        c["coverable"] = column<std::int64_t>(rows, [](const R& r) { return r.coverable; });
        const char* names[] = {"steps_to_90", "steps_to_95", "steps_to_99", "steps_to_100"};
        for (std::size_t m2 = 0; m2 < 4; ++m2) {
          c[names[m2]] = column<std::int64_t>(rows, [m2](const R& r) { return r.steps_to[m2]; });
        }
        c["wall_time_s"] = column<double>(rows, [](const R& r) { return r.wall_time_s; });
        c["decision_time_s"] = column<double>(rows, [](const R& r) { return r.decision_time_s; });
        c["finished_at"] = strings(rows, [](const R& r) { return r.finished_at; });
        py::list curves;
        for (const R& r : rows) {
          py::array_t<std::uint32_t> curve(static_cast<py::ssize_t>(r.covered.size()));
          std::memcpy(curve.mutable_data(), r.covered.data(),
                      r.covered.size() * sizeof(std::uint32_t));
          curves.append(curve);
        }
        c["coverage_curve"] = curves;
        return py::make_tuple(c, planners);
      },
      py::arg("db"));

  m.def(
      "_report_markdown",
      [](const std::filesystem::path& db, double level) {
        py::gil_scoped_release release;
        if (!std::filesystem::exists(db)) throw ParseError(db.string(), "no such file");
        const ex::ResultStore store(db, ex::ResultStore::Mode::ReadOnly);
        ex::ReportOptions options;
        options.level = level;
        return ex::reportMarkdown(ex::buildReport(store, options));
      },
      py::arg("db"), py::arg("level") = 0.95);

  m.def(
      "paper_moments",
      [](const py::handle& per_map_means) {
        const std::vector<double> v = values(per_map_means, "per_map_means");
        if (v.empty()) throw py::value_error("per_map_means: expected at least one value");
        const ex::PaperMoments pm = ex::paperMoments(v);
        return py::make_tuple(pm.mu, pm.sigma);
      },
      py::arg("per_map_means"),
      "The paper's (mu [steps], sigma [steps^2]) over per-map mean steps: mu the mean,\n"
      "sigma the variance with divisor n.");
  m.def(
      "mean_interval",
      [](const py::handle& v, double level) {
        requireInRange("level", level, 1e-9, 1 - 1e-9);
        const ex::MeanInterval mi = ex::meanInterval(values(v, "values"), level);
        py::dict d;
        d["n"] = mi.n;
        d["mean"] = mi.mean;
        d["sd"] = mi.sd;
        d["se"] = mi.se;
        d["lo"] = mi.lo;
        d["hi"] = mi.hi;
        return d;
      },
      py::arg("values"), py::arg("level") = 0.95,
      "Mean, sample sd, standard error and two-sided t interval (lo, hi; NaN for n < 2).");
  m.def(
      "paired_improvement",
      [](const py::handle& baseline, const py::handle& variant, double level) {
        requireInRange("level", level, 1e-9, 1 - 1e-9);
        const std::vector<double> b = values(baseline, "baseline");
        const std::vector<double> v = values(variant, "variant");
        if (b.size() != v.size() || b.empty()) {
          throw py::value_error(
              "baseline, variant: expected two non-empty sequences of equal "
              "length (paired per-map means), got " +
              std::to_string(b.size()) + " and " + std::to_string(v.size()));
        }
        const ex::Improvement s = ex::pairedImprovement(b, v, level);
        py::dict d;
        d["n"] = s.n;
        d["S"] = s.s;
        d["se"] = s.se;
        d["lo"] = s.lo;
        d["hi"] = s.hi;
        return d;
      },
      py::arg("baseline"), py::arg("variant"), py::arg("level") = 0.95,
      "The improvement S = (mu_b - mu_v) / mu_b * 100 [%] of paired per-map means, with\n"
      "its standard error and delta-method t interval (lo, hi) [%].");
  m.def(
      "wilcoxon",
      [](const py::handle& differences) {
        const ex::WilcoxonResult w = ex::wilcoxonSignedRank(values(differences, "differences"));
        py::dict d;
        d["n"] = w.n;
        d["zeros"] = w.zeros;
        d["w_plus"] = w.w_plus;
        d["z"] = w.z;
        d["p"] = w.p;
        d["exact"] = w.exact;
        return d;
      },
      py::arg("differences"), "Wilcoxon signed-rank test (two-sided) of paired differences.");
}

}  // namespace scout::python
