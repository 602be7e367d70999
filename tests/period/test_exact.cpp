// The exact rational pipeline (lib/solve/exact.hpp). Claims checked: proofs/precision.md §4–§5.
#include <doctest/doctest.h>

#include <random>

#include "core/complex.hpp"
#include "core/error.hpp"
#include "forms/geometry.hpp"
#include "forms/wedge.hpp"
#include "period/exact_periods.hpp"
#include "solve/exact.hpp"
#include "solve/refine_solver.hpp"

using namespace pm;

namespace {

Rational q(long a, long b = 1) { return Rational(a) / Rational(b); }

/// The flat torus C / (Z + τZ), τ = tx + i ty, triangulated as an n x m periodic grid: vertex
/// (i, j) sits at i/n + (j/m) τ; cell (i, j) has faces (i,j),(i+1,j),(i+1,j+1) and
/// (i,j),(i+1,j+1),(i,j+1), counter-clockwise. Cochain a* counts signed crossings of the seam
/// i = 0 (dual to the cycle a: i = 0..n, j fixed), b* those of the seam j = 0. Their harmonic
/// representatives are the constant forms ds = di/n and dt = dj/m (s + t τ = z).
struct FlatTorus {
  Complex complex;
  std::vector<Rational> sq_lengths;
  std::vector<std::vector<long long>> cochains;  // a*, b*
  std::vector<std::array<int, 2>> step;           // [E] (di, dj) along the edge's orientation
};

/// As above, with vertex (i, j) at lattice coordinates (X_i, Y_j) instead of (i/n, j/m):
/// X, Y increasing in [0, 1). Expected harmonic forms: h_a(e) = Δs, h_b(e) = Δt along e.
struct FlatTorusGeneral : FlatTorus {
  std::vector<std::array<Rational, 2>> delta;  // [E] (Δs, Δt) along the edge's orientation
};

FlatTorusGeneral flat_torus_on(const std::vector<Rational>& X, const std::vector<Rational>& Y,
                               const Rational& tx, const Rational& ty) {
  const int n = static_cast<int>(X.size()), m = static_cast<int>(Y.size());
  FlatTorusGeneral t;
  auto id = [&](int i, int j) { return ((i + n) % n) * m + (j + m) % m; };
  std::vector<std::array<int, 3>> faces;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  t.complex = build_complex(n * m, faces);
  const int E = t.complex.num_edges();
  t.cochains.assign(2, std::vector<long long>(E, 0));
  for (int e = 0; e < E; ++e) {
    int a = t.complex.edge_tail(e), b = t.complex.edge_head(e);
    int ia = a / m, ja = a % m, ib = b / m, jb = b % m;
    auto wrap = [](int d, int k) { d = (d + k) % k; return d == k - 1 ? -1 : d; };
    int di = wrap(ib - ia, n), dj = wrap(jb - ja, m);
    t.step.push_back({di, dj});
    // Lattice displacement, +-1 across a seam.
    Rational ds = X[ib] - X[ia], dt = Y[jb] - Y[ja];
    if (di == 1 && ib == 0) ds += 1, t.cochains[0][e] = 1;
    if (di == -1 && ia == 0) ds -= 1, t.cochains[0][e] = -1;
    if (dj == 1 && jb == 0) dt += 1, t.cochains[1][e] = 1;
    if (dj == -1 && ja == 0) dt -= 1, t.cochains[1][e] = -1;
    t.delta.push_back({ds, dt});
    Rational x = ds + dt * tx, y = dt * ty;
    t.sq_lengths.push_back(x * x + y * y);
  }
  return t;
}

FlatTorus flat_torus(int n, int m, const Rational& tx, const Rational& ty) {
  std::vector<Rational> X(n), Y(m);
  for (int i = 0; i < n; ++i) X[i] = q(i, n);
  for (int j = 0; j < m; ++j) Y[j] = q(j, m);
  return flat_torus_on(X, Y, tx, ty);
}

void check_flat_torus(int n, int m, const Rational& tx, const Rational& ty) {
  CAPTURE(n);
  CAPTURE(m);
  CAPTURE(tx.str());
  CAPTURE(ty.str());
  FlatTorus t = flat_torus(n, m, tx, ty);
  REQUIRE(t.complex.euler_characteristic() == 0);
  ExactPeriodData p = exact_periods(t.complex, t.sq_lengths, t.cochains);
  const Complex& c = t.complex;
  // The harmonic forms are exactly the constant forms ds, dt.
  for (int e = 0; e < c.num_edges(); ++e) {
    CHECK(p.harmonic[0][e] == q(t.step[e][0], n));
    CHECK(p.harmonic[1][e] == q(t.step[e][1], m));
  }
  // Co-closed exactly: Σ_{tail = x} w h - Σ_{head = x} w h = 0 at every vertex.
  for (int k = 0; k < 2; ++k) {
    std::vector<Rational> div(c.num_vertices, Rational(0));
    for (int e = 0; e < c.num_edges(); ++e) {
      div[c.edge_tail(e)] += p.weights[e] * p.harmonic[k][e];
      div[c.edge_head(e)] -= p.weights[e] * p.harmonic[k][e];
    }
    for (auto& d : div) CHECK(d == 0);
  }
  // H = (1/ty) [[|τ|², -tx], [-tx, 1]] (the continuous Dirichlet energies), W = J exactly.
  RationalMatrix H(2, 2), J(2, 2);
  H(0, 0) = (tx * tx + ty * ty) / ty;
  H(0, 1) = H(1, 0) = -tx / ty;
  H(1, 1) = 1 / ty;
  J(0, 1) = 1;
  J(1, 0) = -1;
  CHECK(p.H == H);
  CHECK(p.W == J);
  // S = W^{-1} H; W S = H recomputed by multiplication.
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) CHECK(p.W(i, 0) * p.S(0, j) + p.W(i, 1) * p.S(1, j) == p.H(i, j));
  // Rounded to MPFR (for the general-genus evaluation) each entry is correctly rounded: it equals
  // the correctly rounded quotient of its (exactly representable) numerator and denominator.
  auto Hm = to_mpfr(p.H);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      CHECK(Hm(i, j) == Mpfr(Mpfr(numerator(p.H(i, j)).str()) / Mpfr(denominator(p.H(i, j)).str())));
  ExactGenusOneTau tau = exact_genus_one_tau(p.H);
  CHECK(tau.re == tx);
  CHECK(tau.im_squared == ty * ty);
  CHECK(tau.im_radicand == 1);
  CHECK(tau.im_coefficient == ty);
  MESSAGE(n << "x" << m << " grid: " << tau.text() << " (factor nnz " << p.factor_nonzeros
            << ", max entry " << p.max_entry_bits << " bits)");
}

}  // namespace

