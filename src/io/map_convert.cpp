#include "scout/io/map_convert.hpp"

#include "file_access.hpp"
#include "scout/core/error.hpp"
#include "scout/grid/resample.hpp"

namespace scout::io {

void MapConvertParams::validate() const {
  requireInRange("resolution", resolution, 1e-9, 1e9);
  if (source_resolution != 0) requireInRange("source resolution", source_resolution, 1e-9, 1e9);
  read.validate();
}

MapConvertResult convertMap(const std::filesystem::path& in, const std::filesystem::path& out,
                            const MapConvertParams& params) {
  params.validate();
  const MapFile file = readMap(in, params.read);
  const std::string ext = detail::lowerExtension(in);
  const bool has_resolution = ext == ".yaml" || ext == ".yml" || ext == ".json";
  MapConvertResult result;
  result.width = file.cells.width();
  result.height = file.cells.height();
  result.source_resolution = params.source_resolution != 0 ? params.source_resolution
                             : has_resolution              ? file.ros.resolution
                                                           : 1.0;
  result.cells = coarsen(file.cells, result.source_resolution, params.resolution);
  RosMetadata ros = file.ros;
  ros.resolution = params.resolution;
  ros.origin[1] +=
      result.height * result.source_resolution - result.cells.height() * params.resolution;
  writeMap(out, result.cells, ros);
  return result;
}

}  // namespace scout::io
