#include "reduce/symplectic.hpp"

#include <string>

#include "core/error.hpp"
#include "solve/scalar.hpp"

namespace pm {

bool is_symplectic(const IntMatrix& M) {
  if (M.rows() != M.cols() || M.rows() % 2 != 0 || M.rows() == 0) return false;
  const int n = static_cast<int>(M.rows()), g = n / 2;
  // (MᵀJM)_ij = Σ_k M_{k,i} M_{g+k,j} - M_{g+k,i} M_{k,j}, exactly in big integers.
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      BigInt s = 0;
      for (int k = 0; k < g; ++k) {
        s += BigInt(M(k, i)) * BigInt(M(g + k, j));
        s -= BigInt(M(g + k, i)) * BigInt(M(k, j));
      }
      int want = (j == i + g) ? 1 : (i == j + g) ? -1 : 0;
      if (s != want) return false;
    }
  return true;
}

IntMatrix multiply_exact(const IntMatrix& a, const IntMatrix& b) {
  if (a.cols() != b.rows()) throw Error(ErrorCode::internal, "multiply_exact: shape mismatch");
  IntMatrix c(a.rows(), b.cols());
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < b.cols(); ++j) {
      std::int64_t s = 0;
      for (Eigen::Index k = 0; k < a.cols(); ++k) {
        std::int64_t p;
        if (__builtin_mul_overflow(a(i, k), b(k, j), &p) || __builtin_add_overflow(s, p, &s))
          throw Error(ErrorCode::numerical_failure,
                      "integer overflow composing symplectic transforms (entries beyond 2^63)");
      }
      c(i, j) = s;
    }
  return c;
}

IntMatrix symplectic_inverse(const IntMatrix& M) {
  const int g = static_cast<int>(M.rows() / 2);
  IntMatrix J = symplectic_j(g);
  IntMatrix Jneg = -J;
  return multiply_exact(multiply_exact(Jneg, M.transpose()), J);
}

IntMatrix shift_transform(const IntMatrix& S) {
  const int g = static_cast<int>(S.rows());
  if (S.cols() != g || S != S.transpose())
    throw Error(ErrorCode::internal, "shift_transform: S must be square and symmetric");
  IntMatrix M = IntMatrix::Identity(2 * g, 2 * g);
  M.block(g, 0, g, g) = S;
  return M;
}

IntMatrix unimodular_inverse(const IntMatrix& U) {
  const int n = static_cast<int>(U.rows());
  if (U.cols() != n) throw Error(ErrorCode::internal, "unimodular_inverse: not square");
  // Gauss-Jordan over the rationals (exact).
  std::vector<std::vector<Rational>> a(n, std::vector<Rational>(2 * n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      a[i][j] = Rational(static_cast<long long>(U(i, j)));
      a[i][n + j] = (i == j) ? 1 : 0;
    }
  for (int c = 0; c < n; ++c) {
    int p = c;
    while (p < n && a[p][c] == 0) ++p;
    if (p == n) throw Error(ErrorCode::numerical_failure, "unimodular_inverse: singular matrix");
    std::swap(a[p], a[c]);
    Rational inv = 1 / a[c][c];
    for (int j = 0; j < 2 * n; ++j) a[c][j] *= inv;
    for (int r = 0; r < n; ++r)
      if (r != c && a[r][c] != 0) {
        Rational f = a[r][c];
        for (int j = 0; j < 2 * n; ++j) a[r][j] -= f * a[c][j];
      }
  }
  IntMatrix inv(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Rational& q = a[i][n + j];
      if (denominator(q) != 1)
        throw Error(ErrorCode::numerical_failure, "unimodular_inverse: determinant is not ±1");
      BigInt z = numerator(q);
      if (abs(z) > BigInt(std::int64_t(1) << 62))
        throw Error(ErrorCode::numerical_failure, "unimodular_inverse: entries beyond 2^62");
      inv(i, j) = z.convert_to<long long>();
    }
  return inv;
}

IntMatrix basis_change_transform(const IntMatrix& U) {
  const int g = static_cast<int>(U.rows());
  IntMatrix M = IntMatrix::Zero(2 * g, 2 * g);
  M.block(0, 0, g, g) = unimodular_inverse(U);
  M.block(g, g, g, g) = U.transpose();
  return M;
}

IntMatrix quasi_inversion_transform(int g) {
  IntMatrix M = IntMatrix::Zero(2 * g, 2 * g);
  for (int i = 1; i < g; ++i) {
    M(i, i) = 1;
    M(g + i, g + i) = 1;
  }
  M(0, g) = 1;   // B_11 = 1: a'_1 = b_1
  M(g, 0) = -1;  // C_11 = -1: b'_1 = -a_1
  return M;
}

template <class T>
RealMatrix<T> to_real(const IntMatrix& M) {
  RealMatrix<T> r(M.rows(), M.cols());
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j) r(i, j) = T(static_cast<long long>(M(i, j)));
  return r;
}