TEST_CASE("exact: flat tori on rational lattices give τ exactly and W = J") {
  check_flat_torus(4, 3, q(1, 2), q(1));  // τ = 1/2 + i
  check_flat_torus(3, 4, q(1, 3), q(2));  // τ = 1/3 + 2i
  check_flat_torus(5, 5, q(0), q(1));     // τ = i
  check_flat_torus(6, 4, q(-2, 5), q(3, 4));
}

TEST_CASE("exact: the genus-1 closed form prints Im τ as rational·sqrt(integer)") {
  RationalMatrix H(2, 2);
  H(0, 0) = 1;
  H(0, 1) = H(1, 0) = q(-1, 2);
  H(1, 1) = 1;  // the hexagonal torus, scaled: τ = 1/2 + i sqrt(3)/2
  ExactGenusOneTau t = exact_genus_one_tau(H);
  CHECK(t.text() == "re = 1/2, im = sqrt(3)/2");
  CHECK(t.im_squared == q(3, 4));
  // Decimal evaluation agrees with an independent MPFR evaluation of sqrt(3)/2.
  int saved = mpfr_precision_bits();
  set_mpfr_precision_bits(300);
  Mpfr im = parse_scalar<Mpfr>(t.im_decimal(60));
  Mpfr ref = sqrt_s(Mpfr(3)) / 2;
  CHECK(abs_s(Mpfr(im - ref)) < parse_scalar<Mpfr>("1e-59"));
  CHECK(parse_scalar<Mpfr>(t.re_decimal(40)) == Mpfr(1) / 2);
  set_mpfr_precision_bits(saved);

  RationalMatrix K(2, 2);
  K(0, 0) = 12;
  K(1, 1) = 1;
  CHECK(exact_genus_one_tau(K).text() == "re = 0, im = 2*sqrt(3)");
  K(0, 0) = 5;
  K(1, 1) = 7;
  CHECK(exact_genus_one_tau(K).text() == "re = 0, im = sqrt(35)/7");
  K(0, 0) = 2;
  K(1, 1) = 8;
  CHECK(exact_genus_one_tau(K).text() == "re = 0, im = 1/2");
  K(0, 1) = K(1, 0) = 4;  // det = 0
  CHECK_THROWS_AS(exact_genus_one_tau(K), Error);
}

