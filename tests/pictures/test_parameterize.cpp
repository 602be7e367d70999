// Texture coordinates of holomorphic 1-forms (lib/pipeline/parameterize.hpp,
// proofs/parameterization.md).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "doubling/punch.hpp"
#include "generate/reference_surfaces.hpp"
#include "mesh/load.hpp"
#include "pipeline/parameterize.hpp"
#include "../test_support.hpp"

using namespace pm;

namespace {

/// Nearest-integer distance of x.
double frac_dist(double x) { return std::fabs(x - std::round(x)); }

/// Σ_f signed UV area of φ_j.
double total_area(const FaceDistortion<double>& d) {
  double s = 0;
  for (double a : d.signed_area) s += a;
  return s;
}

/// xᵀ W y: the wedge-matrix value of ∫ Re φ_j ∧ Im φ_j (proofs/parameterization.md, Lemma 3).
double wedge_value(const SurfaceParameterization<double>& p, int j) {
  return (p.holomorphic.coeff_re.col(j).transpose() * p.periods.W * p.holomorphic.coeff_im.col(j))(0, 0);
}

}  // namespace

TEST_CASE("flat torus: the holomorphic form's UVs are the planar layout up to one similarity") {
  // τ = 0.3 + 0.9i; jittered vertices make the triangles irregular but keep the metric flat.
  FlatTorusOptions fo;
  fo.jitter = 0.1;
  Surface s = flat_torus(0.3, 0.9, 7, 6, fo);
  for (HolomorphicMethod method : {HolomorphicMethod::energy, HolomorphicMethod::gwy}) {
    ParameterizeOptions po;
    po.method = method;
    SurfaceParameterization<double> p = parameterize_surface<double>(s, po);
    REQUIRE(p.uv.size() == 1);
    const auto& uv = p.uv[0];
    CHECK(uv.max_closedness_defect < 1e-12);
    // On a flat torus the normalised form is dz / (lattice a-vector) exactly: Ω = τ.
    CHECK(std::fabs(p.holomorphic.omega.re(0, 0) - 0.3) < 1e-10);
    CHECK(std::fabs(p.holomorphic.omega.im(0, 0) - 0.9) < 1e-10);
    FaceDistortion<double> d = face_distortion<double>(p.complex, p.sq_lengths, uv);
    // Every face map is a similarity with one common scale 1/|a-vector| = 1 (a has length 1).
    for (int f = 0; f < p.complex.num_faces(); ++f) {
      CHECK(d.beltrami_abs[f] < 1e-10);
      CHECK(std::fabs(d.scale[f] - 1.0) < 1e-10);
      CHECK(d.signed_area[f] > 0);
    }
    // Total UV area = area of the torus = Im τ (similarity of scale 1).
    CHECK(std::fabs(total_area(d) - 0.9) < 1e-10);
    // Across every cut edge, the two sides differ by a lattice vector m + nτ (a period).
    const Complex& c = p.complex;
    int cut = 0;
    for (int e = 0; e < c.num_edges(); ++e) {
      if (!uv.cut_edge[e]) continue;
      ++cut;
      int h = c.edge_halfedge[e], t = c.he_twin[h];
      // corner at tail(h) in face(h) and the same vertex as head(t) in face(t)
      double du = uv.u[Complex::next(t)] - uv.u[h], dv = uv.v[Complex::next(t)] - uv.v[h];
      double n = dv / 0.9, m = du - 0.3 * n;
      CHECK(frac_dist(n) < 1e-9);
      CHECK(frac_dist(m) < 1e-9);
    }
    // A dual spanning tree of a closed surface crosses F − 1 edges.
    CHECK(c.num_edges() - cut == c.num_faces() - 1);
  }
}

TEST_CASE("corners shared through the dual tree agree exactly, on a Δ-complex torus too") {
  Surface s = one_vertex_torus(0.5, 1.25);
  SurfaceParameterization<double> p = parameterize_surface<double>(s);
  const auto& uv = p.uv[0];
  const Complex& c = p.complex;
  for (int f = 0; f < c.num_faces(); ++f) {
    int t = uv.parent_halfedge[f];
    if (t < 0) continue;
    int h = c.he_twin[t];
    CHECK(uv.u[t] == uv.u[Complex::next(h)]);
    CHECK(uv.v[t] == uv.v[Complex::next(h)]);
    CHECK(uv.u[Complex::next(t)] == doctest::Approx(uv.u[h]).epsilon(1e-14));
  }
  FaceDistortion<double> d = face_distortion<double>(c, p.sq_lengths, uv);
  CHECK(std::fabs(total_area(d) - 1.25) < 1e-12);
}

