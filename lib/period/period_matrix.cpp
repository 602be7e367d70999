#include "period/period_matrix.hpp"

#include <Eigen/LU>
#include <chrono>
#include <random>
#include <string>

#include "core/error.hpp"
#include "forms/geometry.hpp"
#include "forms/intrinsic_delaunay.hpp"
#include "forms/star_wedge.hpp"
#include "forms/wedge.hpp"
#include "period/error_estimate.hpp"  // max_abs_entry, gram_rounding_in_u
#include "solve/symmetric_eigen.hpp"
#include "solve/scalar.hpp"

namespace pm {

namespace {

template <class T>
using Mat = PmMatrix<T>;

template <class T>
Mat<T> symmetric_part(const Mat<T>& A) {
  return (A + A.transpose()) / T(2);
}

// f(A) = V f(Λ) Vᵀ for symmetric A; f applied to each eigenvalue.
template <class T, class F>
Mat<T> symmetric_function(const Mat<T>& A, F f) {
  SymmetricEigen<T> es = symmetric_eigen<T>(A);
  const Mat<T>& V = es.vectors;
  Mat<T> D = Mat<T>::Zero(A.rows(), A.cols());
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    T l = es.values(i);
    if (!(l > 0))
      throw Error(ErrorCode::numerical_failure, "matrix is not positive definite",
                  "eigenvalue " + to_decimal(l, 6));
    D(i, i) = f(l);
  }
  return V * D * V.transpose();
}

template <class T>
Mat<T> solve_general(const Mat<T>& A, const Mat<T>& B, const char* what) {
  Eigen::FullPivLU<Mat<T>> lu(A);
  if (!lu.isInvertible())
    throw Error(ErrorCode::numerical_failure, std::string("singular matrix: ") + what);
  return lu.solve(B);
}

// Z = N D⁻¹ for complex N = Nr + iNi, D = Dr + iDi (g×g), via the real 2g×2g block system
// Dᵀ Zᵀ = Nᵀ, i.e. [[Drᵀ, −Diᵀ], [Diᵀ, Drᵀ]] [Ur; Ui] = [Nrᵀ; Niᵀ] with U = Zᵀ.
template <class T>
PeriodMatrix<T> complex_right_divide(const Mat<T>& Nr, const Mat<T>& Ni, const Mat<T>& Dr,
                                     const Mat<T>& Di) {
  const Eigen::Index g = Dr.rows();
  Mat<T> A(2 * g, 2 * g), B(2 * g, Nr.rows());
  A.topLeftCorner(g, g) = Dr.transpose();
  A.topRightCorner(g, g) = -Di.transpose();
  A.bottomLeftCorner(g, g) = Di.transpose();
  A.bottomRightCorner(g, g) = Dr.transpose();
  B.topRows(g) = Nr.transpose();
  B.bottomRows(g) = Ni.transpose();
  Mat<T> U = solve_general<T>(A, B, "complex normalisation A + iB");
  return PeriodMatrix<T>{U.topRows(g).transpose(), U.bottomRows(g).transpose()};
}

template <class T>
PeriodMatrix<T> method_by_name(const std::string& name, const Mat<T>& H, const Mat<T>& W) {
  if (name == "energy") return period_energy<T>(H);
  if (name == "gwy") return period_gwy<T>(H, W, GwyReading::normalised);
  if (name == "gwy-reading2") return period_gwy<T>(H, W, GwyReading::renormalised);
  throw Error(ErrorCode::usage, "unknown period method", name);
}

}  // namespace

// ---- pure functions ----------------------------------------------------------------------

template <class T>
PmMatrix<T> symplectic_gram(const PmMatrix<T>& H) {
  const int g = static_cast<int>(H.rows() / 2);
  if (g == 0) return H;
  Mat<T> R = symmetric_function<T>(H, [](const T& l) { return sqrt_s(l); });
  Mat<T> J = standard_symplectic<T>(g);
  Mat<T> M = R * J * R;                       // antisymmetric
  Mat<T> P = M.transpose() * M;               // = −M², SPD
  Mat<T> N = symmetric_function<T>(P, [](const T& l) { return T(1) / sqrt_s(l); });
  return symmetric_part<T>(R * N * R);
}

