#include "topology/walk.hpp"
#include "core/large_buffer.hpp"

#include "topology/detail.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"
#include "core/union_find.hpp"

namespace pm {

namespace {

std::int64_t checked_add(std::int64_t a, std::int64_t b) { return detail::add_or_throw(a, b, "cochain arithmetic"); }
std::int64_t checked_mul(std::int64_t a, std::int64_t b) { return detail::mul_or_throw(a, b, "cochain arithmetic"); }

void require_closed_walk(const Complex& c, const Walk& w, const char* what) {
  if (!is_closed_walk(c, w)) throw Error(ErrorCode::usage, std::string(what) + ": not a closed edge walk");
}

}  // namespace

int step_halfedge(const Complex& c, const WalkStep& s) {
  int h = c.edge_halfedge[s.edge];
  return s.dir > 0 ? h : c.he_twin[h];
}

bool is_closed_walk(const Complex& c, const Walk& w) {
  if (w.empty()) return false;
  for (const WalkStep& s : w) {
    if (s.edge < 0 || s.edge >= c.num_edges()) return false;
    if (s.dir != 1 && s.dir != -1) return false;
    if (step_halfedge(c, s) < 0) return false;
  }
  for (size_t i = 0; i < w.size(); ++i) {
    int h = step_halfedge(c, w[i]);
    int g = step_halfedge(c, w[(i + 1) % w.size()]);
    if (c.head(h) != c.tail(g)) return false;
  }
  return true;
}

std::vector<std::int64_t> walk_chain(const Complex& c, const Walk& w) {
  std::vector<std::int64_t> chain(c.num_edges(), 0);
  for (const WalkStep& s : w) chain[s.edge] += s.dir;
  return chain;
}

std::vector<int> walk_vertices(const Complex& c, const Walk& w) {
  std::vector<int> v;
  v.reserve(w.size() + 1);
  for (const WalkStep& s : w) v.push_back(c.tail(step_halfedge(c, s)));
  if (!v.empty()) v.push_back(v.front());
  return v;
}

Walk reversed_walk(const Walk& w) {
  Walk r(w.rbegin(), w.rend());
  for (WalkStep& s : r) s.dir = -s.dir;
  return r;
}

Walk cancel_backtracks(const Walk& w) {
  // Free reduction with a stack, then cyclic reduction of the two ends.
  Walk st;
  st.reserve(w.size());
  for (const WalkStep& s : w) {
    if (!st.empty() && st.back().edge == s.edge && st.back().dir == -s.dir)
      st.pop_back();
    else
      st.push_back(s);
  }
  size_t lo = 0, hi = st.size();
  while (hi - lo >= 2 && st[lo].edge == st[hi - 1].edge && st[lo].dir == -st[hi - 1].dir) {
    ++lo;
    --hi;
  }
  return Walk(st.begin() + lo, st.begin() + hi);
}

std::vector<std::pair<int, int>> left_push_crossings(const Complex& c, const Walk& w) {
  // At the visit between steps in -> out at vertex v, the curve pushed to the left crosses every
  // edge-end (half-edge leaving v) strictly between g_out and twin(g_in) counter-clockwise;
  // crossing edge-end h counts sign(h). Rotation: the next half-edge ccw of h around tail(h) is
  // twin(prev(h)). See proofs/intersection.md, "Left push".
  std::vector<std::pair<int, int>> out;
  const size_t n = w.size();
  for (size_t i = 0; i < n; ++i) {
    int g_in = step_halfedge(c, w[i]);
    int g_out = step_halfedge(c, w[(i + 1) % n]);
    int stop = c.he_twin[g_in];
    int h = c.he_twin[Complex::prev(g_out)];
    size_t guard = 0;
    while (h != stop) {
      out.emplace_back(c.he_edge[h], c.sign(h));
      h = c.he_twin[Complex::prev(h)];
      if (++guard > static_cast<size_t>(c.num_halfedges()))
        throw Error(ErrorCode::internal, "vertex rotation does not close", ErrorElement::vertex(c.tail(g_out)));
    }
  }
  return out;
}

std::vector<std::int64_t> poincare_dual_cochain(const Complex& c, const Walk& w) {
  require_closed_orientable_connected(c, "poincare_dual_cochain");
  require_closed_walk(c, w, "poincare_dual_cochain");
  std::vector<std::int64_t> eta(c.num_edges(), 0);
  for (auto [e, s] : left_push_crossings(c, w)) eta[e] += s;
  return eta;
}

IntMatrix intersection_matrix(const Complex& c, const std::vector<Walk>& walks) {
  require_closed_orientable_connected(c, "intersection_matrix");
  for (const Walk& w : walks) require_closed_walk(c, w, "intersection_matrix");
  return detail::intersection_matrix_unchecked(c, walks);
}

IntMatrix detail::intersection_matrix_unchecked(const Complex& c, const std::vector<Walk>& walks) {
  const size_t n = walks.size();
  IntMatrix C = IntMatrix::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  std::vector<std::int64_t> eta = large_vector<std::int64_t>(c.num_edges(), 0);  // scratch, reset after each row
  for (size_t i = 0; i < n; ++i) {
    auto crossings = left_push_crossings(c, walks[i]);
    for (auto [e, s] : crossings) eta[e] += s;
    for (size_t j = 0; j < n; ++j) C(i, j) = evaluate_cochain(c, eta, walks[j]);
    for (auto [e, s] : crossings) eta[e] = 0;
  }
  return C;
}

std::int64_t intersection_number(const Complex& c, const Walk& a, const Walk& b) {
  return intersection_matrix(c, {a, b})(0, 1);
}

std::int64_t evaluate_cochain(const Complex& c, const std::vector<std::int64_t>& x, const Walk& w) {
  if ((int)x.size() != c.num_edges()) throw Error(ErrorCode::usage, "evaluate_cochain: cochain size differs from the edge count");
  std::int64_t sum = 0;
  for (const WalkStep& s : w) sum = checked_add(sum, checked_mul(s.dir, x[s.edge]));
  return sum;
}

Rational wedge_integral(const Complex& c, const std::vector<std::int64_t>& x, const std::vector<std::int64_t>& y) {
  if ((int)x.size() != c.num_edges() || (int)y.size() != c.num_edges())
    throw Error(ErrorCode::usage, "wedge_integral: cochain size differs from the edge count");
  // 6 * (x∧y)(f) = (x1 y2 - x2 y1) + (x2 y0 - x0 y2) + (x0 y1 - x1 y0), an integer: sum the
  // integers exactly, divide by 6 once.
  const std::int64_t small = std::int64_t(1) << 40;
  bool fits = true;
  for (auto v : x) fits = fits && v < small && v > -small;
  for (auto v : y) fits = fits && v < small && v > -small;
  BigInt total = 0;
  __int128 acc = 0;
  for (int f = 0; f < c.num_faces(); ++f) {
    std::int64_t a[3], b[3];
    for (int i = 0; i < 3; ++i) {
      int h = 3 * f + i;
      a[i] = c.sign(h) * x[c.he_edge[h]];
      b[i] = c.sign(h) * y[c.he_edge[h]];
    }
    if (fits) {
      // each term < 2^81, 3 terms per face: at most 2^46 faces keep |acc| < 2^127.
      acc += (__int128)a[1] * b[2] - (__int128)a[2] * b[1] + (__int128)a[2] * b[0] - (__int128)a[0] * b[2] +
             (__int128)a[0] * b[1] - (__int128)a[1] * b[0];
    } else {
      BigInt A0 = a[0], A1 = a[1], A2 = a[2], B0 = b[0], B1 = b[1], B2 = b[2];
      total += A1 * B2 - A2 * B1 + A2 * B0 - A0 * B2 + A0 * B1 - A1 * B0;
    }
  }
  if (fits) {
    // __int128 -> BigInt via two 64-bit halves.
    bool neg = acc < 0;
    unsigned __int128 m = neg ? -(unsigned __int128)acc : (unsigned __int128)acc;
    BigInt hi = static_cast<std::uint64_t>(m >> 64), lo = static_cast<std::uint64_t>(m);
    BigInt v = hi * BigInt(std::uint64_t(1) << 32) * BigInt(std::uint64_t(1) << 32) + lo;
    total = neg ? BigInt(-v) : v;
  }
  return Rational(total) / 6;
}

bool is_closed_cochain(const Complex& c, const std::vector<std::int64_t>& x) {
  for (int f = 0; f < c.num_faces(); ++f) {
    __int128 s = 0;
    for (int i = 0; i < 3; ++i) s += (__int128)c.sign(3 * f + i) * x[c.he_edge[3 * f + i]];
    if (s != 0) return false;
  }
  return true;
}

void require_closed_orientable_connected(const Complex& c, const char* what) {
  if (!c.orientable) throw Error(ErrorCode::non_orientable, std::string(what) + ": the surface is not orientable");
  for (int h = 0; h < c.num_halfedges(); ++h)
    if (c.he_twin[h] < 0)
      throw Error(ErrorCode::open_surface, std::string(what) + ": the surface has a boundary",
                  "edge " + std::to_string(c.he_edge[h]));
  if (c.num_faces() == 0) throw Error(ErrorCode::usage, std::string(what) + ": the complex has no face");
  std::vector<char> used(c.num_vertices, 0);
  for (int v : c.he_vertex) used[v] = 1;
  for (int v = 0; v < c.num_vertices; ++v)
    if (!used[v]) throw Error(ErrorCode::usage, std::string(what) + ": isolated vertex", ErrorElement::vertex(v));
  UnionFind sets(c.num_vertices);
  int components = c.num_vertices;
  for (int h = 0; h < c.num_halfedges(); ++h)
    if (sets.unite(c.tail(h), c.head(h))) --components;
  if (components != 1)
    throw Error(ErrorCode::usage, std::string(what) + ": the surface is not connected (one component expected)");
}

}  // namespace pm
