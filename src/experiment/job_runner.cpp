#include "scout/experiment/job_runner.hpp"

#include <bit>
#include <cstring>
#include <type_traits>

#include "scout/core/error.hpp"
#include "scout/experiment/store.hpp"
#include "scout/rollout/planner_factory.hpp"

namespace scout::experiment {

struct JobRunner::Impl {
  const ExperimentConfig& config;
  // One instance of every planner's model: predict() writes into the instance.
  std::vector<std::unique_ptr<FutureReturnModel>> models;
  // The last map built.
  std::size_t set = SIZE_MAX;
  std::string group;
  int index = -1;
  OccupancyGrid grid;
  std::optional<Cell> marked_start;  // the start the map file marks
};

JobRunner::JobRunner(const ExperimentConfig& config, const ModelFiles* models)
    : impl_(std::make_unique<Impl>(Impl{config, {}, SIZE_MAX, {}, -1, {}, std::nullopt})) {
  const ModelFiles& files = models != nullptr ? *models : noModelFiles();
  for (const PlannerSpec& p : config.planners) impl_->models.push_back(files.load(p));
}

JobRunner::~JobRunner() = default;

JobOutcome JobRunner::run(const Job& job) {
  Impl& m = *impl_;
  if (m.set != job.set_index || m.group != job.map_group || m.index != job.map_index) {
    JobMap built = buildJobMap(m.config, job);
    m.grid = std::move(built.truth);
    m.marked_start = built.marked_start;
    m.set = job.set_index;
    m.group = job.map_group;
    m.index = job.map_index;
  }
  JobOutcome out{job.key, m.grid.width(), m.grid.height(), std::nullopt, {}};
  out.start = jobStart(m.config, job, m.grid, m.marked_start);
  if (out.start) {
    // Every planner gets the true map; only "bound" uses it.
    const auto planner =
        makePlanner(m.config.planners[job.planner_index].config, m.config.world.sensor,
                    PlannerResources{m.models[job.planner_index].get(), &m.grid,
                                     m.config.world.done_unexplored});
    out.record = runEpisode(m.grid, *out.start, *planner, jobEpisodeParams(m.config, job));
  } else {
    out.record.fail(EpisodeStatus::NoStartCell, "the map has no free cell to start from");
  }
  out.record.trajectory = {};
  return out;
}

namespace {

// "SJO" and the format version.
constexpr char kMagic[4] = {'S', 'J', 'O', '1'};

static_assert(std::endian::native == std::endian::little, "the outcome format is little-endian");

class Writer {
 public:
  template <typename T>
  void put(T value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto at = out_.size();
    out_.resize(at + sizeof(T));
    std::memcpy(out_.data() + at, &value, sizeof(T));
  }
  void putBytes(std::string_view s) {
    put<std::uint64_t>(s.size());
    out_.append(s);
  }
  std::string& text() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  template <typename T>
  T get() {
    need(sizeof(T));
    T value;
    std::memcpy(&value, in_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  std::string_view getBytes() {
    const auto n = get<std::uint64_t>();
    need(n);
    const std::string_view s = in_.substr(at_, n);
    at_ += n;
    return s;
  }
  void expect(std::string_view magic) {
    need(magic.size());
    if (in_.substr(at_, magic.size()) != magic) {
      throw Error("job outcomes: not scout's outcome format (or another version of it)");
    }
    at_ += magic.size();
  }
  [[nodiscard]] bool done() const noexcept { return at_ == in_.size(); }

 private:
  void need(std::size_t n) const {
    if (in_.size() - at_ < n) throw Error("job outcomes: truncated bytes");
  }
  std::string_view in_;
  std::size_t at_ = 0;
};

}  // namespace

std::string encodeJobOutcomes(const std::vector<JobOutcome>& outcomes) {
  Writer w;
  w.text().append(kMagic, sizeof kMagic);
  w.put<std::uint64_t>(outcomes.size());
  for (const JobOutcome& o : outcomes) {
    const EpisodeRecord& r = o.record;
    w.putBytes(o.job_key);
    w.put<std::int32_t>(o.width);
    w.put<std::int32_t>(o.height);
    w.put<std::uint8_t>(o.start ? 1 : 0);
    w.put<std::int32_t>(o.start ? o.start->x : -1);
    w.put<std::int32_t>(o.start ? o.start->y : -1);
    w.put<std::uint8_t>(static_cast<std::uint8_t>(r.status));
    w.putBytes(r.failure);
    for (const std::int64_t v : {r.steps, r.diagonal_steps, r.decisions, r.replans, r.fallbacks,
                                 r.exhaustive, r.expansions, static_cast<std::int64_t>(r.coverable),
                                 static_cast<std::int64_t>(r.reachable), r.steps_to[0],
                                 r.steps_to[1], r.steps_to[2], r.steps_to[3]}) {
      w.put<std::int64_t>(v);
    }
    w.put<double>(r.wall_time_s);
    w.put<double>(r.decision_time_s);
    w.putBytes(encodeCurve(r.covered));
  }
  return std::move(w.text());
}

std::vector<JobOutcome> decodeJobOutcomes(std::string_view bytes) {
  Reader in(bytes);
  in.expect(std::string_view(kMagic, sizeof kMagic));
  const auto n = in.get<std::uint64_t>();
  std::vector<JobOutcome> out;
  for (std::uint64_t i = 0; i < n; ++i) {
    JobOutcome o;
    EpisodeRecord& r = o.record;
    o.job_key = std::string(in.getBytes());
    o.width = in.get<std::int32_t>();
    o.height = in.get<std::int32_t>();
    const bool has_start = in.get<std::uint8_t>() != 0;
    const Cell start{in.get<std::int32_t>(), in.get<std::int32_t>()};
    if (has_start) o.start = start;
    r.status = static_cast<EpisodeStatus>(in.get<std::uint8_t>());
    r.failure = std::string(in.getBytes());
    r.steps = in.get<std::int64_t>();
    r.diagonal_steps = in.get<std::int64_t>();
    r.decisions = in.get<std::int64_t>();
    r.replans = in.get<std::int64_t>();
    r.fallbacks = in.get<std::int64_t>();
    r.exhaustive = in.get<std::int64_t>();
    r.expansions = in.get<std::int64_t>();
    r.coverable = static_cast<std::size_t>(in.get<std::int64_t>());
    r.reachable = static_cast<std::size_t>(in.get<std::int64_t>());
    for (std::int64_t& s : r.steps_to) s = in.get<std::int64_t>();
    r.wall_time_s = in.get<double>();
    r.decision_time_s = in.get<double>();
    r.covered = decodeCurve(in.getBytes());
    out.push_back(std::move(o));
  }
  if (!in.done()) throw Error("job outcomes: trailing bytes after the last outcome");
  return out;
}

}  // namespace scout::experiment
