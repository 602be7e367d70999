// The real closed meshes of /work/shared/meshes (MANIFEST.md) through the whole pipeline: genus
// as in the manifest, canonical basis (intersection matrix J, 2g closed cycles), energy Ω
// symmetric (relative defect < 1e-10, checked on the printed matrix) with positive definite Im
// (λ_min > 0 and a Cholesky factorisation), the gwy symmetry defect reported and finite, and the
// energy Ω reported by the pipeline equal to the methods.energy one. Skips with a message when
// /work/shared is absent.
#pragma once
#include <cmath>
#include <string>

#include "integration_util.hpp"

namespace integration {

struct RealMesh {
  const char* file;
  int genus;
};

inline void check_real_mesh(const RealMesh& m) {
  const std::string path = std::string(PM_SHARED_DIR) + "/meshes/" + m.file;
  if (!std::filesystem::exists(path)) {
    MESSAGE("skipped: " << path << " absent");
    return;
  }
  const std::string name = m.file;
  CAPTURE(name);
  auto t0 = std::chrono::steady_clock::now();
  std::vector<pm::Surface> surfaces = pm::load_surfaces(path);
  REQUIRE(surfaces.size() == 1);
  pm::JsonValue c = analyse(surfaces[0]);
  const double seconds = seconds_since(t0);
  MESSAGE(name << ": genus " << m.genus << ", " << surfaces[0].complex.num_faces() << " faces, " << seconds
                  << " s (load + period_json)");
  CHECK(std::stoi(c.at("genus").number_text()) == m.genus);
  CHECK(std::stoi(c.at("boundary_loops").number_text()) == 0);
  const auto& betti = c.at("betti").as_array();
  CHECK(std::stoi(betti[1].number_text()) == 2 * m.genus);
  REQUIRE(c.at("cycles").as_array().size() == static_cast<size_t>(2 * m.genus));
  for (const auto& cyc : cycles_of(c)) CHECK((cyc.size() >= 2 && cyc.front() == cyc.back()));
  CHECK(intersection_is_j(c, m.genus));

  const Omega energy = omega_of(c);
  CHECK(energy.rows() == m.genus);
  CHECK(pm::read_period_matrix_json(c).re == pm::read_period_matrix_json(c.at("methods").at("energy")).re);
  CHECK(symmetry_defect(energy) < 1e-10);
  const double lmin = lambda_min_im(energy);
  CHECK(lmin > 0);
  Eigen::MatrixXd y = (energy.im + energy.im.transpose()) / 2;
  CHECK(Eigen::LLT<Eigen::MatrixXd>(y).info() == Eigen::Success);
  const pm::JsonValue& ed = c.at("methods").at("energy").at("diagnostics");
  CHECK(decimal(ed.at("lambda_min_im")) > 0);
  // the diagnostics' λ_min is the one of the printed matrix (to the printed 6 digits)
  CHECK(std::fabs(decimal(ed.at("lambda_min_im")) - lmin) <= 1e-5 * std::fabs(lmin));

  const pm::JsonValue& gd = c.at("methods").at("gwy").at("diagnostics");
  REQUIRE(gd.find("symmetry_defect") != nullptr);
  const double gwy_defect = decimal(gd.at("symmetry_defect"));
  CHECK(std::isfinite(gwy_defect));
  CHECK(gwy_defect >= 0);
  MESSAGE(name << ": energy lambda_min(Im) = " << lmin << ", gwy symmetry defect = " << gwy_defect
                  << ", energy symmetry defect = " << symmetry_defect(energy));
}

}  // namespace integration
