#pragma once
/// Merging the results databases of shards (or of several machines) into one.

#include <filesystem>
#include <vector>

namespace scout::experiment {

struct MergeSummary {
  std::size_t inputs = 0;
  std::size_t added = 0;      ///< rows copied into the output
  std::size_t identical = 0;  ///< rows present in more than one input, identical outcome
  std::size_t jobs = 0;       ///< jobs in the job list
  std::size_t results = 0;    ///< rows in the output after the merge
};

/// Merges `inputs` into `output`. The output may be new (it takes the job list
/// of the first input) or an existing database; every database must have the
/// same job-list fingerprint (the same config, extended the same way). Rows
/// are copied by job key; a job present in two databases must have the same
/// outcome (every column except timings), else scout::Error names it and the
/// output is left as it was (a new output is removed).
MergeSummary mergeDatabases(const std::filesystem::path& output,
                            const std::vector<std::filesystem::path>& inputs);

}  // namespace scout::experiment