template <class T>
ComplexMatrix<T> apply_symplectic(const IntMatrix& M, const RealMatrix<T>& re,
                                  const RealMatrix<T>& im, Symmetrise symmetrise) {
  const int g = static_cast<int>(re.rows());
  if (re.cols() != g || im.rows() != g || im.cols() != g || M.rows() != 2 * g ||
      M.cols() != 2 * g)
    throw Error(ErrorCode::usage, "apply_symplectic: M must be 2g×2g and Ω g×g",
                "g = " + std::to_string(g));
  RealMatrix<T> Mr = to_real<T>(M);
  RealMatrix<T> A = Mr.block(0, 0, g, g), B = Mr.block(0, g, g, g);
  RealMatrix<T> C = Mr.block(g, 0, g, g), D = Mr.block(g, g, g, g);
  // K = A + BΩ, N = C + DΩ; W = N K⁻¹ = (K⁻ᵀ Nᵀ)ᵀ, solved as Kᵀ Wᵀ = Nᵀ.
  RealMatrix<T> Kr = A + B * re, Ki = B * im;
  RealMatrix<T> Nr = C + D * re, Ni = D * im;
  // Real form of the complex system Kᵀ Z = Nᵀ: [[Krᵀ, -Kiᵀ], [Kiᵀ, Krᵀ]] [Zr; Zi] = [Nrᵀ; Niᵀ].
  RealMatrix<T> big(2 * g, 2 * g), rhs(2 * g, g);
  big.block(0, 0, g, g) = Kr.transpose();
  big.block(0, g, g, g) = -Ki.transpose();
  big.block(g, 0, g, g) = Ki.transpose();
  big.block(g, g, g, g) = Kr.transpose();
  rhs.block(0, 0, g, g) = Nr.transpose();
  rhs.block(g, 0, g, g) = Ni.transpose();
  Eigen::FullPivLU<RealMatrix<T>> lu(big);
  if (!lu.isInvertible())
    throw Error(ErrorCode::numerical_failure, "apply_symplectic: A + BΩ is singular");
  RealMatrix<T> z = lu.solve(rhs);
  for (Eigen::Index i = 0; i < z.rows(); ++i)
    for (Eigen::Index j = 0; j < z.cols(); ++j)
      if (!isfinite_s(z(i, j)))
        throw Error(ErrorCode::numerical_failure, "apply_symplectic: non-finite result");
  RealMatrix<T> wr = z.block(0, 0, g, g).transpose(), wi = z.block(g, 0, g, g).transpose();
  ComplexMatrix<T> out;
  if (symmetrise == Symmetrise::no) {
    out.re = wr;
    out.im = wi;
    return out;
  }
  out.re = (wr + wr.transpose()) / T(2);
  out.im = (wi + wi.transpose()) / T(2);
  return out;
}

template <class T>
RealMatrix<T> riemann_form(const ComplexMatrix<T>& omega) {
  const int g = omega.rows();
  Eigen::LLT<RealMatrix<T>> llt(omega.im);
  if (llt.info() != Eigen::Success)
    throw Error(ErrorCode::numerical_failure, "Im Ω is not positive definite");
  RealMatrix<T> Yinv = llt.solve(RealMatrix<T>::Identity(g, g));
  Yinv = (Yinv + Yinv.transpose()) / T(2);
  RealMatrix<T> YinvX = Yinv * omega.re;
  RealMatrix<T> Q(2 * g, 2 * g);
  Q.block(0, 0, g, g) = Yinv;
  Q.block(0, g, g, g) = YinvX;
  Q.block(g, 0, g, g) = YinvX.transpose();
  RealMatrix<T> q22 = omega.im + omega.re * YinvX;
  Q.block(g, g, g, g) = (q22 + q22.transpose()) / T(2);
  return Q;
}

#define PM_X(T)                                                                               \
  template RealMatrix<T> to_real<T>(const IntMatrix&);                                        \
  template ComplexMatrix<T> apply_symplectic<T>(const IntMatrix&, const RealMatrix<T>&,       \
                                                const RealMatrix<T>&, Symmetrise);            \
  template RealMatrix<T> riemann_form<T>(const ComplexMatrix<T>&);
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
