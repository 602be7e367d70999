// periodmatrix (internal to lib/generate): intrinsic Δ-complexes cut from the plane.
//
// A LiftedMesh is a planar triangulation (the "lift", e.g. a fundamental polygon) plus a pairing
// of some of its boundary half-edges. Gluing the paired half-edges gives a Δ-complex whose
// vertices are the classes of lifted vertices under the pairing, and whose metric is the flat
// metric of the planar triangles, provided every pairing is an isometry of the segments (a
// translation or rotation of the plane). Twins are recorded from the lift, never inferred from
// quotient vertex pairs, so loops and multi-edges come out right.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/complex.hpp"

namespace pm::generate_detail {

struct LiftedMesh {
  std::vector<std::array<double, 2>> coords;  ///< [lifted V] planar coordinates
  std::vector<std::array<int, 3>> faces;      ///< [F] lifted vertex triples, counter-clockwise
  /// Pairs of boundary half-edges ((a, b), (c, d)): half-edge a->b of one face is glued to
  /// half-edge c->d of another, so that a ~ d and b ~ c (the gluing reverses direction, as an
  /// orientable gluing must).
  std::vector<std::array<std::array<int, 2>, 2>> gluing;
};

struct QuotientSurface {
  Surface surface;                               ///< intrinsic: edge_sq_lengths filled
  std::vector<int> lifted_to_vertex;             ///< [lifted V] quotient vertex of each
  std::vector<std::array<int, 2>> edge_lifted;   ///< [E] lifted endpoints of each edge's canonical half-edge
};

/// Glues `lift` into a Δ-complex. Quotient vertices are numbered in order of their smallest
/// lifted vertex; edges in order of their first half-edge (their canonical half-edge).
/// Unpaired boundary half-edges stay boundary. Throws Error(degenerate_face) for a face of
/// non-positive area, Error(internal) for a pairing that is not between boundary half-edges of
/// equal length (relative 1e-9).
QuotientSurface glue_lifted_mesh(const LiftedMesh& lift);

/// Deterministic 64-bit generator (splitmix64), identical on every platform.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  /// Uniform in [-1, 1), a multiple of 2^-52.
  double symmetric_unit();

 private:
  std::uint64_t state_;
};

}  // namespace pm::generate_detail
