// Temporary comparison (issue 8): the Arb ball enclosure of --certify (solve/certify.cpp) against the
// hand-written MPFR directed-rounding interval code it replaces (copied here verbatim, renamed), on
// the same meshes, potentials and precision in one run. Removed with the hand-written code; the
// figures are in bench/RESULTS.md, "Certified enclosure: Arb balls vs hand-written intervals".
//   bench_certify_compare [MESH...]
#include <mpfr.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>

#include "core/error.hpp"
#include "forms/geometry.hpp"
#include "forms/harmonic.hpp"
#include "generate/reference_surfaces.hpp"
#include "generate/subdivide.hpp"
#include "mesh/load.hpp"
#include "period/period_matrix.hpp"
#include "pipeline/precision_analysis.hpp"
#include "solve/certify.hpp"
#include "solve/exact.hpp"
#include "topology/symplectic.hpp"

namespace old_intervals {
using namespace pm;
namespace {

/// Closed interval with outward-rounded MPFR endpoints (at the default precision when created).
struct Interval {
  Mpfr lo, hi;
};

mpfr_ptr raw(Mpfr& x) { return x.backend().data(); }
mpfr_srcptr raw(const Mpfr& x) { return x.backend().data(); }

Interval point(double x) {
  Interval r;
  r.lo = x;  // exact: the precision is >= 53 bits
  r.hi = x;
  return r;
}

Interval from_rational(const Rational& q) {
  Interval r;
  mpfr_set_q(raw(r.lo), q.backend().data(), MPFR_RNDD);
  mpfr_set_q(raw(r.hi), q.backend().data(), MPFR_RNDU);
  return r;
}

Interval operator+(const Interval& a, const Interval& b) {
  Interval r;
  mpfr_add(raw(r.lo), raw(a.lo), raw(b.lo), MPFR_RNDD);
  mpfr_add(raw(r.hi), raw(a.hi), raw(b.hi), MPFR_RNDU);
  return r;
}

Interval operator-(const Interval& a, const Interval& b) {
  Interval r;
  mpfr_sub(raw(r.lo), raw(a.lo), raw(b.hi), MPFR_RNDD);
  mpfr_sub(raw(r.hi), raw(a.hi), raw(b.lo), MPFR_RNDU);
  return r;
}

Interval operator*(const Interval& a, const Interval& b) {
  const Mpfr* x[2] = {&a.lo, &a.hi};
  const Mpfr* y[2] = {&b.lo, &b.hi};
  Interval r;
  Mpfr t;
  bool first = true;
  for (const Mpfr* p : x)
    for (const Mpfr* q : y) {
      mpfr_mul(raw(t), raw(*p), raw(*q), MPFR_RNDD);
      if (first || t < r.lo) r.lo = t;
      mpfr_mul(raw(t), raw(*p), raw(*q), MPFR_RNDU);
      if (first || t > r.hi) r.hi = t;
      first = false;
    }
  return r;
}

bool contains_zero(const Interval& a) { return a.lo <= 0 && a.hi >= 0; }

Interval reciprocal(const Interval& a, const char* what) {
  if (contains_zero(a))
    throw Error(ErrorCode::numerical_failure,
                "interval pivot contains 0: the certified enclosure needs more bits", what);
  Interval r;
  mpfr_ui_div(raw(r.lo), 1, raw(a.hi), MPFR_RNDD);
  mpfr_ui_div(raw(r.hi), 1, raw(a.lo), MPFR_RNDU);
  return r;
}

/// Enclosure of sqrt(q) for a rational q > 0.
Interval sqrt_rational(const Rational& q) {
  Interval x = from_rational(q), r;
  mpfr_sqrt(raw(r.lo), raw(x.lo), MPFR_RNDD);
  mpfr_sqrt(raw(r.hi), raw(x.hi), MPFR_RNDU);
  return r;
}

using IntervalMatrix = std::vector<std::vector<Interval>>;

/// Enclosure of A⁻¹ by Gauss–Jordan without pivoting (A an enclosure of an SPD matrix, whose
/// pivots are positive in the exact arithmetic; an interval pivot containing 0 throws).
IntervalMatrix inverse(IntervalMatrix A) {
  const int n = static_cast<int>(A.size());
  IntervalMatrix X(n, std::vector<Interval>(n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) X[i][j] = point(i == j ? 1.0 : 0.0);
  for (int k = 0; k < n; ++k) {
    Interval inv = reciprocal(A[k][k], ("pivot " + std::to_string(k)).c_str());
    for (int j = 0; j < n; ++j) {
      A[k][j] = A[k][j] * inv;
      X[k][j] = X[k][j] * inv;
    }
    for (int i = 0; i < n; ++i) {
      if (i == k) continue;
      Interval f = A[i][k];
      for (int j = 0; j < n; ++j) {
        A[i][j] = A[i][j] - f * A[k][j];
        X[i][j] = X[i][j] - f * X[k][j];
      }
    }
  }
  return X;
}

CertifiedInterval out(const Interval& a) { return CertifiedInterval{a.lo, a.hi}; }

}  // namespace

CertifiedEnclosure certify_im_period_intervals(const Complex& c, const std::vector<Rational>& sq,
                                     const std::vector<std::vector<std::int64_t>>& cochains,
                                     const std::vector<std::vector<double>>& potentials, int bits) {
  const int E = c.num_edges(), V = c.num_vertices, n = static_cast<int>(cochains.size()), g = n / 2;
  if (static_cast<int>(sq.size()) != E || static_cast<int>(potentials.size()) != n || n % 2 != 0)
    throw Error(ErrorCode::usage, "certify_im_period: sizes of lengths, cochains or potentials disagree");
  for (int k = 0; k < n; ++k)
    if (static_cast<int>(cochains[k].size()) != E || static_cast<int>(potentials[k].size()) != V)
      throw Error(ErrorCode::usage, "certify_im_period: cochain or potential of the wrong size",
                  "cochain " + std::to_string(k));
  MpfrPrecisionScope scope(std::max(bits, 64));
  CertifiedEnclosure result;
  result.genus = g;
  result.bits = mpfr_precision_bits();
  if (g == 0) return result;

  // Enclosures of the cotan weights from the exact lengths: cot = (b + c − a) / (4A).
  std::vector<Interval> w(E, point(0.0));
  for (int f = 0; f < c.num_faces(); ++f) {
    const Rational* l[3] = {&sq[c.he_edge[3 * f]], &sq[c.he_edge[3 * f + 1]], &sq[c.he_edge[3 * f + 2]]};
    const Rational &a = *l[0], &b = *l[1], &cc = *l[2];
    Rational sixteen_area_sq = 2 * (a * b + b * cc + cc * a) - (a * a + b * b + cc * cc);
    if (!(sixteen_area_sq > 0))
      throw Error(ErrorCode::degenerate_face, "zero area or violated triangle inequality",
                  ErrorElement::face(f));
    Interval inv_four_area = reciprocal(sqrt_rational(sixteen_area_sq), "4A");
    for (int i = 0; i < 3; ++i) {
      Rational num = (*l[(i + 1) % 3] + *l[(i + 2) % 3] - *l[i]) / 2;  // exact
      int e = c.he_edge[3 * f + i];
      w[e] = w[e] + from_rational(num) * inv_four_area;
    }
  }
  // Enclosure of H̃_kl = Σ_e w_e h̃_k(e) h̃_l(e), h̃_k = ω_k + δf_k (exactly closed, integer periods).
  IntervalMatrix H(n, std::vector<Interval>(n, point(0.0)));
  std::vector<Interval> h(n);
  for (int e = 0; e < E; ++e) {
    const int t = c.edge_tail(e), hd = c.edge_head(e);
    for (int k = 0; k < n; ++k)
      h[k] = point(static_cast<double>(cochains[k][e])) + (point(potentials[k][hd]) - point(potentials[k][t]));
    for (int k = 0; k < n; ++k) {
      Interval wk = w[e] * h[k];
      for (int l = k; l < n; ++l) H[k][l] = H[k][l] + wk * h[l];
    }
  }
  for (int k = 0; k < n; ++k)
    for (int l = 0; l < k; ++l) H[k][l] = H[l][k];
  // Y_jj ≥ ((H̃_bb)⁻¹)_jj and Y_jj ≤ (H̃_aa − H̃_ab H̃_bb⁻¹ H̃_ba)_jj.
  IntervalMatrix Hbb(g, std::vector<Interval>(g));
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j) Hbb[i][j] = H[g + i][g + j];
  IntervalMatrix X = inverse(Hbb);
  for (int j = 0; j < g; ++j) {
    // (H_ab X H_ba)_jj = Σ_pq H_a(j) b(p) X_pq H_b(q) a(j)
    Interval quad = point(0.0);
    for (int p = 0; p < g; ++p)
      for (int q = 0; q < g; ++q) quad = quad + H[j][g + p] * X[p][q] * H[g + q][j];
    Interval upper = H[j][j] - quad;
    result.im_diagonal.push_back(CertifiedInterval{X[j][j].lo, upper.hi});
  }
  result.gram.resize(n);
  for (int k = 0; k < n; ++k)
    for (int l = 0; l < n; ++l) result.gram[k].push_back(out(H[k][l]));
  return result;
}

}  // namespace old_intervals

