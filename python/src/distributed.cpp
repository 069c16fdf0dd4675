// The pieces the Dask driver and workers (python/scout/distributed.py) call:
// a run's database side (RunSession) for the driver, a job runner for the
// workers, job outcomes as bytes between them, and a dataset's maps generated
// elsewhere. Job keys, fingerprints and rows are the C++ library's; Python
// only moves the bytes.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <unordered_map>

#include "common.hpp"
#include "experiment_run.hpp"
#include "scout/core/error.hpp"
#include "scout/core/version.hpp"
#include "scout/experiment/config.hpp"
#include "scout/experiment/dataset_design.hpp"
#include "scout/experiment/job_runner.hpp"
#include "scout/experiment/learn_model_files.hpp"
#include "scout/experiment/run_session.hpp"
#include "scout/experiment/runner.hpp"
#include "scout/experiment/seed_ranges.hpp"
#include "scout/learn/dataset.hpp"

namespace scout::python {

namespace {

namespace ex = scout::experiment;
namespace fs = std::filesystem;

// The driver's side: the database, the jobs to do, and storing outcomes.
class Session {
 public:
  Session(const fs::path& config_path, const fs::path& db, int jobs, bool extend,
          bool allow_other_build, bool dry_run)
      : config_(ex::loadExperimentConfig(config_path, ex::learnModelFiles())) {
    ex::RunOptions options = runOptions(db, jobs, extend, allow_other_build, dry_run);
    options.progress = ex::ProgressStyle::None;
    session_ = std::make_unique<ex::RunSession>(config_, options);
  }
  [[nodiscard]] std::vector<std::string> todo() const {
    std::vector<std::string> keys;
    for (const ex::Job* job : session_->todo()) keys.push_back(job->key);
    return keys;
  }
  // Stores the outcomes in `bytes`; returns how many were new.
  std::size_t store(std::string_view bytes) {
    std::size_t added = 0;
    for (const ex::JobOutcome& o : ex::decodeJobOutcomes(bytes)) added += session_->store(o);
    return added;
  }
  [[nodiscard]] const ex::ExperimentConfig& config() const { return config_; }
  [[nodiscard]] const std::string& fingerprint() const { return session_->fingerprint(); }
  ex::RunSummary& summary() { return session_->summary(); }

 private:
  ex::ExperimentConfig config_;
  std::unique_ptr<ex::RunSession> session_;
};

// A worker's side: the config parsed from the driver's text, its jobs by key.
class Worker {
 public:
  Worker(const std::string& text, const std::string& source_name, const fs::path& base_dir)
      : config_(ex::parseExperimentConfig(text, source_name, base_dir, ex::learnModelFiles())),
        jobs_(ex::expandJobs(config_)),
        runner_(config_, &ex::learnModelFiles()) {
    std::vector<std::pair<std::string, std::string>> key_params;
    for (const ex::Job& job : jobs_) {
      by_key_.emplace(job.key, &job);
      key_params.emplace_back(job.key, job.params);
    }
    fingerprint_ = ex::jobListFingerprint(std::move(key_params));
  }
  // Runs the jobs in order; the outcomes as bytes.
  std::string run(const std::vector<std::string>& keys) {
    std::vector<ex::JobOutcome> out;
    out.reserve(keys.size());
    for (const std::string& key : keys) {
      const auto it = by_key_.find(key);
      if (it == by_key_.end()) {
        throw Error("job " + key + " is not a job of experiment " + config_.name +
                    " as this worker reads it");
      }
      out.push_back(runner_.run(*it->second));
    }
    return ex::encodeJobOutcomes(out);
  }
  [[nodiscard]] const std::string& fingerprint() const { return fingerprint_; }
  [[nodiscard]] const ex::ExperimentConfig& config() const { return config_; }

