// periodmatrix: period matrices from discrete harmonic forms. Two methods:
//  * energy (default): the symplectic-SPD "geometric mean" Qn = H # (Jᵀ H⁻¹ J) of the energy Gram
//    matrix H, read as Qn = Q(Ω); symmetric Ω with Im Ω > 0, exactly Sp(2g,Z)-covariant.
//  * gwy: Gu, Wang and Yau's (2004) conjugate forms (eq. 33: W Λ = H) and holomorphic forms h + i*h, in two
//    readings of its normalisation.
// Conventions: cycles (a_1..a_g, b_1..b_g) with intersection matrix J = [[0, I], [−I, 0]];
// index blocks a = 0..g−1, b = g..2g−1; forms h_k Kronecker dual to the cycles; Ω = X + iY.
// Proofs: proofs/period-matrix.md (methods, covariance), proofs/bounds.md (enclosure),
// proofs/flat-torus.md (exactness on flat tori), proofs/star-wedge.md (W = J, star = energy).
#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/complex.hpp"
#include "forms/harmonic.hpp"
#include "reduce/symplectic.hpp"  // IntMatrix, is_symplectic, symplectic_inverse, symplectic_j

namespace pm {

template <class T>
using PmMatrix = RealMatrix<T>;

/// Ω = re + i·im, both g×g: the library's one complex-matrix type (reduce/symplectic.hpp).
template <class T>
using PeriodMatrix = ComplexMatrix<T>;

enum class GwyReading {
  normalised,    ///< reading 1: real combinations x of h with h + i*h having a-periods e_j
  renormalised,  ///< reading 2: the g a-dual forms h_k + i*h_k, Ω = B A⁻¹
};

// ---- pure 2g×2g functions (no mesh) ------------------------------------------------------

/// Qn = H^{1/2} (−M²)^{−1/2} H^{1/2}, M = H^{1/2} J H^{1/2}: symmetric positive definite with
/// Qn J Qn = J, Qn = H when H J H = J, Qn = H # (Jᵀ H⁻¹ J). H: 2g×2g SPD (proofs/period-matrix.md).
template <class T>
PmMatrix<T> symplectic_gram(const PmMatrix<T>& H);
/// Energy method: Qn = symplectic_gram(H), Y = (Qn_bb)⁻¹, X = −Qn_ab Y (J used, not a measured W).
template <class T>
PeriodMatrix<T> period_energy(const PmMatrix<T>& H);
/// Gu, Wang and Yau's (2004) method with S = W⁻¹ H (measured W), in the given reading. Throws Error(numerical_failure)
/// if the normalisation is singular (S_ab singular for reading 1, I + iS_aa for reading 2).
template <class T>
PeriodMatrix<T> period_gwy(const PmMatrix<T>& H, const PmMatrix<T>& W, GwyReading reading);
/// Reading 1 in closed form for W = J: Ω = −H_bb⁻¹H_ba + i(H_aa − H_ab H_bb⁻¹ H_ba).
template <class T>
PeriodMatrix<T> period_gwy_closed_form(const PmMatrix<T>& H);
/// Genus 1 closed form of the energy method: τ = (−H_ab + i√det H)/H_bb.
template <class T>
PeriodMatrix<T> period_energy_genus1(const PmMatrix<T>& H);
/// Q(Ω) = [[Y + X Y⁻¹ X, −X Y⁻¹], [−Y⁻¹ X, Y⁻¹]]: the energy Gram matrix of the smooth
/// harmonic forms Kronecker dual to the basis, on a surface with period matrix Ω.
template <class T>
PmMatrix<T> gram_of_period_matrix(const PeriodMatrix<T>& omega);

/// New cycles (a'; b') = M (a; b), M = [[A, B], [C, D]] ∈ Sp(2g, Z) (M J Mᵀ = J): Ω moves by
/// apply_symplectic (reduce/symplectic.hpp), M·Ω = (C + DΩ)(A + BΩ)⁻¹, and the Gram matrices
/// transform as H' = M⁻ᵀ H M⁻¹.
template <class T>
PmMatrix<T> transform_gram(const IntMatrix& M, const PmMatrix<T>& H);
/// The fixed covariance test set (proofs/period-matrix.md §5): for each i the transvections
/// a_i → a_i + b_i and b_i → b_i + a_i, the rotation (a_i, b_i) → (b_i, −a_i); for i < j the
/// mixing a_i → a_i + a_j, b_j → b_j − b_i.
std::vector<IntMatrix> covariance_test_set(int g);
/// Product of `length` elementary generators drawn with the fixed `seed` (tests).
IntMatrix random_symplectic(int g, int length, unsigned seed);

/// Loewner enclosure of Y of the polyhedral surface (proofs/bounds.md): lower = H_bb⁻¹,
/// upper = H_aa − H_ab H_bb⁻¹ H_ba; width = λmax(upper − lower).
template <class T>
struct PeriodBounds {
  PmMatrix<T> lower, upper;
  T width = 0;
};
template <class T>
PeriodBounds<T> period_bounds(const PmMatrix<T>& H);

// ---- diagnostics and the mesh-level driver ----------------------------------------------

template <class T>
struct PeriodDiagnostics {
  T symmetry_defect = 0;          ///< max entry of |Ω − Ωᵀ| (real and imaginary parts)
  std::vector<T> im_eigenvalues;  ///< eigenvalues of (Y + Yᵀ)/2, ascending
  T lambda_min_im = 0;            ///< the smallest of them
  T energy_identity_defect = 0;   ///< max_j |x_jᵀ H x_j − Y_jj| / Y_jj, x_j = (e_j, X e_j)
  T covariance_defect = 0;        ///< max over covariance_test_set of |Ω(M⁻ᵀHM⁻¹) − M·Ω(H)|
  T bounds_lower_margin = 0;      ///< λmin((Y+Yᵀ)/2 − lower) (≥ 0 when inside the enclosure)
  T bounds_upper_margin = 0;      ///< λmin(upper − (Y+Yᵀ)/2)
};

template <class T>
struct MethodResult {
  std::string name;  ///< "energy", "gwy" (reading 1), "gwy-reading2"
  PeriodMatrix<T> omega;
  PeriodDiagnostics<T> diagnostics;
};

/// Computes a method's Ω and all its 2g×2g diagnostics from H, W (no solves).
template <class T>
MethodResult<T> evaluate_method(const std::string& name, const PmMatrix<T>& H, const PmMatrix<T>& W);

struct PeriodOptions {
  HarmonicOptions harmonic;
  bool intrinsic_delaunay = false;   ///< flip to the intrinsic Delaunay triangulation first
  bool keep_harmonic_forms = false;  ///< keep the E×2g harmonic forms (for --dump)
  bool check_cochains = true;        ///< verify closedness and the exact wedge 6W = 6J of the input
  bool estimate_inputs = false;      ///< evaluate what estimate_period_error needs (PeriodResult::gram_rounding)
};

/// The mesh-dependent part of the a-posteriori error estimate (period/error_estimate.hpp,
/// proofs/error-bounds.md §2, §2b), in double and in units of the working precision's unit roundoff u.
struct GramRoundingInU {
  Eigen::MatrixXd rounding;          ///< 2g×2g: rounding of the weights, of forming h and of forming H, / u
  std::vector<double> residual_norm;  ///< [2g] ‖r_k‖₂ / u, the residual enlarged by its rounding bounds
};

template <class T>
struct PeriodResult {
  int genus = 0;
  PmMatrix<T> H, W, S;          ///< 2g×2g: energy Gram, wedge matrix, S = W⁻¹H
  PmMatrix<T> harmonic_forms;   ///< E×2g (of the flipped complex when intrinsic_delaunay)
  std::vector<MethodResult<T>> methods;  ///< energy, gwy, gwy-reading2 (in this order)
  PeriodBounds<T> bounds;
  T w_minus_j = 0;              ///< max |W − J|
  T s_squared_plus_identity = 0;  ///< max |S² + I|
  T star_wedge_defect = 0;      ///< max |corrected star-wedge matrix − H| / max |H|
  std::vector<T> harmonic_residuals;  ///< [2g]
  T max_harmonic_residual = 0;
  SolveReport solve;
  double lambda_min = 0, lambda_max = 0, condition_estimate = 0;
  int negative_weights = 0;     ///< after flips when intrinsic_delaunay
  int negative_weights_input = 0;
  int flips = 0;
  std::optional<GramRoundingInU> gram_rounding;  ///< with PeriodOptions::estimate_inputs
  double seconds_estimate_inputs = 0;             ///< what gram_rounding cost
  double seconds_geometry = 0, seconds_harmonic = 0, seconds_periods = 0;

  const MethodResult<T>& method(const std::string& name) const;
};

/// The full pipeline on a closed connected orientable surface: geometry (throws
/// Error(degenerate_face)), optional intrinsic Delaunay flips, harmonic projection (one
/// factorization, 2g solves), H, W, S, all methods, bounds, diagnostics. `dual_cochains` are
/// 2g integer closed 1-cochains Kronecker dual to a symplectic basis (a; b). Genus 0: empty
/// results, no solve. Throws Error(open_surface) for a boundary, Error(bad_cycles) when the
/// cochains are not 2g closed cochains with exact wedge matrix J.
template <class T>
PeriodResult<T> compute_period_matrices(const Complex& complex, const std::vector<T>& sq_lengths,
                                        const std::vector<std::vector<std::int64_t>>& dual_cochains,
                                        const PeriodOptions& options = {});

}  // namespace pm
