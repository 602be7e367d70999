// Hyperelliptic curves as polyhedral double covers of a doubled flat polygon.
// Proofs: proofs/reference-surfaces.md, "Hyperelliptic covers".
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <set>

#include "core/error.hpp"
#include "generate/double_cover.hpp"
#include "generate/planar_delaunay.hpp"
#include "generate/reference_surfaces.hpp"

namespace pm {
namespace {

using Point = std::array<double, 2>;

double segment_distance(Point p, Point a, Point b) {
  double dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

double segments_distance(Point a, Point b, Point c, Point d) {
  auto cross = [](Point o, Point p, Point q) { return (p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0]); };
  bool crossing = (cross(a, b, c) > 0) != (cross(a, b, d) > 0) && (cross(c, d, a) > 0) != (cross(c, d, b) > 0);
  if (crossing) return 0;
  return std::min({segment_distance(a, c, d), segment_distance(b, c, d), segment_distance(c, a, b), segment_distance(d, a, b)});
}

}  // namespace

Surface hyperelliptic_cover(const std::vector<std::complex<double>>& branch_points, int resolution, double grading) {
  constexpr double pi = std::numbers::pi;
  const int B = static_cast<int>(branch_points.size());
  if (B < 2 || B % 2 != 0 || B > 200) throw Error(ErrorCode::usage, "hyperelliptic_cover needs an even number (2..200) of branch points");
  if (resolution < 4 || resolution > 2000) throw Error(ErrorCode::usage, "hyperelliptic_cover needs resolution in [4, 2000]");
  if (!(grading >= 1.0 && grading <= 8.0)) throw Error(ErrorCode::usage, "hyperelliptic_cover needs grading in [1, 8]");
  std::complex<double> centre = 0;
  for (auto e : branch_points) {
    if (!std::isfinite(e.real()) || !std::isfinite(e.imag())) throw Error(ErrorCode::usage, "branch points must be finite");
    centre += e;
  }
  centre /= double(B);
  double spread = 0;
  for (auto e : branch_points) spread = std::max(spread, std::abs(e - centre));
  if (!(spread > 0)) throw Error(ErrorCode::usage, "branch points must be distinct");
  std::vector<Point> xi;
  for (auto e : branch_points) xi.push_back({(e - centre).real() / spread, (e - centre).imag() / spread});
  const double h = 1.0 / resolution, outer = 3.0;
  for (int i = 0; i < B; ++i)
    for (int j = 0; j < i; ++j)
      if (std::hypot(xi[i][0] - xi[j][0], xi[i][1] - xi[j][1]) < 2 * h)
        throw Error(ErrorCode::usage, "branch points closer than 2 / resolution (after normalisation)",
                    "branch points " + std::to_string(j) + " and " + std::to_string(i));
  const int slits = B / 2;
  for (int s = 0; s < slits; ++s)
    for (int t = 0; t < s; ++t)
      if (segments_distance(xi[2 * s], xi[2 * s + 1], xi[2 * t], xi[2 * t + 1]) < 2 * h)
        throw Error(ErrorCode::usage, "slits closer than 2 / resolution", "slits " + std::to_string(t) + " and " + std::to_string(s));

  // Points: outer circle, branch points, slit samples, grading rings, lattice.
  std::vector<Point> pts;
  const int n_outer = std::max(16, (int)std::ceil(2 * pi * outer / h));
  for (int s = 0; s < n_outer; ++s) pts.push_back({outer * std::cos(2 * pi * s / n_outer), outer * std::sin(2 * pi * s / n_outer)});
  const int first_branch = (int)pts.size();
  for (auto& p : xi) pts.push_back(p);
  const double ring0 = 0.5 * h;
  const int rings = grading > 1 ? std::max(1, (int)std::ceil(std::log(8.0) / std::log(grading))) : 0;
  const int ring_points = grading > 1 ? std::max(8, (int)std::lround(2 * pi / (grading - 1))) : 0;
  std::vector<std::pair<int, int>> slit_chords;  // consecutive slit samples
  for (int s = 0; s < slits; ++s) {
    Point a = xi[2 * s], b = xi[2 * s + 1];
    double length = std::hypot(b[0] - a[0], b[1] - a[1]);
    Point dir{(b[0] - a[0]) / length, (b[1] - a[1]) / length};
    // Distances from a of the interior samples: ring radii near both ends, uniform between.
    std::vector<double> at;
    for (int k = rings - 1; k >= 0; --k) at.push_back(ring0 * std::pow(grading, -k));
    double lo = rings > 0 ? ring0 : 0.0, hi = length - lo;
    int pieces = std::max(1, (int)std::ceil((hi - lo) / h));
    for (int q = 1; q < pieces; ++q) at.push_back(lo + (hi - lo) * q / pieces);
    for (int k = 0; k < rings; ++k) at.push_back(length - ring0 * std::pow(grading, -k));
    int previous = first_branch + 2 * s;
    for (double d : at) {
      int id = (int)pts.size();
      pts.push_back({a[0] + d * dir[0], a[1] + d * dir[1]});
      slit_chords.push_back({previous, id});
      previous = id;
    }
    slit_chords.push_back({previous, first_branch + 2 * s + 1});
  }
  for (int k = 0; k < B && rings > 0; ++k) {
    // The slit leaves branch point k in direction theta; ring points skip that direction.
    const Point& other = xi[k ^ 1];
    double theta = std::atan2(other[1] - xi[k][1], other[0] - xi[k][0]);
    for (int r = 0; r < rings; ++r) {
      double radius = ring0 * std::pow(grading, -r);
      for (int j = 1; j < ring_points; ++j) {
        double angle = theta + 2 * pi * j / ring_points;
        pts.push_back({xi[k][0] + radius * std::cos(angle), xi[k][1] + radius * std::sin(angle)});
      }
    }
  }
  const double row = h * std::sqrt(3.0) / 2;
  const int rows = (int)std::ceil(outer / row);
  const int cols = (int)std::ceil(outer / h) + 1;
  for (int k = -rows; k <= rows; ++k)
    for (int l = -cols; l <= cols; ++l) {
      Point p{(l + (k % 2 != 0 ? 0.5 : 0.0)) * h, k * row};
      bool keep = outer - std::hypot(p[0], p[1]) >= 0.75 * h;
      for (int s = 0; s < slits && keep; ++s) keep = segment_distance(p, xi[2 * s], xi[2 * s + 1]) >= 0.75 * h;
      for (int b = 0; b < B && keep && rings > 0; ++b) keep = std::hypot(p[0] - xi[b][0], p[1] - xi[b][1]) >= 1.0 * h;
      if (keep) pts.push_back(p);
    }
  // Everything strictly inside the outer circle first, its samples last (see the predicate note
  // of delaunay_triangulation).
  std::vector<int> order;
  for (int v = n_outer; v < (int)pts.size(); ++v) order.push_back(v);
  for (int v = 0; v < n_outer; ++v) order.push_back(v);
  auto triangles = generate_detail::delaunay_triangulation(pts, order);
  std::vector<std::array<int, 3>> top;
  for (auto& t : triangles) {
    double x = (pts[t[0]][0] + pts[t[1]][0] + pts[t[2]][0]) / 3, y = (pts[t[0]][1] + pts[t[1]][1] + pts[t[2]][1]) / 3;
    if (std::hypot(x, y) < outer) top.push_back(t);
  }
  std::set<std::pair<int, int>> directed;
  for (auto& t : top)
    for (int c = 0; c < 3; ++c) directed.insert({t[c], t[(c + 1) % 3]});
  for (int s = 0; s < n_outer; ++s)
    if (!directed.count({s, (s + 1) % n_outer}))
      throw Error(ErrorCode::internal, "hyperelliptic_cover: an outer chord is missing from the mesh");
  for (auto [a, b] : slit_chords)
    if (!directed.count({a, b}) || !directed.count({b, a}))
      throw Error(ErrorCode::internal, "hyperelliptic_cover: a slit chord is missing from the mesh");

  // Base sphere: top disk, and its mirror copy (reversed faces) sharing the outer circle.
  const int NP = (int)pts.size();
  auto bottom = [&](int v) { return v < n_outer ? v : NP + v; };
  std::vector<std::array<int, 3>> base = top;
  for (auto& t : top) base.push_back({bottom(t[0]), bottom(t[2]), bottom(t[1])});
  Complex sphere = build_complex(2 * NP, base);  // unused point ids are simply isolated
  const int F = sphere.num_faces();
  std::set<std::pair<int, int>> slit_set;
  for (auto [a, b] : slit_chords) slit_set.insert({std::min(a, b), std::max(a, b)});
  auto planar = [&](int sphere_vertex) { return pts[sphere_vertex < NP ? sphere_vertex : sphere_vertex - NP]; };
  std::vector<char> slit(sphere.num_edges(), 0);
  std::vector<double> sq(sphere.num_edges(), 0.0);
  for (int e = 0; e < sphere.num_edges(); ++e) {
    int h = sphere.edge_halfedge[e], a = sphere.tail(h), b = sphere.head(h);
    slit[e] = slit_set.count({std::min(a, b), std::max(a, b)}) > 0;
    Point p = planar(a), q = planar(b);
    sq[e] = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]);
  }
  (void)F;
  return generate_detail::double_cover(sphere, slit, sq);
}

}  // namespace pm