TEST_CASE("exact: a face whose 16A² is not a rational square is named") {
  // Tetrahedron: apex 0 with squared side 5/2 to the base, equilateral base of side 1. The side
  // faces have 16A² = s(4t - s) = 9 (4A = 3), the base 16A² = 3: face 3 is the first failure.
  Complex c = build_complex(4, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
  std::vector<Rational> sq(c.num_edges());
  for (int e = 0; e < c.num_edges(); ++e)
    sq[e] = (c.edge_tail(e) == 0 || c.edge_head(e) == 0) ? q(5, 2) : q(1);
  try {
    exact_cotan_weights(c, sq);
    FAIL("expected not_rational");
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::not_rational);
    CHECK(e.element() == "face 3");
  }
  // Through a Surface, the face is named in the input file's numbering.
  Surface surf;
  surf.complex = c;
  surf.edge_sq_length_text.resize(c.num_edges());
  for (int e = 0; e < c.num_edges(); ++e) surf.edge_sq_length_text[e] = sq[e].str();
  surf.input_face = {10, 11, 12, 13};
  try {
    exact_cotan_weights(surf, false);
    FAIL("expected not_rational");
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::not_rational);
    CHECK(e.element() == "face 13");
  }
  // Violated triangle inequality: degenerate_face.
  for (auto& s : sq) s = 1;
  sq[0] = 9;
  CHECK_THROWS_AS(exact_cotan_weights(c, sq), Error);
}

TEST_CASE("exact: decimal text is parsed exactly") {
  CHECK(parse_exact_rational("0.1") == q(1, 10));
  CHECK(parse_exact_rational("1e-3") == q(1, 1000));
  CHECK(parse_exact_rational("-2.5E+2") == q(-250));
  CHECK(parse_exact_rational("1.25") == q(5, 4));
  CHECK(parse_exact_rational("-3e-2") == q(-3, 100));
  CHECK(parse_exact_rational("7/3") == q(7, 3));
  CHECK(parse_exact_rational("0.9") == q(9, 10));  // leading zero is not octal
  CHECK(parse_exact_rational("08") == q(8));
  CHECK(parse_exact_rational(".5") == q(1, 2));
  CHECK(parse_exact_rational("5.") == q(5));
  CHECK(parse_exact_rational("+1.5/-0.5") == q(-3));
  CHECK(parse_exact_rational(" 2 ") == q(2));
  CHECK(parse_exact_rational("1e20") == Rational(BigInt("100000000000000000000")));
  for (const char* bad : {"", ".", "1e", "abc", "1/0", "1.2.3", "1e+", "--1", "1e5x", "0x10"}) {
    CAPTURE(bad);
    try {
      parse_exact_rational(bad);
      FAIL("expected bad_token");
    } catch (const Error& e) {
      CHECK(e.code() == ErrorCode::bad_token);
    }
  }
}

TEST_CASE("exact: squared lengths from doubles, decimal text and intrinsic text") {
  Surface s;
  s.complex = build_complex(3, {{0, 1, 2}});
  s.positions = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}};
  s.position_text = {{"0", "0", "0"}, {"0.1", "0", "0"}, {"0", "0.1", "0"}};
  auto exact_text = exact_squared_lengths(s, true);
  auto from_double = exact_squared_lengths(s, false);
  for (int e = 0; e < 3; ++e) {
    int a = s.complex.edge_tail(e), b = s.complex.edge_head(e);
    bool diagonal = (a == 1 && b == 2) || (a == 2 && b == 1);
    CHECK(exact_text[e] == (diagonal ? q(2, 100) : q(1, 100)));
    // The double 0.1 is an exact binary rational different from 1/10.
    Rational d = Rational(0.1);
    CHECK(from_double[e] == (diagonal ? Rational(2 * d * d) : Rational(d * d)));
    CHECK(from_double[e] != exact_text[e]);
  }
  Surface t;
  t.complex = s.complex;
  t.edge_sq_lengths = {0.25, 0.5, 1.0};
  t.edge_sq_length_text = {"L:0.5", "2/3", ""};
  auto sq = exact_squared_lengths(t, false);
  CHECK(sq[0] == q(1, 4));
  CHECK(sq[1] == q(2, 3));
  CHECK(sq[2] == q(1));
  t.edge_sq_length_text[2] = "-1";
  CHECK_THROWS_AS(exact_squared_lengths(t, false), Error);
}

