// periodmatrix: systems of 2g loops through one root vertex that form a basis of H1(M; Z), with
// their Kronecker-dual integer closed cochains, by the tree-cotree construction:
//  * greedy_generators: the greedy shortest system of loops of Erickson & Whittlesey (2005):
//    shortest-path tree T from the root + maximum-weight spanning tree of the dual graph on the
//    edges not in T (weight of e = length of its loop).
//  * seed_generators: Gu, Wang and Yau's (2004) own route (Algorithms 1-3): fundamental domain by
//    breadth-first face peeling (its gluing edges are the cotree), spanning tree of the cut graph,
//    cohomology by reverse peeling.
// Both need a closed, connected, orientable complex; genus g = (2 - χ)/2.
// Proofs: proofs/symplectic.md ("Tree-cotree").
#pragma once
#include <cstdint>
#include <vector>

#include "core/complex.hpp"
#include "topology/walk.hpp"

namespace pm {

/// 2g loops γ_k through `root_vertex` and 2g closed integer cochains ζ_k with <ζ_k, γ_j> = δ_jk.
struct GeneratorSystem {
  int genus = 0;
  int root_vertex = 0;
  std::vector<int> generator_edges;               ///< [2g] the edges in neither tree, increasing
  std::vector<Walk> loops;                        ///< [2g] γ_k = path(root, tail e_k) + e_k + path(head e_k, root)
  std::vector<std::vector<std::int64_t>> duals;   ///< [2g][E] ζ_k: 1 on e_k, 0 on the tree and other e_j
};

/// Erickson-Whittlesey greedy system of loops. edge_lengths: [E] positive finite lengths (not
/// squared). Dijkstra from root_vertex with ties broken by vertex index (a vertex's tree edge
/// changes only on a strictly shorter distance); Kruskal on the dual graph by decreasing weight,
/// ties by increasing edge index. Throws Error(usage) on bad input. O(E log E) + O(g·F) for the
/// duals (skipped when with_duals is false).
GeneratorSystem greedy_generators(const Complex& complex, const std::vector<double>& edge_lengths,
                                  int root_vertex = 0, bool with_duals = true);

/// Gu, Wang and Yau (2004), Algorithms 1-3: faces peeled breadth-first from root_face (each face glued along the first
/// of its half-edges 3f, 3f+1, 3f+2 whose twin face is already in the domain), cut graph = edges
/// not glued, its spanning tree by breadth-first search from root_vertex (half-edges in index
/// order), loops as in Algorithm 2, cochains by reverse peeling (Algorithm 3, with the free
/// value always put on the gluing edge).
GeneratorSystem seed_generators(const Complex& complex, int root_vertex = 0, int root_face = 0);

/// Gu, Wang and Yau (2004), Algorithm 2: the 2g loops of seed_generators.
std::vector<Walk> seed_homology_basis(const Complex& complex, int root_vertex = 0, int root_face = 0);
/// Gu, Wang and Yau (2004), Algorithm 3: the 2g closed cochains of seed_generators, <ω_k, γ_j> = δ_jk.
std::vector<std::vector<std::int64_t>> seed_cohomology_basis(const Complex& complex, int root_vertex = 0,
                                                             int root_face = 0);

}  // namespace pm