using namespace pm;

namespace {

double secs(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string sci(const Mpfr& x) { return to_decimal(x, 6); }

void run(const std::string& name, const Surface& s, const char* exact_value) {
  std::vector<double> len = s.squared_lengths_double();
  for (double& x : len) x = std::sqrt(x);
  SymplecticBasis basis = compute_symplectic_basis(s.complex, len);
  if (!basis.canonical) throw Error(ErrorCode::internal, "basis not canonical");
  const auto& cochains = basis.dual_cochains;
  std::vector<Rational> sq = exact_squared_lengths(s, false);
  HarmonicOptions ho;
  ho.estimate_condition = false;
  HarmonicForms<double> hf = harmonic_projection<double>(
      s.complex, compute_geometry<double>(s.complex, squared_lengths<double>(s)), cochains, ho);
  std::vector<std::vector<double>> f(cochains.size(), std::vector<double>(s.complex.num_vertices));
  for (size_t k = 0; k < cochains.size(); ++k)
    for (int v = 0; v < s.complex.num_vertices; ++v) f[k][v] = hf.potentials(v, static_cast<Eigen::Index>(k));
  for (int bits : {128, 256}) {
    auto t0 = std::chrono::steady_clock::now();
    CertifiedEnclosure a = old_intervals::certify_im_period_intervals(s.complex, sq, cochains, f, bits);
    double ta = secs(t0);
    t0 = std::chrono::steady_clock::now();
    CertifiedEnclosure b = certify_im_period(s.complex, sq, cochains, f, bits);
    double tb = secs(t0);
    MpfrPrecisionScope scope(512);
    PeriodResult<Mpfr> r = compute_period_matrices<Mpfr>(s.complex, squared_lengths<Mpfr>(s), cochains);
    std::cout << name << " F=" << s.complex.num_faces() << " g=" << a.genus << " bits=" << bits
              << "  time intervals " << std::setprecision(3) << ta << " s, arb " << tb << " s\n";
    for (int j = 0; j < a.genus; ++j) {
      const auto &x = a.im_diagonal[j], &y = b.im_diagonal[j];
      Mpfr wa = x.upper - x.lower, wb = y.upper - y.lower;
      const Mpfr& yj = r.method("energy").omega.im(j, j);
      bool in_a = x.lower <= yj && yj <= x.upper, in_b = y.lower <= yj && yj <= y.upper;
      bool nested = x.lower <= y.lower && y.upper <= x.upper;
      std::cout << "  Y_" << j << j << ": intervals [" << sci(x.lower) << ", " << sci(x.upper) << "] width "
                << sci(wa) << " | arb width " << sci(wb) << " | arb - intervals: lower "
                << sci(Mpfr(y.lower - x.lower)) << " upper " << sci(Mpfr(y.upper - x.upper))
                << (nested ? " (arb inside)" : " (NOT nested)") << " | 512-bit energy Y inside: " << in_a << in_b;
      if (exact_value) {
        Mpfr ex(exact_value);
        std::cout << " | exact " << exact_value << " inside: " << (x.lower <= ex && ex <= x.upper)
                  << (y.lower <= ex && ex <= y.upper);
      }
      std::cout << "\n";
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    run("flat torus 1/2+i 3x2", flat_torus("1/2", "1", 3, 2), "1");
    run("flat torus 1/2+i 24x16", flat_torus("1/2", "1", 24, 16), "1");
    run("torus of revolution R=2 r=1 12x8", torus_of_revolution(2, 1, 12, 8), nullptr);
    run("torus of revolution R=2 r=1 64x32", torus_of_revolution(2, 1, 64, 32), nullptr);
    run("genus 2 (genus_surface 2, 6)", genus_surface(2, 6), nullptr);
    run("default genus 2 (genus_surface 2, 10)", genus_surface(2, 10), nullptr);
    for (int i = 1; i < argc; ++i) {
      std::vector<Surface> all = load_surfaces(argv[i]);
      run(argv[i], all.at(0), nullptr);
      run(std::string(argv[i]) + " --subdivide 1", midpoint_subdivide(all.at(0)), nullptr);
    }
  } catch (const Error& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
