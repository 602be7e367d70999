// Mixed-precision refinement and CG over T (lib/solve/refine_solver.hpp, cg_solver.hpp).
// Claims checked: proofs/precision.md §1–§3.
#include <doctest/doctest.h>

#include <Eigen/Sparse>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <random>
#include <string>

#include "core/error.hpp"
#include "solve/cg_solver.hpp"
#include "solve/double_factor.hpp"
#include "solve/nested_dissection.hpp"
#include "solve/cholmod_solver.hpp"
#include "solve/refine_solver.hpp"
#include "solve/threads.hpp"

using namespace pm;

namespace {

template <class T>
using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;
template <class T>
using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

/// A connected graph: a Hamiltonian path plus random chords, weights p/q (not doubles exactly).
template <class T>
WeightedLaplacian<T> random_graph(int n, int chords, std::uint32_t seed) {
  std::mt19937 rng(seed);
  WeightedLaplacian<T> L;
  L.num_vertices = n;
  L.pinned = n / 3;
  auto weight = [&] { return T(1 + rng() % 97) / T(3 + rng() % 89); };
  for (int v = 0; v + 1 < n; ++v) {
    L.edges.push_back({v, v + 1});
    L.weights.push_back(weight());
  }
  for (int k = 0; k < chords; ++k) {
    int u = static_cast<int>(rng() % n), v = static_cast<int>(rng() % n);
    if (u == v) continue;
    L.edges.push_back({u, v});
    L.weights.push_back(weight());
  }
  return L;
}

/// Cotan weights of an nu x nv periodic grid on a torus of revolution with a bump, positions in T.
/// Half-cotangent weights w_e = (cot α + cot β)/2 from the two faces at e.
template <class T>
WeightedLaplacian<T> bumpy_torus(int nu, int nv) {
  const T pi = boost::math::constants::pi<T>();
  std::vector<std::array<T, 3>> p(nu * nv);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      T th = 2 * pi * T(i) / T(nu), ph = 2 * pi * T(j) / T(nv);
      T r = T(1) + T(1) / T(5) * cos(3 * th) * sin(2 * ph);  // the bump
      T R = T(3);
      p[i * nv + j] = {(R + r * cos(ph)) * cos(th), (R + r * cos(ph)) * sin(th), r * sin(ph)};
    }
  auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  std::map<std::pair<int, int>, T> w;
  auto add_face = [&](int a, int b, int c) {
    int tri[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) {
      int o = tri[k], u = tri[(k + 1) % 3], v = tri[(k + 2) % 3];
      T e1[3], e2[3];
      for (int d = 0; d < 3; ++d) {
        e1[d] = p[u][d] - p[o][d];
        e2[d] = p[v][d] - p[o][d];
      }
      T dot = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2];
      T cx = e1[1] * e2[2] - e1[2] * e2[1], cy = e1[2] * e2[0] - e1[0] * e2[2],
        cz = e1[0] * e2[1] - e1[1] * e2[0];
      T cr = sqrt_s(T(cx * cx + cy * cy + cz * cz));
      w[{std::min(u, v), std::max(u, v)}] += dot / cr / 2;
    }
  };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      add_face(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      add_face(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  WeightedLaplacian<T> L;
  L.num_vertices = nu * nv;
  L.pinned = 0;
  for (auto& [e, we] : w) {
    L.edges.push_back({e.first, e.second});
    L.weights.push_back(we);
  }
  return L;
}

/// Right-hand sides: random with entries summing to zero (any b works once pinned).
template <class T>
Mat<T> random_rhs(int n, int cols, std::uint32_t seed) {
  std::mt19937 rng(seed);
  Mat<T> b(n, cols);
  for (int c = 0; c < cols; ++c)
    for (int i = 0; i < n; ++i) b(i, c) = T(static_cast<int>(rng() % 2001) - 1000) / T(999);
  return b;
}

/// Independent reference: Eigen SimplicialLDLT over T on the assembled reduced matrix.
template <class T>
struct DirectSolve {
  int n, p;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<T>> ldlt;
  int red(int v) const { return v < p ? v : v - 1; }
  explicit DirectSolve(const WeightedLaplacian<T>& L) : n(L.num_vertices), p(L.pinned) {
    std::vector<Eigen::Triplet<T>> t;
    for (std::size_t e = 0; e < L.edges.size(); ++e) {
      auto [u, v] = L.edges[e];
      const T& w = L.weights[e];
      if (u != p) t.emplace_back(red(u), red(u), w);
      if (v != p) t.emplace_back(red(v), red(v), w);
      if (u != p && v != p) {
        t.emplace_back(red(u), red(v), -w);
        t.emplace_back(red(v), red(u), -w);
      }
    }
    Eigen::SparseMatrix<T> A(n - 1, n - 1);
    A.setFromTriplets(t.begin(), t.end());
    ldlt.compute(A);
    REQUIRE(ldlt.info() == Eigen::Success);
  }
  Mat<T> solve(const Mat<T>& b) const {
    Mat<T> br(n - 1, b.cols());
    for (int v = 0; v < n; ++v)
      if (v != p) br.row(red(v)) = b.row(v);
    Mat<T> xr = ldlt.solve(br);
    Mat<T> x = Mat<T>::Zero(n, b.cols());
    for (int v = 0; v < n; ++v)
      if (v != p) x.row(v) = xr.row(red(v));
    return x;
  }
};

template <class T>
Mat<T> direct_solve(const WeightedLaplacian<T>& L, const Mat<T>& b) {
  return DirectSolve<T>(L).solve(b);
}

/// 2-norm condition number of the pinned Laplacian: power iteration for λmax (in double) and
/// inverse power iteration for λmin with the direct factor over T. An estimate (a few percent).
template <class T>
double condition_estimate(const WeightedLaplacian<T>& L) {
  WeightedLaplacian<double> Ld;
  Ld.num_vertices = L.num_vertices;
  Ld.pinned = L.pinned;
  Ld.edges = L.edges;
  for (auto& w : L.weights) Ld.weights.push_back(to_double(w));
  LaplacianOperator<double> op(Ld);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(op.num_vertices()), y;
  x(op.pinned()) = 0;
  double lmax = 0;
  for (int it = 0; it < 300; ++it) {
    op.apply(x, y);
    lmax = y.norm() / x.norm();
    x = y / y.norm();
  }
  DirectSolve<T> direct(L);
  Mat<T> z = Mat<T>::Ones(L.num_vertices, 1), w;
  z(L.pinned, 0) = 0;
  double lmin_inv = 0;
  for (int it = 0; it < 60; ++it) {
    w = direct.solve(z);
    T nz = sqrt_s(T(z.squaredNorm())), nw = sqrt_s(T(w.squaredNorm()));
    lmin_inv = to_double(T(nw / nz));
    z = w / nw;
  }
  return lmax * lmin_inv;
}

template <class T>
T max_abs(const Mat<T>& m) {
  T a = 0;
  for (Eigen::Index i = 0; i < m.size(); ++i) a = std::max(a, abs_s(m.data()[i]));
  return a;
}

/// The refinement solution agrees with the direct solve over T to O(κ u_T) (proofs/precision.md
/// §1: both have forward error <= c κ u_T; c = 1000 covers the γ_n-type constants at these n).
template <class T>
void check_refinement_against_direct(const WeightedLaplacian<T>& L, const Mat<T>& b) {
  RefinementSolver<T> solver;
  solver.factor(L);
  Mat<T> x = solver.solve(b);
  SolveReport rep = solver.report();
  CHECK(rep.converged);
  CHECK(rep.note.empty());
  CHECK(rep.method.rfind("refine(", 0) == 0);
  // The backward error test of §2 holds, recomputed here independently of the solver.
  LaplacianOperator<T> op(L);
  ConvergenceTest<T> test(op, 0);
  for (Eigen::Index c = 0; c < b.cols(); ++c) {
    Vec<T> bc = b.col(c), xc = x.col(c), r;
    bc(L.pinned) = 0;
    op.residual(bc, xc, r);
    CHECK(test.converged(norm_inf(r), norm_inf(bc), norm_inf(xc)));
    CHECK(to_double(T(norm_inf(r) / norm_inf(bc))) <= rep.relative_residual * (1 + 1e-9));
    CHECK(x(L.pinned, c) == 0);
  }
  Mat<T> xd = direct_solve(L, b);
  double kappa = condition_estimate(L);
  T err = max_abs<T>(x - xd) / max_abs<T>(xd);
  MESSAGE(std::string(ScalarTraits<T>::name()) << " " << ScalarTraits<T>::bits() << " bits, n = " << L.num_vertices
          << ": " << rep.method << ", " << rep.iterations << " steps, rel. residual "
          << rep.relative_residual << ", |x - x_direct|/|x| = " << to_double(err)
          << ", kappa ~ " << kappa);
  CHECK(to_double(err) <= 1000 * kappa * to_double(unit_roundoff<T>()));
  // Refinement must beat plain double by far (the double solution alone has error ~ κ u_double).
  CHECK(to_double(err) < 1e-3 * kappa * 1.1e-16);
}

struct MpfrPrecision {
  int saved;
  explicit MpfrPrecision(int bits) : saved(mpfr_precision_bits()) { set_mpfr_precision_bits(bits); }
  ~MpfrPrecision() { set_mpfr_precision_bits(saved); }
};

}  // namespace

