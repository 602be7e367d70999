#include "pipeline/parameterize.hpp"

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "forms/geometry.hpp"
#include "solve/scalar.hpp"
#include "topology/walk.hpp"

namespace pm {

namespace {

template <class T>
using Mat = PmMatrix<T>;

/// A complex number over T with the few operations the face maps need (std::complex is only
/// specified for the standard floating types).
template <class T>
struct Cx {
  T re = 0, im = 0;
  Cx operator-(const Cx& o) const { return {re - o.re, im - o.im}; }
  Cx operator*(const Cx& o) const { return {re * o.re - im * o.im, re * o.im + im * o.re}; }
  Cx conj() const { return {re, T(-im)}; }
  T norm() const { return re * re + im * im; }
};

template <class T>
T halfedge_value(const Complex& c, const std::vector<T>& form, int h) {
  const T& x = form[c.he_edge[h]];
  return c.sign(h) > 0 ? x : T(-x);
}

}  // namespace

template <class T>
HolomorphicBasis<T> holomorphic_basis(const PmMatrix<T>& H, const PmMatrix<T>& W,
                                      const PmMatrix<T>& harmonic_forms, HolomorphicMethod method) {
  const Eigen::Index n = H.rows();
  if (n % 2 || H.cols() != n || W.rows() != n || W.cols() != n || harmonic_forms.cols() != n)
    throw Error(ErrorCode::usage, "holomorphic_basis: H, W must be 2g×2g and the forms E×2g");
  const Eigen::Index g = n / 2;
  HolomorphicBasis<T> b;
  b.coeff_re = Mat<T>::Zero(n, g);
  b.coeff_im = Mat<T>::Zero(n, g);
  if (method == HolomorphicMethod::energy) {
    PeriodMatrix<T> omega = period_energy<T>(H);
    b.coeff_re.topRows(g) = Mat<T>::Identity(g, g);
    b.coeff_re.bottomRows(g) = omega.re;
    b.coeff_im.bottomRows(g) = omega.im;
  } else {
    Eigen::FullPivLU<Mat<T>> wlu(W);
    if (!wlu.isInvertible())
      throw Error(ErrorCode::numerical_failure, "the wedge matrix W is singular", "holomorphic_basis");
    Mat<T> S = wlu.solve(H);  // conjugate *h_k = Σ_m S_mk h_m
    Eigen::FullPivLU<Mat<T>> sab(Mat<T>(S.topRightCorner(g, g)));
    if (!sab.isInvertible())
      throw Error(ErrorCode::numerical_failure, "S_ab is singular (gwy reading 1)", "holomorphic_basis");
    b.coeff_re.topRows(g) = Mat<T>::Identity(g, g);
    b.coeff_re.bottomRows(g) = -sab.solve(Mat<T>(S.topLeftCorner(g, g)));
    b.coeff_im = S * b.coeff_re;
    b.coeff_im.topRows(g).setZero();  // S_aa + S_ab x_b = 0 by construction; drop the rounding
  }
  b.omega.re = b.coeff_re.bottomRows(g);
  b.omega.im = b.coeff_im.bottomRows(g);
  b.forms_re = harmonic_forms * b.coeff_re;
  b.forms_im = harmonic_forms * b.coeff_im;
  return b;
}

template <class T>
CutParameterization<T> integrate_on_cut_surface(const Complex& c, const std::vector<T>& alpha,
                                                const std::vector<T>& beta) {
  const int F = c.num_faces(), E = c.num_edges();
  if (static_cast<int>(alpha.size()) != E || static_cast<int>(beta.size()) != E)
    throw Error(ErrorCode::usage, "integrate_on_cut_surface: the form needs one value per edge");
  CutParameterization<T> p;
  p.u.assign(3 * static_cast<size_t>(F), T(0));
  p.v.assign(3 * static_cast<size_t>(F), T(0));
  p.parent_halfedge.assign(F, -1);
  p.cut_edge.assign(E, 1);
  p.face_order.reserve(F);
  std::vector<char> seen(F, 0);
  // Fills corners j+1, j+2 of the face of half-edge t from corner j (already set).
  auto fill_from = [&](int t) {
    int h = t;
    for (int step = 0; step < 2; ++step) {
      int nh = Complex::next(h);
      p.u[nh] = p.u[h] + halfedge_value(c, alpha, h);
      p.v[nh] = p.v[h] + halfedge_value(c, beta, h);
      h = nh;
    }
  };
  for (int root = 0; root < F; ++root) {
    if (seen[root]) continue;
    seen[root] = 1;
    size_t head = p.face_order.size();
    p.face_order.push_back(root);
    fill_from(3 * root);
    while (head < p.face_order.size()) {
      int f = p.face_order[head++];
      for (int i = 0; i < 3; ++i) {
        int h = 3 * f + i, t = c.he_twin[h];
        if (t < 0 || seen[Complex::face(t)]) continue;
        int g = Complex::face(t);
        seen[g] = 1;
        p.parent_halfedge[g] = t;
        p.cut_edge[c.he_edge[h]] = 0;
        // t runs head(h) -> tail(h): its tail corner is the parent's corner at the head of h.
        p.u[t] = p.u[Complex::next(h)];
        p.v[t] = p.v[Complex::next(h)];
        fill_from(t);
        p.face_order.push_back(g);
      }
    }
  }
  for (int f = 0; f < F; ++f) {
    T a = 0, b = 0;
    for (int i = 0; i < 3; ++i) {
      a += halfedge_value(c, alpha, 3 * f + i);
      b += halfedge_value(c, beta, 3 * f + i);
    }
    T d = abs_s(a) + abs_s(b);
    if (d > p.max_closedness_defect) p.max_closedness_defect = d;
  }
  return p;
}

template <class T>
FaceDistortion<T> face_distortion(const Complex& c, const std::vector<T>& sq_lengths,
                                  const CutParameterization<T>& uv) {
  const int F = c.num_faces();
  if (static_cast<int>(sq_lengths.size()) != c.num_edges() || static_cast<int>(uv.u.size()) != 3 * F)
    throw Error(ErrorCode::usage, "face_distortion: sizes do not match the complex");
  FaceDistortion<T> d;
  d.signed_area.resize(F);
  d.beltrami_abs.resize(F);
  d.scale.resize(F);
  for (int f = 0; f < F; ++f) {
    // Intrinsic layout: corner 0 at 0, corner 1 at l01 on the real axis, corner 2 above it.
    const T& s01 = sq_lengths[c.he_edge[3 * f]];
    const T& s12 = sq_lengths[c.he_edge[3 * f + 1]];
    const T& s20 = sq_lengths[c.he_edge[3 * f + 2]];
    T l01 = sqrt_s(s01);
    T area = triangle_area<T>(s01, s12, s20);
    Cx<T> z1{l01, T(0)};
    Cx<T> z2{(s01 + s20 - s12) / (T(2) * l01), T(2) * area / l01};
    Cx<T> w0{uv.u[3 * f], uv.v[3 * f]};
    Cx<T> w1 = Cx<T>{uv.u[3 * f + 1], uv.v[3 * f + 1]} - w0;
    Cx<T> w2 = Cx<T>{uv.u[3 * f + 2], uv.v[3 * f + 2]} - w0;
    // a z + b z̄ = w on both edge vectors: D = z1 z̄2 − z̄1 z2 (purely imaginary, −4i·area).
    Cx<T> D = z1 * z2.conj() - z1.conj() * z2;
    Cx<T> na = w1 * z2.conj() - w2 * z1.conj();
    Cx<T> nb = z1 * w2 - z2 * w1;
    T dn = D.norm();
    T a_abs = sqrt_s(na.norm() / dn), b_abs = sqrt_s(nb.norm() / dn);
    d.scale[f] = a_abs;
    d.beltrami_abs[f] = a_abs > 0 ? T(b_abs / a_abs) : std::numeric_limits<T>::infinity();
    d.signed_area[f] = (w1.re * w2.im - w1.im * w2.re) / T(2);
  }
  return d;
}

template <class T>
SurfaceParameterization<T> parameterize_surface(const Surface& surface, const ParameterizeOptions& options) {
  SurfaceParameterization<T> r;
  if (!surface.complex.orientable)
    throw Error(ErrorCode::non_orientable, "a non-orientable surface has no holomorphic forms");
  bool open = false;
  for (int e = 0; e < surface.complex.num_edges() && !open; ++e) open = surface.complex.is_boundary_edge(e);
  const Surface* work = &surface;
  if (open) {
    r.doubled = true;
    r.double_surface = double_surface(surface);
    work = &r.double_surface.surface;
  }
  r.complex = work->complex;
  r.sq_lengths = squared_lengths<T>(surface);
  if (r.doubled) r.sq_lengths = pull_back_edge_values(r.double_surface, r.sq_lengths);
  std::vector<double> lengths = work->squared_lengths_double();
  for (double& x : lengths) x = std::sqrt(x);
  BasisOptions bo;
  bo.root_vertex = std::min(std::max(options.root_vertex, 0), r.complex.num_vertices - 1);
  r.basis = compute_symplectic_basis(r.complex, lengths, bo);
  if (r.basis.genus == 0) throw Error(ErrorCode::usage, "genus 0: there are no holomorphic 1-forms");
  for (const Walk& w : r.basis.cycles) r.cycle_vertices.push_back(walk_vertices(r.complex, w));
  PeriodOptions po;
  po.harmonic.solver = options.solver;
  po.harmonic.estimate_condition = false;
  po.keep_harmonic_forms = true;
  r.periods = compute_period_matrices<T>(r.complex, r.sq_lengths, r.basis.dual_cochains, po);
  r.holomorphic = holomorphic_basis<T>(r.periods.H, r.periods.W, r.periods.harmonic_forms, options.method);
  const int E = r.complex.num_edges();
  for (int j = 0; j < r.basis.genus; ++j) {
    std::vector<T> a(E), b(E);
    for (int e = 0; e < E; ++e) {
      a[e] = r.holomorphic.forms_re(e, j);
      b[e] = r.holomorphic.forms_im(e, j);
    }
    r.uv.push_back(integrate_on_cut_surface<T>(r.complex, a, b));
  }
  return r;
}

#define PM_X(T)                                                                                     \
  template HolomorphicBasis<T> holomorphic_basis<T>(const PmMatrix<T>&, const PmMatrix<T>&,         \
                                                    const PmMatrix<T>&, HolomorphicMethod);         \
  template CutParameterization<T> integrate_on_cut_surface<T>(const Complex&, const std::vector<T>&, \
                                                              const std::vector<T>&);                \
  template FaceDistortion<T> face_distortion<T>(const Complex&, const std::vector<T>&,             \
                                                const CutParameterization<T>&);                    \
  template SurfaceParameterization<T> parameterize_surface<T>(const Surface&, const ParameterizeOptions&);
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
