// The real closed meshes of /work/shared/meshes (MANIFEST.md) through the whole pipeline: genus
// as in the manifest, canonical basis (intersection matrix J, 2g closed cycles), energy Ω
// symmetric (relative defect < 1e-10, checked on the printed matrix) with positive definite Im
// (λ_min > 0 and a Cholesky factorisation), the gwy symmetry defect reported and finite, and the
// energy Ω reported by the pipeline equal to the methods.energy one. Each TEST_CASE is decorated
// with doctest::skip(pm::test::absent(...)), so a missing mesh is a doctest skip.
#pragma once
#include <cmath>
#include <string>

#include "integration_util.hpp"
#include "../test_support.hpp"

namespace integration {

struct RealMesh {
  const char* file;
  int genus;
};

inline void check_real_mesh(const RealMesh& m) {
  const std::string path = std::string(PM_SHARED_DIR) + "/meshes/" + m.file;
  const std::string name = m.file;
  CAPTURE(name);
  auto t0 = std::chrono::steady_clock::now();
  std::vector<pm::Surface> surfaces = pm::load_surfaces(path);
  REQUIRE(surfaces.size() == 1);
  pm::Analysis c = analyse(surfaces[0]);
  const double seconds = seconds_since(t0);
  MESSAGE(name << ": genus " << m.genus << ", " << surfaces[0].complex.num_faces() << " faces, " << seconds
                  << " s (load + analyze)");
  CHECK(c.genus == m.genus);
  CHECK(c.boundary_loops == 0);
  CHECK(c.betti[1] == 2 * m.genus);
  REQUIRE(c.cycles.size() == static_cast<size_t>(2 * m.genus));
  for (const auto& cyc : cycles_of(c)) CHECK((cyc.size() >= 2 && cyc.front() == cyc.back()));
  CHECK(intersection_is_j(c, m.genus));

  const Omega energy = omega_of(c);
  CHECK(energy.rows() == m.genus);
  CHECK(c.omega() == c.omega(pm::Method::energy));
  CHECK(symmetry_defect(energy) < 1e-10);
  const double lmin = lambda_min_im(energy);
  CHECK(lmin > 0);
  Eigen::MatrixXd y = (energy.im + energy.im.transpose()) / 2;
  CHECK(Eigen::LLT<Eigen::MatrixXd>(y).info() == Eigen::Success);
  const pm::MethodDiagnostics& ed = c.method_result(pm::Method::energy).diagnostics;
  CHECK(ed.lambda_min_im > 0);
  // the diagnostics' λ_min is the one of the printed matrix (to the printed 6 digits)
  CHECK(std::fabs(std::stod(ed.text.lambda_min_im) - lmin) <= 1e-5 * std::fabs(lmin));

  const pm::MethodDiagnostics& gd = c.method_result(pm::Method::gwy).diagnostics;
  REQUIRE(gd.present);
  const double gwy_defect = gd.symmetry_defect;
  CHECK(std::isfinite(gwy_defect));
  CHECK(gwy_defect >= 0);
  MESSAGE(name << ": energy lambda_min(Im) = " << lmin << ", gwy symmetry defect = " << gwy_defect
                  << ", energy symmetry defect = " << symmetry_defect(energy));
}

}  // namespace integration