TEST_CASE("refinement: random graph Laplacian, float128 and 256-bit MPFR") {
  {
    auto L = random_graph<Float128>(400, 600, 7);
    check_refinement_against_direct(L, random_rhs<Float128>(400, 2, 11));
  }
  {
    MpfrPrecision prec(256);
    auto L = random_graph<Mpfr>(400, 600, 7);
    auto b = random_rhs<Mpfr>(400, 2, 11);
    check_refinement_against_direct(L, b);
    RefinementSolver<Mpfr> s;
    s.factor(L);
    s.solve(b);
    CHECK(s.report().relative_residual <= 1e-70);
  }
}

TEST_CASE("double-double residual: s = r - L d to about 2^-100 of |r| + |L||d| (proofs/precision.md §1b)") {
  // Inputs r, d given as double-double pairs; the exact residual of the double-double weights is
  // computed at 512 bits from the same pairs and compared with s_hi + s_lo.
  MpfrPrecision prec(256);
  auto L = bumpy_torus<Mpfr>(24, 16);
  LaplacianOperator<Mpfr> op(L);
  const int n = L.num_vertices;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uni(-1, 1);
  std::vector<double> rh(n), rl(n), dh(n), dl(n), sh(n), sl(n);
  for (int i = 0; i < n; ++i) {
    rh[i] = uni(rng);
    rl[i] = std::ldexp(uni(rng), -54) * std::fabs(rh[i]);
    dh[i] = i == L.pinned ? 0 : uni(rng) * 1e3;
    dl[i] = i == L.pinned ? 0 : std::ldexp(uni(rng), -54) * std::fabs(dh[i]);
  }
  const double norm = op.residual_double_double(rh.data(), rl.data(), dh.data(), dl.data(), sh.data(), sl.data());
  // Reference at 512 bits: r - L d with the weights as stored (256 bits), minus nothing else.
  set_mpfr_precision_bits(512);
  std::vector<Mpfr> ref(n);
  for (int i = 0; i < n; ++i) ref[i] = Mpfr(rh[i]) + Mpfr(rl[i]);
  std::vector<Mpfr> scale(n, Mpfr(0));
  double max_scale = 0, max_err = 0, max_s = 0;
  for (std::size_t e = 0; e < L.edges.size(); ++e) {
    auto [u, v] = L.edges[e];
    Mpfr w(L.weights[e]);
    Mpfr flux = w * ((Mpfr(dh[v]) + Mpfr(dl[v])) - (Mpfr(dh[u]) + Mpfr(dl[u])));
    ref[u] += flux;
    ref[v] -= flux;
    scale[u] += abs(flux);
    scale[v] += abs(flux);
  }
  for (int i = 0; i < n; ++i) {
    if (i == L.pinned) {
      CHECK(sh[i] == 0);
      CHECK(sl[i] == 0);
      continue;
    }
    max_scale = std::max(max_scale, to_double(Mpfr(scale[i] + abs(ref[i]))));
    max_err = std::max(max_err, std::fabs(to_double(Mpfr(ref[i] - (Mpfr(sh[i]) + Mpfr(sl[i]))))));
    max_s = std::max(max_s, std::fabs(sh[i]));
  }
  set_mpfr_precision_bits(256);
  MESSAGE("double-double residual error " << max_err << " against terms of size " << max_scale);
  CHECK(norm == max_s);
  CHECK(max_err <= std::ldexp(max_scale, -100));
  CHECK(max_err > 0);  // the weights' double-double rounding is visible: this is not the T residual
}

