#include "generate/planar_delaunay.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.hpp"

namespace pm::generate_detail {
namespace {

using Point = std::array<double, 2>;

double orient_raw(const Point& a, const Point& b, const Point& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

/// Side of c relative to the line a -> b (> 0: left). Evaluated in a canonical order of a and b,
/// so the two triangles on either side of an edge always agree (exactly opposite signs).
double orient(const Point& a, const Point& b, const Point& c) {
  return (a < b) ? orient_raw(a, b, c) : -orient_raw(b, a, c);
}

/// > 0 when d lies inside the circumcircle of the counter-clockwise triangle abc.
double incircle(const Point& a, const Point& b, const Point& c, const Point& d) {
  double ax = a[0] - d[0], ay = a[1] - d[1], bx = b[0] - d[0], by = b[1] - d[1], cx = c[0] - d[0], cy = c[1] - d[1];
  double a2 = ax * ax + ay * ay, b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  return ax * (by * c2 - b2 * cy) - ay * (bx * c2 - b2 * cx) + a2 * (bx * cy - by * cx);
}

struct Triangle {
  std::array<int, 3> v;   // counter-clockwise
  std::array<int, 3> nb;  // nb[i]: triangle across the edge v[i+1] v[i+2], or -1
  bool alive = true;
};

}  // namespace

std::vector<std::array<int, 3>> delaunay_triangulation(const std::vector<Point>& input,
                                                       const std::vector<int>& insertion_order) {
  const int n = static_cast<int>(input.size());
  if (n < 3) return {};
  std::vector<int> order = insertion_order;
  if (order.empty()) {
    order.resize(n);
    std::iota(order.begin(), order.end(), 0);
  }
  if ((int)order.size() != n) throw Error(ErrorCode::internal, "Delaunay insertion order is not a permutation");
  std::vector<Point> pts(n);
  for (int k = 0; k < n; ++k) pts[k] = input[order[k]];
  double lo_x = pts[0][0], hi_x = lo_x, lo_y = pts[0][1], hi_y = lo_y;
  for (auto& p : pts) {
    lo_x = std::min(lo_x, p[0]), hi_x = std::max(hi_x, p[0]);
    lo_y = std::min(lo_y, p[1]), hi_y = std::max(hi_y, p[1]);
  }
  double cx = (lo_x + hi_x) / 2, cy = (lo_y + hi_y) / 2, m = 16 * std::max({hi_x - lo_x, hi_y - lo_y, 1e-300});
  pts.push_back({cx - 2 * m, cy - m});
  pts.push_back({cx + 2 * m, cy - m});
  pts.push_back({cx, cy + 2 * m});
  std::vector<Triangle> tri;
  tri.push_back({{n, n + 1, n + 2}, {-1, -1, -1}, true});

  std::vector<int> cavity, stack, first_of(pts.size(), -1), second_of(pts.size(), -1);
  std::vector<char> in_cavity;
  int last = 0;
  for (int p = 0; p < n; ++p) {
    const Point& q = pts[p];
    // Visibility walk to a triangle containing q.
    // The edge tested first rotates with the step count (a deterministic "stochastic walk"),
    // which cannot cycle forever; after too many steps fall back to a scan.
    int t = last;
    bool found = false;
    for (long steps = 0; steps < 64L + 4 * (long)std::sqrt((double)tri.size()) * 8; ++steps) {
      int next = -1;
      for (int k = 0; k < 3 && next < 0; ++k) {
        int i = (k + steps) % 3;
        const auto& T = tri[t];
        if (orient(pts[T.v[(i + 1) % 3]], pts[T.v[(i + 2) % 3]], q) < 0) next = T.nb[i];
      }
      if (next < 0) {
        found = true;
        break;
      }
      t = next;
    }
    if (!found) {
      t = -1;
      for (int s = 0; s < (int)tri.size() && t < 0; ++s) {
        const auto& T = tri[s];
        if (T.alive && orient(pts[T.v[0]], pts[T.v[1]], q) >= 0 && orient(pts[T.v[1]], pts[T.v[2]], q) >= 0 &&
            orient(pts[T.v[2]], pts[T.v[0]], q) >= 0)
          t = s;
      }
      if (t < 0) throw Error(ErrorCode::internal, "Delaunay point location failed");
    }
    // Cavity: the connected triangles whose circumcircle contains q.
    in_cavity.resize(tri.size(), 0);
    cavity.clear();
    stack.assign(1, t);
    in_cavity[t] = 1;
    while (!stack.empty()) {
      int s = stack.back();
      stack.pop_back();
      cavity.push_back(s);
      for (int nb : tri[s].nb)
        if (nb >= 0 && !in_cavity[nb]) {
          const auto& N = tri[nb];
          if (incircle(pts[N.v[0]], pts[N.v[1]], pts[N.v[2]], q) > 0) {
            in_cavity[nb] = 1;
            stack.push_back(nb);
          }
        }
    }
    std::sort(cavity.begin(), cavity.end());  // deterministic creation order
    // Re-triangulate: one triangle (q, a, b) per cavity boundary edge (a, b).
    std::vector<int> created;
    for (int s : cavity)
      for (int i = 0; i < 3; ++i) {
        int outer = tri[s].nb[i];
        if (outer >= 0 && in_cavity[outer]) continue;
        int a = tri[s].v[(i + 1) % 3], b = tri[s].v[(i + 2) % 3];
        if (orient(pts[a], pts[b], q) <= 0) throw Error(ErrorCode::internal, "Delaunay cavity is not star-shaped");
        int id = static_cast<int>(tri.size());
        tri.push_back({{p, a, b}, {outer, -1, -1}, true});
        if (outer >= 0)
          for (int& back : tri[outer].nb)
            if (back == s) back = id;
        if (first_of[a] >= 0 || second_of[b] >= 0) throw Error(ErrorCode::internal, "Delaunay cavity boundary is not a loop");
        first_of[a] = id;
        second_of[b] = id;
        created.push_back(id);
      }
    for (int id : created) {
      auto& T = tri[id];
      T.nb[1] = first_of[T.v[2]];   // across (b, q): the new triangle starting at b
      T.nb[2] = second_of[T.v[1]];  // across (q, a): the new triangle ending at a
      if (T.nb[1] < 0 || T.nb[2] < 0) throw Error(ErrorCode::internal, "Delaunay cavity boundary is not a loop");
    }
    for (int id : created) first_of[tri[id].v[1]] = second_of[tri[id].v[2]] = -1;
    for (int s : cavity) tri[s].alive = false, in_cavity[s] = 0;
    in_cavity.resize(tri.size(), 0);
    last = created.back();
  }
  std::vector<std::array<int, 3>> out;
  for (auto& T : tri)
    if (T.alive && T.v[0] < n && T.v[1] < n && T.v[2] < n) out.push_back({order[T.v[0]], order[T.v[1]], order[T.v[2]]});
  return out;
}

}  // namespace pm::generate_detail
