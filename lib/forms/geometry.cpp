#include "forms/geometry.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include <type_traits>

#include "core/error.hpp"
#include "solve/compact_mpfr.hpp"
#include "solve/threads.hpp"

namespace pm {

namespace {
/// 16A² = 2(ab + bc + ca) − (a² + b² + c²) of squared sides a, b, c (exact for Rational).
template <class T>
T sixteen_area_squared(const T& a, const T& b, const T& c) {
  return 2 * (a * b + b * c + c * a) - (a * a + b * b + c * c);
}
/// Faces (or edges) in at most this many fixed blocks for the raw-MPFR kernels below; every result
/// is computed by one thread from its own inputs, so the bits do not depend on the thread count.
constexpr int kBlocks = 64;

int block_begin(int n, int blocks, int b) { return static_cast<int>(static_cast<long long>(n) * b / blocks); }

[[noreturn]] void throw_degenerate(const Complex& complex, const std::vector<Mpfr>& sq, int f) {
  throw Error(ErrorCode::degenerate_face,
              "zero area or violated triangle inequality (squared lengths " +
                  to_decimal(sq[complex.he_edge[3 * f]], 6) + ", " + to_decimal(sq[complex.he_edge[3 * f + 1]], 6) +
                  ", " + to_decimal(sq[complex.he_edge[3 * f + 2]], 6) + ")",
              ErrorElement::face(f));
}

/// compute_geometry for Mpfr in raw MPFR: the same operations in the same order as the generic code
/// (Kahan's Heron formula, cot = (b + c − a)/(4A), w_e = Σ cot/2 in half-edge order), hence the same
/// bits, with per-thread scratch numbers instead of a Boost temporary per operation; the side
/// lengths once per edge, faces in parallel, then each edge's weight sum (its half-edges in
/// increasing order, as the generic loop adds them) in parallel over edges.
Geometry<Mpfr> compute_geometry_mpfr(const Complex& complex, const std::vector<Mpfr>& sq) {
  const int F = complex.num_faces(), E = complex.num_edges();
  const mpfr_prec_t prec = static_cast<mpfr_prec_t>(mpfr_precision_bits());
  const int blocks = std::max(1, std::min(kBlocks, F)), edge_blocks = std::max(1, std::min(kBlocks, E));
  const int threads = resolved_threads(SolverOptions{});
  Geometry<Mpfr> g;
  g.sq_length = make_mpfr_vector(sq.size(), threads, &sq);
  g.area = make_mpfr_vector(static_cast<std::size_t>(F), threads);
  g.cot = make_mpfr_vector(3 * static_cast<std::size_t>(F), threads);
  g.weight = make_mpfr_vector(static_cast<std::size_t>(E), threads);
  CompactMpfrArray sides(static_cast<std::size_t>(E), prec);
  parallel_for(edge_blocks, threads, [&](int b) {
    for (int e = block_begin(E, edge_blocks, b), end = block_begin(E, edge_blocks, b + 1); e < end; ++e)
      mpfr_sqrt(sides.ptr(e), sq[e].backend().data(), MPFR_RNDN);
  });
  std::vector<int> first_bad(blocks, std::numeric_limits<int>::max());
  parallel_for(blocks, threads, [&](int b) {
    mpfr_t f1, f2, f3, f4, t;
    for (mpfr_ptr x : {f1, f2, f3, f4, t}) mpfr_init2(x, prec);
    for (int f = block_begin(F, blocks, b), end = block_begin(F, blocks, b + 1); f < end; ++f) {
      mpfr_srcptr l[3], side[3];
      for (int i = 0; i < 3; ++i) {
        l[i] = sq[complex.he_edge[3 * f + i]].backend().data();
        side[i] = sides.ptr(complex.he_edge[3 * f + i]);
      }
      mpfr_srcptr s3[3] = {side[0], side[1], side[2]};  // sorted a >= b >= c (ties: equal values)
      std::sort(s3, s3 + 3, [](mpfr_srcptr x, mpfr_srcptr y) { return mpfr_greater_p(x, y) != 0; });
      mpfr_srcptr a = s3[0], bb = s3[1], c = s3[2];
      mpfr_add(t, bb, c, MPFR_RNDN);
      mpfr_add(f1, a, t, MPFR_RNDN);  // a + (b + c)
      mpfr_sub(t, a, bb, MPFR_RNDN);
      mpfr_sub(f2, c, t, MPFR_RNDN);  // c − (a − b)
      mpfr_add(f3, c, t, MPFR_RNDN);  // c + (a − b)
      mpfr_sub(t, bb, c, MPFR_RNDN);
      mpfr_add(f4, a, t, MPFR_RNDN);  // a + (b − c)
      if (!(mpfr_sgn(f2) > 0) || !(mpfr_sgn(f4) > 0) || mpfr_nan_p(f2) || mpfr_nan_p(f4)) {
        first_bad[b] = f;
        break;
      }
      mpfr_mul(t, f1, f2, MPFR_RNDN);
      mpfr_mul(t, t, f3, MPFR_RNDN);
      mpfr_mul(t, t, f4, MPFR_RNDN);
      if (!(mpfr_sgn(t) > 0) || mpfr_nan_p(t)) {
        first_bad[b] = f;
        break;
      }
      mpfr_ptr A = g.area[f].backend().data();
      mpfr_sqrt(A, t, MPFR_RNDN);
      mpfr_div_2ui(A, A, 2, MPFR_RNDN);  // sqrt(p)/4, exact
      if (!(mpfr_sgn(A) > 0)) {
        first_bad[b] = f;
        break;
      }
      mpfr_mul_2ui(f1, A, 2, MPFR_RNDN);  // 4A, exact
      for (int i = 0; i < 3; ++i) {
        // cot at the corner opposite half-edge 3f+i: (l_{i+1} + l_{i+2} − l_i) / 4A
        mpfr_add(t, l[(i + 1) % 3], l[(i + 2) % 3], MPFR_RNDN);
        mpfr_sub(t, t, l[i], MPFR_RNDN);
        mpfr_div(g.cot[3 * f + i].backend().data(), t, f1, MPFR_RNDN);
      }
    }
    for (mpfr_ptr x : {f1, f2, f3, f4, t}) mpfr_clear(x);
  });
  const int bad = *std::min_element(first_bad.begin(), first_bad.end());
  if (bad != std::numeric_limits<int>::max()) throw_degenerate(complex, sq, bad);
  sides = CompactMpfrArray();
  parallel_for(edge_blocks, threads, [&](int b) {
    mpfr_t t;
    mpfr_init2(t, prec);
    for (int e = block_begin(E, edge_blocks, b), end = block_begin(E, edge_blocks, b + 1); e < end; ++e) {
      // w_e = (0 + cot_h/2) + cot_h'/2 for its half-edges h < h' (the generic loop's order).
      const int h0 = complex.edge_halfedge[e], h1 = complex.he_twin[h0];
      const int lo = h1 < 0 ? h0 : std::min(h0, h1), hi = h1 < 0 ? -1 : std::max(h0, h1);
      mpfr_ptr w = g.weight[e].backend().data();
      mpfr_div_2ui(t, g.cot[lo].backend().data(), 1, MPFR_RNDN);
      mpfr_add(w, w, t, MPFR_RNDN);
      if (hi >= 0) {
        mpfr_div_2ui(t, g.cot[hi].backend().data(), 1, MPFR_RNDN);
        mpfr_add(w, w, t, MPFR_RNDN);
      }
    }
    mpfr_clear(t);
  });
  for (int e = 0; e < E; ++e)
    if (mpfr_sgn(g.weight[e].backend().data()) < 0) ++g.negative_weights;
  return g;
}

}  // namespace

template <class T>
T triangle_area(const T& a2, const T& b2, const T& c2) {
  if constexpr (is_exact_v<T>) {
    const T s16 = sixteen_area_squared(a2, b2, c2);
    if (!(s16 > 0)) return T(0);
    return sqrt_s(s16, "16A^2 is not a rational square") / 4;
  }
  T s[3] = {sqrt_s(a2), sqrt_s(b2), sqrt_s(c2)};
  std::sort(s, s + 3, [](const T& x, const T& y) { return x > y; });
  const T& a = s[0];
  const T& b = s[1];
  const T& c = s[2];
  T f1 = a + (b + c), f2 = c - (a - b), f3 = c + (a - b), f4 = a + (b - c);
  if (!(f2 > 0) || !(f4 > 0)) return T(0);
  T p = f1 * f2 * f3 * f4;
  if (!(p > 0)) return T(0);
  return sqrt_s(p) / 4;
}

template <class T>
Geometry<T> compute_geometry(const Complex& complex, const std::vector<T>& sq_lengths) {
  const int F = complex.num_faces(), E = complex.num_edges();
  if (static_cast<int>(sq_lengths.size()) != E)
    throw Error(ErrorCode::usage, "compute_geometry: need one squared length per edge",
                std::to_string(sq_lengths.size()) + " lengths for " + std::to_string(E) + " edges");
  if constexpr (std::is_same_v<T, Mpfr>) return compute_geometry_mpfr(complex, sq_lengths);
  Geometry<T> g;
  g.sq_length = sq_lengths;
  g.area.resize(F);
  g.cot.resize(3 * static_cast<size_t>(F));
  g.weight.assign(E, T(0));
  for (int f = 0; f < F; ++f) {
    const T& l0 = sq_lengths[complex.he_edge[3 * f]];
    const T& l1 = sq_lengths[complex.he_edge[3 * f + 1]];
    const T& l2 = sq_lengths[complex.he_edge[3 * f + 2]];
    if constexpr (is_exact_v<T>) {  // name the face whose 4A is irrational
      const T s16 = sixteen_area_squared(l0, l1, l2);
      if (s16 > 0 && !exact_rational_sqrt(s16))
        throw Error(ErrorCode::not_rational,
                    "16A^2 = " + to_decimal(s16) + " is not a rational square, so the cotangent "
                    "weights are irrational; use a floating precision",
                    ErrorElement::face(f));
    }
    T A = triangle_area(l0, l1, l2);
    if (!(A > 0))
      throw Error(ErrorCode::degenerate_face,
                  "zero area or violated triangle inequality (squared lengths " + to_decimal(l0, 6) +
                      ", " + to_decimal(l1, 6) + ", " + to_decimal(l2, 6) + ")",
                  ErrorElement::face(f));
    g.area[f] = A;
    const T four_a = 4 * A;
    g.cot[3 * f] = (l1 + l2 - l0) / four_a;
    g.cot[3 * f + 1] = (l2 + l0 - l1) / four_a;
    g.cot[3 * f + 2] = (l0 + l1 - l2) / four_a;
  }
  for (int h = 0; h < 3 * F; ++h) g.weight[complex.he_edge[h]] += g.cot[h] / 2;
  for (int e = 0; e < E; ++e)
    if (g.weight[e] < 0) ++g.negative_weights;
  return g;
}

template <class T>
std::vector<T> squared_lengths(const Surface& surface) {
  const Complex& c = surface.complex;
  const int E = c.num_edges();
  std::vector<T> out;
  if constexpr (std::is_same_v<T, Mpfr>)
    out = make_mpfr_vector(static_cast<std::size_t>(E), resolved_threads(SolverOptions{}));
  else
    out.resize(E);
  if constexpr (std::is_same_v<T, Mpfr>) {
    if (surface.embedded()) {
      // Raw MPFR, edges in parallel: d = q_k − p_k (both converted as T(x)), s = Σ d² in k order.
      const mpfr_prec_t prec = static_cast<mpfr_prec_t>(mpfr_precision_bits());
      const int blocks = std::max(1, std::min(kBlocks, E));
      parallel_for(blocks, resolved_threads(SolverOptions{}), [&](int b) {
        mpfr_t p, q, d;
        for (mpfr_ptr x : {p, q, d}) mpfr_init2(x, prec);
        for (int e = block_begin(E, blocks, b), end = block_begin(E, blocks, b + 1); e < end; ++e) {
          const auto& P = surface.positions[c.edge_tail(e)];
          const auto& Q = surface.positions[c.edge_head(e)];
          mpfr_ptr s = out[e].backend().data();
          mpfr_set_zero(s, 1);
          for (int k = 0; k < 3; ++k) {
            mpfr_set_d(p, P[k], MPFR_RNDN);
            mpfr_set_d(q, Q[k], MPFR_RNDN);
            mpfr_sub(d, q, p, MPFR_RNDN);
            mpfr_mul(d, d, d, MPFR_RNDN);
            mpfr_add(s, s, d, MPFR_RNDN);
          }
        }
        for (mpfr_ptr x : {p, q, d}) mpfr_clear(x);
      });
      return out;
    }
  }
  if (surface.embedded()) {
    for (int e = 0; e < E; ++e) {
      const auto& p = surface.positions[c.edge_tail(e)];
      const auto& q = surface.positions[c.edge_head(e)];
      T s = 0;
      for (int k = 0; k < 3; ++k) {
        T d = from_double<T>(q[k]) - from_double<T>(p[k]);
        s += d * d;
      }
      out[e] = s;
    }
  } else if (static_cast<int>(surface.edge_sq_length_text.size()) == E) {
    // Text convention of IntrinsicEdge (lib/mesh/load.hpp): "L:<decimal>" is a length, squared
    // here at T; "<decimal>" or "p/q" the squared length; empty: the double is exact.
    for (int e = 0; e < E; ++e) {
      const std::string& text = surface.edge_sq_length_text[e];
      if (text.rfind("L:", 0) == 0) {
        const T l = parse_scalar<T>(text.substr(2));
        out[e] = l * l;
      } else if (text.empty() && static_cast<int>(surface.edge_sq_lengths.size()) == E) {
        out[e] = from_double<T>(surface.edge_sq_lengths[e]);
      } else {
        out[e] = parse_scalar<T>(text);
      }
    }
  } else if (static_cast<int>(surface.edge_sq_lengths.size()) == E) {
    for (int e = 0; e < E; ++e) out[e] = from_double<T>(surface.edge_sq_lengths[e]);
  } else {
    throw Error(ErrorCode::usage, "surface has neither positions nor one length per edge");
  }
  return out;
}

#define PM_X(T)                                               \
  template T triangle_area<T>(const T&, const T&, const T&); \
  template Geometry<T> compute_geometry<T>(const Complex&, const std::vector<T>&);
PM_INSTANTIATE_ALL_SCALARS(PM_X)
#undef PM_X
#define PM_X(T) template std::vector<T> squared_lengths<T>(const Surface&);
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