TEST_CASE("refinement at 256 bits: the double-double correction solve needs at most 3 steps where plain refinement needs 6") {
  // Plain refinement gains about -log2(κ u_double) ≈ 40 bits per step, so 256 bits need >= 6
  // steps (proofs/precision.md §1); with the correction solved in double-double each step gains
  // about 100 bits (§1b).
  MpfrPrecision prec(256);
  auto L = bumpy_torus<Mpfr>(30, 20);
  auto b = random_rhs<Mpfr>(600, 3, 9);
  RefinementSolver<Mpfr> s;
  s.factor(L);
  Mat<Mpfr> x = s.solve(b);
  for (int c = 0; c < 3; ++c) CHECK(s.refinement_steps()[c] <= 3);
  CHECK(s.report().relative_residual <= 1e-70);
  Mat<Mpfr> xd = direct_solve(L, b);
  CHECK(to_double(Mpfr(max_abs<Mpfr>(x - xd) / max_abs<Mpfr>(xd))) <= 1000 * condition_estimate(L) * 1e-77);
}

TEST_CASE("refinement: bumpy torus cotan Laplacian, float128 and 256-bit MPFR") {
  {
    auto L = bumpy_torus<Float128>(30, 20);
    check_refinement_against_direct(L, random_rhs<Float128>(600, 2, 5));
  }
  {
    MpfrPrecision prec(256);
    auto L = bumpy_torus<Mpfr>(30, 20);
    auto b = random_rhs<Mpfr>(600, 2, 5);
    check_refinement_against_direct(L, b);
    RefinementSolver<Mpfr> s;
    s.factor(L);
    s.solve(b);
    CHECK(s.report().relative_residual <= 1e-70);
  }
}

