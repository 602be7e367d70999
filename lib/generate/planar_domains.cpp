// Planar domains: the unit disk with round holes (Delaunay mesh).
#include <cmath>
#include <numbers>
#include <numeric>
#include <set>

#include "core/error.hpp"
#include "generate/planar_delaunay.hpp"
#include "generate/reference_surfaces.hpp"

namespace pm {

Surface disk_with_holes(const std::vector<DiskHole>& holes, int resolution) {
  constexpr double pi = std::numbers::pi;
  if (resolution < 4 || resolution > 4000) throw Error(ErrorCode::usage, "disk_with_holes needs resolution in [4, 4000]");
  const double h = 1.0 / resolution;
  for (size_t i = 0; i < holes.size(); ++i) {
    const auto& H = holes[i];
    std::string which = "hole " + std::to_string(i);
    if (!(H.radius >= h) || !std::isfinite(H.center[0]) || !std::isfinite(H.center[1]))
      throw Error(ErrorCode::usage, "hole radius must be at least the mesh size 1/resolution", which);
    if (std::hypot(H.center[0], H.center[1]) + H.radius > 1 - 2 * h)
      throw Error(ErrorCode::usage, "hole must stay 2/resolution inside the unit circle", which);
    for (size_t j = 0; j < i; ++j) {
      const auto& G = holes[j];
      if (std::hypot(H.center[0] - G.center[0], H.center[1] - G.center[1]) < H.radius + G.radius + 2 * h)
        throw Error(ErrorCode::usage, "holes must be 2/resolution apart", which + " and hole " + std::to_string(j));
    }
  }
  std::vector<std::array<double, 2>> pts;
  // Circle k: 0 = outer (counter-clockwise is D on the left), k >= 1 = hole k - 1 (D on the right).
  std::vector<std::pair<int, int>> circle_range;  // [first, first + count) in pts
  auto sample_circle = [&](std::array<double, 2> c, double radius, int minimum) {
    int count = std::max(minimum, (int)std::ceil(2 * pi * radius / h));
    circle_range.push_back({(int)pts.size(), count});
    for (int s = 0; s < count; ++s) {
      double angle = 2 * pi * s / count;
      pts.push_back({c[0] + radius * std::cos(angle), c[1] + radius * std::sin(angle)});
    }
  };
  sample_circle({0.0, 0.0}, 1.0, 16);
  for (const auto& H : holes) sample_circle(H.center, H.radius, 8);
  for (const auto& H : holes) pts.push_back(H.center);  // keeps the hole fans non-degenerate
  const double row = h * std::sqrt(3.0) / 2;
  const int rows = (int)std::ceil(1.0 / row);
  for (int k = -rows; k <= rows; ++k)
    for (int l = -resolution - 1; l <= resolution + 1; ++l) {
      std::array<double, 2> p{(l + (k % 2 != 0 ? 0.5 : 0.0)) * h, k * row};
      bool keep = 1 - std::hypot(p[0], p[1]) >= 0.75 * h;
      for (const auto& H : holes) keep = keep && std::hypot(p[0] - H.center[0], p[1] - H.center[1]) - H.radius >= 0.75 * h;
      if (keep) pts.push_back(p);
    }
  // Interior points (lattice, hole centres) first, then the circle samples (see the predicate
  // note of delaunay_triangulation).
  std::vector<int> order;
  for (int v = circle_range.back().first + circle_range.back().second; v < (int)pts.size(); ++v) order.push_back(v);
  for (int v = 0; v < circle_range.back().first + circle_range.back().second; ++v) order.push_back(v);
  auto triangles = generate_detail::delaunay_triangulation(pts, order);

  auto inside_domain = [&](double x, double y) {
    if (std::hypot(x, y) >= 1) return false;
    for (const auto& H : holes)
      if (std::hypot(x - H.center[0], y - H.center[1]) <= H.radius) return false;
    return true;
  };
  std::vector<std::array<int, 3>> kept;
  for (auto& t : triangles) {
    double x = (pts[t[0]][0] + pts[t[1]][0] + pts[t[2]][0]) / 3, y = (pts[t[0]][1] + pts[t[1]][1] + pts[t[2]][1]) / 3;
    if (inside_domain(x, y)) kept.push_back(t);
  }
  // Every circle chord must be an edge of the kept triangles, with D on its left.
  std::set<std::pair<int, int>> directed;
  for (auto& t : kept)
    for (int c = 0; c < 3; ++c) directed.insert({t[c], t[(c + 1) % 3]});
  for (size_t k = 0; k < circle_range.size(); ++k) {
    auto [first, count] = circle_range[k];
    for (int s = 0; s < count; ++s) {
      int a = first + s, b = first + (s + 1) % count;
      if (k > 0) std::swap(a, b);
      if (!directed.count({a, b}))
        throw Error(ErrorCode::internal, "disk_with_holes: a boundary chord is missing from the mesh",
                    "circle " + std::to_string(k));
    }
  }
  // Compact numbering: the used points in their order (hole centres drop out).
  std::vector<int> new_index(pts.size(), -1);
  for (auto& t : kept)
    for (int v : t) new_index[v] = 0;
  Surface s;
  for (size_t v = 0; v < pts.size(); ++v)
    if (new_index[v] == 0) {
      new_index[v] = (int)s.positions.size();
      s.positions.push_back({pts[v][0], pts[v][1], 0.0});
    }
  for (auto& t : kept)
    for (int& v : t) v = new_index[v];
  s.complex = build_complex((int)s.positions.size(), kept);
  s.complex.check_invariants();
  s.input_vertex.resize(s.positions.size());
  std::iota(s.input_vertex.begin(), s.input_vertex.end(), 0);
  s.input_face.resize(kept.size());
  std::iota(s.input_face.begin(), s.input_face.end(), 0);
  return s;
}

}  // namespace pm
