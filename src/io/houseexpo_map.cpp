#include "scout/io/houseexpo_map.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "file_access.hpp"
#include "scout/core/error.hpp"
#include "text_reader.hpp"

namespace scout::io {

void HouseExpoParams::validate() const { requireInRange("resolution", resolution, 0.005, 10.0); }

namespace {

using Json = nlohmann::json;

constexpr std::size_t kMaxVertices = 20000;
constexpr double kMaxSide = 65536;  // cells

struct Point {
  double x;
  double y;
  friend bool operator==(const Point&, const Point&) = default;
};

class PlanReader {
 public:
  explicit PlanReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ParseError(file_, "key '" + key + "': " + what);
  }

  double number(const Json& node, const std::string& key) const {
    if (!node.is_number()) fail(key, "expected a number, got " + std::string(node.type_name()));
    const double v = node.get<double>();
    if (!std::isfinite(v)) fail(key, "expected a finite number");
    return v;
  }

  Point point(const Json& node, const std::string& key) const {
    if (!node.is_array() || node.size() != 2) fail(key, "expected a pair [x, y] of numbers");
    return {number(node[0], key), number(node[1], key)};
  }

 private:
  std::string file_;
};

// Sign of the cross product (b - a) x (c - a): > 0 counter-clockwise.
int orientation(Point a, Point b, Point c) {
  const double v = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  return (v > 0) - (v < 0);
}

bool onSegment(Point a, Point b, Point p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// Whether the closed segments ab and cd share a point.
bool segmentsMeet(Point a, Point b, Point c, Point d) {
  const int o1 = orientation(a, b, c);
  const int o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a);
  const int o4 = orientation(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && onSegment(a, b, c)) || (o2 == 0 && onSegment(a, b, d)) ||
         (o3 == 0 && onSegment(c, d, a)) || (o4 == 0 && onSegment(c, d, b));
}

// Neighbouring edges ab and bc overlap when c lies on ab beyond b's side, or a on bc.
bool neighboursOverlap(Point a, Point b, Point c) {
  if (orientation(a, b, c) != 0) return false;
  const double dot = (a.x - b.x) * (c.x - b.x) + (a.y - b.y) * (c.y - b.y);
  return dot > 0;  // a and c on the same side of b: the edges fold back onto each other
}

// The first pair of edges (i, j) that makes the polygon not simple, or false.
bool findSelfIntersection(const std::vector<Point>& p, std::size_t& ei, std::size_t& ej) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point a = p[i];
    const Point b = p[(i + 1) % n];
    if (neighboursOverlap(a, b, p[(i + 2) % n])) {
      ei = i;
      ej = (i + 1) % n;
      return true;
    }
    const double ax0 = std::min(a.x, b.x), ax1 = std::max(a.x, b.x);
    const double ay0 = std::min(a.y, b.y), ay1 = std::max(a.y, b.y);
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing edge
      const Point c = p[j];
      const Point d = p[(j + 1) % n];
      if (std::max(c.x, d.x) < ax0 || std::min(c.x, d.x) > ax1 || std::max(c.y, d.y) < ay0 ||
          std::min(c.y, d.y) > ay1) {
        continue;
      }
      if (segmentsMeet(a, b, c, d)) {
        ei = i;
        ej = j;
        return true;
      }
    }
  }
  return false;
}

// Coordinates in cell units, snapped to an integer within rounding error so
// that 0.3 m / 0.1 m is cell boundary 3, not 2.9999999999999996.
double toCells(double metres, double origin, double resolution) {
  const double u = (metres - origin) / resolution;
  const double r = std::round(u);
  return std::abs(u - r) < 1e-9 * std::max(1.0, std::abs(u)) ? r : u;
}