template <class T>
PeriodMatrix<T> period_energy(const PmMatrix<T>& H) {
  const Eigen::Index g = H.rows() / 2;
  Mat<T> Q = symplectic_gram<T>(H);
  Mat<T> Qbb = Q.bottomRightCorner(g, g);
  Mat<T> Y = Qbb.llt().solve(Mat<T>::Identity(g, g));
  Mat<T> X = -(Q.topRightCorner(g, g) * Y);
  return PeriodMatrix<T>{X, Y};
}

template <class T>
PeriodMatrix<T> period_gwy(const PmMatrix<T>& H, const PmMatrix<T>& W, GwyReading reading) {
  const Eigen::Index g = H.rows() / 2;
  Mat<T> S = solve_general<T>(W, H, "wedge matrix W");  // S = W⁻¹H; conjugate h_k* = Σ_j S_jk h_j
  Mat<T> Saa = S.topLeftCorner(g, g), Sab = S.topRightCorner(g, g);
  Mat<T> Sba = S.bottomLeftCorner(g, g), Sbb = S.bottomRightCorner(g, g);
  if (reading == GwyReading::normalised) {
    // Real combination x = (I; x_b) of the h_k with a-periods of x + iSx equal to (I, 0):
    // S_aa + S_ab x_b = 0. b-periods: x_b + i (S_ba + S_bb x_b).
    Mat<T> xb = -solve_general<T>(Sab, Saa, "S_ab (gwy reading 1)");
    return PeriodMatrix<T>{xb, Sba + Sbb * xb};
  }
  // Reading 2: φ_k = h_k + i h_k*, k in a: A = I + i S_aa, B = 0 + i S_ba, Ω = B A⁻¹.
  return complex_right_divide<T>(Mat<T>::Zero(g, g), Sba, Mat<T>::Identity(g, g), Saa);
}

template <class T>
PeriodMatrix<T> period_gwy_closed_form(const PmMatrix<T>& H) {
  const Eigen::Index g = H.rows() / 2;
  Mat<T> Hbb = H.bottomRightCorner(g, g);
  Mat<T> HbbInvHba = Hbb.llt().solve(Mat<T>(H.bottomLeftCorner(g, g)));
  return PeriodMatrix<T>{-HbbInvHba, Mat<T>(H.topLeftCorner(g, g)) - H.topRightCorner(g, g) * HbbInvHba};
}

template <class T>
PeriodMatrix<T> period_energy_genus1(const PmMatrix<T>& H) {
  if (H.rows() != 2) throw Error(ErrorCode::usage, "period_energy_genus1 needs a 2×2 matrix");
  T det = H(0, 0) * H(1, 1) - H(0, 1) * H(1, 0);
  Mat<T> re(1, 1), im(1, 1);
  re(0, 0) = -H(0, 1) / H(1, 1);
  im(0, 0) = sqrt_s(det) / H(1, 1);
  return PeriodMatrix<T>{re, im};
}

template <class T>
PmMatrix<T> gram_of_period_matrix(const PeriodMatrix<T>& omega) {
  const Eigen::Index g = omega.re.rows();
  const Mat<T>& X = omega.re;
  const Mat<T>& Y = omega.im;
  Mat<T> Yinv = symmetric_part<T>(Y).llt().solve(Mat<T>::Identity(g, g));
  Mat<T> Q(2 * g, 2 * g);
  Q.topLeftCorner(g, g) = Y + X * Yinv * X;
  Q.topRightCorner(g, g) = -X * Yinv;
  Q.bottomLeftCorner(g, g) = -Yinv * X;
  Q.bottomRightCorner(g, g) = Yinv;
  return Q;
}

template <class T>
PmMatrix<T> transform_gram(const IntMatrix& M, const PmMatrix<T>& H) {
  Mat<T> Minv = to_real<T>(symplectic_inverse(M));
  return Minv.transpose() * H * Minv;
}

