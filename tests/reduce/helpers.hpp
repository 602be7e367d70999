// Shared helpers of the lib/reduce tests: reference matrices and random symplectic transforms.
#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <random>
#include <string>

#include "core/error.hpp"
#include "json/json.hpp"
#include "reduce/compare.hpp"
#include "reduce/symplectic.hpp"
#include "solve/scalar.hpp"

namespace pm::test {

inline std::string reference_json_path() {
  return std::string(PM_SHARED_DIR) + "/reference/riemann_matrices.json";
}
inline bool have_reference() { return std::filesystem::exists(reference_json_path()); }

/// The reference curves (name → (genus, matrix text)), read with our JSON parser.
inline std::map<std::string, PeriodMatrixText> reference_matrices() {
  std::map<std::string, PeriodMatrixText> out;
  for (const ReferenceCurve& c : read_reference_curves(reference_json_path())) out[c.name] = c.riemann_matrix;
  return out;
}

/// Exact formulas that need no shared data: the Bolza matrix of the README,
/// (1/2)[[−1 + i√2, 1], [1, −1 + i√2]], and τ = i, e^{2πi/3}.
template <class T>
ComplexMatrix<T> bolza_readme() {
  ComplexMatrix<T> m;
  m.re.resize(2, 2);
  m.im.resize(2, 2);
  T h = T(1) / 2, s = sqrt_s(T(2)) / 2;
  m.re << -h, h, h, -h;
  m.im << s, 0, 0, s;
  return m;
}
template <class T>
ComplexMatrix<T> scalar_tau(const T& re, const T& im) {
  ComplexMatrix<T> m;
  m.re = RealMatrix<T>::Constant(1, 1, re);
  m.im = RealMatrix<T>::Constant(1, 1, im);
  return m;
}

/// A deterministic pseudo-random element of Sp(2g, Z): a product of `length` elementary
/// generators (shifts Ω ↦ Ω ± E, basis changes U = I ± E_ij, quasi-inversions of a coordinate).
/// Only std::mt19937's raw output is used (portable).
inline IntMatrix random_symplectic(int g, int length, std::uint32_t seed) {
  std::mt19937 rng(seed);
  IntMatrix M = IntMatrix::Identity(2 * g, 2 * g);
  for (int s = 0; s < length; ++s) {
    int kind = static_cast<int>(rng() % 3);
    int i = static_cast<int>(rng() % g), j = static_cast<int>(rng() % g);
    int sign = (rng() % 2) ? 1 : -1;
    IntMatrix step;
    if (kind == 0) {
      IntMatrix S = IntMatrix::Zero(g, g);
      S(i, j) += sign;
      if (i != j) S(j, i) += sign;
      step = shift_transform(S);
    } else if (kind == 1 && g > 1) {
      if (i == j) j = (i + 1) % g;
      IntMatrix U = IntMatrix::Identity(g, g);
      U(i, j) = sign;
      step = basis_change_transform(U);
    } else {
      // Quasi-inversion of coordinate i: conjugate the first-coordinate one by a swap.
      IntMatrix P = IntMatrix::Identity(g, g);
      if (i != 0) {
        P(0, 0) = P(i, i) = 0;
        P(0, i) = P(i, 0) = 1;
      }
      IntMatrix W = basis_change_transform(P);
      step = multiply_exact(symplectic_inverse(W), multiply_exact(quasi_inversion_transform(g), W));
    }
    M = multiply_exact(step, M);
  }
  return M;
}

/// A generic Riemann matrix (no symmetry expected): X random in [−1, 1], Y = AAᵀ + I/2.
template <class T>
ComplexMatrix<T> random_riemann_matrix(int g, std::uint32_t seed) {
  std::mt19937 rng(seed);
  auto uniform = [&]() { return T(static_cast<long long>(rng() % 2000001) - 1000000) / T(1000000); };
  ComplexMatrix<T> m;
  m.re.resize(g, g);
  m.im.resize(g, g);
  RealMatrix<T> A(g, g);
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j) A(i, j) = uniform();
  for (int i = 0; i < g; ++i)
    for (int j = 0; j <= i; ++j) m.re(i, j) = m.re(j, i) = uniform();
  m.im = A * A.transpose() + RealMatrix<T>::Identity(g, g) / T(2);
  return m;
}

template <class T>
T max_abs_difference(const ComplexMatrix<T>& a, const ComplexMatrix<T>& b) {
  T m = 0;
  for (int i = 0; i < a.rows(); ++i)
    for (int j = 0; j < a.rows(); ++j) {
      m = std::max(m, abs_s(a.re(i, j) - b.re(i, j)));
      m = std::max(m, abs_s(a.im(i, j) - b.im(i, j)));
    }
  return m;
}

}  // namespace pm::test