// Marks every cell whose open interior segment pq passes through. An edge
// along a cell boundary marks nothing: the cell on its outer side has its
// centre outside and is Occupied anyway, and the one inside keeps its full
// width, so an axis-aligned plan on the grid loses no free cell.
void markSegment(Point p, Point q, Grid<CellState>& cells) {
  const auto mark = [&cells](int x, int y) {
    if (cells.contains(Cell{x, y})) cells(Cell{x, y}) = CellState::Occupied;
  };
  // Rows r with (r, r + 1) meeting the open interval (lo, hi), lo < hi.
  const auto rows = [](double lo, double hi, int& first, int& last) {
    first = static_cast<int>(std::floor(lo));
    last = static_cast<int>(std::ceil(hi)) - 1;
  };
  if (p.x > q.x) std::swap(p, q);
  if (p.x == q.x) {  // vertical: inside one column unless on a column boundary
    if (p.x == std::floor(p.x)) return;
    int first = 0;
    int last = 0;
    rows(std::min(p.y, q.y), std::max(p.y, q.y), first, last);
    for (int y = first; y <= last; ++y) mark(static_cast<int>(std::floor(p.x)), y);
    return;
  }
  if (p.y == q.y) {  // horizontal: inside one row unless on a row boundary
    if (p.y == std::floor(p.y)) return;
    const int y = static_cast<int>(std::floor(p.y));
    for (int x = static_cast<int>(std::floor(p.x)); x <= static_cast<int>(std::ceil(q.x)) - 1;
         ++x) {
      mark(x, y);
    }
    return;
  }
  const double slope = (q.y - p.y) / (q.x - p.x);
  const int c0 = static_cast<int>(std::floor(p.x));
  const int c1 = static_cast<int>(std::ceil(q.x)) - 1;
  for (int c = c0; c <= c1; ++c) {
    const double xa = std::max(p.x, static_cast<double>(c));
    const double xb = std::min(q.x, static_cast<double>(c + 1));
    if (!(xa < xb)) continue;
    // The same formula on both sides of a column boundary, so neighbouring
    // columns agree on where the edge crosses it.
    const double ya = xa == p.x ? p.y : p.y + (xa - p.x) * slope;
    const double yb = xb == q.x ? q.y : p.y + (xb - p.x) * slope;
    int first = 0;
    int last = 0;
    rows(std::min(ya, yb), std::max(ya, yb), first, last);
    for (int y = first; y <= last; ++y) mark(c, y);
  }
}

// Even-odd rule along the row of cell centres y + 0.5: sets cells whose
// centre lies inside the polygon to Free. A centre is never on an edge that
// matters, since touched cells are marked Occupied afterwards.
void fillInside(const std::vector<Point>& poly, Grid<CellState>& cells) {
  std::vector<double> crossings;
  const std::size_t n = poly.size();
  for (int y = 0; y < cells.height(); ++y) {
    const double yc = y + 0.5;
    crossings.clear();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const Point a = poly[i];
      const Point b = poly[j];
      if ((a.y > yc) != (b.y > yc))
        crossings.push_back(a.x + (yc - a.y) * (b.x - a.x) / (b.y - a.y));
    }
    std::sort(crossings.begin(), crossings.end());
    for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
      // Centres x + 0.5 in (crossings[k], crossings[k + 1]).
      const int x0 = static_cast<int>(std::ceil(crossings[k] - 0.5));
      const int x1 = static_cast<int>(std::floor(crossings[k + 1] - 0.5));
      for (int x = std::max(x0, 0); x <= std::min(x1, cells.width() - 1); ++x) {
        cells(Cell{x, y}) = CellState::Free;
      }
    }
  }
}

}  // namespace

