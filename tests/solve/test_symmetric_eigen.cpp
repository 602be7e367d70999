#include <doctest/doctest.h>

#include <random>

#include "solve/symmetric_eigen.hpp"
#include "solve/scalar.hpp"

using namespace pm;

// Jacobi must converge at every precision, also for clustered eigenvalues (a 2g×2g Gram matrix of
// a genus-3 surface at 256 bits once failed to meet a stopping rule of exactly u·|A|).
TEST_CASE_TEMPLATE("symmetric_eigen: A V = V diag(values), V orthogonal", T, double, long double, Float128, Mpfr) {
  struct RestorePrecision {  // the caller's MPFR precision is restored however the test ends
    int saved = mpfr_precision_bits();
    ~RestorePrecision() { set_mpfr_precision_bits(saved); }
  } restore;
  if constexpr (std::is_same_v<T, Mpfr>) set_mpfr_precision_bits(256);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-1, 1);
  using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  const T u = unit_roundoff<T>();
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 2 + trial % 7;
    Mat B(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) B(i, j) = T(d(rng));
    // Clustered spectrum: 1 + tiny perturbations, plus a few well separated eigenvalues.
    Mat A = Mat::Identity(n, n) + T(1e-6) * (B + B.transpose()) / T(2);
    if (trial % 2) A += (B * B.transpose()) / T(n);
    SymmetricEigen<T> e = symmetric_eigen<T>(A);
    Mat R = A * e.vectors - e.vectors * e.values.asDiagonal();
    Mat O = e.vectors.transpose() * e.vectors - Mat::Identity(n, n);
    T r = 0, o = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        if (abs_s(T(R(i, j))) > r) r = abs_s(T(R(i, j)));
        if (abs_s(T(O(i, j))) > o) o = abs_s(T(O(i, j)));
      }
    CHECK(r <= T(1000) * u * T(n));
    CHECK(o <= T(1000) * u * T(n));
    for (int k = 1; k < n; ++k) CHECK(e.values(k - 1) <= e.values(k));
  }
}