TEST_CASE("exact: LDL^T solves exactly and agrees with 256-bit refinement") {
  std::mt19937 rng(17);
  const int n = 60;
  std::vector<std::array<int, 2>> edges;
  std::vector<Rational> w;
  for (int v = 1; v < n; ++v) {
    edges.push_back({v - 1, v});
    w.push_back(q(1 + rng() % 9, 1 + rng() % 7));
  }
  for (int k = 0; k < 80; ++k) {
    int a = rng() % n, b = rng() % n;
    if (a == b) continue;
    edges.push_back({a, b});
    w.push_back(q(1 + rng() % 9, 1 + rng() % 7));
  }
  const int pinned = 5;
  ExactLaplacianSolver solver(n, edges, w, pinned);
  std::vector<Rational> b(n);
  for (auto& x : b) x = q(static_cast<long>(rng() % 21) - 10, 1 + rng() % 5);
  std::vector<Rational> x = solver.solve(b);
  CHECK(x[pinned] == 0);
  // L x = b on every unpinned row, by direct multiplication.
  std::vector<Rational> Lx(n, Rational(0));
  for (std::size_t e = 0; e < edges.size(); ++e) {
    auto [u, v] = edges[e];
    Rational t = w[e] * (x[u] - x[v]);
    Lx[u] += t;
    Lx[v] -= t;
  }
  for (int i = 0; i < n; ++i)
    if (i != pinned) CHECK(Lx[i] == b[i]);
  // Independent floating computation: refinement at 256 bits agrees to ~κ u.
  int saved = mpfr_precision_bits();
  set_mpfr_precision_bits(256);
  WeightedLaplacian<Mpfr> L;
  L.num_vertices = n;
  L.pinned = pinned;
  L.edges = edges;
  for (auto& r : w) L.weights.push_back(Mpfr(numerator(r).str()) / Mpfr(denominator(r).str()));
  Eigen::Matrix<Mpfr, Eigen::Dynamic, Eigen::Dynamic> bm(n, 1);
  for (int i = 0; i < n; ++i) bm(i, 0) = Mpfr(numerator(b[i]).str()) / Mpfr(denominator(b[i]).str());
  RefinementSolver<Mpfr> refine;
  refine.factor(L);
  auto xm = refine.solve(bm);
  Mpfr err = 0, scale = 0;
  for (int i = 0; i < n; ++i) {
    Mpfr xi = Mpfr(numerator(x[i]).str()) / Mpfr(denominator(x[i]).str());
    err = std::max(err, abs_s(Mpfr(xm(i, 0) - xi)));
    scale = std::max(scale, abs_s(xi));
  }
  CHECK(to_double(Mpfr(err / scale)) < 1e-65);
  set_mpfr_precision_bits(saved);
}

TEST_CASE("exact: a cochain that is not closed is rejected, naming the face") {
  FlatTorus t = flat_torus(3, 3, q(0), q(1));
  t.cochains[0][0] += 1;
  try {
    exact_periods(t.complex, t.sq_lengths, t.cochains);
    FAIL("expected bad_cycles");
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::bad_cycles);
    CHECK(e.element().rfind("face ", 0) == 0);
  }
}