std::vector<IntMatrix> covariance_test_set(int g) {
  std::vector<IntMatrix> set;
  const int n = 2 * g;
  for (int i = 0; i < g; ++i) {
    IntMatrix U = IntMatrix::Identity(n, n);
    U(i, g + i) = 1;  // a_i -> a_i + b_i
    set.push_back(U);
    IntMatrix L = IntMatrix::Identity(n, n);
    L(g + i, i) = 1;  // b_i -> b_i + a_i
    set.push_back(L);
    IntMatrix R = IntMatrix::Identity(n, n);
    R(i, i) = 0;
    R(g + i, g + i) = 0;
    R(i, g + i) = 1;   // a_i -> b_i
    R(g + i, i) = -1;  // b_i -> -a_i
    set.push_back(R);
  }
  for (int i = 0; i < g; ++i)
    for (int j = i + 1; j < g; ++j) {
      IntMatrix X = IntMatrix::Identity(n, n);
      X(i, j) = 1;           // a_i -> a_i + a_j
      X(g + j, g + i) = -1;  // b_j -> b_j - b_i
      set.push_back(X);
    }
  return set;
}

IntMatrix random_symplectic(int g, int length, unsigned seed) {
  std::vector<IntMatrix> gens = covariance_test_set(g);
  std::mt19937 rng(seed);
  IntMatrix M = IntMatrix::Identity(2 * g, 2 * g);
  for (int k = 0; k < length; ++k) {
    const IntMatrix& G = gens[rng() % gens.size()];
    M = (rng() % 2) ? IntMatrix(G * M) : IntMatrix(symplectic_inverse(G) * M);
  }
  return M;
}

template <class T>
PeriodBounds<T> period_bounds(const PmMatrix<T>& H) {
  const Eigen::Index g = H.rows() / 2;
  PeriodBounds<T> b;
  if (g == 0) return b;
  Mat<T> Hbb = H.bottomRightCorner(g, g);
  b.lower = Hbb.llt().solve(Mat<T>::Identity(g, g));
  b.upper = Mat<T>(H.topLeftCorner(g, g)) -
            H.topRightCorner(g, g) * Hbb.llt().solve(Mat<T>(H.bottomLeftCorner(g, g)));
  b.lower = symmetric_part<T>(b.lower);
  b.upper = symmetric_part<T>(b.upper);
  b.width = symmetric_eigenvalues<T>(Mat<T>(b.upper - b.lower)).back();
  return b;
}

template <class T>
MethodResult<T> evaluate_method(const std::string& name, const PmMatrix<T>& H,
                                const PmMatrix<T>& W) {
  MethodResult<T> r;
  r.name = name;
  r.omega = method_by_name<T>(name, H, W);
  const Eigen::Index g = H.rows() / 2;
  if (g == 0) return r;
  auto& d = r.diagnostics;
  d.symmetry_defect = std::max(max_abs_entry<T>(Mat<T>(r.omega.re - r.omega.re.transpose())),
                               max_abs_entry<T>(Mat<T>(r.omega.im - r.omega.im.transpose())));
  d.im_eigenvalues = symmetric_eigenvalues<T>(r.omega.im);
  d.lambda_min_im = d.im_eigenvalues.front();
  for (Eigen::Index j = 0; j < g; ++j) {
    Eigen::Matrix<T, Eigen::Dynamic, 1> x = Eigen::Matrix<T, Eigen::Dynamic, 1>::Zero(2 * g);
    x(j) = 1;
    x.tail(g) = r.omega.re.col(j);
    T energy = x.dot(H * x);
    T rel = abs_s(T(energy - r.omega.im(j, j))) / abs_s(T(r.omega.im(j, j)));
    if (rel > d.energy_identity_defect) d.energy_identity_defect = rel;
  }
  // The fixed test set has 3g + g(g-1)/2 elements; at high genus (e.g. 133) its first 64 keep the
  // diagnostic cheap (each costs an extraction of O(g^3)) and still cover the first handles.
  const std::vector<IntMatrix> test_set = covariance_test_set(static_cast<int>(g));
  const size_t used = std::min<size_t>(test_set.size(), 64);
  for (size_t t = 0; t < used; ++t) {
    const IntMatrix& M = test_set[t];
    PeriodMatrix<T> moved = method_by_name<T>(name, transform_gram<T>(M, H), transform_gram<T>(M, W));
    PeriodMatrix<T> acted = apply_symplectic<T>(M, r.omega, Symmetrise::no);
    T defect = std::max(max_abs_entry<T>(Mat<T>(moved.re - acted.re)), max_abs_entry<T>(Mat<T>(moved.im - acted.im)));
    if (defect > d.covariance_defect) d.covariance_defect = defect;
  }
  PeriodBounds<T> b = period_bounds<T>(H);
  Mat<T> Ys = symmetric_part<T>(r.omega.im);
  d.bounds_lower_margin = symmetric_eigenvalues<T>(Mat<T>(Ys - b.lower)).front();
  d.bounds_upper_margin = symmetric_eigenvalues<T>(Mat<T>(b.upper - Ys)).front();
  return r;
}

