#include "reduce/siegel.hpp"

#include <string>

#include "core/error.hpp"
#include "reduce/lattice.hpp"
#include "solve/scalar.hpp"

namespace pm {

template <class T>
void check_riemann_matrix(const ComplexMatrix<T>& omega) {
  const int g = omega.rows();
  if (g < 1 || omega.re.cols() != g || omega.im.rows() != g || omega.im.cols() != g)
    throw Error(ErrorCode::usage, "a period matrix must be square g×g with g ≥ 1");
  T scale = 1;
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j) {
      if (!isfinite_s(omega.re(i, j)) || !isfinite_s(omega.im(i, j)))
        throw Error(ErrorCode::usage, "the period matrix has a non-finite entry",
                    "entry (" + std::to_string(i) + ", " + std::to_string(j) + ")");
      scale = std::max(scale, std::max(abs_s(omega.re(i, j)), abs_s(omega.im(i, j))));
    }
  // Input decimal text limits symmetry to the text's accuracy; accept 2^-20 relative asymmetry
  // (the matrix is then symmetrised by apply_symplectic).
  T tol = scale * std::max(T(1024) * unit_roundoff<T>(), T(1) / T(1 << 20));
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < i; ++j)
      if (abs_s(omega.re(i, j) - omega.re(j, i)) > tol ||
          abs_s(omega.im(i, j) - omega.im(j, i)) > tol)
        throw Error(ErrorCode::usage, "the period matrix is not symmetric",
                    "entries (" + std::to_string(i) + ", " + std::to_string(j) + ")");
  Eigen::LLT<RealMatrix<T>> llt(omega.im);
  bool pd = llt.info() == Eigen::Success;
  if (pd) {
    RealMatrix<T> L = llt.matrixL();
    for (int i = 0; i < g; ++i) pd = pd && L(i, i) > 0;
  }
  if (!pd) throw Error(ErrorCode::usage, "Im Ω is not positive definite");
}

template <class T>
SiegelResult<T> siegel_reduce(const ComplexMatrix<T>& omega, const SiegelOptions& options) {
  check_riemann_matrix(omega);
  const int g = omega.rows();
  const T delta = options.boundary_tolerance > 0 ? T(options.boundary_tolerance)
                                                 : T(1024) * unit_roundoff<T>();
  SiegelResult<T> res;
  res.transform = IntMatrix::Identity(2 * g, 2 * g);
  res.minkowski = g <= options.max_minkowski_genus;
  ComplexMatrix<T> w = apply_symplectic<T>(res.transform, omega);  // symmetrised copy
  for (;;) {
    if (++res.iterations > options.max_iterations)
      throw Error(ErrorCode::numerical_failure,
                  "Siegel reduction did not terminate within " +
                      std::to_string(options.max_iterations) + " iterations");
    // (a) lattice step.
    IntMatrix U = minkowski_reduce<T>(w.im, options.max_minkowski_genus);
    if (U != IntMatrix::Identity(g, g)) {
      IntMatrix step = basis_change_transform(U);
      res.transform = multiply_exact(step, res.transform);
      w = apply_symplectic<T>(step, w);
    }
    // (b) integer shift of the real part into [-1/2, 1/2).
    IntMatrix S(g, g);
    for (int i = 0; i < g; ++i)
      for (int j = 0; j <= i; ++j) S(i, j) = S(j, i) = -nearest_integer(w.re(i, j));
    if (!S.isZero()) {
      IntMatrix step = shift_transform(S);
      res.transform = multiply_exact(step, res.transform);
      w = apply_symplectic<T>(step, w);
    }
    // (c) stop or invert.
    T abs2 = w.re(0, 0) * w.re(0, 0) + w.im(0, 0) * w.im(0, 0);
    if (abs2 >= T(1) - delta) break;
    IntMatrix step = quasi_inversion_transform(g);
    res.transform = multiply_exact(step, res.transform);
    w = apply_symplectic<T>(step, w);
    ++res.inversions;
  }
  if (!is_symplectic(res.transform))
    throw Error(ErrorCode::internal, "Siegel reduction produced a non-symplectic transform");
  res.reduced = apply_symplectic<T>(res.transform, omega);
  return res;
}

template <class T>
bool is_siegel_reduced(const ComplexMatrix<T>& omega, const T& tol) {
  const int g = omega.rows();
  const T half = T(1) / 2;
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j)
      if (abs_s(omega.re(i, j)) > half + tol) return false;
  T abs2 = omega.re(0, 0) * omega.re(0, 0) + omega.im(0, 0) * omega.im(0, 0);
  if (sqrt_s(abs2) < T(1) - tol) return false;
  if (omega.im(0, 0) < sqrt_s(T(3)) / 2 - tol) return false;
  const RealMatrix<T>& Y = omega.im;
  for (int k = 0; k + 1 < g; ++k)
    if (Y(k, k + 1) < -tol) return false;
  if (g > 4) return true;
  // Minkowski conditions on the box {-2..2}^g.
  IntVector v = IntVector::Zero(g);
  long long total = 1;
  for (int i = 0; i < g; ++i) total *= 5;
  for (long long code = 0; code < total; ++code) {
    long long c = code;
    for (int i = 0; i < g; ++i) {
      v(i) = c % 5 - 2;
      c /= 5;
    }
    RealMatrix<T> vr = to_real<T>(IntMatrix(v));
    T norm = (vr.transpose() * Y * vr)(0, 0);
    for (int k = 0; k < g; ++k) {
      BigInt gc = 0;
      for (int i = k; i < g; ++i) gc = gcd(gc, BigInt(static_cast<long long>(v(i))));
      if (gc == 1 && norm < Y(k, k) - tol) return false;
    }
  }
  return true;
}

#define PM_X(T)                                                                      \
  template void check_riemann_matrix<T>(const ComplexMatrix<T>&);                    \
  template SiegelResult<T> siegel_reduce<T>(const ComplexMatrix<T>&, const SiegelOptions&); \
  template bool is_siegel_reduced<T>(const ComplexMatrix<T>&, const T&);
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
