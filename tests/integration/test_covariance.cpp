// Covariance of the energy period matrix under a change of symplectic basis, end to end: the bases
// computed from different roots of the greedy loops are related by an integer M ∈ Sp(2g, Z),
// read off exactly from the Kronecker-dual cochains of one basis evaluated on the cycles of the
// other (M_ij = <h_j, c'_i>, so c'_i = Σ_j M_ij c_j in homology), and the pipeline's Ω' equals
// M·Ω = (C + DΩ)(A + BΩ)⁻¹ (reduce/symplectic.hpp) to rounding. The compare search finds an
// equivalence as well (proofs/period-matrix.md §5, proofs/compare.md).
#include <cmath>

#include "generate/reference_surfaces.hpp"
#include "integration_util.hpp"
#include "reduce/symplectic.hpp"
#include "topology/symplectic.hpp"
#include "topology/walk.hpp"

using namespace pm;
using namespace integration;

namespace {

std::vector<double> lengths_of(const Surface& s) {
  std::vector<double> l = s.squared_lengths_double();
  for (double& x : l) x = std::sqrt(x);
  return l;
}

/// <h, walk>: the integer cochain summed along the walk.
std::int64_t pairing(const std::vector<std::int64_t>& h, const Walk& w) {
  std::int64_t sum = 0;
  for (const WalkStep& st : w) sum += st.dir * h[st.edge];
  return sum;
}

void check_root_covariance(const Surface& s, int genus, const std::vector<int>& roots) {
  const std::vector<double> lengths = lengths_of(s);
  AnalysisOptions o0;
  o0.root_vertex = roots[0];
  Analysis j0 = analyse(s, o0);
  BasisOptions b0;
  b0.root_vertex = roots[0];
  SymplecticBasis basis0 = compute_symplectic_basis(s.complex, lengths, b0);
  REQUIRE(basis0.genus == genus);
  const Omega omega0 = omega_of(j0);
  int changed_bases = 0;
  for (size_t k = 1; k < roots.size(); ++k) {
    const int root = roots[k];
    CAPTURE(root);
    AnalysisOptions o;
    o.root_vertex = root;
    Analysis j = analyse(s, o);
    CHECK(intersection_is_j(j, genus));
    BasisOptions b;
    b.root_vertex = root;
    SymplecticBasis basis = compute_symplectic_basis(s.complex, lengths, b);
    // the basis computed here is the one the pipeline used (generators: input numbering = identity)
    std::vector<std::vector<std::int64_t>> walks;
    for (const Walk& w : basis.cycles) {
      std::vector<int> vs = walk_vertices(s.complex, w);
      walks.emplace_back(vs.begin(), vs.end());
    }
    REQUIRE(walks == cycles_of(j));
    // the greedy loops from another root: another basis (else the test would prove nothing)
    CHECK(walks != cycles_of(j0));

    IntMatrix M(2 * genus, 2 * genus);
    for (int i = 0; i < 2 * genus; ++i)
      for (int c = 0; c < 2 * genus; ++c) M(i, c) = pairing(basis0.dual_cochains[c], basis.cycles[i]);
    REQUIRE(is_symplectic(M));
    // exact: the intersection numbers of the new cycles are M J Mᵀ = J
    const Omega omega = omega_of(j);
    const Omega predicted = apply_symplectic<double>(M, omega0);
    CHECK(relative_difference(predicted, omega) < 1e-12);
    if (M == IntMatrix::Identity(2 * genus, 2 * genus)) MESSAGE("genus " << genus << ", root " << root << ": same homology basis");
    else ++changed_bases;

    CompareResult<double> r = compare_energy(j0, j);
    CHECK(r.equivalent);
    CHECK_FALSE(r.mirror);
    CHECK(r.distance < 1e-10);
    REQUIRE(r.transform.rows() == 2 * genus);
    CHECK(is_symplectic(r.transform));
    // the transform found maps Ω to Ω' (it may differ from M by an automorphism of the surface)
    CHECK(relative_difference(apply_symplectic<double>(r.transform, omega0), omega) < 1e-10);
  }
  // at least one root gives another homology basis, so the covariance was exercised
  CHECK(changed_bases >= 1);
}

}  // namespace

TEST_CASE("greedy-loop roots 0, 17, 123: Omega' = M.Omega exactly, M from the dual cochains (genus 2)") {
  check_root_covariance(default_genus2_surface(), 2, {0, 17, 123});
}

TEST_CASE("greedy-loop roots: covariance on a genus-3 surface and a torus of revolution") {
  check_root_covariance(genus_surface(3, 5), 3, {0, 17, 123});
  check_root_covariance(torus_of_revolution(2.0, 1.0, 32, 16), 1, {0, 17, 123});
}