template <class T>
const MethodResult<T>& PeriodResult<T>::method(const std::string& name) const {
  for (const auto& m : methods)
    if (m.name == name) return m;
  throw Error(ErrorCode::usage, "no such period method in the result", name);
}

// ---- the mesh-level driver -----------------------------------------------------------------

template <class T>
PeriodResult<T> compute_period_matrices(const Complex& complex, const std::vector<T>& sq_lengths,
                                        const std::vector<std::vector<std::int64_t>>& dual_cochains,
                                        const PeriodOptions& options) {
  using clock = std::chrono::steady_clock;
  auto seconds = [](clock::time_point t0) {
    return std::chrono::duration<double>(clock::now() - t0).count();
  };
  PeriodResult<T> out;
  if (!complex.orientable)
    throw Error(ErrorCode::non_orientable, "period matrices need an orientable surface");
  for (int h = 0; h < complex.num_halfedges(); ++h)
    if (complex.he_twin[h] < 0)
      throw Error(ErrorCode::open_surface, "period matrices need a closed surface (double it first)",
                  "edge " + std::to_string(complex.he_edge[h]));
  if (connected_components(complex).size() != 1)
    throw Error(ErrorCode::usage, "compute_period_matrices needs a connected surface");
  const int chi = complex.euler_characteristic();
  const int g = (2 - chi) / 2;
  out.genus = g;
  const int E = complex.num_edges();
  if (static_cast<int>(dual_cochains.size()) != 2 * g)
    throw Error(ErrorCode::bad_cycles,
                "need 2g = " + std::to_string(2 * g) + " dual cochains, got " +
                    std::to_string(dual_cochains.size()));
  auto t0 = clock::now();
  Geometry<T> geometry = compute_geometry<T>(complex, sq_lengths);
  out.negative_weights_input = geometry.negative_weights;
  if (g == 0) {
    out.negative_weights = geometry.negative_weights;
    out.seconds_geometry = seconds(t0);
    return out;
  }
  for (int k = 0; k < 2 * g; ++k)
    if (static_cast<int>(dual_cochains[k].size()) != E)
      throw Error(ErrorCode::bad_cycles, "dual cochain has the wrong number of edges",
                  "cochain " + std::to_string(k));
  if (options.check_cochains) {
    // Closedness, then the exact wedge matrix of the integer cochains: 6W = 6J (the discrete
    // wedge of closed cochains depends only on their classes, proofs/star-wedge.md §1).
    std::vector<std::array<long long, 3>> vals(2 * g);
    IntMatrix W6 = IntMatrix::Zero(2 * g, 2 * g);
    for (int f = 0; f < complex.num_faces(); ++f) {
      for (int k = 0; k < 2 * g; ++k) {
        long long s = 0;
        for (int i = 0; i < 3; ++i) {
          int h = 3 * f + i;
          vals[k][i] = complex.sign(h) * dual_cochains[k][complex.he_edge[h]];
          s += vals[k][i];
        }
        if (s != 0)
          throw Error(ErrorCode::bad_cycles, "dual cochain " + std::to_string(k) + " is not closed",
                      ErrorElement::face(f));
      }
      for (int k = 0; k < 2 * g; ++k)
        for (int l = 0; l < 2 * g; ++l) {
          const auto& x = vals[k];
          const auto& y = vals[l];
          W6(k, l) += (x[1] * y[2] - x[2] * y[1]) - (x[0] * y[2] - x[2] * y[0]) +
                      (x[0] * y[1] - x[1] * y[0]);
        }
    }
    if (W6 != 6 * symplectic_j(g))
      throw Error(ErrorCode::bad_cycles,
                  "the dual cochains are not Kronecker dual to a symplectic basis (a; b): their "
                  "wedge matrix is not J = [[0, I], [-I, 0]]");
  }
  const Complex* work_complex = &complex;
  const std::vector<std::vector<std::int64_t>>* work_cochains = &dual_cochains;
  IntrinsicDelaunayResult<T> flipped;
  if (options.intrinsic_delaunay) {
    flipped = intrinsic_delaunay<T>(complex, sq_lengths, dual_cochains);
    out.flips = flipped.flips;
    geometry = compute_geometry<T>(flipped.complex, flipped.sq_lengths);
    work_complex = &flipped.complex;
    work_cochains = &flipped.cochains;
  }
  out.negative_weights = geometry.negative_weights;
  // The cotangents are needed only for the weights (computed) and the estimate's weight errors:
  // free them before the harmonic stage (3F numbers at the working precision).
  std::vector<double> weight_errors;
  if (options.estimate_inputs) weight_errors = weight_errors_in_u<T>(*work_complex, geometry);
  std::vector<T>().swap(geometry.cot);
  out.seconds_geometry = seconds(t0);
  if (options.harmonic.progress) options.harmonic.progress("geometry", out.seconds_geometry);

  t0 = clock::now();
  HarmonicForms<T> hf = harmonic_projection<T>(*work_complex, geometry, *work_cochains, options.harmonic);
  out.harmonic_residuals = hf.residual;
  out.max_harmonic_residual = hf.max_residual;
  out.solve = hf.solve;
  out.lambda_min = hf.lambda_min;
  out.lambda_max = hf.lambda_max;
  out.condition_estimate = hf.condition_estimate;
  out.seconds_harmonic = seconds(t0);
  if (options.estimate_inputs) {
    t0 = clock::now();
    out.gram_rounding = gram_rounding_in_u<T>(*work_complex, geometry.weight, weight_errors, hf, *work_cochains);
    out.seconds_estimate_inputs = seconds(t0);
  }

  t0 = clock::now();
  out.H = energy_matrix<T>(geometry.weight, hf.forms);
  out.W = wedge_matrix<T>(*work_complex, hf.forms);
  out.S = solve_general<T>(out.W, out.H, "wedge matrix W");
  Mat<T> J = standard_symplectic<T>(g);
  out.w_minus_j = max_abs_entry<T>(Mat<T>(out.W - J));
  out.s_squared_plus_identity = max_abs_entry<T>(Mat<T>(out.S * out.S + Mat<T>::Identity(2 * g, 2 * g)));
  Mat<T> star = star_wedge_matrix<T>(*work_complex, geometry, hf.forms, StarWedgeForm::corrected);
  out.star_wedge_defect = max_abs_entry<T>(Mat<T>(star - out.H)) / max_abs_entry<T>(out.H);
  for (const char* name : {"energy", "gwy", "gwy-reading2"})
    out.methods.push_back(evaluate_method<T>(name, out.H, out.W));
  out.bounds = period_bounds<T>(out.H);
  if (options.keep_harmonic_forms) out.harmonic_forms = std::move(hf.forms);
  out.seconds_periods = seconds(t0);
  return out;
}

