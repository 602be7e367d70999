#include "forms/intrinsic_delaunay.hpp"

#include <deque>
#include <string>

#include "core/error.hpp"
#include "forms/geometry.hpp"
#include "solve/scalar.hpp"

namespace pm {

namespace {

// cot of the angle opposite half-edge h in its face, from squared lengths.
template <class T>
T cot_opposite(const Complex& c, const std::vector<T>& L, int h) {
  const T& a = L[c.he_edge[h]];
  const T& b = L[c.he_edge[Complex::next(h)]];
  const T& d = L[c.he_edge[Complex::prev(h)]];
  T A = triangle_area(a, b, d);
  if (!(A > 0))
    throw Error(ErrorCode::degenerate_face, "degenerate triangle during intrinsic flips",
                ErrorElement::face(Complex::face(h)));
  return (b + d - a) / (4 * A);
}

template <class T>
bool is_flippable_non_delaunay(const Complex& c, const std::vector<T>& L, int e) {
  int h = c.edge_halfedge[e];
  int t = c.he_twin[h];
  if (t < 0 || Complex::face(h) == Complex::face(t)) return false;
  return cot_opposite(c, L, h) + cot_opposite(c, L, t) < 0;
}

// Value of the cochain on half-edge h.
inline std::int64_t he_value(const Complex& c, const std::vector<std::int64_t>& w, int h) {
  return c.sign(h) * w[c.he_edge[h]];
}

}  // namespace

template <class T>
IntrinsicDelaunayResult<T> intrinsic_delaunay(const Complex& input,
                                              const std::vector<T>& sq_lengths,
                                              const std::vector<std::vector<std::int64_t>>& cochains,
                                              long long max_flips) {
  IntrinsicDelaunayResult<T> r{input, sq_lengths, cochains, 0};
  Complex& c = r.complex;
  std::vector<T>& L = r.sq_lengths;
  const int E = c.num_edges();
  if (static_cast<int>(L.size()) != E)
    throw Error(ErrorCode::usage, "intrinsic_delaunay: need one squared length per edge");
  for (auto& w : r.cochains)
    if (static_cast<int>(w.size()) != E)
      throw Error(ErrorCode::usage, "intrinsic_delaunay: cochain has the wrong size");
  if (max_flips < 0) max_flips = 100LL * E + 1000;

  std::deque<int> queue;
  std::vector<char> queued(E, 1);
  for (int e = 0; e < E; ++e) queue.push_back(e);
  while (!queue.empty()) {
    const int e = queue.front();
    queue.pop_front();
    queued[e] = 0;
    if (!is_flippable_non_delaunay(c, L, e)) continue;
    if (r.flips >= max_flips)
      throw Error(ErrorCode::numerical_failure, "intrinsic Delaunay flips did not terminate",
                  "edge " + std::to_string(e));

    // Faces f = (a, b, cc) with h = a→b and g = (b, a, d) with t = b→a.
    const int h = c.edge_halfedge[e], t = c.he_twin[h];
    const int n1 = Complex::next(h), p1 = Complex::prev(h);  // b→cc, cc→a
    const int n2 = Complex::next(t), p2 = Complex::prev(t);  // a→d, d→b
    const int a = c.tail(h), b = c.head(h), cc = c.tail(p1), d = c.tail(p2);

    // New squared length |cc d|²: unfold both triangles over a b, a at 0, b at (|ab|, 0).
    const T lab2 = L[e];
    const T lab = sqrt_s(lab2);
    const T lbc = L[c.he_edge[n1]], lca = L[c.he_edge[p1]];
    const T lad = L[c.he_edge[n2]], ldb = L[c.he_edge[p2]];
    const T Af = triangle_area(lab2, lbc, lca), Ag = triangle_area(lab2, lad, ldb);
    const T xc = (lab2 + lca - lbc) / (2 * lab), yc = 2 * Af / lab;
    const T xd = (lab2 + lad - ldb) / (2 * lab), yd = -2 * Ag / lab;
    const T new_sq = (xc - xd) * (xc - xd) + (yc - yd) * (yc - yd);

    // Old data of the four outer half-edges.
    struct Slot {
      int edge, twin;
      bool canonical;
    };
    auto slot = [&](int s) { return Slot{c.he_edge[s], c.he_twin[s], c.edge_halfedge[c.he_edge[s]] == s}; };
    const Slot o_n1 = slot(n1), o_p1 = slot(p1), o_n2 = slot(n2), o_p2 = slot(p2);
    // Cochain value of the new diagonal d→cc = path d→b→cc.
    std::vector<std::int64_t> new_val(r.cochains.size());
    for (size_t k = 0; k < r.cochains.size(); ++k)
      new_val[k] = he_value(c, r.cochains[k], p2) + he_value(c, r.cochains[k], n1);

    // New faces: f = (d, cc, a) in slots [h, n1, p1] = [d→cc, cc→a, a→d];
    //            g = (cc, d, b) in slots [t, n2, p2] = [cc→d, d→b, b→cc].
    // Old slot -> new slot of the moved outer half-edges.
    auto moved = [&](int s) {
      if (s == p1) return n1;  // cc→a
      if (s == n2) return p1;  // a→d
      if (s == p2) return n2;  // d→b
      if (s == n1) return p2;  // b→cc
      return s;
    };
    c.he_vertex[h] = d;
    c.he_vertex[n1] = cc;
    c.he_vertex[p1] = a;
    c.he_vertex[t] = cc;
    c.he_vertex[n2] = d;
    c.he_vertex[p2] = b;
    auto place = [&](int new_slot, const Slot& old) {
      c.he_edge[new_slot] = old.edge;
      int tw = moved(old.twin);
      c.he_twin[new_slot] = tw;
      if (tw >= 0) c.he_twin[tw] = new_slot;
      if (old.canonical) c.edge_halfedge[old.edge] = new_slot;
    };
    place(n1, o_p1);
    place(p1, o_n2);
    place(n2, o_p2);
    place(p2, o_n1);
    c.he_twin[h] = t;
    c.he_twin[t] = h;
    c.edge_halfedge[e] = h;  // new diagonal oriented d→cc
    L[e] = new_sq;
    for (size_t k = 0; k < r.cochains.size(); ++k) r.cochains[k][e] = new_val[k];
    ++r.flips;
    for (int s : {n1, p1, n2, p2}) {
      int oe = c.he_edge[s];
      if (!queued[oe]) {
        queued[oe] = 1;
        queue.push_back(oe);
      }
    }
  }
  return r;
}

#define PM_X(T)                                                               \
  template IntrinsicDelaunayResult<T> intrinsic_delaunay<T>(                  \
      const Complex&, const std::vector<T>&,                                  \
      const std::vector<std::vector<std::int64_t>>&, long long);
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
