#include "pipeline/precision_analysis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <type_traits>

#include "core/error.hpp"
#include "forms/geometry.hpp"
#include "forms/harmonic.hpp"
#include "period/error_estimate.hpp"
#include "solve/certify.hpp"
#include "period/exact_periods.hpp"
#include "solve/exact.hpp"

namespace pm {

namespace {

std::vector<std::vector<std::string>> rational_table(const RationalMatrix& m) {
  std::vector<std::vector<std::string>> rows(m.rows, std::vector<std::string>(m.cols));
  for (int i = 0; i < m.rows; ++i)
    for (int j = 0; j < m.cols; ++j) rows[i][j] = m(i, j).str();
  return rows;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

// ---- exact mode ------------------------------------------------------------------------------

std::vector<Rational> exact_lengths_for(const Surface& surface, bool exact_input) {
  // The weights are cheap next to the exact solve; computing them here first names a
  // not_rational / degenerate face in the input file's numbering (exact.hpp).
  (void)exact_cotan_weights(surface, exact_input);
  return exact_squared_lengths(surface, exact_input);
}

ExactPeriodResult exact_period_data(const Complex& complex, const std::vector<Rational>& sq_lengths,
                                    const std::vector<std::vector<std::int64_t>>& dual_cochains,
                                    int digits) {
  if (digits < 1 || digits > 1200) throw Error(ErrorCode::usage, "digits must be 1..1200", std::to_string(digits));
  std::vector<std::vector<long long>> cochains(dual_cochains.size());
  for (size_t k = 0; k < dual_cochains.size(); ++k)
    cochains[k].assign(dual_cochains[k].begin(), dual_cochains[k].end());
  ExactPeriodData p = exact_periods(complex, sq_lengths, cochains);
  const int n = p.H.rows, g = n / 2;
  RationalMatrix J(n, n);
  for (int i = 0; i < g; ++i) {
    J(i, g + i) = 1;
    J(g + i, i) = -1;
  }
  ExactPeriodResult out;
  ExactPeriods& ex = out.exact;
  ex.W_equals_J = p.W == J;
  if (!ex.W_equals_J)
    throw Error(ErrorCode::bad_cycles,
                "the exact wedge matrix W of the harmonic forms is not J: the cochains are not dual "
                "to a symplectic basis");
  ex.H = rational_table(p.H);
  ex.W = rational_table(p.W);
  ex.S = rational_table(p.S);
  const int bits = (digits * 333 + 99) / 100 + 64;
  MpfrPrecisionScope scope(std::min(bits, 4096));
  ex.evaluation_bits = mpfr_precision_bits();
  if (g == 1) {
    ExactGenusOneTau tau = exact_genus_one_tau(p.H);
    ex.has_tau = true;
    ex.tau_text = tau.text();
    ex.tau_re = tau.re_decimal(digits);
    ex.tau_im = tau.im_decimal(digits);
  }
  ex.factor_nonzeros = p.factor_nonzeros;
  ex.max_entry_bits = p.max_entry_bits;
  if (g == 0) return out;
  PmMatrix<Mpfr> H = to_mpfr(p.H);
  out.methods.push_back(period_energy<Mpfr>(H));
  out.methods.push_back(period_gwy_closed_form<Mpfr>(H));
  out.methods.push_back(period_gwy<Mpfr>(H, to_mpfr(J), GwyReading::renormalised));
  return out;
}

// ---- --verify ---------------------------------------------------------------------------------

template <class T>
int verification_bits() {
  if constexpr (std::is_same_v<T, double>) return 106;
  else if constexpr (std::is_same_v<T, long double>) return 128;
  else if constexpr (std::is_same_v<T, Float128>) return 226;
  else return std::min(2 * mpfr_precision_bits(), 4096);
}

double agreeing_digits(const PmMatrix<Mpfr>& A, const PmMatrix<Mpfr>& B, const Mpfr& reference_scale) {
  Mpfr diff = 0;
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    for (Eigen::Index j = 0; j < A.cols(); ++j) {
      Mpfr d = abs_s(Mpfr(A(i, j) - B(i, j)));
      if (d > diff) diff = d;
    }
  if (diff == 0) return 1e9;
  return -boost::multiprecision::log10(Mpfr(diff / reference_scale)).convert_to<double>();
}

double agreeing_digits(const PmMatrix<Mpfr>& A, const PmMatrix<Mpfr>& B) {
  if (A.rows() != B.rows() || A.cols() != B.cols())
    throw Error(ErrorCode::internal, "agreeing_digits: shapes differ");
  Mpfr diff = 0, scale = 0;
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    for (Eigen::Index j = 0; j < A.cols(); ++j) {
      Mpfr d = abs_s(Mpfr(A(i, j) - B(i, j)));
      if (d > diff) diff = d;
      Mpfr b = abs_s(B(i, j));
      if (b > scale) scale = b;
    }
  if (diff == 0) return 1e9;
  if (scale == 0) return -boost::multiprecision::log10(diff).convert_to<double>();
  return -boost::multiprecision::log10(Mpfr(diff / scale)).convert_to<double>();
}

template <class T>
Verification verify_periods(const Surface& input, const DoubledSurface* doubled,
                            const std::vector<std::vector<std::int64_t>>& dual_cochains,
                            const PeriodOptions& options, const PeriodResult<T>& result) {
  const int bits2 = verification_bits<T>();
  auto t0 = std::chrono::steady_clock::now();
  MpfrPrecisionScope scope(bits2);
  std::vector<Mpfr> sq = squared_lengths<Mpfr>(input);
  if (doubled) sq = pull_back_edge_values(*doubled, sq);
  const Complex& complex = doubled ? doubled->surface.complex : input.complex;
  PeriodOptions po = options;
  po.keep_harmonic_forms = false;
  po.estimate_inputs = false;  // the verification run needs no error estimate of its own
  po.harmonic.estimate_condition = false;
  if (po.harmonic.solver.kind == SolverKind::cholmod) po.harmonic.solver.kind = SolverKind::automatic;
  po.harmonic.solver.tolerance = 0;  // the rounding level of the verification precision
  PeriodResult<Mpfr> hi = compute_period_matrices<Mpfr>(complex, sq, dual_cochains, po);
  Verification v;
  v.min_agreeing_digits = 1e9;
  auto put = [&](const char* name, const PmMatrix<T>& a, const PmMatrix<Mpfr>& b, const Mpfr* scale = nullptr) {
    double d = scale && *scale > 0 ? agreeing_digits(exact_mpfr_matrix<T>(a), b, *scale)
                                   : agreeing_digits(exact_mpfr_matrix<T>(a), b);
    v.min_agreeing_digits = std::min(v.min_agreeing_digits, d);
    v.agreeing_digits.emplace_back(name, d);
  };
  if (result.genus > 0) {
    put("H", result.H, hi.H);
    put("W", result.W, hi.W);
    // Re Ω and Im Ω relative to max |Ω₂| (Re Ω may vanish exactly, e.g. by symmetry).
    for (const char* m : {"energy", "gwy"}) {
      const PeriodMatrix<Mpfr>& o = hi.method(m).omega;
      Mpfr scale = std::max(max_abs_entry<Mpfr>(o.re), max_abs_entry<Mpfr>(o.im));
      put(std::string(m) == "energy" ? "energy_re" : "gwy_re", result.method(m).omega.re, o.re, &scale);
      put(std::string(m) == "energy" ? "energy_im" : "gwy_im", result.method(m).omega.im, o.im, &scale);
    }
  }
  v.bits = mpfr_precision_bits();
  v.solver = hi.solve.method;
  v.statement =
      "digits = -log10(max|A - A2| / max|A2|), A2 recomputed from the same input at the verification precision";
  v.seconds = seconds_since(t0);
  return v;
}

// ---- --certify ---------------------------------------------------------------------------------

std::string directed_decimal(const Mpfr& x, int digits, bool round_up) {
  if (x == 0) return "0";
  mpfr_exp_t exp = 0;
  char* text = mpfr_get_str(nullptr, &exp, 10, static_cast<std::size_t>(digits), x.backend().data(),
                            round_up ? MPFR_RNDU : MPFR_RNDD);
  std::string m = text;
  mpfr_free_str(text);
  std::string sign;
  if (!m.empty() && m[0] == '-') {
    sign = "-";
    m.erase(0, 1);
  }
  // m = d1 d2 ... with value 0.d1d2... × 10^exp = d1.d2... × 10^(exp-1)
  std::string out = sign + m.substr(0, 1);
  if (m.size() > 1) out += "." + m.substr(1);
  if (exp - 1 != 0) out += "e" + std::to_string(static_cast<long>(exp - 1));
  return out;
}

Certificate certify_periods(const Surface& input, const DoubledSurface* doubled,
                            const std::vector<std::vector<std::int64_t>>& dual_cochains,
                            bool exact_input, int bits) {
  auto t0 = std::chrono::steady_clock::now();
  std::vector<Rational> sq = exact_squared_lengths(input, exact_input);
  std::vector<double> sqd = squared_lengths<double>(input);
  if (doubled) {
    sq = pull_back_edge_values(*doubled, sq);
    sqd = pull_back_edge_values(*doubled, sqd);
  }
  const Complex& complex = doubled ? doubled->surface.complex : input.complex;
  // Any potentials give a valid enclosure; the double harmonic ones make it tight.
  HarmonicOptions ho;
  ho.estimate_condition = false;
  HarmonicForms<double> hf = harmonic_projection<double>(complex, compute_geometry<double>(complex, sqd), dual_cochains, ho);
  std::vector<std::vector<double>> f(dual_cochains.size(), std::vector<double>(complex.num_vertices));
  for (size_t k = 0; k < dual_cochains.size(); ++k)
    for (int v = 0; v < complex.num_vertices; ++v) f[k][v] = hf.potentials(v, static_cast<Eigen::Index>(k));
  MpfrPrecisionScope scope(bits);  // certify_im_period sets the MPFR default itself
  CertifiedEnclosure enc = certify_im_period(complex, sq, dual_cochains, f, bits);
  Certificate c;
  for (const auto& iv : enc.im_diagonal)
    c.im_diagonal.emplace_back(directed_decimal(iv.lower, 25, false), directed_decimal(iv.upper, 25, true));
  c.bits = enc.bits;
  c.statement =
      "for the exact input metric: ((Ht_bb)^-1)_jj <= (Im Omega_poly)_jj <= (Ht_aa - Ht_ab Ht_bb^-1 Ht_ba)_jj, "
      "Ht the Gram matrix of exactly closed cochains h_k + delta f_k with the given periods, every "
      "step in Arb ball arithmetic, endpoints rounded outward (proofs/error-bounds.md section 4)";
  c.seconds = seconds_since(t0);
  return c;
}

#define PM_X(T)                                                                                   \
  template int verification_bits<T>();                                                            \
  template Verification verify_periods<T>(const Surface&, const DoubledSurface*,                  \
                                          const std::vector<std::vector<std::int64_t>>&,          \
                                          const PeriodOptions&, const PeriodResult<T>&);
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