TEST_CASE("refinement: double and long double reach their own rounding level") {
  auto Ld = random_graph<double>(300, 400, 3);
  check_refinement_against_direct(Ld, random_rhs<double>(300, 1, 4));
  auto Ll = random_graph<long double>(300, 400, 3);
  RefinementSolver<long double> s;
  s.factor(Ll);
  Mat<long double> b = random_rhs<long double>(300, 1, 4);
  Mat<long double> x = s.solve(b), xd = direct_solve(Ll, b);
  CHECK(s.report().converged);
  CHECK(to_double(max_abs<long double>(x - xd) / max_abs<long double>(xd)) <=
        1000 * condition_estimate(Ll) * to_double(unit_roundoff<long double>()));
}

TEST_CASE("refinement: an explicit tolerance is honoured, a zero right-hand side gives zero") {
  MpfrPrecision prec(192);
  auto L = random_graph<Mpfr>(200, 300, 9);
  SolverOptions o;
  o.tolerance = 1e-40;
  RefinementSolver<Mpfr> s(o);
  s.factor(L);
  Mat<Mpfr> b = random_rhs<Mpfr>(200, 1, 2);
  b.conservativeResize(200, 2);
  for (int i = 0; i < 200; ++i) b(i, 1) = 0;
  Mat<Mpfr> x = s.solve(b);
  CHECK(s.report().relative_residual <= 1e-40);
  CHECK(s.refinement_steps()[0] >= 2);  // 1e-40 is beyond one double-double correction (≈ 2^-106, §1b)
  CHECK(s.refinement_steps()[1] == 0);
  CHECK(max_abs<Mpfr>(x.col(1)) == 0);
}

/// A cycle whose one negative edge nearly cancels the series conductance of the others, so that
/// L_pinned has λmin ∝ δ: rounding the weights to double moves λmin by O(n u_double / δ)
/// relative to itself, so refinement contracts slowly (δ = 1e-13: a step fails to halve the
/// residual) or the double matrix is even indefinite (δ = 1e-15) (proofs/precision.md §3).
template <class T>
WeightedLaplacian<T> nearly_singular_cycle(int n, const T& delta) {
  WeightedLaplacian<T> L;
  L.num_vertices = n;
  L.pinned = 0;
  T series_resistance = 0;
  for (int v = 1; v < n; ++v) {
    T w = T(1 + v % 5) / T(3);
    L.edges.push_back({v - 1, v});
    L.weights.push_back(w);
    series_resistance += 1 / w;
  }
  // The edge (n-1, 0) in parallel with the path 0..n-1: total conductance δ / R.
  L.edges.push_back({n - 1, 0});
  L.weights.push_back(-(1 - delta) / series_resistance);
  return L;
}

