// The period matrix is a conformal invariant of the surface: it does not change under rigid
// motions and scaling of the embedding (the cotan weights are scale-invariant functions of the
// edge lengths), and does not depend on the labels of vertices and faces. Through the whole
// pipeline (pm::analyze): the same cycles give the same Ω to rounding; the program's own
// basis may change (ties in the greedy loops), so computed Ω are compared up to Sp(2g, Z).
#include <cmath>

#include "generate/reference_surfaces.hpp"
#include "integration_util.hpp"

using namespace pm;
using namespace integration;

namespace {

/// Rotation about the unit axis (1, 2, 3)/sqrt(14) by 0.7 rad, then translation, then scale.
Surface moved(const Surface& s, double scale, std::array<double, 3> shift) {
  const double n = std::sqrt(14.0), x = 1 / n, y = 2 / n, z = 3 / n, c = std::cos(0.7), si = std::sin(0.7), t = 1 - c;
  const double R[3][3] = {{t * x * x + c, t * x * y - si * z, t * x * z + si * y},
                          {t * x * y + si * z, t * y * y + c, t * y * z - si * x},
                          {t * x * z - si * y, t * y * z + si * x, t * z * z + c}};
  Surface m = s;
  m.position_text.clear();  // the text no longer describes the moved positions
  for (auto& p : m.positions) {
    std::array<double, 3> q{};
    for (int i = 0; i < 3; ++i) q[i] = scale * (R[i][0] * p[0] + R[i][1] * p[1] + R[i][2] * p[2] + shift[i]);
    p = q;
  }
  return m;
}

void check_motion_invariance(const Surface& s, int genus) {
  Analysis ref = analyse(s);
  REQUIRE(ref.genus == genus);
  const Omega ref_energy = omega_of(ref), ref_gwy = omega_of(ref, "gwy");
  AnalysisOptions same_cycles;
  same_cycles.cycles = cycles_of(ref);
  struct Motion {
    const char* name;
    double scale;
    std::array<double, 3> shift;
  };
  for (const Motion& m : {Motion{"rotation + translation", 1.0, {3.25, -1.5, 0.125}},
                          Motion{"rotation + translation + scale 1e-3", 1e-3, {-7.0, 2.0, 11.0}},
                          Motion{"rotation + translation + scale 1e3", 1e3, {0.5, 0.25, -4.0}}}) {
    const std::string name = m.name;
    CAPTURE(name);
    Surface t = moved(s, m.scale, m.shift);
    // 1. the original cycles: the same Ω (energy and gwy) up to rounding
    Analysis fixed = analyse(t, same_cycles);
    CHECK(intersection_is_j(fixed, genus));
    CHECK(relative_difference(omega_of(fixed), ref_energy) < 1e-12);
    CHECK(relative_difference(omega_of(fixed, "gwy"), ref_gwy) < 1e-12);
    // 2. the program's own basis: Sp(2g, Z)-equivalent to the original Ω, not mirrored
    Analysis own = analyse(t);
    CHECK(intersection_is_j(own, genus));
    CompareResult<double> r = compare_energy(ref, own);
    CHECK(r.equivalent);
    CHECK_FALSE(r.mirror);
    CHECK(r.distance < 1e-10);
    if (cycles_of(own) == cycles_of(ref)) CHECK(relative_difference(omega_of(own), ref_energy) < 1e-12);
    else MESSAGE(name << ": the greedy basis changed (ties in edge lengths); compared up to Sp(2g,Z)");
  }
}

/// The surface with vertices renumbered by `perm` (new index perm[v]), faces listed in the order
/// of `face_perm` and each face's corners rotated cyclically by f mod 3 (orientation kept).
Surface relabelled(const Surface& s, const std::vector<int>& perm, const std::vector<int>& face_perm) {
  TriangleSoup soup = soup_of(s);
  std::vector<std::array<double, 3>> pos(soup.positions.size());
  for (size_t v = 0; v < pos.size(); ++v) pos[perm[v]] = soup.positions[v];
  std::vector<std::array<int, 3>> faces;
  for (size_t k = 0; k < face_perm.size(); ++k) {
    const auto& f = soup.faces[face_perm[k]];
    const int r = static_cast<int>(k % 3);
    faces.push_back({perm[f[r]], perm[f[(r + 1) % 3]], perm[f[(r + 2) % 3]]});
  }
  std::vector<Surface> out = surfaces_from_triangles(pos, faces);
  REQUIRE(out.size() == 1);
  return out[0];
}

void check_relabelling_invariance(const Surface& s, int genus, std::uint64_t seed) {
  REQUIRE(s.input_vertex.size() == static_cast<size_t>(s.complex.num_vertices));
  for (int v = 0; v < s.complex.num_vertices; ++v) REQUIRE(s.input_vertex[v] == v);  // generators: identity
  Analysis ref = analyse(s);
  const std::vector<int> perm = fixed_permutation(s.complex.num_vertices, seed);
  const std::vector<int> face_perm = fixed_permutation(s.complex.num_faces(), seed + 1);
  Surface t = relabelled(s, perm, face_perm);
  CHECK(t.complex.num_vertices == s.complex.num_vertices);
  CHECK(t.complex.num_edges() == s.complex.num_edges());

  // 1. its own basis: Ω is Sp(2g, Z)-equivalent (same orientation)
  Analysis own = analyse(t);
  CHECK(intersection_is_j(own, genus));
  CompareResult<double> r = compare_energy(ref, own);
  CHECK(r.equivalent);
  CHECK_FALSE(r.mirror);
  CHECK(r.distance < 1e-10);

  // 2. the original cycles carried along the labels: the same Ω, energy and gwy
  AnalysisOptions carried;
  for (auto c : cycles_of(ref)) {
    for (auto& v : c) v = perm[v];
    carried.cycles.push_back(c);
  }
  Analysis mapped = analyse(t, carried);
  CHECK(intersection_is_j(mapped, genus));
  // the reported cycles are the mapped ones (input numbering of the relabelled mesh)
  CHECK(cycles_of(mapped) == carried.cycles);
  CHECK(relative_difference(omega_of(mapped), omega_of(ref)) < 1e-12);
  CHECK(relative_difference(omega_of(mapped, "gwy"), omega_of(ref, "gwy")) < 1e-12);
  CHECK(relative_difference(omega_of(mapped, "gwy_reading2"), omega_of(ref, "gwy_reading2")) < 1e-12);
}

}  // namespace

TEST_CASE("rigid motion and scaling: the default genus-2 surface") {
  check_motion_invariance(default_genus2_surface(), 2);
}

TEST_CASE("rigid motion and scaling: a torus of revolution") {
  check_motion_invariance(torus_of_revolution(2.0, 1.0, 32, 16), 1);
}

TEST_CASE("vertex and face relabelling: the default genus-2 surface") {
  check_relabelling_invariance(default_genus2_surface(), 2, 20241214);
}

TEST_CASE("vertex and face relabelling: a genus-3 surface and a torus of revolution") {
  check_relabelling_invariance(genus_surface(3, 5), 3, 7);
  check_relabelling_invariance(torus_of_revolution(3.0, 1.0, 24, 12), 1, 99);
}
