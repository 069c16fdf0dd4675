#pragma once
/// How the experiment library gets at the planners' model files: the config
/// reader asks where a file is and has it checked, the runner has a copy
/// loaded per worker. The library itself loads no model, so reading,
/// expanding and storing experiments needs no libtorch; the implementation
/// with scout::learn (H3 models, cost-to-go models) is learnModelFiles() of
/// experiment/learn_model_files.hpp, in its own target.

#include <filesystem>
#include <memory>
#include <string>

#include "scout/heuristic/future_return.hpp"

namespace scout::experiment {

struct PlannerSpec;

class ModelFiles {
 public:
  virtual ~ModelFiles() = default;
  /// The file that `model = "text"` of planner `planner` names: the path when
  /// absolute, else beside the config (`base_dir`), then among the shipped
  /// files (core/data_dir.hpp), so configs in any folder can name the shipped
  /// "models/h3_d40_T1.pt". Throws Error naming the places looked at.
  [[nodiscard]] virtual std::filesystem::path resolve(const std::string& planner,
                                                      const std::string& text,
                                                      const std::filesystem::path& base_dir) const;
  /// Loads the planner's model once to check it (the file loads, its d equals
  /// model.d when that is given, it suits the planner) and fills model.d and
  /// model.hash. Throws Error naming the planner and the file.
  virtual void check(PlannerSpec& planner) const = 0;
  /// A new instance of the planner's model, or null when it has none. Every
  /// thread needs its own: predict() writes into a buffer of the instance.
  [[nodiscard]] virtual std::unique_ptr<FutureReturnModel> load(
      const PlannerSpec& planner) const = 0;
};

/// Model files for programs without models: check() and load() throw Error
/// for a planner with a model (load() of one without returns null). The
/// default of the config reader and the runner.
const ModelFiles& noModelFiles();

/// FNV-1a 64 of the file's bytes, 16 hex digits (ModelSpec::hash).
std::string modelFileHash(const std::filesystem::path& file);

}  // namespace scout::experiment
