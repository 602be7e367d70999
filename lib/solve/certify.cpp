#include "solve/certify.hpp"

#include <arb.h>
#include <arb_mat.h>
#include <flint/fmpq.h>
#include <mpfr.h>

#include <algorithm>
#include <string>

#include "core/error.hpp"

namespace pm {

namespace {

constexpr slong kGuardBits = 32;

// Arb balls (midpoint ± radius; every operation's output ball contains the exact result of the
// operation on any points of its input balls), owned by RAII.
class Ball {
 public:
  Ball() { arb_init(x_); }
  ~Ball() { arb_clear(x_); }
  Ball(const Ball&) = delete;
  Ball& operator=(const Ball&) = delete;
  arb_ptr get() { return x_; }
  arb_srcptr get() const { return x_; }

 private:
  arb_t x_;
};

class BallVector {
 public:
  explicit BallVector(int n) : n_(n), v_(_arb_vec_init(n)) {}  // all exact zeros
  ~BallVector() { _arb_vec_clear(v_, n_); }
  BallVector(const BallVector&) = delete;
  BallVector& operator=(const BallVector&) = delete;
  arb_ptr operator[](int i) { return v_ + i; }

 private:
  slong n_;
  arb_ptr v_;
};

class BallMatrix {
 public:
  BallMatrix(int rows, int cols) { arb_mat_init(m_, rows, cols); }  // all exact zeros
  ~BallMatrix() { arb_mat_clear(m_); }
  BallMatrix(const BallMatrix&) = delete;
  BallMatrix& operator=(const BallMatrix&) = delete;
  arb_ptr operator()(int i, int j) { return arb_mat_entry(m_, i, j); }
  arb_mat_struct* get() { return m_; }

