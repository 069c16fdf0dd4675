#include "scout/experiment/merge.hpp"

#include <system_error>

#include "scout/core/error.hpp"
#include "scout/experiment/store.hpp"

namespace scout::experiment {

MergeSummary mergeDatabases(const std::filesystem::path& output,
                            const std::vector<std::filesystem::path>& inputs) {
  if (inputs.empty()) throw ParameterError("merge inputs", "none", "at least one database");
  for (const auto& in : inputs) {
    std::error_code ec;
    if (std::filesystem::exists(output) && std::filesystem::equivalent(in, output, ec)) {
      throw ParameterError("merge input", in.string(), "a database other than the output");
    }
    // Open each input once up front, so a bad one is found before writing.
    ResultStore(in, ResultStore::Mode::ReadOnly).requireInitialized();
  }
  const bool fresh = !std::filesystem::exists(output);
  MergeSummary summary;
  summary.inputs = inputs.size();
  try {
    ResultStore out(output, ResultStore::Mode::Create);
    if (!out.initialized()) out.initializeFrom(inputs.front());
    out.requireInitialized();
    const ResultStore::MergeCounts counts = out.mergeFrom(inputs);
    summary.added = counts.added;
    summary.identical = counts.identical;
    summary.jobs = out.jobs().size();
    summary.results = out.resultCount();
  } catch (...) {
    if (fresh) {
      std::error_code ec;
      for (const char* suffix : {"", "-wal", "-shm"}) {
        std::filesystem::remove(output.string() + suffix, ec);
      }
    }
    throw;
  }
  return summary;
}

}  // namespace scout::experiment
