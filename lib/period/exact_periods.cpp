#include "period/exact_periods.hpp"

#include <Eigen/Dense>
#include <array>
#include <string>

#include "core/error.hpp"
#include "forms/geometry.hpp"
#include "forms/wedge.hpp"

namespace pm {

std::vector<Rational> exact_cotan_weights(const Complex& complex,
                                          const std::vector<Rational>& sq_lengths) {
  if (sq_lengths.size() != static_cast<std::size_t>(complex.num_edges()))
    throw Error(ErrorCode::usage, "exact_cotan_weights: one squared length per edge expected");
  return compute_geometry<Rational>(complex, sq_lengths).weight;
}

std::vector<Rational> exact_cotan_weights(const Surface& surface, bool exact_input) {
  std::vector<Rational> sq = exact_squared_lengths(surface, exact_input);
  try {
    return exact_cotan_weights(surface.complex, sq);
  } catch (const Error& e) {
    const ErrorElement& face = e.element();
    if (face.kind != "face" || face.indices.size() != 1 ||
        surface.input_face.size() != static_cast<std::size_t>(surface.complex.num_faces()))
      throw;
    throw Error(e.code(), e.message(), face.with_indices({surface.input_face[face.indices[0]]}));
  }
}


ExactPeriodData exact_periods(const Complex& complex, const std::vector<Rational>& sq_lengths,
                              const std::vector<std::vector<long long>>& cochains) {
  const int E = complex.num_edges(), F = complex.num_faces(), n = static_cast<int>(cochains.size());
  if (!complex.orientable) throw Error(ErrorCode::non_orientable, "exact periods need an orientable complex");
  for (int k = 0; k < n; ++k) {
    if (cochains[k].size() != static_cast<std::size_t>(E))
      throw Error(ErrorCode::usage, "cochain " + std::to_string(k) + " does not have one value per edge");
    for (int f = 0; f < F; ++f) {
      long long s = 0;
      for (int i = 0; i < 3; ++i) s += complex.sign(3 * f + i) * cochains[k][complex.he_edge[3 * f + i]];
      if (s != 0)
        throw Error(ErrorCode::bad_cycles, "cochain " + std::to_string(k) + " is not closed",
                    ErrorElement::face(f));
    }
  }
  ExactPeriodData out;
  out.weights = exact_cotan_weights(complex, sq_lengths);
  std::vector<std::array<int, 2>> edges;
  std::vector<Rational> edge_weights;
  for (int e = 0; e < E; ++e)
    if (complex.edge_tail(e) != complex.edge_head(e)) {
      edges.push_back({complex.edge_tail(e), complex.edge_head(e)});
      edge_weights.push_back(out.weights[e]);
    }
  ExactLaplacianSolver solver(complex.num_vertices, edges, edge_weights, 0);
  out.factor_nonzeros = solver.factor_nonzeros();
  out.max_entry_bits = solver.max_entry_bits();
  out.harmonic.resize(n);
  for (int k = 0; k < n; ++k) {
    // Minimise Σ w (ω + δf)²: (L f)_x = Σ_{tail e = x} w_e ω_e - Σ_{head e = x} w_e ω_e.
    std::vector<Rational> b(complex.num_vertices, Rational(0));
    for (int e = 0; e < E; ++e) {
      Rational t = out.weights[e] * Rational(cochains[k][e]);
      b[complex.edge_tail(e)] += t;
      b[complex.edge_head(e)] -= t;
    }
    std::vector<Rational> f = solver.solve(b);
    auto& h = out.harmonic[k];
    h.resize(E);
    for (int e = 0; e < E; ++e) h[e] = Rational(cochains[k][e]) + f[complex.edge_head(e)] - f[complex.edge_tail(e)];
  }
  out.H = RationalMatrix(n, n);
  out.W = RationalMatrix(n, n);
  for (int k = 0; k < n; ++k)
    for (int l = k; l < n; ++l) {
      Rational s = 0;
      for (int e = 0; e < E; ++e) s += out.weights[e] * out.harmonic[k][e] * out.harmonic[l][e];
      out.H(k, l) = s;
      out.H(l, k) = s;
    }
  Eigen::Matrix<Rational, Eigen::Dynamic, Eigen::Dynamic> forms(E, n);
  for (int k = 0; k < n; ++k)
    for (int e = 0; e < E; ++e) forms(e, k) = out.harmonic[k][e];
  const Eigen::Matrix<Rational, Eigen::Dynamic, Eigen::Dynamic> W = wedge_matrix<Rational>(complex, forms);
  for (int k = 0; k < n; ++k)
    for (int l = 0; l < n; ++l) out.W(k, l) = W(k, l);
  out.S = n > 0 ? solve_exact(out.W, out.H) : RationalMatrix();
  return out;
}

}  // namespace pm