TEST_CASE("refinement: stagnation on an ill-conditioned system falls back to CG over T") {
  MpfrPrecision prec(256);
  auto L = nearly_singular_cycle<Mpfr>(40, Mpfr("1e-13"));
  double kappa_u = condition_estimate(L) * 1.1e-16;
  MESSAGE("nearly singular cycle: kappa * u_double ~ " << kappa_u);
  Mat<Mpfr> b = random_rhs<Mpfr>(40, 1, 8);
  RefinementSolver<Mpfr> s;
  s.factor(L);
  Mat<Mpfr> x = s.solve(b);
  SolveReport rep = s.report();
  MESSAGE(rep.method << ": " << rep.note << "; rel. residual " << rep.relative_residual);
  CHECK(rep.converged);
  CHECK(s.fallback_cg_iterations()[0] > 0);
  CHECK(kappa_u > 0.01);  // the premise: far from the κ u_double << 1 regime
  CHECK(rep.note.find("CG") != std::string::npos);
  LaplacianOperator<Mpfr> op(L);
  ConvergenceTest<Mpfr> test(op, 0);
  Vec<Mpfr> bc = b.col(0), xc = x.col(0), r;
  bc(0) = 0;
  op.residual(bc, xc, r);
  CHECK(test.converged(norm_inf(r), norm_inf(bc), norm_inf(xc)));
  Mat<Mpfr> xd = direct_solve(L, b);
  CHECK(to_double(Mpfr(max_abs<Mpfr>(x - xd) / max_abs<Mpfr>(xd))) <=
        1000 * condition_estimate(L) * to_double(unit_roundoff<Mpfr>()));
}

TEST_CASE("CgSolver: double-factor and Jacobi preconditioning agree with the direct solve") {
  auto L = bumpy_torus<Float128>(12, 10);
  Mat<Float128> b = random_rhs<Float128>(120, 2, 1);
  Mat<Float128> xd = direct_solve(L, b);
  double bound = 1000 * condition_estimate(L) * to_double(unit_roundoff<Float128>());
  for (auto pre : {CgPreconditioner::double_factor, CgPreconditioner::jacobi}) {
    SolverOptions o;
    o.max_iterations = 2000;
    CgSolver<Float128> s(o, pre);
    s.factor(L);
    Mat<Float128> x = s.solve(b);
    MESSAGE(s.report().method << ": " << s.report().iterations << " iterations");
    CHECK(s.report().converged);
    CHECK(to_double(max_abs<Float128>(x - xd) / max_abs<Float128>(xd)) <= bound);
  }
}

TEST_CASE("CompactMpfrArray: values round-trip, and the pool is smaller than Boost's numbers") {
  MpfrPrecision prec(256);
  CompactMpfrArray a(1000, mpfr_precision_bits());
  for (int i = 0; i < 1000; ++i) a.set(i, Mpfr(1) / Mpfr(i + 1) - Mpfr(i));
  for (int i = 0; i < 1000; ++i) CHECK(a.get(i) == Mpfr(Mpfr(1) / Mpfr(i + 1) - Mpfr(i)));
  CompactMpfrArray b = std::move(a);  // headers keep pointing into the moved pool
  CHECK(b.get(6) == Mpfr(Mpfr(1) / Mpfr(7) - Mpfr(6)));
  // 257 bits -> 5 limbs of 8 bytes, plus a 32-byte header.
  CHECK(b.bytes() == 1000 * (sizeof(__mpfr_struct) + mpfr_custom_get_size(mpfr_precision_bits())));
  MESSAGE("CompactMpfrArray at " << mpfr_precision_bits() << " bits: " << b.bytes() / 1000 << " bytes per number");
}

TEST_CASE("CgSolver: the iteration cap is reported as numerical_failure") {
  auto L = bumpy_torus<double>(20, 20);
  SolverOptions o;
  o.max_iterations = 2;
  CgSolver<double> s(o, CgPreconditioner::jacobi);
  s.factor(L);
  try {
    s.solve(random_rhs<double>(400, 1, 1));
    FAIL("expected numerical_failure");
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::numerical_failure);
    CHECK(e.element() == "right-hand side 0");
  }
}

namespace {
long peak_rss_kib() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}
}  // namespace

