#include "forms/geometry.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"

namespace pm {

namespace {
/// 16A² = 2(ab + bc + ca) − (a² + b² + c²) of squared sides a, b, c (exact for Rational).
template <class T>
T sixteen_area_squared(const T& a, const T& b, const T& c) {
  return 2 * (a * b + b * c + c * a) - (a * a + b * b + c * c);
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
  std::vector<T> out(E);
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