TEST_CASE("exact: an irregular flat torus, cochains changed by coboundaries give the same forms") {
  // Uneven rational columns and rows, τ = 1/4 + (2/3) i: the harmonic forms are the constant forms
  // ds, dt, which on this mesh are not multiples of the index steps.
  std::vector<Rational> X = {q(0), q(1, 7), q(1, 3), q(1, 2), q(4, 5)};
  std::vector<Rational> Y = {q(0), q(2, 9), q(1, 2), q(5, 6)};
  const Rational tx = q(1, 4), ty = q(2, 3);
  FlatTorusGeneral t = flat_torus_on(X, Y, tx, ty);
  // Add δg for an integer 0-cochain g to both cochains: same classes, same harmonic forms.
  std::mt19937 rng(4);
  std::vector<long long> g(t.complex.num_vertices);
  for (auto& x : g) x = static_cast<long long>(rng() % 7) - 3;
  auto shifted = t.cochains;
  for (int k = 0; k < 2; ++k)
    for (int e = 0; e < t.complex.num_edges(); ++e)
      shifted[k][e] += g[t.complex.edge_head(e)] - g[t.complex.edge_tail(e)];
  ExactPeriodData p = exact_periods(t.complex, t.sq_lengths, t.cochains);
  ExactPeriodData p2 = exact_periods(t.complex, t.sq_lengths, shifted);
  for (int e = 0; e < t.complex.num_edges(); ++e) {
    CHECK(p.harmonic[0][e] == t.delta[e][0]);
    CHECK(p.harmonic[1][e] == t.delta[e][1]);
    CHECK(p2.harmonic[0][e] == p.harmonic[0][e]);
    CHECK(p2.harmonic[1][e] == p.harmonic[1][e]);
  }
  RationalMatrix J(2, 2);
  J(0, 1) = 1;
  J(1, 0) = -1;
  CHECK(p.W == J);
  CHECK(p2.W == J);
  CHECK(p2.H == p.H);
  CHECK(p.H(0, 0) == (tx * tx + ty * ty) / ty);
  CHECK(p.H(0, 1) == -tx / ty);
  CHECK(p.H(1, 1) == 1 / ty);
  ExactGenusOneTau tau = exact_genus_one_tau(p.H);
  CHECK(tau.re == tx);
  CHECK(tau.im_squared == ty * ty);
  MESSAGE("irregular 5x4 torus: " << tau.text() << ", max factor entry " << p.max_entry_bits << " bits");
}

TEST_CASE("exact: the Rational cotan weights and wedge are the generic kernels, and agree with 256-bit MPFR") {
  // An irregular rational flat torus (rational 4A on every face): the exact weights from
  // compute_geometry<Rational> rounded to 256 bits equal compute_geometry<Mpfr> on the same
  // squared lengths to rounding, and the exact wedge matrix of the harmonic forms is J.
  FlatTorusGeneral t = flat_torus_on({q(0), q(1, 3), q(1, 2), q(4, 5)}, {q(0), q(1, 4), q(2, 3)}, q(1, 3), q(5, 4));
  const std::vector<Rational> exact = exact_cotan_weights(t.complex, t.sq_lengths);
  CHECK(exact == compute_geometry<Rational>(t.complex, t.sq_lengths).weight);
  MpfrPrecisionScope scope(256);
  std::vector<Mpfr> sq(t.sq_lengths.size());
  for (std::size_t e = 0; e < sq.size(); ++e) sq[e] = Mpfr(t.sq_lengths[e]);
  const Geometry<Mpfr> g = compute_geometry<Mpfr>(t.complex, sq);
  for (std::size_t e = 0; e < exact.size(); ++e) {
    CAPTURE(e);
    CHECK(abs_s(Mpfr(g.weight[e] - Mpfr(exact[e]))) < Mpfr("1e-70") * (1 + abs_s(g.weight[e])));
  }
  ExactPeriodData p = exact_periods(t.complex, t.sq_lengths, t.cochains);
  Eigen::Matrix<Rational, Eigen::Dynamic, Eigen::Dynamic> forms(t.complex.num_edges(), 2);
  for (int k = 0; k < 2; ++k)
    for (int e = 0; e < t.complex.num_edges(); ++e) forms(e, k) = p.harmonic[k][e];
  const auto W = wedge_matrix<Rational>(t.complex, forms);
  CHECK(W(0, 1) == 1);
  CHECK(W(1, 0) == -1);
  CHECK(W(0, 0) == 0);
  CHECK(W(1, 1) == 0);
  // The area kernel at T = Rational: the 3-4-5 triangle has A = 6 exactly; the equilateral one
  // has A = sqrt(3)/4, irrational, so the hook throws not_rational.
  CHECK(triangle_area<Rational>(Rational(9), Rational(16), Rational(25)) == 6);
  CHECK_THROWS_AS(triangle_area<Rational>(Rational(1), Rational(1), Rational(1)), Error);
}