MapFile readHouseExpoMap(const std::filesystem::path& path, const HouseExpoParams& params) {
  params.validate();
  const std::string file = path.string();
  const std::string bytes = detail::readFileBytes(path);
  Json root;
  try {
    root = Json::parse(bytes);
  } catch (const Json::parse_error& e) {
    throw ParseError(file, ParseError::ByteOffset{e.byte}, "not valid JSON");
  } catch (const Json::exception& e) {
    // A number beyond a double's range (out_of_range 406) is found while
    // parsing but is not a parse_error (found by fuzz_houseexpo).
    throw ParseError(file, std::string("not valid JSON: ") + e.what());
  }
  const PlanReader r(file);
  if (!root.is_object()) throw ParseError(file, "expected a JSON object (a HouseExpo plan)");
  if (!root.contains("verts")) r.fail("verts", "missing (the polygon of the free space [m])");
  const Json& verts = root["verts"];
  if (!verts.is_array()) r.fail("verts", "expected an array of [x, y] pairs");
  if (verts.size() > kMaxVertices) {
    r.fail("verts", std::to_string(verts.size()) + " vertices, more than the limit of " +
                        std::to_string(kMaxVertices));
  }
  std::vector<Point> poly;
  for (std::size_t i = 0; i < verts.size(); ++i) {
    const Point p = r.point(verts[i], "verts[" + std::to_string(i) + "]");
    if (poly.empty() || !(poly.back() == p)) poly.push_back(p);
  }
  while (poly.size() > 1 && poly.back() == poly.front()) poly.pop_back();  // explicitly closed
  if (poly.size() < 3) {
    r.fail("verts", "expected a polygon of at least 3 distinct vertices, got " +
                        std::to_string(poly.size()));
  }
  std::size_t ei = 0;
  std::size_t ej = 0;
  if (findSelfIntersection(poly, ei, ej)) {
    r.fail("verts", "the polygon intersects itself: edge " + std::to_string(ei) + " (verts[" +
                        std::to_string(ei) + "] to verts[" +
                        std::to_string((ei + 1) % poly.size()) + "]) meets edge " +
                        std::to_string(ej) + " (distinct vertices counted)");
  }
  Point lo = poly.front();
  Point hi = poly.front();
  for (const Point p : poly) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  if (root.contains("bbox")) {
    const Json& box = root["bbox"];
    if (!box.is_object() || !box.contains("min") || !box.contains("max")) {
      r.fail("bbox", "expected {\"min\": [x, y], \"max\": [x, y]}");
    }
    const Point bmin = r.point(box["min"], "bbox.min");
    const Point bmax = r.point(box["max"], "bbox.max");
    constexpr double kSlack = 1e-6;  // [m]
    if (lo.x < bmin.x - kSlack || lo.y < bmin.y - kSlack || hi.x > bmax.x + kSlack ||
        hi.y > bmax.y + kSlack) {
      r.fail("bbox", "does not contain every vertex of verts");
    }
  }
  if (root.contains("room_category") && !root["room_category"].is_object()) {
    r.fail("room_category", "expected an object (room type -> list of boxes)");
  }
  const double res = params.resolution;
  const double span_x = (hi.x - lo.x) / res;
  const double span_y = (hi.y - lo.y) / res;
  if (!(span_x + 3 <= kMaxSide && span_y + 3 <= kMaxSide)) {
    r.fail("verts", "extent " + formatNumber(hi.x - lo.x) + " x " + formatNumber(hi.y - lo.y) +
                        " m at " + formatNumber(res) + " m per cell is more than " +
                        formatNumber(kMaxSide) + " cells a side");
  }
  const double x0 = (std::floor(lo.x / res) - 1) * res;
  const double y0 = (std::floor(lo.y / res) - 1) * res;
  std::vector<Point> cells_poly;
  cells_poly.reserve(poly.size());
  for (const Point p : poly) cells_poly.push_back({toCells(p.x, x0, res), toCells(p.y, y0, res)});
  double max_x = 0;
  double max_y = 0;
  for (const Point p : cells_poly) {
    max_x = std::max(max_x, p.x);
    max_y = std::max(max_y, p.y);
  }
  const auto width = static_cast<std::uint64_t>(std::floor(max_x)) + 2;
  const auto height = static_cast<std::uint64_t>(std::floor(max_y)) + 2;
  if (const auto why = detail::tooManyCells(width, height)) r.fail("verts", *why);
  Grid<CellState> cells(static_cast<int>(width), static_cast<int>(height), CellState::Occupied);
  // Free where the centre is inside, then every touched cell back to Occupied.
  fillInside(cells_poly, cells);
  for (std::size_t i = 0; i < cells_poly.size(); ++i) {
    markSegment(cells_poly[i], cells_poly[(i + 1) % cells_poly.size()], cells);
  }
  // Row 0 is the top of the map (largest y), as in ROS maps, so that `origin`
  // is the lower-left corner as ROS defines it.
  Grid<CellState> flipped(cells.width(), cells.height());
  for (int y = 0; y < cells.height(); ++y) {
    for (int x = 0; x < cells.width(); ++x) {
      flipped(Cell{x, cells.height() - 1 - y}) = cells(Cell{x, y});
    }
  }
  MapFile out{std::move(flipped), {}, std::nullopt};
  out.ros.resolution = res;
  out.ros.origin = {x0, y0, 0.0};
  return out;
}

}  // namespace scout::io