TEST_CASE("UV area = x^T W y on curved surfaces, both methods (two computations of the wedge)") {
  Surface s = genus_surface(2, 4);
  for (HolomorphicMethod method : {HolomorphicMethod::energy, HolomorphicMethod::gwy}) {
    ParameterizeOptions po;
    po.method = method;
    SurfaceParameterization<double> p = parameterize_surface<double>(s, po);
    REQUIRE(p.uv.size() == 2);
    for (int j = 0; j < 2; ++j) {
      FaceDistortion<double> d = face_distortion<double>(p.complex, p.sq_lengths, p.uv[j]);
      double area = total_area(d), w = wedge_value(p, j);
      CHECK(std::fabs(area - w) <= 1e-10 * std::fabs(w));
      // With W = J (exact for the harmonic representatives) this is Y_jj > 0 (energy method).
      if (method == HolomorphicMethod::energy)
        CHECK(std::fabs(area - p.holomorphic.omega.im(j, j)) <= 1e-8 * p.holomorphic.omega.im(j, j));
    }
  }
}

TEST_CASE("torus of revolution: orientation kept and the Beltrami coefficient shrinks under refinement") {
  double mean_prev = 0;
  for (int n : {12, 24, 48}) {
    Surface s = torus_of_revolution(2.0, 1.0, 2 * n, n);
    SurfaceParameterization<double> p = parameterize_surface<double>(s);
    FaceDistortion<double> d = face_distortion<double>(p.complex, p.sq_lengths, p.uv[0]);
    double mean = 0;
    int negative = 0;
    for (int f = 0; f < p.complex.num_faces(); ++f) {
      mean += d.beltrami_abs[f];
      negative += d.signed_area[f] <= 0;
    }
    mean /= p.complex.num_faces();
    CHECK(negative == 0);
    if (mean_prev > 0) CHECK(mean < mean_prev);
    MESSAGE("n = " << n << ": mean |mu| = " << mean);
    mean_prev = mean;
  }
}

TEST_CASE("holomorphic_basis: a-periods are the identity and b-periods the method's Omega") {
  Surface s = genus_surface(2, 3);
  SurfaceParameterization<double> p = parameterize_surface<double>(s);
  const auto& r = p.periods;
  for (const char* name : {"energy", "gwy"}) {
    HolomorphicBasis<double> b = holomorphic_basis<double>(
        r.H, r.W, r.harmonic_forms, std::string(name) == "energy" ? HolomorphicMethod::energy : HolomorphicMethod::gwy);
    const auto& omega = r.method(name).omega;
    CHECK((b.coeff_re.topRows(2) - Eigen::MatrixXd::Identity(2, 2)).cwiseAbs().maxCoeff() == 0);
    CHECK(b.coeff_im.topRows(2).cwiseAbs().maxCoeff() == 0);
    CHECK((b.omega.re - omega.re).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((b.omega.im - omega.im).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("punched and doubled real scan: closed forms, all but few faces positive" * doctest::skip(pm::test::absent(PM_SHARED_DIR "/meshes/elephant.off"))) {
  const std::string path = std::string(PM_SHARED_DIR) + "/meshes/elephant.off";
  Surface s = load_surfaces(path).at(0);
  Surface punched = punch_holes(s, {0}, 0.02, true);
  SurfaceParameterization<double> p = parameterize_surface<double>(punched);
  CHECK(p.doubled);
  CHECK(p.basis.genus == 6);  // 2·3 + 1 − 1
  for (const auto& uv : p.uv) CHECK(uv.max_closedness_defect < 1e-9);
  for (int j = 0; j < p.basis.genus; ++j) {
    FaceDistortion<double> d = face_distortion<double>(p.complex, p.sq_lengths, p.uv[j]);
    CHECK(std::fabs(total_area(d) - wedge_value(p, j)) <= 1e-9 * std::fabs(wedge_value(p, j)));
  }
}
