#include "scout/run/run_map.hpp"

#include "scout/grid/map_generator_json.hpp"

namespace scout::run {

RunMap loadRunMap(const std::filesystem::path& file, const io::MapReadOptions& read,
                  const MapRequest& request, std::uint64_t seed) {
  RunMap out;
  if (file.empty()) {
    const MapGeneratorParams generator = toGeneratorParams(request);
    out.truth = generateMap(generator, seed);
    out.description = mapGeneratorJson(generator);
    return out;
  }
  const io::MapFile map = io::readMap(file, read);
  out.truth = io::toTruth(map.cells);
  out.marked = map.start;
  const std::string ext = file.extension().string();
  if (ext == ".yaml" || ext == ".yml" || ext == ".json") out.resolution = map.ros.resolution;
  out.description["file"] = file.string();
  if (out.resolution != 0) out.description["resolution"] = out.resolution;
  if (read.image_rule != io::ImageRule::Automatic) {
    out.description["image_rule"] = io::toString(read.image_rule);
  }
  if (read.downsample != 1) out.description["downsample"] = read.downsample;
  return out;
}

}  // namespace scout::run
