// The invariants every Surface that loads must satisfy, shared by the fuzz target and the
// regression test over tests/data/broken/fuzz ("fuzzer regressions load or fail with a
// pm::Error"). Free of doctest so that the libFuzzer build can use it.
#pragma once
#include <string>
#include <vector>

#include "core/complex.hpp"
#include "core/error.hpp"

namespace pm_fuzz {

/// Empty when `s` is consistent, else the first violation: Complex::check_invariants; one
/// position (or none, intrinsic: one squared length) per vertex (edge); every vertex on a face;
/// input numbering of the right sizes and strictly increasing faces; 3F = 2E - B for B boundary
/// edges; on an orientable surface boundary half-edges chain into loops; chi = V - E + F with chi + loops even and
/// chi <= 2 - loops on an orientable surface (chi = 2 - 2g - b, g >= 0).
inline std::string mesh_invariant_violation(const pm::Surface& s) {
  const pm::Complex& c = s.complex;
  try {
    c.check_invariants();
  } catch (const pm::Error& e) {
    return std::string("check_invariants: ") + e.what();
  }
  const int V = c.num_vertices, E = c.num_edges(), F = c.num_faces(), H = c.num_halfedges();
  if (F == 0) return "a surface without faces";
  if (s.embedded() ? static_cast<int>(s.positions.size()) != V : static_cast<int>(s.edge_sq_lengths.size()) != E)
    return "geometry does not match the complex";
  if (static_cast<int>(s.input_vertex.size()) != V || static_cast<int>(s.input_face.size()) != F)
    return "input numbering of the wrong size";
  std::vector<char> seen(V, 0);
  for (int h = 0; h < H; ++h) {
    if (c.he_vertex[h] < 0 || c.he_vertex[h] >= V) return "half-edge vertex out of range";
    seen[c.he_vertex[h]] = 1;
  }
  for (int v = 0; v < V; ++v)
    if (!seen[v]) return "vertex " + std::to_string(v) + " on no face";
  int boundary = 0;
  std::vector<int> out_boundary(V, -1);
  for (int h = 0; h < H; ++h)
    if (c.he_twin[h] < 0) {
      ++boundary;
      if (!c.orientable) continue;  // boundary half-edges need not chain head to tail
      if (out_boundary[c.tail(h)] >= 0) return "two boundary half-edges leave vertex " + std::to_string(c.tail(h));
      out_boundary[c.tail(h)] = h;
    }
  if (3 * F != 2 * E - boundary) return "3F != 2E - B";
  int loops = 0;
  std::vector<char> done(H, 0);
  for (int h = 0; h < H; ++h) {
    if (!c.orientable || c.he_twin[h] >= 0 || done[h]) continue;
    ++loops;
    for (int g = h, steps = 0; !done[g]; ++steps) {
      if (steps > H) return "boundary walk does not close";
      done[g] = 1;
      g = out_boundary[c.head(g)];
      if (g < 0) return "boundary walk stops";
    }
  }
  const int chi = V - E + F;
  if (chi != c.euler_characteristic()) return "euler_characteristic() != V - E + F";
  if (c.orientable && ((chi + loops) % 2 != 0 || chi > 2 - loops)) return "chi and boundary loops give no genus";
  return {};
}

}  // namespace pm_fuzz