TEST_CASE("bench: 1M-face flat torus grid at 256 bits (set PM_BENCH_REFINE=1)" *
          doctest::skip(std::getenv("PM_BENCH_REFINE") == nullptr)) {
  MpfrPrecision prec(256);
  // 1000 x 500 periodic grid, 1M faces; a flat torus with a skewed lattice so weights vary.
  const int nu = 1000, nv = 500;
  WeightedLaplacian<Mpfr> L;
  L.num_vertices = nu * nv;
  auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  // Lattice steps a = (1, 0), b = (-1/3, 1) (acute triangles, positive weights); cell (i, j) has triangles T1 = (0, a, a+b) and
  // T2 = (0, a+b, b). Edge a lies in T1 (opposite a+b) and in T2 of the cell below (opposite its
  // 0); edge b in T2 (opposite a+b) and in T1 of the cell to the left (opposite its 0); the
  // diagonal in T1 (opposite a) and T2 (opposite b).
  using P2 = std::array<Mpfr, 2>;
  auto cot_at = [](const P2& p, const P2& q, const P2& r) {
    Mpfr ux = q[0] - p[0], uy = q[1] - p[1], vx = r[0] - p[0], vy = r[1] - p[1];
    return Mpfr((ux * vx + uy * vy) / abs_s(Mpfr(ux * vy - uy * vx)));
  };
  const P2 o{Mpfr(0), Mpfr(0)}, a{Mpfr(1), Mpfr(0)}, bb{Mpfr(-1) / 3, Mpfr(1)};  // all angles acute
  const P2 ab{a[0] + bb[0], a[1] + bb[1]};
  const Mpfr w_a = (cot_at(ab, o, a) + cot_at(o, ab, bb)) / 2;
  const Mpfr w_b = (cot_at(ab, o, bb) + cot_at(o, a, ab)) / 2;
  const Mpfr w_d = (cot_at(a, o, ab) + cot_at(bb, o, ab)) / 2;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      L.edges.push_back({id(i, j), id(i + 1, j)});
      L.weights.push_back(w_a);
      L.edges.push_back({id(i, j), id(i, j + 1)});
      L.weights.push_back(w_b);
      L.edges.push_back({id(i, j), id(i + 1, j + 1)});
      L.weights.push_back(w_d);
    }
  // Weights carry a tiny per-edge perturbation so no two weights share a double rounding.
  for (std::size_t e = 0; e < L.weights.size(); ++e) L.weights[e] *= 1 + Mpfr(static_cast<int>(e % 1000)) / Mpfr("1e7");
  Mat<Mpfr> b = random_rhs<Mpfr>(L.num_vertices, 2, 3);
  long rss0 = peak_rss_kib();
  auto t0 = std::chrono::steady_clock::now();
  RefinementSolver<Mpfr> s(SolverOptions{});
  s.factor(L);
  Mat<Mpfr> x = s.solve(b);
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  SolveReport rep = s.report();
  MESSAGE("1M faces, 256 bits: " << rep.method << ", factor " << rep.factor_seconds << " s, solve "
          << rep.solve_seconds << " s (2 rhs), total " << secs << " s, steps " << rep.iterations
          << ", rel. residual " << rep.relative_residual << ", peak RSS " << peak_rss_kib() / 1024
          << " MiB (before solver: " << rss0 / 1024 << " MiB)");
  CHECK(rep.converged);
}

TEST_CASE("refinement: a double matrix that is not positive definite goes to Jacobi CG over T") {
  MpfrPrecision prec(256);
  auto L = nearly_singular_cycle<Mpfr>(40, Mpfr("1e-15"));
  // Premise: the weights rounded to double give an indefinite (or singular) matrix.
  LaplacianOperator<Mpfr> op(L);
  DoubleLaplacianFactor f;
  REQUIRE_FALSE(f.factor(op.num_vertices(), op.edges(), op.weights_double(), op.pinned(), 1 << 30));
  Mat<Mpfr> b = random_rhs<Mpfr>(40, 1, 8);
  SolverOptions o;
  o.max_iterations = 400;
  RefinementSolver<Mpfr> s(o);
  s.factor(L);
  Mat<Mpfr> x = s.solve(b);
  SolveReport rep = s.report();
  CHECK(rep.converged);
  CHECK(rep.method == "cg(mpfr, jacobi)");
  CHECK(rep.note.find("not numerically positive definite") != std::string::npos);
  Mat<Mpfr> xd = direct_solve(L, b);
  CHECK(to_double(Mpfr(max_abs<Mpfr>(x - xd) / max_abs<Mpfr>(xd))) <=
        1000 * condition_estimate(L) * to_double(unit_roundoff<Mpfr>()));
}

