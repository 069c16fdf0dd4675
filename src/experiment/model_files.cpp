#include "scout/experiment/model_files.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "scout/core/data_dir.hpp"
#include "scout/core/error.hpp"
#include "scout/experiment/config.hpp"
#include "scout/experiment/jobs.hpp"

namespace scout::experiment {

std::filesystem::path ModelFiles::resolve(const std::string& /*planner*/, const std::string& text,
                                          const std::filesystem::path& base_dir) const {
  const std::filesystem::path path(text);
  std::vector<std::filesystem::path> tried;
  if (path.is_absolute()) {
    tried.push_back(path);
  } else {
    tried.push_back(base_dir / path);
    if (const auto share = shareDir()) tried.push_back(*share / path);
  }
  for (const std::filesystem::path& p : tried) {
    if (std::filesystem::is_regular_file(p)) return p.lexically_normal();
  }
  std::string list;
  for (const std::filesystem::path& p : tried) list += (list.empty() ? "" : ", ") + p.string();
  throw Error("no such model file (looked for " + list + ")");
}

namespace {

class NoModelFiles final : public ModelFiles {
 public:
  void check(PlannerSpec& planner) const override {
    if (!planner.model.path.empty()) refuse(planner);
  }
  [[nodiscard]] std::unique_ptr<FutureReturnModel> load(const PlannerSpec& planner) const override {
    if (!planner.model.path.empty()) refuse(planner);
    return nullptr;
  }

 private:
  [[noreturn]] static void refuse(const PlannerSpec& planner) {
    throw Error("planner " + planner.label + ": the model " + planner.model.path.string() +
                " cannot be loaded here (no model files were given; scout::experiment_learn's "
                "learnModelFiles() loads them)");
  }
};

}  // namespace

const ModelFiles& noModelFiles() {
  static const NoModelFiles files;
  return files;
}

std::string modelFileHash(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(bytes.str())));
  return hex;
}

}  // namespace scout::experiment
