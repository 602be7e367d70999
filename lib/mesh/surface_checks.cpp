#include "mesh/surface_checks.hpp"
#include "core/large_buffer.hpp"
#include "core/union_find.hpp"

#include <algorithm>
#include <numeric>

namespace pm::mesh_detail {

void Problems::end_stage() {
  std::stable_sort(stage_.begin(), stage_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& p : stage_) all_.push_back(std::move(p.second));
  stage_.clear();
  if (!collect_ && !all_.empty()) throw all_.front();
}

std::vector<int> vertices_with_several_fans(const Complex& c, const std::vector<char>& parallel) {
  const int H = c.num_halfedges();
  UnionFind sets(H);
  auto find = [&](int x) { return sets.find(x); };
  auto unite = [&](int a, int b) { sets.unite(a, b); };
  for (int h = 0; h < H; ++h) {
    const int t = c.he_twin[h];
    if (t < h) continue;  // each pair once (and skips boundary, t = -1)
    if (parallel[h]) {
      unite(h, t);
      unite(Complex::next(h), Complex::next(t));
    } else {
      unite(h, Complex::next(t));
      unite(Complex::next(h), t);
    }
  }
  std::vector<int> root_of_vertex(c.num_vertices, -1);
  std::vector<char> bad(c.num_vertices, 0);
  for (int h = 0; h < H; ++h) {
    const int v = c.tail(h), r = find(h);
    if (root_of_vertex[v] < 0) root_of_vertex[v] = r;
    else if (root_of_vertex[v] != r) bad[v] = 1;
  }
  std::vector<int> out;
  for (int v = 0; v < c.num_vertices; ++v)
    if (bad[v]) out.push_back(v);
  return out;
}

Orientation orient_by_majority(const Complex& c, const std::vector<char>& parallel) {
  const int F = c.num_faces();
  Orientation o;
  o.flip = large_vector<char>(F, 0);
  o.component_of_face = large_vector<int>(F, -1);
  std::vector<int> queue;
  reserve_large(queue, F);
  for (int root = 0; root < F; ++root) {
    if (o.component_of_face[root] >= 0) continue;
    const int comp = static_cast<int>(o.conflict_face.size());
    o.conflict_face.push_back(-1);
    o.flipped.emplace_back();
    const std::size_t begin = queue.size();
    queue.push_back(root);
    o.component_of_face[root] = comp;
    for (std::size_t qi = begin; qi < queue.size(); ++qi) {
      const int f = queue[qi];
      for (int i = 0; i < 3; ++i) {
        const int h = 3 * f + i, t = c.he_twin[h];
        if (t < 0) continue;
        const int g = Complex::face(t);
        const char want = o.flip[f] ^ parallel[h];
        if (o.component_of_face[g] < 0) {
          o.component_of_face[g] = comp;
          o.flip[g] = want;
          queue.push_back(g);
        } else if (o.flip[g] != want && o.conflict_face[comp] < 0) {
          o.conflict_face[comp] = g;
        }
      }
    }
    std::size_t size = queue.size() - begin, flipped = 0;
    for (std::size_t qi = begin; qi < queue.size(); ++qi) flipped += o.flip[queue[qi]];
    const bool invert = o.conflict_face[comp] < 0 && 2 * flipped > size;  // majority rule
    for (std::size_t qi = begin; qi < queue.size(); ++qi) {
      const int f = queue[qi];
      if (o.conflict_face[comp] >= 0) o.flip[f] = 0;
      else if (invert) o.flip[f] ^= 1;
      if (o.flip[f]) o.flipped[comp].push_back(f);
    }
    std::sort(o.flipped[comp].begin(), o.flipped[comp].end());
  }
  return o;
}

std::string list_numbers(const std::vector<long long>& values, std::size_t shown) {
  std::string s;
  for (std::size_t i = 0; i < values.size() && i < shown; ++i) {
    if (i) s += ", ";
    s += std::to_string(values[i]);
  }
  if (values.size() > shown) s += ", ... (" + std::to_string(values.size() - shown) + " more)";
  return s;
}

std::string reoriented_note(const std::vector<long long>& input_faces) {
  return "reoriented " + std::to_string(input_faces.size()) + " faces (input faces " + list_numbers(input_faces) +
         ") to agree with the majority of their component";
}

}  // namespace pm::mesh_detail
