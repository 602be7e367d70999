// periodmatrix: discrete harmonic representatives of closed integer 1-cochains (Gu, Wang and Yau (2004), §4.3.1).
// Proofs: proofs/harmonic.md.
#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include "core/complex.hpp"
#include "forms/geometry.hpp"
#include "solve/solver.hpp"

namespace pm {

template <class T>
using DenseMatrixT = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

/// The cotan Laplacian L = δ0ᵀ W δ0 as a weighted edge list; loop edges (tail == head) are
/// skipped (δ0 vanishes on them). Multi-edges are kept as separate terms.
template <class T>
WeightedLaplacian<T> make_laplacian(const Complex& complex, const Geometry<T>& geometry,
                                    int pinned = 0);

/// Integer cochains (K of them, each [E]) as an E×K matrix over T.
template <class T>
DenseMatrixT<T> cochains_to_matrix(const std::vector<std::vector<std::int64_t>>& cochains,
                                   int num_edges);

/// Divergence δ0ᵀ W ω (V×K) of the cochains in the columns of `forms` (E×K): at vertex u,
/// sum over edges e of w_e ω(e) ([u = head e] − [u = tail e]). Zero iff the form is harmonic
/// (Gu, Wang and Yau (2004), eq. 30 up to sign).
template <class T>
DenseMatrixT<T> weighted_divergence(const Complex& complex, const std::vector<T>& weights,
                                    const DenseMatrixT<T>& forms);

/// The energy (Gram) matrix H = Fᵀ diag(w) F (K×K) of the forms in the columns of F (E×K),
/// H_kl = sum_e w_e h_k(e) h_l(e), loops included (Gu, Wang and Yau (2004), eq. 21).
template <class T>
DenseMatrixT<T> energy_matrix(const std::vector<T>& weights, const DenseMatrixT<T>& forms);

struct HarmonicOptions {
  SolverOptions solver;
  /// Lanczos estimate of λmax, λmin and cond(L pinned), in double on the solver's double factor
  /// (a direct factorization over T has none: then inverse iteration with T solves).
  bool estimate_condition = true;
  /// Lanczos steps for λmax (one product with L each, full reorthogonalisation). 8 give κ within
  /// 5 % of the converged value on the pretzels (bench/RESULTS.md, session 5), a lower estimate.
  int condition_iterations = 8;
  /// Lanczos steps on L⁻¹ for λmin (one double solve each). 2 agree with 8 to 5 digits on the
  /// pretzels (bench/RESULTS.md); each costs about a third of the 2g-column harmonic solve.
  int condition_solves = 2;
  /// Called at the end of each numeric stage ("factor", "solves", "condition"; and "geometry"
  /// by compute_period_matrices) with the seconds that stage took; empty: silent.
  std::function<void(std::string_view stage, double seconds)> progress;
};

template <class T>
struct HarmonicForms {
  DenseMatrixT<T> forms;          ///< E×K: column k is h_k = ω_k + δ0 f_k, harmonic, same periods
  DenseMatrixT<T> potentials;     ///< V×K: f_k, with f_k(pinned) = 0
  std::vector<T> residual;        ///< [K] max_u |δ0ᵀWh_k(u)| / max_u sum_{e∋u} |w_e h_k(e)|
  /// V×K: the computed divergence |fl(δ0ᵀWh_k)(u)| divided by T's unit roundoff, in double (rounded
  /// up for MPFR, to nearest otherwise): the residual in units of u, whatever T's exponent range
  /// (for the error estimate, proofs/error-bounds.md §2b).
  Eigen::MatrixXd residual_in_u;
  T max_residual = 0;
  SolveReport solve;
  double lambda_max = 0, lambda_min = 0;  ///< estimates for the pinned Laplacian (0 if not run)
  double condition_estimate = 0;          ///< lambda_max / lambda_min (0 if not run)
  double condition_seconds = 0;           ///< what the estimate cost
};

/// Solves L f_k = −δ0ᵀ W ω_k (vertex 0 pinned) with ONE factorization for all K right-hand
/// sides and returns h_k = ω_k + δ0 f_k. Requires a connected closed or open surface.
/// Throws Error(usage) on size mismatch, Error(numerical_failure) from the solver.
template <class T>
HarmonicForms<T> harmonic_projection(const Complex& complex, const Geometry<T>& geometry,
                                     const std::vector<std::vector<std::int64_t>>& cochains,
                                     const HarmonicOptions& options = {});

}  // namespace pm
