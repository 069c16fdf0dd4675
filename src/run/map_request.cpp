#include "scout/run/map_request.hpp"

namespace scout::run {

MapGeneratorParams toGeneratorParams(const MapRequest& o) {
  const int width = o.width > 0 ? o.width : o.size;
  const int height = o.height > 0 ? o.height : o.size;
  MapGeneratorParams params = defaultMapGeneratorParams(o.generator);
  if (auto* p = std::get_if<RandomRectanglesParams>(&params)) {
    p->width = width;
    p->height = height;
    p->max_obstacle_size = o.max_obstacle_size;
    if (o.density >= 0) p->density_min = p->density_max = o.density;
    if (o.density_min >= 0) p->density_min = o.density_min;
    if (o.density_max >= 0) p->density_max = o.density_max;
  } else if (auto* r = std::get_if<RoomsParams>(&params)) {
    *r = o.rooms;
    r->width = width;
    r->height = height;
  } else if (auto* m = std::get_if<MazeParams>(&params)) {
    *m = o.maze;
    m->width = width;
    m->height = height;
  } else if (auto* f = std::get_if<FloorplanParams>(&params)) {
    *f = o.floorplan;
    f->width = width;
    f->height = height;
  }
  return params;
}

}  // namespace scout::run
