// Welding of a triangle soup (STL): vertices that coincide, exactly or within a tolerance, become
// one vertex. The rule and what it guarantees: proofs/mesh.md, "Welding".
#include <algorithm>
#include <cmath>
#include <numeric>

#include "mesh/load.hpp"
#include "mesh/surface_checks.hpp"

namespace pm {

namespace {

// The smallest index of each vertex's class, for exact equality of the three coordinates
// (-0 equals +0; the coordinates are finite, the readers reject the rest).
std::vector<std::int64_t> exact_classes(const std::vector<std::array<double, 3>>& p) {
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  std::vector<std::int64_t> order(n), rep(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::int64_t a, std::int64_t b) { return p[a] != p[b] ? p[a] < p[b] : a < b; });
  for (std::int64_t i = 0; i < n;) {
    std::int64_t j = i;
    while (j < n && p[order[j]] == p[order[i]]) rep[order[j++]] = order[i];  // order[i]: smallest of the run
    i = j;
  }
  return rep;
}

// Classes of the graph "computed |x_a - x_b|, |y_a - y_b|, |z_a - z_b| all <= t" (the L-infinity
// distance in double arithmetic), by cells c = floor(x / t) per coordinate: such a pair lies in
// cells at most 2 apart in each coordinate (proofs/mesh.md), so the 5^3 neighbouring cells are
// searched. Union-find with the smaller index as root gives each class its smallest index.
std::vector<std::int64_t> tolerance_classes(const std::vector<std::array<double, 3>>& p, double t) {
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  using Cell = std::array<std::int64_t, 3>;
  std::vector<Cell> cell(n);
  for (std::int64_t v = 0; v < n; ++v)
    for (int k = 0; k < 3; ++k) {
      const double q = std::floor(p[v][k] / t);
      if (!(std::fabs(q) < 0x1p52))
        throw Error(ErrorCode::usage,
                    "weld tolerance " + std::to_string(t) + " is too small for coordinate " + std::to_string(p[v][k]) +
                        " (more than 2^52 cells)",
                    "vertex " + std::to_string(v));
      cell[v][k] = static_cast<std::int64_t>(q);
    }
  std::vector<std::int64_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::int64_t a, std::int64_t b) { return cell[a] != cell[b] ? cell[a] < cell[b] : a < b; });
  std::vector<std::int64_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::int64_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto close = [&](std::int64_t a, std::int64_t b) {
    for (int k = 0; k < 3; ++k)
      if (!(std::fabs(p[a][k] - p[b][k]) <= t)) return false;
    return true;
  };
  auto by_cell = [&](std::int64_t v, const Cell& c) { return cell[v] < c; };
  // A tolerance of the order of the mesh spacing puts many vertices in one cell; the work is
  // bounded instead of growing quadratically.
  const std::int64_t budget = 64 * n + 10000000;
  std::int64_t pairs = 0;
  auto spend = [&](std::int64_t k) {
    if ((pairs += k) > budget)
      throw Error(ErrorCode::usage,
                  "weld tolerance " + std::to_string(t) + " is too large for this mesh: more than " +
                      std::to_string(budget) + " candidate vertex pairs");
  };
  for (std::int64_t i = 0; i < n;) {
    std::int64_t j = i;
    while (j < n && cell[order[j]] == cell[order[i]]) ++j;
    const Cell c = cell[order[i]];
    // Neighbour cells lexicographically after c (each pair of cells once), then c itself.
    for (std::int64_t dx = 0; dx <= 2; ++dx)
      for (std::int64_t dy = dx == 0 ? 0 : -2; dy <= 2; ++dy) {
        const std::int64_t z0 = dx == 0 && dy == 0 ? c[2] : c[2] - 2;
        auto lo = std::lower_bound(order.begin() + j, order.end(), Cell{c[0] + dx, c[1] + dy, z0}, by_cell);
        auto hi = std::lower_bound(lo, order.end(), Cell{c[0] + dx, c[1] + dy, c[2] + 3}, by_cell);
        spend((j - i) * (hi - lo));
        for (std::int64_t a = i; a < j; ++a)
          for (auto it = lo; it != hi; ++it)
            if (close(order[a], *it)) {
              const std::int64_t ra = find(order[a]), rb = find(*it);
              if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
            }
      }
    spend((j - i) * (j - i - 1) / 2);
    for (std::int64_t a = i; a < j; ++a)
      for (std::int64_t b = a + 1; b < j; ++b)
        if (close(order[a], order[b])) {
          const std::int64_t ra = find(order[a]), rb = find(order[b]);
          if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
        }
    i = j;
  }
  std::vector<std::int64_t> rep(n);
  for (std::int64_t v = 0; v < n; ++v) rep[v] = find(v);
  return rep;
}

}  // namespace

void weld_vertices(PolygonMesh& m, double tolerance) {
  if (!(tolerance >= 0) || !std::isfinite(tolerance))
    throw Error(ErrorCode::usage, "the weld tolerance must be finite and >= 0", std::to_string(tolerance));
  const std::int64_t n = static_cast<std::int64_t>(m.positions.size());
  if (n == 0) return;
  const std::vector<std::int64_t> rep = tolerance > 0 ? tolerance_classes(m.positions, tolerance) : exact_classes(m.positions);
  // New numbering: the classes in increasing order of their smallest member; each keeps the
  // position (and text) of that member.
  std::vector<std::int64_t> new_id(n, -1);
  std::int64_t count = 0;
  for (std::int64_t v = 0; v < n; ++v)
    if (rep[v] == v) {
      new_id[v] = count;
      if (count != v) {
        m.positions[count] = m.positions[v];
        if (!m.position_text.empty()) m.position_text[count] = std::move(m.position_text[v]);
      }
      ++count;
    }
  for (auto& idx : m.face_vertices)
    if (idx >= 0 && idx < n) idx = new_id[rep[idx]];
  m.positions.resize(count);
  m.positions.shrink_to_fit();
  if (!m.position_text.empty()) m.position_text.resize(count);
  std::string rule = tolerance > 0 ? "within " + std::to_string(tolerance) + " in each coordinate" : "with equal coordinates";
  m.notes.push_back("welded " + std::to_string(n) + " facet corners " + rule + " into " + std::to_string(count) +
                    " vertices (" + std::to_string(n - count) + " merged)");
}

}  // namespace pm
