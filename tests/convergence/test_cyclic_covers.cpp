// Cyclic covers y^n = prod (x - e_k)^{a_k} on the sphere: period matrices against values known
// independently (proofs/reference-surfaces.md, "Cyclic covers of the sphere", C5 and C6) and
// against SageMath.
#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <numbers>

#include "../generate/sphere_points.hpp"
#include "generate/reference_surfaces.hpp"
#include "json/json.hpp"
#include "period_helpers.hpp"

using namespace pm;
using namespace pm::test;

namespace {
constexpr double pi = std::numbers::pi;
using C = std::complex<double>;

ComplexMatrix<double> sage(const std::string& name) {
  const std::string path = std::string(PM_SHARED_DIR) + "/reference/riemann_matrices.json";
  if (!std::filesystem::exists(path)) return {};
  for (const ReferenceCurve& c : read_reference_curves(path))
    if (c.name == name) return period_matrix_from_text<double>(c.riemann_matrix);
  return {};
}
}  // namespace

TEST_CASE("cyclic cover, rigid curves: y^3 = x (x - 1) and y^3 = x^3 - 1 have tau = exp(2 pi i / 3) on every mesh") {
  // The deck transformation is an isometry of the mesh with fixed points, of order 3: the discrete
  // modulus is a fixed point of its action on the upper half plane, which is omega alone (C5).
  ComplexMatrix<double> omega{RealMatrix<double>(1, 1), RealMatrix<double>(1, 1)};
  omega.re(0, 0) = -0.5;
  omega.im(0, 0) = std::sqrt(3.0) / 2;
  for (const auto& b : {points({C(0, 0), C(1, 0)}), roots_of_unity(3), points({C(0.3, 0.2), C(-2, 1), C(5, -1)})})
    for (auto [coarse, K] : {std::pair{30, 0}, std::pair{30, 2}, std::pair{200, 0}}) {
      Surface s = cyclic_sphere_cover(cyclic_curve(b, {}, 3), coarse, K);
      double d = distance(omega_of(s), omega);
      CAPTURE(coarse);
      CAPTURE(K);
      CHECK(d < 1e-11);
    }
}

TEST_CASE("cyclic cover, rigid curves: Klein quartic and y^5 = x (x - 1) agree across resolutions, y^2 = x^5 - 1 converges to the latter at order >= 1.9") {
  // Three branch points: the curve has no moduli, and the discrete period matrix is the fixed
  // point of the deck transformation's symplectic action (C5), whatever the mesh.
  const CyclicCurve klein = cyclic_curve(points({C(0, 0), C(1, 0)}), {1, 2}, 7);
  const auto k0 = omega_of(cyclic_sphere_cover(klein, 30, 0)), k2 = omega_of(cyclic_sphere_cover(klein, 30, 2));
  CHECK(distance(k0, k2) < 1e-11);
  CHECK(distance(k0, omega_of(cyclic_sphere_cover(klein, 97, 1))) < 1e-11);
  const CyclicCurve quintic = cyclic_curve(points({C(0, 0), C(1, 0)}), {}, 5);  // y^5 = x (x - 1) = (x - 1/2)^2 - 1/4
  const auto q0 = omega_of(cyclic_sphere_cover(quintic, 30, 0)), q2 = omega_of(cyclic_sphere_cover(quintic, 30, 2));
  CHECK(distance(q0, q2) < 1e-11);
  // w = x - 1/2: w^2 = y^5 + 1/4, the hyperelliptic curve branched at the fifth roots of -1/4 and
  // inf, isomorphic to y^2 = x^5 - 1 (scale x): the hyperelliptic generator converges to q2.
  std::vector<double> err;
  std::vector<long long> faces;
  for (int K = 1; K <= 3; ++K) {
    Surface s = hyperelliptic_sphere_cover(roots_of_unity(5), 40, K);
    faces.push_back(s.complex.num_faces());
    err.push_back(distance(omega_of(s), q2));
  }
  CAPTURE(err[0]);
  CAPTURE(err[1]);
  CAPTURE(err[2]);
  CHECK(rate(err[0], err[1], faces[0], faces[1]) >= 1.9);
  CHECK(rate(err[1], err[2], faces[1], faces[2]) >= 1.9);
  CHECK(err[2] < 1e-4);
  const auto ref = sage("g3_klein_quartic");
  if (ref.re.rows() == 0) {
    MESSAGE("skipped the SageMath check: ../shared/reference is absent");
    return;
  }
  CHECK(distance(k2, ref) < 1e-11);
}

TEST_CASE("cyclic cover: the Fermat quartic two ways (4th roots of unity, and 0, 1, -1, inf) converge together at order >= 1.9") {
  // y^4 = 1 - x^4 and y^4 = x (x^2 - 1) are the same curve (C6): their meshes differ, their
  // discrete period matrices converge to one limit. 40 coarse vertices: Fibonacci neighbourhoods
  // of the branch points; 80: the hexagon fans of C7.
  const CyclicCurve a = cyclic_curve(roots_of_unity(4), {}, 4), b = cyclic_curve(points({C(0, 0), C(1, 0), C(-1, 0)}), {}, 4);
  const auto ref = sage("g3_fermat_quartic");
  for (int coarse : {40, 80}) {
  CAPTURE(coarse);
  std::vector<double> gap, to_sage;
  std::vector<long long> faces;
  for (int K = 1; K <= 3; ++K) {
    Surface sa = cyclic_sphere_cover(a, coarse, K), sb = cyclic_sphere_cover(b, coarse, K);
    auto oa = omega_of(sa);
    faces.push_back(sa.complex.num_faces());
    gap.push_back(distance(oa, omega_of(sb)));
    if (ref.re.rows() == 3) to_sage.push_back(distance(oa, ref));
  }
  CAPTURE(gap[0]);
  CAPTURE(gap[1]);
  CAPTURE(gap[2]);
  CHECK(rate(gap[1], gap[2], faces[1], faces[2]) >= 1.9);
  CHECK(gap[2] < (coarse == 40 ? 2e-4 : 2e-5));
  if (to_sage.empty()) {
    MESSAGE("skipped the SageMath check: ../shared/reference is absent");
    continue;
  }
  CAPTURE(to_sage[1]);
  CAPTURE(to_sage[2]);
  CHECK(rate(to_sage[1], to_sage[2], faces[1], faces[2]) >= 1.9);
  CHECK(to_sage[2] < (coarse == 40 ? 1.5e-4 : 6e-6));  // 19456 and 39936 faces
  }
}