#define PM_X(T)                                                                                  \
  template PmMatrix<T> symplectic_gram<T>(const PmMatrix<T>&);                                   \
  template PeriodMatrix<T> period_energy<T>(const PmMatrix<T>&);                                 \
  template PeriodMatrix<T> period_gwy<T>(const PmMatrix<T>&, const PmMatrix<T>&, GwyReading);    \
  template PeriodMatrix<T> period_gwy_closed_form<T>(const PmMatrix<T>&);                        \
  template PeriodMatrix<T> period_energy_genus1<T>(const PmMatrix<T>&);                          \
  template PmMatrix<T> gram_of_period_matrix<T>(const PeriodMatrix<T>&);                         \
  template PmMatrix<T> transform_gram<T>(const IntMatrix&, const PmMatrix<T>&);                  \
  template PeriodBounds<T> period_bounds<T>(const PmMatrix<T>&);                                 \
  template MethodResult<T> evaluate_method<T>(const std::string&, const PmMatrix<T>&,            \
                                              const PmMatrix<T>&);                               \
  template struct PeriodResult<T>;                                                               \
  template PeriodResult<T> compute_period_matrices<T>(                                           \
      const Complex&, const std::vector<T>&, const std::vector<std::vector<std::int64_t>>&,      \
      const PeriodOptions&);
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