TEST_CASE("threads: refinement bits do not depend on the thread count, BLAS pinned when deterministic") {
  MpfrPrecision prec(256);
  auto L = bumpy_torus<Mpfr>(40, 24);
  Mat<Mpfr> b = random_rhs<Mpfr>(L.num_vertices, 4, 11);
  auto run = [&](int threads, bool deterministic) {
    SolverOptions o;
    o.cholmod_threshold = cholmod_available() ? 0 : 1 << 30;  // CHOLMOD (and its BLAS) when built
    o.threads = threads;
    o.deterministic = deterministic;
    RefinementSolver<Mpfr> s(o);
    s.factor(L);
    return s.solve(b);
  };
  // --deterministic: BLAS on one thread, so every bit is the same whatever --threads says.
  Mat<Mpfr> d1 = run(1, true), d2 = run(2, true), d3 = run(3, true);
  bool same = true;
  for (Eigen::Index i = 0; i < d1.rows(); ++i)
    for (Eigen::Index c = 0; c < d1.cols(); ++c)
      same = same && mpfr_equal_p(d1(i, c).backend().data(), d2(i, c).backend().data()) &&
             mpfr_equal_p(d1(i, c).backend().data(), d3(i, c).backend().data());
  CHECK(same);
  // Without it the BLAS may round differently with its thread count; the solutions still agree
  // to the refinement's accuracy (κ u_T, proofs/precision.md §2).
  Mat<Mpfr> f1 = run(1, false), f2 = run(2, false);
  const double rel = to_double(Mpfr(max_abs<Mpfr>(Mat<Mpfr>(f1 - f2)) / max_abs<Mpfr>(f1)));
  MESSAGE("threads 1 vs 2 (BLAS free): max |x1 - x2| / max |x| = " << rel);
  CHECK(rel <= 1000 * condition_estimate(L) * to_double(unit_roundoff<Mpfr>()));
  // And the same thread count twice gives the same bits.
  Mat<Mpfr> f2b = run(2, false);
  bool again = true;
  for (Eigen::Index i = 0; i < f2.rows(); ++i)
    for (Eigen::Index c = 0; c < f2.cols(); ++c)
      again = again && mpfr_equal_p(f2(i, c).backend().data(), f2b(i, c).backend().data());
  CHECK(again);
}

TEST_CASE("threads: the BLAS thread control sets and restores its count (OpenBLAS only)") {
  const int before = blas_threads();
  if (before == 0) {
    MESSAGE("no OpenBLAS thread control in this process: nothing to check");
    return;
  }
  {
    BlasThreadScope one(1);
    CHECK(blas_threads() == 1);
  }
  CHECK(blas_threads() == before);
  SolverOptions o;
  o.threads = 2;
  CHECK(resolved_threads(o) == 2);
  CHECK(resolved_blas_threads(o) == 2);
  o.deterministic = true;
  CHECK(resolved_blas_threads(o) == 1);
}

TEST_CASE("threads: parallel_for runs every index once and rethrows the first error by index") {
  std::vector<int> hits(37, 0);
  parallel_for(37, 3, [&](int i) { hits[i] += 1; });
  CHECK(std::all_of(hits.begin(), hits.end(), [](int h) { return h == 1; }));
  CHECK_THROWS_WITH(parallel_for(10, 2,
                                 [](int i) {
                                   if (i == 3 || i == 6) throw Error(ErrorCode::usage, "index " + std::to_string(i));
                                 }),
                    doctest::Contains("index 3"));
}

TEST_CASE("orderings: every fill-reducing ordering of the double factor solves the same system") {
  auto L = bumpy_torus<double>(60, 36);
  Mat<double> b = random_rhs<double>(L.num_vertices, 3, 5);
  b.row(L.pinned).setZero();
  const FillOrdering orders[] = {FillOrdering::amd, FillOrdering::metis, FillOrdering::nesdis,
                                 FillOrdering::cholmod_default, FillOrdering::bfs_nd, FillOrdering::automatic};
  Mat<double> reference;
  for (FillOrdering o : orders) {
    DoubleLaplacianFactor f;
    DoubleFactorOptions fo;
    fo.cholmod_threshold = 0;  // CHOLMOD when built; SimplicialLDLT (AMD) otherwise
    fo.ordering = o;
    REQUIRE(f.factor(L.num_vertices, L.edges, L.weights, L.pinned, fo));
    Mat<double> x = b;
    f.solve(x);
    CHECK(x.row(L.pinned).isZero(0));
    // The residual of the full pinned system, whatever the ordering.
    Mat<double> r = L.apply(x) - b;
    r.row(L.pinned).setZero();
    CHECK(r.cwiseAbs().maxCoeff() <= 1e-10 * b.cwiseAbs().maxCoeff());
    if (reference.size() == 0) reference = x;
    CHECK((x - reference).cwiseAbs().maxCoeff() <= 1e-9 * reference.cwiseAbs().maxCoeff());
    MESSAGE("ordering " << f.ordering() << ": lnz " << f.factor_nonzeros() << ", flops " << f.factor_flops());
  }
}