 private:
  ex::ExperimentConfig config_;
  std::vector<ex::Job> jobs_;
  std::unordered_map<std::string, const ex::Job*> by_key_;
  std::string fingerprint_;
  ex::JobRunner runner_;
};

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path.string(), "cannot open the file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

ex::DatasetDesign design(const std::string& text, const std::string& source_name,
                         const fs::path& base_dir, bool quick) {
  // The protocol's refusal, as `scout dataset --design` has it.
  ex::DatasetDesign d = ex::parseDatasetDesign(text, source_name, base_dir, [](std::uint64_t seed) {
    ex::refuseUntrainableSeed(seed, ex::shippedSeedRanges());
  });
  return quick ? ex::quickDesign(std::move(d)) : d;
}

const learn::DatasetParams& rowParams(const ex::DatasetDesign& d, std::size_t row) {
  if (row >= d.rows.size()) {
    throw ParameterError("row", std::to_string(row),
                         "0 .. " + std::to_string(d.rows.size() - 1) + " (the design's rows)");
  }
  return d.rows[row].params;
}

}  // namespace

void initDistributed(py::module_& m) {
  m.attr("__version__") = kVersion;

  py::class_<Session>(m, "_RunSession")
      .def(py::init([](const fs::path& config_path, const fs::path& db, int jobs, bool extend,
                       bool allow_other_build, bool dry_run) {
             py::gil_scoped_release release;
             return std::make_unique<Session>(config_path, db, jobs, extend, allow_other_build,
                                              dry_run);
           }),
           py::arg("config_path"), py::arg("db"), py::arg("jobs") = 1, py::arg("extend") = false,
           py::arg("allow_other_build") = false, py::arg("dry_run") = false)
      .def("todo", &Session::todo, "Keys of the jobs still to run, in job order")
      .def(
          "store",
          [](Session& s, const py::bytes& bytes) {
            const std::string_view view = bytes;
            py::gil_scoped_release release;
            return s.store(view);
          },
          py::arg("outcomes"), "Stores encoded outcomes; returns how many rows were new")
      .def_property_readonly("fingerprint", &Session::fingerprint)
      .def_property_readonly("config_text", [](const Session& s) { return s.config().source_text; })
      .def_property_readonly("config_name", [](const Session& s) { return s.config().name; })
      .def_property_readonly("behaviour",
                             [](const Session& s) {
                               py::gil_scoped_release release;
                               return ex::plannerBehaviour(s.config(), ex::learnModelFiles());
                             })
      .def("summary", [](Session& s) { return runSummaryDict(s.summary()); })
      .def("set_wall", [](Session& s, double wall_s) { s.summary().wall_s = wall_s; });

  py::class_<Worker>(m, "_JobWorker")
      .def(py::init([](const std::string& text, const std::string& source_name,
                       const fs::path& base_dir) {
             py::gil_scoped_release release;
             return std::make_unique<Worker>(text, source_name, base_dir);
           }),
           py::arg("config_text"), py::arg("source_name"), py::arg("base_dir"))
      .def(
          "run",
          [](Worker& w, const std::vector<std::string>& keys) {
            std::string out;
            {
              py::gil_scoped_release release;
              out = w.run(keys);
            }
            return py::bytes(out);
          },
          py::arg("keys"), "Runs the jobs (GIL released); their outcomes as bytes")
      .def_property_readonly("fingerprint", &Worker::fingerprint)
      .def_property_readonly("behaviour", [](const Worker& w) {
        py::gil_scoped_release release;
        return ex::plannerBehaviour(w.config(), ex::learnModelFiles());
      });

  m.def("_read_text", &readFile, py::arg("path"));

  m.def(
      "_design_rows",
      [](const std::string& text, const std::string& source_name, const fs::path& base_dir,
         bool quick) {
        const ex::DatasetDesign d = design(text, source_name, base_dir, quick);
        std::vector<std::string> names;
        for (const ex::DatasetDesignRow& r : d.rows) names.push_back(r.name);
        return names;
      },
      py::arg("design_text"), py::arg("source_name"), py::arg("base_dir"), py::arg("quick"));
  m.def(
      "_design_pending",
      [](const std::string& text, const std::string& source_name, const fs::path& base_dir,
         bool quick, std::size_t row, const fs::path& dir) {
        py::gil_scoped_release release;
        const ex::DatasetDesign d = design(text, source_name, base_dir, quick);
        return learn::pendingDatasetMaps(rowParams(d, row), dir);
      },
      py::arg("design_text"), py::arg("source_name"), py::arg("base_dir"), py::arg("quick"),
      py::arg("row"), py::arg("dir"));
  m.def(
      "_design_map",
      [](const std::string& text, const std::string& source_name, const fs::path& base_dir,
         bool quick, std::size_t row, int j, const fs::path& shards) {
        py::gil_scoped_release release;
        const ex::DatasetDesign d = design(text, source_name, base_dir, quick);
        const learn::DatasetMapReport r = learn::generateDatasetMap(rowParams(d, row), j, shards);
        return r.samples;
      },
      py::arg("design_text"), py::arg("source_name"), py::arg("base_dir"), py::arg("quick"),
      py::arg("row"), py::arg("j"), py::arg("shards"));
  m.def(
      "_design_finish",
      [](const std::string& text, const std::string& source_name, const fs::path& base_dir,
         bool quick, const fs::path& out) {
        py::gil_scoped_release release;
        const ex::DatasetDesign d = design(text, source_name, base_dir, quick);
        std::size_t samples = 0;
        for (const ex::DesignRowSummary& r : ex::generateDesign(d, out, 1)) {
          samples += r.summary.samples;
        }
        return samples;
      },
      py::arg("design_text"), py::arg("source_name"), py::arg("base_dir"), py::arg("quick"),
      py::arg("out"));
}

}  // namespace scout::python
