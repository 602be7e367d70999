// periodmatrix: texture coordinates from holomorphic 1-forms (Gu, Wang and Yau (2004), Section 6, Figures 6.3/6.4).
// A closed complex-valued 1-form φ = α + iβ on a triangulated surface is integrated over a
// fundamental domain (the surface cut open along the edges not crossed by a dual spanning tree),
// giving per-corner coordinates w = u + iv: a parameterisation of the cut surface, conformal in
// the limit when φ is holomorphic. Proofs: proofs/parameterization.md.
//
// Conventions: as core/complex.hpp (half-edge 3f+i runs from corner i to corner i+1 of face f,
// corners counter-clockwise) and period/period_matrix.hpp (cycles a_1..a_g, b_1..b_g, harmonic
// forms h_k Kronecker dual to them: ∫_{cycle m} h_k = δ_mk). Per-corner arrays are indexed like
// half-edges: entry 3f+i belongs to corner i of face f (the tail of half-edge 3f+i).
#pragma once
#include <vector>

#include "core/complex.hpp"
#include "doubling/doubling.hpp"
#include "period/period_matrix.hpp"
#include "solve/solver.hpp"
#include "topology/symplectic.hpp"

namespace pm {

/// How the imaginary part of the holomorphic forms is obtained.
enum class HolomorphicMethod {
  energy,  ///< Re φ_j has periods (e_j; X e_j), Im φ_j the harmonic form with periods (0; Y e_j),
           ///< Ω = X + iY of the energy method (period_energy): Im φ_j is "the star" of Re φ_j
           ///< read off its periods.
  gwy,     ///< Gu, Wang and Yau's (2004) discrete conjugate *h_k = Σ_m S_mk h_m, S = W⁻¹H, reading 1:
           ///< φ_j = Σ_k x_kj (h_k + i *h_k) with x = (I; −S_ab⁻¹ S_aa) (period_gwy).
};

/// The normalised holomorphic basis φ_1..φ_g as real and imaginary parts over the harmonic forms.
template <class T>
struct HolomorphicBasis {
  PmMatrix<T> coeff_re, coeff_im;  ///< 2g×g: φ_j = Σ_k (coeff_re(k,j) + i coeff_im(k,j)) h_k
  PmMatrix<T> forms_re, forms_im;  ///< E×g: Re φ_j and Im φ_j on the oriented edges
  /// g×g: the b-periods, column j = (∫_{b_k} φ_j)_k; the a-periods are exactly δ_jk
  /// (coeff_re rows 0..g−1 = I, coeff_im rows 0..g−1 = 0). Equals the method's Ω.
  PeriodMatrix<T> omega;
};

/// Builds φ_1..φ_g from the energy Gram matrix H (2g×2g), the wedge matrix W (2g×2g, used by
/// gwy only) and the harmonic forms (E×2g, PeriodResult::harmonic_forms). Throws Error(usage) on
/// shape mismatch, Error(numerical_failure) when gwy's S_ab is singular.
template <class T>
HolomorphicBasis<T> holomorphic_basis(const PmMatrix<T>& H, const PmMatrix<T>& W,
                                      const PmMatrix<T>& harmonic_forms, HolomorphicMethod method);

/// Per-corner coordinates of a closed complex 1-form integrated over a fundamental domain.
template <class T>
struct CutParameterization {
  std::vector<T> u, v;               ///< [3F] w(corner i of face f) = u[3f+i] + i v[3f+i]
  std::vector<int> face_order;       ///< [F] faces in breadth-first order (roots first in their tree)
  std::vector<int> parent_halfedge;  ///< [F] half-edge of f crossed from its parent; −1 at a root
  std::vector<char> cut_edge;        ///< [E] 1 when the dual tree does not cross e (boundary included)
  /// max over faces of |α(∂f)| + |β(∂f)| (0 for forms closed on faces, up to rounding).
  T max_closedness_defect = 0;
};

/// Integrates α + iβ (each [E], values on the oriented edges) by breadth-first search over faces:
/// the lowest-numbered face of each connected component gets w = 0 at corner 0; a face entered
/// through half-edge t (twin of h in the parent) copies the parent's two corner values of the
/// shared edge and adds the form along its own half-edges. Half-edges of a face are visited in
/// order 3f, 3f+1, 3f+2 (deterministic). Corners shared by a parent and child agree exactly; across
/// a cut edge the two sides differ by the form's period on a closed loop
/// (proofs/parameterization.md). Works for open and closed surfaces, and Δ-complexes. O(F).
template <class T>
CutParameterization<T> integrate_on_cut_surface(const Complex& complex, const std::vector<T>& alpha,
                                                const std::vector<T>& beta);

/// Per-face distortion of the map from the face's intrinsic Euclidean triangle (given by the
/// squared edge lengths, oriented counter-clockwise) to its UV triangle: the affine map
/// w = a z + b z̄ + c. Beltrami coefficient μ = b/a; |μ| = 0 iff the face map is a similarity;
/// |μ| < 1 with positive area iff orientation preserving.
template <class T>
struct FaceDistortion {
  std::vector<T> signed_area;   ///< [F] signed area of the UV triangle, ½ Im(conj(w1−w0)(w2−w0))
  std::vector<T> beltrami_abs;  ///< [F] |b|/|a| (+infinity when a = 0)
  std::vector<T> scale;         ///< [F] |a|, the conformal factor of the face map
};

/// Distortion of every face. sq_lengths: [E]. Throws Error(usage) on size mismatch.
template <class T>
FaceDistortion<T> face_distortion(const Complex& complex, const std::vector<T>& sq_lengths,
                                  const CutParameterization<T>& uv);

struct ParameterizeOptions {
  HolomorphicMethod method = HolomorphicMethod::energy;
  SolverOptions solver;
  int root_vertex = 0;  ///< base point of the greedy loops (working complex numbering)
};

/// Everything a picture of the holomorphic forms needs, on the working closed surface: the input
/// when closed, its double (Gu, Wang and Yau (2004), Algorithm 5) when open. Faces 0..F−1 of the double are the input
/// faces with their corners unchanged, so uv[j] restricted to them texture the input mesh.
template <class T>
struct SurfaceParameterization {
  bool doubled = false;
  DoubledSurface double_surface;      ///< filled when doubled
  Complex complex;                    ///< the working closed complex
  std::vector<T> sq_lengths;          ///< [E] of the working complex
  SymplecticBasis basis;              ///< greedy canonical basis of the working complex
  std::vector<std::vector<int>> cycle_vertices;  ///< [2g] vertex lists (working numbering, closed)
  PeriodResult<T> periods;            ///< with harmonic forms kept
  HolomorphicBasis<T> holomorphic;
  std::vector<CutParameterization<T>> uv;  ///< [g] one per φ_j, same dual tree for all
};

/// Runs basis, harmonic forms, period matrices and the parameterisation of each φ_j on a
/// connected orientable surface of genus ≥ 1 (after doubling if open). The basis is always the
/// greedy one of topology/ (for open genus-0 inputs the CLI uses a mirror-adapted basis instead,
/// so Ω may differ from `period` by an Sp(2g,Z) change of basis). Throws Error(usage) for genus 0,
/// Error(non_orientable), and whatever the pipeline throws.
template <class T>
SurfaceParameterization<T> parameterize_surface(const Surface& surface,
                                                const ParameterizeOptions& options = {});

}  // namespace pm