namespace {
/// Symmetric adjacency lists (start[v] .. start[v+1) of adj) of an undirected edge list.
std::pair<std::vector<int>, std::vector<int>> adjacency_lists(int n, const std::vector<std::array<int, 2>>& edges) {
  std::vector<int> start(n + 1, 0), adj;
  for (auto [u, v] : edges) ++start[u + 1], ++start[v + 1];
  for (int i = 0; i < n; ++i) start[i + 1] += start[i];
  adj.resize(start[n]);
  std::vector<int> next(start.begin(), start.end() - 1);
  for (auto [u, v] : edges) adj[next[u]++] = v, adj[next[v]++] = u;
  return {start, adj};
}
}  // namespace

TEST_CASE("orderings: BFS nested dissection returns a permutation, components included") {
  // Two grids (30x20 and 7x5) side by side, not connected: every vertex exactly once.
  std::vector<std::array<int, 2>> edges;
  auto grid = [&](int base, int nx, int ny) {
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) {
        int v = base + i * ny + j;
        if (i + 1 < nx) edges.push_back({v, v + ny});
        if (j + 1 < ny) edges.push_back({v, v + 1});
      }
  };
  grid(0, 30, 20);
  grid(600, 7, 5);
  const int n = 635;
  const auto [start, adj] = adjacency_lists(n, edges);
  for (int leaf : {1, 8, 64}) {
    std::vector<int> order = bfs_nested_dissection(n, start, adj, leaf);
    REQUIRE(order.size() == static_cast<std::size_t>(n));
    std::vector<int> seen(n, 0);
    for (int v : order) {
      REQUIRE(v >= 0);
      REQUIRE(v < n);
      ++seen[v];
    }
    CHECK(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));
  }
}

namespace {
/// Nonzeros of the Cholesky factor (diagonal included) of a matrix with the given graph,
/// eliminated in `order`: the exact symbolic elimination (adjacency sets), for small graphs.
long long cholesky_fill(int n, const std::vector<int>& start, const std::vector<int>& adj, const std::vector<int>& order) {
  std::vector<std::vector<int>> nbr(n);
  for (int u = 0; u < n; ++u) nbr[u].assign(adj.begin() + start[u], adj.begin() + start[u + 1]);
  std::vector<char> gone(n, 0);
  long long fill = 0;
  for (int v : order) {
    std::vector<int> live;
    for (int w : nbr[v])
      if (!gone[w] && w != v) live.push_back(w);
    std::sort(live.begin(), live.end());
    live.erase(std::unique(live.begin(), live.end()), live.end());
    fill += 1 + static_cast<long long>(live.size());
    for (int a : live)  // the eliminated vertex's neighbours become a clique
      nbr[a].insert(nbr[a].end(), live.begin(), live.end());
    gone[v] = 1;
  }
  return fill;
}
}  // namespace

TEST_CASE("orderings: BFS nested dissection fills far less than the natural order on a grid, and its last vertices separate") {
  const int nx = 40, ny = 40, n = nx * ny;
  std::vector<std::array<int, 2>> edges;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const int v = i * ny + j;
      if (i + 1 < nx) edges.push_back({v, v + ny});
      if (j + 1 < ny) edges.push_back({v, v + 1});
      if (i + 1 < nx && j + 1 < ny) edges.push_back({v, v + ny + 1});  // triangulated
    }
  const auto [start, adj] = adjacency_lists(n, edges);
  std::vector<int> natural(n);
  for (int v = 0; v < n; ++v) natural[v] = v;
  const std::vector<int> nd = bfs_nested_dissection(n, start, adj);
  const long long fill_natural = cholesky_fill(n, start, adj, natural), fill_nd = cholesky_fill(n, start, adj, nd);
  MESSAGE("40x40 triangulated grid: fill natural " << fill_natural << ", BFS-ND " << fill_nd);
  // Banded natural order: ~n * ny; nested dissection O(n log n): 0.51 of it at this size (measured).
  CHECK(fill_nd * 5 < fill_natural * 3);
  // The top separator is ordered last: removing the last 2 ny vertices (a separator of a 40x40
  // grid needs about ny) disconnects the graph.
  const int k = 2 * ny;
  std::vector<char> removed(n, 0);
  for (int i = n - k; i < n; ++i) removed[nd[i]] = 1;
  std::vector<int> comp(n, -1);
  int components = 0;
  for (int s = 0; s < n; ++s) {
    if (removed[s] || comp[s] >= 0) continue;
    std::vector<int> stack{s};
    comp[s] = components;
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      for (int j = start[u]; j < start[u + 1]; ++j)
        if (!removed[adj[j]] && comp[adj[j]] < 0) comp[adj[j]] = components, stack.push_back(adj[j]);
    }
    ++components;
  }
  CHECK(components >= 2);
}
