#include "scout/experiment/slurm.hpp"

#include <fstream>
#include <sstream>
#include <vector>

#include "scout/core/error.hpp"
#include "scout/experiment/config.hpp"

namespace scout::experiment {

namespace fs = std::filesystem;

namespace {

// Slurm's option values: no spaces, quotes or newlines (they go into #SBATCH lines).
void requireSbatchValue(const char* option, const std::string& value) {
  for (const char c : value) {
    if (c == ' ' || c == '\n' || c == '\t' || c == '\'' || c == '"' || c == '#') {
      throw ParameterError(option, value, "a Slurm value without spaces, quotes or '#'");
    }
  }
}

fs::path absolutePath(const fs::path& p) {
  return p.empty() ? p : fs::absolute(p).lexically_normal();
}

void header(std::ostream& out, const SlurmArrayParams& p, const std::string& name,
            const fs::path& logs, const std::string& log_pattern) {
  out << "#!/bin/bash\n";
  out << "#SBATCH --job-name=" << name << '\n';
  if (!p.partition.empty()) out << "#SBATCH --partition=" << p.partition << '\n';
  if (!p.time.empty()) out << "#SBATCH --time=" << p.time << '\n';
  out << "#SBATCH --output=" << (logs / log_pattern).string() << '\n';
}

}  // namespace

void SlurmArrayParams::validate() const {
  if (config.empty()) throw ParameterError("config", "\"\"", "an experiment config file");
  if (db.empty()) throw ParameterError("--db", "\"\"", "a results database file");
  requireInRange("--array", array, 1, 100000);
  requireInRange("--cpus", cpus, 1, 256);
  requireSbatchValue("--time", time);
  requireSbatchValue("--partition", partition);
  requireSbatchValue("--job-name", job_name);
  for (const auto& [option, path] :
       {std::pair{"--db", db}, std::pair{"--work-dir", work_dir}, std::pair{"config", config}}) {
    requireSbatchValue(option, path.string());
  }
}

std::string shellQuote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

SlurmScripts slurmArrayScripts(const SlurmArrayParams& p, const std::string& config_name) {
  p.validate();
  const std::string name = p.job_name.empty() ? "scout-" + config_name : p.job_name;
  requireSbatchValue("--job-name", name);
  const fs::path db = absolutePath(p.db);
  fs::path work = absolutePath(p.work_dir);
  if (work.empty()) work = db.parent_path() / (db.stem().string() + "-shards");
  const fs::path logs = work / "logs";
  const fs::path config = absolutePath(p.config);
  // A bare name ("scout") is looked up on the PATH of the node.
  const fs::path scout = p.scout.has_parent_path() ? absolutePath(p.scout) : p.scout;
  const std::string k = std::to_string(p.array);
  const std::string shard_db = "shard-${I}-of-" + k + ".db";

  SlurmScripts s;
  {
    std::ostringstream out;
    header(out, p, name, logs, "%x-%a.out");
    out << "#SBATCH --array=1-" << k << '\n';
    out << "#SBATCH --cpus-per-task=" << p.cpus << '\n';
    out << "# Task I of " << k << " runs shard I/" << k << " of " << config.string()
        << " into its own database; merge.sbatch merges them into " << db.string() << ".\n";
    out << "set -euo pipefail\n";
    out << "I=\"${SLURM_ARRAY_TASK_ID:?run by sbatch --array (or set SLURM_ARRAY_TASK_ID)}\"\n";
    out << "mkdir -p " << shellQuote(logs.string()) << '\n';
    out << "exec " << shellQuote(scout.string()) << " experiment run "
        << shellQuote(config.string()) << " --db " << shellQuote(work.string()) << "/\"" << shard_db
        << "\" --shard \"${I}/" << k << "\" --jobs " << p.cpus << " --progress lines\n";
    s.array = out.str();
  }
  {
    std::ostringstream out;
    header(out, p, name + "-merge", logs, "%x.out");
    out << "# After every task of array.sbatch: the " << k << " shard databases into "
        << db.string() << ".\n";
    out << "set -euo pipefail\n";
    out << "shards=()\n";
    out << "for I in $(seq 1 " << k << "); do shards+=(" << shellQuote(work.string()) << "/\""
        << shard_db << "\"); done\n";
    out << "exec " << shellQuote(scout.string()) << " experiment merge " << shellQuote(db.string())
        << " \"${shards[@]}\"\n";
    s.merge = out.str();
  }
  {
    std::ostringstream out;
    out << "#!/bin/bash\n";
    out << "# Submits the array, then the merge once every array task succeeded.\n";
    out << "set -euo pipefail\n";
    out << "here=\"$(cd \"$(dirname \"$0\")\" && pwd)\"\n";
    out << "mkdir -p " << shellQuote(logs.string()) << '\n';
    out << "array=\"$(sbatch --parsable \"$here/array.sbatch\")\"\n";
    out << "array=\"${array%%;*}\"\n";
    out << "merge=\"$(sbatch --parsable --dependency=afterok:\"$array\" "
           "\"$here/merge.sbatch\")\"\n";
    out << "echo \"submitted array job $array (" << k
        << " tasks) and merge job ${merge%%;*} (after it)\"\n";
    s.submit = out.str();
  }
  return s;
}

std::vector<fs::path> writeSlurmScripts(const SlurmScripts& scripts, const fs::path& dir) {
  fs::create_directories(dir);
  std::vector<fs::path> paths;
  for (const auto& [file, text] :
       {std::pair{"array.sbatch", &scripts.array}, std::pair{"merge.sbatch", &scripts.merge},
        std::pair{"submit.sh", &scripts.submit}}) {
    const fs::path path = dir / file;
    {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out << *text;
      if (!out) throw Error(path.string() + ": write failed");
    }
    fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                    fs::perm_options::add);
    paths.push_back(path);
  }
  return paths;
}

}  // namespace scout::experiment
