// periodmatrix: internal checks shared by embedded and intrinsic validation: the problem list,
// the vertex-fan (manifold vertex) test and orientation repair by the majority rule.
#pragma once
#include <string>
#include <vector>

#include "core/complex.hpp"
#include "core/error.hpp"

namespace pm::mesh_detail {

/// Problems of one validation run. In collect mode everything is kept; otherwise end_stage()
/// throws the first problem of the stage (problems added with a key are ordered by it, stably).
class Problems {
 public:
  explicit Problems(bool collect) : collect_(collect) {}
  void add(long long key, Error e) { stage_.emplace_back(key, std::move(e)); }
  void end_stage();
  bool collect() const { return collect_; }
  bool any() const { return !all_.empty(); }
  std::vector<Error> take() { return std::move(all_); }

 private:
  bool collect_;
  std::vector<std::pair<long long, Error>> stage_;
  std::vector<Error> all_;
};

/// parallel[h] = 1 when h has a twin traversing the edge in the same direction as h.
/// Internal vertices whose corners form more than one fan (increasing). Corners are identified
/// with half-edges (the corner at tail(h) in face(h)); gluing h to its twin t identifies the
/// corners at the shared endpoints. O(F α(F)).
std::vector<int> vertices_with_several_fans(const Complex& c, const std::vector<char>& parallel);

/// Result of orientation repair (proofs/mesh.md).
struct Orientation {
  std::vector<char> flip;                ///< [F] reverse this face
  std::vector<int> component_of_face;    ///< [F] edge-connected component, numbered by smallest face
  std::vector<int> conflict_face;        ///< [components] a face where propagation conflicts, or -1 (orientable)
  std::vector<std::vector<int>> flipped; ///< [components] faces flipped, increasing
};

/// Propagates orientations by BFS over twins from the smallest face of each component; an
/// orientable component keeps the orientation of the majority of its faces (ties: that of its
/// smallest face). Non-orientable components are left as they are (flip = 0).
Orientation orient_by_majority(const Complex& c, const std::vector<char>& parallel);

/// "a, b, c, ... (N more)" of at most `shown` numbers.
std::string list_numbers(const std::vector<long long>& values, std::size_t shown = 20);
/// The note "reoriented n faces (input faces ...) to agree with the majority of their component".
std::string reoriented_note(const std::vector<long long>& input_faces);

}  // namespace pm::mesh_detail