 private:
  arb_mat_t m_;
};

/// The block of `m` with rows r0.. and columns c0.. of the size of `out`, copied exactly.
void copy_block(BallMatrix& out, BallMatrix& m, int r0, int c0) {
  for (slong i = 0; i < arb_mat_nrows(out.get()); ++i)
    for (slong j = 0; j < arb_mat_ncols(out.get()); ++j)
      arb_set(out(static_cast<int>(i), static_cast<int>(j)), m(r0 + static_cast<int>(i), c0 + static_cast<int>(j)));
}

/// A ball containing the exact rational q.
void set_rational(arb_ptr out, const Rational& q, slong prec) {
  fmpq_t f;
  fmpq_init(f);
  fmpq_set_mpq(f, q.backend().data());
  arb_set_fmpq(out, f, prec);
  fmpq_clear(f);
}

/// [lower, upper] ⊇ the ball, endpoints rounded outward to the current MPFR precision.
CertifiedInterval interval_of(arb_srcptr x) {
  CertifiedInterval r;
  arb_get_interval_mpfr(r.lower.backend().data(), r.upper.backend().data(), x);
  return r;
}

}  // namespace

CertifiedEnclosure certify_im_period(const Complex& c, const std::vector<Rational>& sq,
                                     const std::vector<std::vector<std::int64_t>>& cochains,
                                     const std::vector<std::vector<double>>& potentials, int bits) {
  const int E = c.num_edges(), V = c.num_vertices, n = static_cast<int>(cochains.size()), g = n / 2;
  if (static_cast<int>(sq.size()) != E || static_cast<int>(potentials.size()) != n || n % 2 != 0)
    throw Error(ErrorCode::usage, "certify_im_period: sizes of lengths, cochains or potentials disagree");
  for (int k = 0; k < n; ++k)
    if (static_cast<int>(cochains[k].size()) != E || static_cast<int>(potentials[k].size()) != V)
      throw Error(ErrorCode::usage, "certify_im_period: cochain or potential of the wrong size",
                  "cochain " + std::to_string(k));
  MpfrPrecisionScope scope(std::max(bits, 64));  // the endpoints' precision
  // Arb works with guard bits, so that its accumulated rounding radii stay below the one outward
  // rounding of each endpoint to `bits` (bench/RESULTS.md, "Certified enclosure: Arb balls vs hand-written intervals").
  const slong prec = mpfr_precision_bits() + kGuardBits;
  CertifiedEnclosure result;
  result.genus = g;
  result.bits = mpfr_precision_bits();
  if (g == 0) return result;

  // Balls around the cotan weights from the exact lengths: cot = (b + c − a) / (4A), 1/(4A) = (16A²)^(−1/2).
  BallVector w(E);
  Ball t, inv_four_area;
  for (int f = 0; f < c.num_faces(); ++f) {
    const Rational* l[3] = {&sq[c.he_edge[3 * f]], &sq[c.he_edge[3 * f + 1]], &sq[c.he_edge[3 * f + 2]]};
    const Rational &a = *l[0], &b = *l[1], &cc = *l[2];
    Rational sixteen_area_sq = 2 * (a * b + b * cc + cc * a) - (a * a + b * b + cc * cc);
    if (!(sixteen_area_sq > 0))
      throw Error(ErrorCode::degenerate_face, "zero area or violated triangle inequality",
                  ErrorElement::face(f));
    set_rational(inv_four_area.get(), sixteen_area_sq, prec);
    arb_rsqrt(inv_four_area.get(), inv_four_area.get(), prec);
    for (int i = 0; i < 3; ++i) {
      Rational num = (*l[(i + 1) % 3] + *l[(i + 2) % 3] - *l[i]) / 2;  // exact
      set_rational(t.get(), num, prec);
      arb_addmul(w[c.he_edge[3 * f + i]], t.get(), inv_four_area.get(), prec);
    }
  }
  // H̃_kl = Σ_e w_e h̃_k(e) h̃_l(e), h̃_k = ω_k + δf_k (exactly closed, integer periods); the doubles
  // f_k and the integers ω_k are exact balls.
  BallMatrix H(n, n);
  BallVector h(n);
  Ball wh;
  for (int e = 0; e < E; ++e) {
    const int tail = c.edge_tail(e), head = c.edge_head(e);
    for (int k = 0; k < n; ++k) {
      arb_set_d(h[k], potentials[k][head]);
      arb_set_d(t.get(), potentials[k][tail]);
      arb_sub(h[k], h[k], t.get(), prec);
      arb_add_si(h[k], h[k], static_cast<slong>(cochains[k][e]), prec);
    }
    for (int k = 0; k < n; ++k) {
      arb_mul(wh.get(), w[e], h[k], prec);
      for (int l = k; l < n; ++l) arb_addmul(H(k, l), wh.get(), h[l], prec);
    }
  }
  for (int k = 0; k < n; ++k)
    for (int l = 0; l < k; ++l) arb_set(H(k, l), H(l, k));
  // Y_jj ≥ ((H̃_bb)⁻¹)_jj and Y_jj ≤ (H̃_aa − H̃_ab H̃_bb⁻¹ H̃_ba)_jj. X ⊇ H̃_bb⁻¹ by Arb's
  // Cholesky inverse, which also proves H̃_bb positive definite (0 when it cannot at this precision).
  BallMatrix Haa(g, g), Hab(g, g), Hba(g, g), Hbb(g, g), X(g, g), T(g, g), S(g, g);
  copy_block(Haa, H, 0, 0);
  copy_block(Hab, H, 0, g);
  copy_block(Hba, H, g, 0);
  copy_block(Hbb, H, g, g);
  if (!arb_mat_spd_inv(X.get(), Hbb.get(), prec))
    throw Error(ErrorCode::numerical_failure,
                "the ball Cholesky factor of H_bb is not certainly positive: the certified enclosure needs more bits",
                "H_bb");
  arb_mat_mul(T.get(), Hab.get(), X.get(), prec);
  arb_mat_mul(S.get(), T.get(), Hba.get(), prec);
  arb_mat_sub(S.get(), Haa.get(), S.get(), prec);  // S ⊇ H̃_aa − H̃_ab H̃_bb⁻¹ H̃_ba
  for (int j = 0; j < g; ++j)
    result.im_diagonal.push_back(CertifiedInterval{interval_of(X(j, j)).lower, interval_of(S(j, j)).upper});
  result.gram.resize(n);
  for (int k = 0; k < n; ++k)
    for (int l = 0; l < n; ++l) result.gram[k].push_back(interval_of(H(k, l)));
  return result;
}

}  // namespace pm
