// periodmatrix: deterministic generators of reference surfaces with known conformal invariants.
//
// Every generator returns a connected pm::Surface whose faces are counter-clockwise for the
// stated orientation (embedded closed surfaces: the outward normal; planar meshes: +z; intrinsic
// meshes: the orientation of the plane they are cut from). input_vertex / input_face are the
// identity numbering. Intrinsic surfaces fill edge_sq_lengths (and edge_sq_length_text where the
// squared lengths are exact rationals); embedded ones fill positions.
//
// Intersection convention: gamma_i . gamma_j = +1 when (tangent gamma_i, tangent gamma_j) is a
// positively oriented frame at the crossing. Every "a", "b" stated below satisfies a . b = +1,
// and tau = (integral over b of omega) / (integral over a of omega) for the holomorphic 1-form.
// Derivations: proofs/reference-surfaces.md.
#pragma once
#include <array>
#include <complex>
#include <cstdint>
#include <string>
#include <vector>

#include "core/complex.hpp"

namespace pm {

// ----------------------------------------------------------------------------------------------
// Flat tori (intrinsic)

/// How each grid cell of a flat torus is split into two triangles.
enum class DiagonalPattern {
  uniform,      ///< every cell along the diagonal (i,j)-(i+1,j+1)
  alternating,  ///< checkerboard: (i+j) even as uniform, odd along (i+1,j)-(i,j+1)
  random        ///< each cell chooses by the seeded generator (deterministic for a seed)
};

struct FlatTorusOptions {
  /// Each vertex moves by up to `jitter` grid steps in each lattice direction (uniform, seeded).
  /// Must be in [0, 0.125): that bound keeps every triangle positively oriented.
  double jitter = 0.0;
  std::uint64_t seed = 1;  ///< seed of the generator used for jitter and random diagonals
  DiagonalPattern diagonals = DiagonalPattern::uniform;
  /// Builds the grid on the lattice basis (1, tau + shear) instead of (1, tau): the same torus
  /// (same lattice), but for |shear| >= 1 long obtuse triangles (a non-Delaunay triangulation).
  int shear = 0;
};

/// The flat torus C / (Z + tau Z) as an intrinsic Δ-complex: an n x m grid on the lattice basis
/// (1, tau + shear), each cell split into two triangles; squared edge lengths come from the
/// lattice vectors (plus jitter). V = n m, E = 3 n m, F = 2 n m; n, m >= 1 (n = m = 1 is a
/// 1-vertex torus). Orientation: that of C. Cycles: a = the grid row j = 0 (translation by 1),
/// b = the grid column i = 0 (translation by tau + shear); a . b = +1 and the modulus in this
/// basis is exactly tau + shear (proofs/reference-surfaces.md, "Flat tori"). Total area Im tau.
/// edge_sq_length_text holds the exact rational squared lengths of this double input (every
/// double is a binary rational). Requires tau_im > 0. Throws Error(usage) on bad arguments.
Surface flat_torus(double tau_re, double tau_im, int n, int m, const FlatTorusOptions& options = {});

/// Same, with tau given exactly as text: an integer, "p/q", or a decimal ("0.5", "-1.25e-1").
/// edge_sq_length_text then holds the exact squared lengths of the flat metric of this exact tau
/// (with jitter, the jittered positions are exact binary rationals too). E.g. tau = "1/2" + i "1".
Surface flat_torus(const std::string& tau_re, const std::string& tau_im, int n, int m,
                   const FlatTorusOptions& options = {});

/// The 1-vertex Δ-complex torus: the parallelogram [0, 1, 1 + tau, tau] cut along its diagonal
/// 0 -> 1 + tau; 1 vertex, 3 loop edges, 2 triangles. Same a, b and modulus as flat_torus.
Surface one_vertex_torus(double tau_re, double tau_im);
Surface one_vertex_torus(const std::string& tau_re, const std::string& tau_im);

/// Parses an exact rational ("p/q", integer or decimal) and returns its shortest exact text
/// "p/q" (or "p"). Throws Error(usage) when the text is not such a number.
std::string canonical_rational_text(const std::string& text);

// ----------------------------------------------------------------------------------------------
// Embedded closed surfaces

/// The image of an embedded surface under the inversion p -> c + (p - c) / |p - c|^2 of R^3 in the
/// unit sphere about c: a conformal (anti-conformal on R^3, orientation-reversing) map, so with the
/// faces reversed to stay outward the image is conformally the same surface (same period matrix).
/// Simplicial embedded input with no vertex at c; Error(usage) otherwise.
Surface mobius_invert(const Surface& surface, const std::array<double, 3>& center);

/// Torus of revolution ((R + r cos v) cos u, (R + r cos v) sin u, r sin v), u = 2 pi i / n_u,
/// v = 2 pi j / n_v, cells split along (i,j)-(i+1,j+1). Faces are counter-clockwise for the
/// outward normal, because d/du x d/dv is outward. a = parallel (u increasing), b = meridian
/// (v increasing); a . b = +1; exact modulus tau = i r / sqrt(R^2 - r^2) (R = 2, r = 1:
/// j = 54000). Requires R > r > 0, n_u, n_v >= 3.
Surface torus_of_revolution(double R, double r, int n_u, int n_v);

/// An embedded closed surface of genus g >= 1: the boundary of a rounded slab over the planar
/// domain D = rectangle [0, 2g] x [-1, 1] with its 4 corners rounded (radius 1/2), minus the g
/// disks |p - (2k+1, 0)| <= 1/2. Top face at z = +1/4, bottom at z = -1/4, joined along every
/// boundary loop of D by a half-circle wall of radius 1/4 bulging out of D, so the surface is
/// C^1-like (smooth up to its polyhedral approximation). D is meshed by g structured log-polar
/// rings (4 * resolution rays per hole, geometric layers), so triangles are nearly
/// right-isosceles: min angle ~26 degrees at every resolution. Faces are counter-clockwise for
/// the outward normal. Embedded, deterministic; about (18.5 g + 1.5) resolution^2 faces
/// (g = 2: resolution 10 gives 3.7k faces, 163 about 1M). Requires 2 <= resolution <= 5000.
Surface genus_surface(int genus, int resolution);

/// The CLI's built-in surface: genus_surface(2, 10), 3680 faces.
Surface default_genus2_surface();

// ----------------------------------------------------------------------------------------------
// Planar open meshes (z = 0, faces counter-clockwise for +z)

/// The annulus r1 <= |z| <= r2: n_angular rays, radii r1 (r2/r1)^(k / n_radial) (geometric, so
/// cells are conformally uniform), cells split along their shorter diagonal. Two boundary loops.
/// Its double has tau = i log(r2/r1) / pi with a = a circle |z| = const traversed
/// counter-clockwise on the top sheet and b = the radial cycle running inward on the top sheet and
/// outward on the bottom sheet (proofs/reference-surfaces.md, "Doubled annulus").
/// Requires 0 < r1 < r2, n_radial >= 1, n_angular >= 3.
Surface planar_annulus(double r1, double r2, int n_radial, int n_angular);

/// A round hole of disk_with_holes.
struct DiskHole {
  std::array<double, 2> center;
  double radius;
};

/// The unit disk minus the given closed round holes, meshed in z = 0 with mesh size
/// h = 1 / resolution: every circle sampled uniformly (at least 16 samples outside, 8 per hole,
/// spacing <= h, counter-clockwise from angle 0), interior points on a triangular lattice of
/// spacing h kept at distance >= 0.75 h from every circle, Delaunay triangulation, triangles
/// inside holes or outside the disk dropped. Boundary vertices lie on the circles; the result
/// tiles the polygon with these vertices exactly. 1 + holes.size() boundary loops; holes = one
/// concentric hole of radius r is an annulus (double: tau = i log(1/r) / pi, see planar_annulus).
/// Requires resolution in [4, 4000], each hole inside the disk with a gap >= 2h to the circle
/// and to every other hole, radius >= h; otherwise Error(usage).
Surface disk_with_holes(const std::vector<DiskHole>& holes, int resolution);

// ----------------------------------------------------------------------------------------------
// The regular octagon (intrinsic, genus 2, Bolza curve)

/// The Euclidean regular octagon with vertices e^{i pi (2k+1)/8} (circumradius 1, area 2 sqrt 2),
/// opposite sides glued by translation: a closed flat genus-2 surface whose 8 corners are one
/// vertex, a cone point of angle 6 pi; conformally the Bolza curve y^2 = x^5 - x
/// (proofs/reference-surfaces.md, "Regular octagon"). Triangulation: the fan of 8 triangles at
/// the centre, each split into 4^refinement triangles by midpoint subdivision; then, for
/// grading > 1, every point within distance 0.45 * side of a corner A moves radially to
/// A + (p - A) (|p - A| / (0.45 side))^(grading - 1), refining towards the cone point. Lengths come
/// from the planar coordinates, so the metric is exactly the flat octagon metric. Orientation:
/// that of the plane. refinement 0: V = 2, E = 12, F = 8. Requires 0 <= refinement <= 10,
/// grading >= 1.
Surface regular_octagon_surface(int refinement, double grading = 1.0);

// ----------------------------------------------------------------------------------------------
// Hyperelliptic curves (intrinsic)

/// The hyperelliptic curve y^2 = prod_k (x - e_k) (an even number >= 2 of distinct finite branch
/// points; infinity is not one; genus (#e - 2) / 2) as a polyhedral double cover. Base: the
/// affinely normalised points xi_k = (e_k - c) / S (c their mean, S their largest distance to c)
/// lie in the unit disk; the base sphere is the regular N-gon inscribed in |xi| = 3, doubled
/// (glued to its mirror copy along the boundary), triangulated by Delaunay with mesh size
/// h = 1 / resolution (branch points and the slits [xi_1, xi_2], [xi_3, xi_4], ... are made of mesh
/// vertices and edges); for grading > 1, rings of radii 0.5 h grading^-k (k < log 8 / log grading)
/// around each branch point refine it 16-fold. Two sheets, glued crosswise along the slits.
/// The flat base is conformally CP^1 with the branch points at phi(xi_k), phi the Riemann map of
/// the N-gon, phi(z) = z (1 + O(3^-N)) by the N-fold symmetry, N >= 6 pi resolution: so the cover
/// is conformally the curve up to that (negligible) error (proofs/reference-surfaces.md,
/// "Hyperelliptic covers"). Orientation: that of the xi-plane on the top disk. Branch vertices
/// have angle 4 pi. Slits must be 2h apart; branch points 2h apart. Throws Error(usage).
Surface hyperelliptic_cover(const std::vector<std::complex<double>>& branch_points, int resolution,
                            double grading = 1.0);

/// A point of the Riemann sphere: a finite x, or infinity.
struct SpherePoint {
  std::complex<double> x{0.0, 0.0};
  bool infinite = false;
};

/// The resolution of cyclic_sphere_cover: coarse spherical triangulation with `coarse_vertices`
/// vertices (branch points included), subdivided `subdivisions` times; the n-sheeted cover has
/// faces = n (2 coarse_vertices - 4) 4^subdivisions faces.
struct BranchedCoverPlan {
  int coarse_vertices = 0;
  int subdivisions = 0;
  long long faces = 0;
};

/// The plan with `subdivisions` levels whose face count is nearest to target_faces for a cover
/// with `sheets` sheets: coarse vertices round((target / (n 4^K) + 4) / 2), at least
/// max(24, 3 #branch + 12) (so within 1% of any target >= n (2 that - 4) 4^K; Error(usage) below
/// that, above 2^31 faces or 600000 coarse vertices). #branch counts infinity. Faces
/// n (2 coarse_vertices - 4) 4^K.
BranchedCoverPlan plan_branched_cover(int branch_points, long long target_faces, int subdivisions = 0, int sheets = 2);

/// The cyclic curve y^n = prod_k (x - e_k)^{a_k} over the finite branch points e_k, completed:
/// `points` lists every branch point (infinity included: a_inf = -sum a_k mod n, a branch point
/// iff a_inf != 0; appended when not listed), `exponents[k]` in [1, n - 1] is the exponent of
/// points[k] (a_inf for infinity).
struct CyclicCurve {
  int sheets = 2;
  std::vector<SpherePoint> points;
  std::vector<int> exponents;
};

/// Checks and completes a cyclic curve. `exponents` has one integer per listed point, or one per
/// finite point (infinity's derived), or is empty (all 1); they are reduced mod n. Error(usage),
/// naming the offending point: 2 <= sheets <= 64; gcd(a_k, n) = 1 for every branch point
/// (infinity included, so every branch point is fully ramified); infinity listed at most once,
/// and listed only when a_inf != 0; when infinity's exponent is given it must be -sum a_k mod n;
/// points finite numbers and distinct; at least 3 branch points in total, at most 200, and genus
/// (n - 1)(B - 2) / 2 >= 1.
CyclicCurve cyclic_curve(const std::vector<SpherePoint>& points, const std::vector<int>& exponents, int sheets);

/// The number of branch points of hyperelliptic_sphere_cover's curve: infinity counted, added
/// when the finite points are odd in number and it is not listed (cyclic_curve(points, {}, 2)).
int branch_point_count(const std::vector<SpherePoint>& branch_points);

/// The cyclic curve y^n = prod (x - e_k)^{a_k} (cyclic_curve) as a closed intrinsic surface with
/// a smooth metric conformal to the curve, n (2 coarse_vertices - 4) 4^subdivisions faces, genus
/// (n - 1)(B - 2) / 2 (Riemann–Hurwitz). The construction of hyperelliptic_sphere_cover with:
/// * n sheets; the sheet shifts by c_k = a_0 + ... + a_k across the coarse shortest edge path
///   from P_k to P_{k+1} (k = 0..B-2; summed mod n where paths share edges), so the monodromy
///   around P_k is a_k;
/// * the metric g = ds_S^2 / prod_k |V - P_k|^{2(n-1)/n}, smooth on the cover in the charts
///   zeta = z^{1/n} at the branch points;
/// * for n >= 3, the coarse triangles at a branch point are subdivided uniformly in zeta (their
///   points at chart radius t^n |z_c|: the mesh is zeta-uniform there; order 2 instead of 4/n),
///   which needs no coarse edge between two branch points (such an edge's midpoint replaces a
///   filler point; Error(usage) if that does not settle it). For n = 2 the subdivision is the
///   central projection of hyperelliptic_sphere_cover, so that n = 2, a = 1 reproduces it bit for
///   bit. With n >= 3 and at least 12 B filler points, each branch point's coarse neighbours are a
///   regular hexagon at chordal radius min(0.35 d_k, 1.7 spacing) (large fans: errors ~66x smaller).
///   Single meshes (subdivisions = 0) do not profit from this: for n >= 3 use a family.
/// A coarse mesh that cannot resolve clustered branch points gives Error(usage, "give more
/// --faces") (a triangle violating the triangle inequality), never a wrong mesh.
/// Derivation: proofs/reference-surfaces.md, "Cyclic covers of the sphere".
Surface cyclic_sphere_cover(const CyclicCurve& curve, int coarse_vertices, int subdivisions);

/// cyclic_sphere_cover at plan_branched_cover(#points, target_faces, 0, n).
Surface cyclic_sphere_cover(const CyclicCurve& curve, long long target_faces);

/// The hyperelliptic curve y^2 = prod (x - e_k) over the finite e_k (infinity is a branch point
/// when listed, and must be listed exactly when the number of finite points is odd; an odd count
/// without it adds it) as a closed intrinsic surface that carries a *smooth* metric conformal to
/// the curve, so the discrete period matrix converges at second order with no cone points:
/// * the branch points are moved to the sphere S^2 (x = (X + iY)/(1 + Z)) and normalised by a
///   Mobius map (conformal barycentre at the centre; an isomorphism of the curve);
/// * a coarse spherical Delaunay triangulation of them plus quasi-uniform (Fibonacci) filler
///   points is subdivided `subdivisions` times (midpoint subdivision of each coarse triangle,
///   centrally projected to the sphere); the family over K is nested (level K + 1 subdivides level
///   K and every level-K vertex keeps its position), so it refines regularly;
/// * the two sheets are glued crosswise along edge paths pairing the branch points;
/// * edge lengths are those of the metric g = ds_S^2 / prod_k |V - P_k| (chordal distances), smooth
///   on the cover (cone angle 2 pi everywhere), computed in the zeta charts near branch points and
///   on the sphere elsewhere, blended by a smooth partition of unity.
/// Derivation: proofs/reference-surfaces.md, "Hyperelliptic covers on the sphere". At least 3
/// branch points in total (4 after adding infinity), at most 200, distinct (Error(usage)).
/// It is cyclic_sphere_cover(cyclic_curve(branch_points, {}, 2), ...).
Surface hyperelliptic_sphere_cover(const std::vector<SpherePoint>& branch_points, int coarse_vertices,
                                   int subdivisions);

/// hyperelliptic_sphere_cover at plan_branched_cover(branch_point_count, target_faces, 0): the most
/// accurate single mesh of that size (a fresh Delaunay mesh; bench/RESULTS.md).
Surface hyperelliptic_sphere_cover(const std::vector<SpherePoint>& branch_points, long long target_faces);

}  // namespace pm
