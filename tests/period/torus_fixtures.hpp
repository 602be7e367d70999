// Test fixtures shared by tests/forms and tests/period: periodic grids on flat tori C/(Z + τZ)
// and embedded tori of revolution, with the integer cochains Kronecker dual to
// a = the loop in grid direction i (lattice vector 1), b = the loop in direction j (vector τ),
// a·b = +1. Faces are counter-clockwise in (i, j), which is positively oriented.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "core/complex.hpp"
#include "forms/geometry.hpp"
#include "solve/scalar.hpp"

namespace pm::test {

template <class T>
struct TorusMesh {
  Complex complex;
  std::vector<T> sq_lengths;
  std::vector<std::vector<std::int64_t>> cochains;  ///< {h_a, h_b}
  std::vector<T> du, dv;  ///< [E] the exact cochains of the lattice coordinates (flat torus)
};

enum class Diagonals { main, anti, random };

// Faces of an n×m periodic grid, vertex (i, j) -> i + n j.
inline std::vector<std::array<int, 3>> grid_faces(int n, int m, Diagonals diag, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::array<int, 3>> faces;
  auto vid = [&](int i, int j) { return (i % n) + n * (j % m); };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      int v00 = vid(i, j), v10 = vid(i + 1, j), v11 = vid(i + 1, j + 1), v01 = vid(i, j + 1);
      bool main = diag == Diagonals::main || (diag == Diagonals::random && rng() % 2);
      if (main) {
        faces.push_back({v00, v10, v11});
        faces.push_back({v00, v11, v01});
      } else {
        faces.push_back({v00, v10, v01});
        faces.push_back({v10, v11, v01});
      }
    }
  return faces;
}

// Grid step (di, dj) and wraps of edge e (n, m >= 3).
inline void edge_steps(const Complex& c, int n, int m, int e, int& wi, int& wj) {
  int u = c.edge_tail(e), v = c.edge_head(e);
  int iu = u % n, ju = u / n, iv = v % n, jv = v / n;
  int di = ((iv - iu + n + 1) % n) - 1, dj = ((jv - ju + m + 1) % m) - 1;
  wi = (iu + di - iv) / n;
  wj = (ju + dj - jv) / m;
}

/// Flat torus C/(Z + τZ), vertex (i, j) at ((i + δ)/n) + ((j + ε)/m) τ with δ, ε uniform in
/// [−jitter, jitter] (fixed seed); squared lengths from lattice vectors, computed in T.
template <class T>
TorusMesh<T> flat_torus(int n, int m, const T& tau_re, const T& tau_im, double jitter,
                        Diagonals diag, unsigned seed) {
  TorusMesh<T> t;
  t.complex = build_complex(n * m, grid_faces(n, m, diag, seed));
  std::mt19937 rng(seed + 1);
  std::vector<T> s(n * m), q(n * m);
  for (int v = 0; v < n * m; ++v) {
    double d = jitter * (2.0 * (rng() / 4294967296.0) - 1.0);
    double f = jitter * (2.0 * (rng() / 4294967296.0) - 1.0);
    s[v] = (T(v % n) + from_double<T>(d)) / T(n);
    q[v] = (T(v / n) + from_double<T>(f)) / T(m);
  }
  const int E = t.complex.num_edges();
  t.cochains.assign(2, std::vector<std::int64_t>(E));
  t.sq_lengths.resize(E);
  t.du.resize(E);
  t.dv.resize(E);
  for (int e = 0; e < E; ++e) {
    int wi, wj;
    edge_steps(t.complex, n, m, e, wi, wj);
    t.cochains[0][e] = wi;
    t.cochains[1][e] = wj;
    int u = t.complex.edge_tail(e), v = t.complex.edge_head(e);
    T ds = s[v] - s[u] + T(wi), dt = q[v] - q[u] + T(wj);
    t.du[e] = ds;
    t.dv[e] = dt;
    T re = ds + dt * tau_re, im = dt * tau_im;
    t.sq_lengths[e] = re * re + im * im;
  }
  return t;
}

/// Torus of revolution ((R + r cos v) cos u, (R + r cos v) sin u, r sin v), u = 2πi/n,
/// v = 2πj/m + phase (positions as doubles, as a mesh file would hold them); lengths at T.
/// Exact conformal modulus: τ = i r / sqrt(R² − r²) for a = u-loop, b = v-loop.
template <class T>
TorusMesh<T> torus_of_revolution(int n, int m, double R, double r, Diagonals diag = Diagonals::main,
                                 double jitter = 0, unsigned seed = 1) {
  TorusMesh<T> t;
  Surface surf;
  surf.complex = build_complex(n * m, grid_faces(n, m, diag, seed));
  std::mt19937 rng(seed + 7);
  const double pi = std::acos(-1.0);
  for (int v = 0; v < n * m; ++v) {
    double du = jitter * (2.0 * (rng() / 4294967296.0) - 1.0);
    double dv = jitter * (2.0 * (rng() / 4294967296.0) - 1.0);
    double uu = 2 * pi * ((v % n) + du) / n, vv = 2 * pi * ((v / n) + dv) / m;
    surf.positions.push_back(
        {(R + r * std::cos(vv)) * std::cos(uu), (R + r * std::cos(vv)) * std::sin(uu), r * std::sin(vv)});
  }
  t.sq_lengths = squared_lengths<T>(surf);
  t.complex = surf.complex;
  const int E = t.complex.num_edges();
  t.cochains.assign(2, std::vector<std::int64_t>(E));
  for (int e = 0; e < E; ++e) {
    int wi, wj;
    edge_steps(t.complex, n, m, e, wi, wj);
    t.cochains[0][e] = wi;
    t.cochains[1][e] = wj;
  }
  return t;
}

}  // namespace pm::test
