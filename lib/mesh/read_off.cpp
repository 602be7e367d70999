// OFF reader. Grammar: optional header token ending in "OFF" (OFF, COFF, NOFF, ...), then the
// counts V F E (E ignored), then V vertex records "x y z [extra...]" and F face records
// "k i_1 ... i_k [extra...]". Each record starts on a new line and anything after its required
// numbers on that line (colours, normals) is ignored. '#' starts a comment.
#include <climits>

#include "mesh/load.hpp"
#include "core/large_buffer.hpp"
#include "mesh/text_scan.hpp"

namespace pm {

using mesh_detail::TextScanner;

PolygonMesh read_off(std::string_view data, bool keep_text) {
  TextScanner in(data, '#');
  std::string_view t = in.token();
  if (t.empty()) throw Error(ErrorCode::empty_file, "the OFF file has no content");
  if (t.size() >= 3 && t.substr(t.size() - 3) == "OFF") t = in.token();
  std::int64_t counts[3];
  const char* names[3] = {"vertex count", "face count", "edge count"};
  for (int k = 0; k < 3; ++k) {
    if (k > 0) t = in.token();
    if (t.empty()) throw Error(ErrorCode::truncated_file, std::string("file ends before the ") + names[k], in.where());
    if (!mesh_detail::parse_int(t, counts[k]) || counts[k] < 0) in.bad(t, std::string("a ") + names[k]);
  }
  const std::int64_t V = counts[0], F = counts[1];
  in.next_line();
  // Each vertex needs 3 tokens, each face at least 1; a token takes 2 bytes except the last.
  const std::uint64_t tokens = mesh_detail::max_tokens(in.remaining());
  mesh_detail::check_count(3 * static_cast<unsigned __int128>(V) + static_cast<unsigned __int128>(F), tokens,
                           std::to_string(V) + " vertices and " + std::to_string(F) + " faces");
  if (V > INT_MAX || F > INT_MAX) throw Error(ErrorCode::count_too_large, "more than 2^31-1 elements", "header");

  PolygonMesh m;
  reserve_large(m.positions, V);
  m.positions.resize(V);
  if (keep_text) m.position_text.resize(V);
  for (std::int64_t v = 0; v < V; ++v) {
    for (int k = 0; k < 3; ++k) {
      t = in.token();
      if (t.empty())
        throw Error(ErrorCode::truncated_file,
                    "file ends in vertex " + std::to_string(v) + " of " + std::to_string(V),
                    "vertex " + std::to_string(v));
      if (!mesh_detail::parse_double(t, m.positions[v][k])) in.bad(t, "a coordinate of vertex " + std::to_string(v));
      if (keep_text) m.position_text[v][k] = std::string(t);
    }
    in.next_line();
  }
  reserve_large(m.face_start, F + 1);
  reserve_large(m.face_vertices, 3 * F);
  for (std::int64_t f = 0; f < F; ++f) {
    auto truncated = [&] {
      throw Error(ErrorCode::truncated_file, "file ends in face " + std::to_string(f) + " of " + std::to_string(F),
                  "face " + std::to_string(f));
    };
    t = in.token();
    if (t.empty()) truncated();
    std::int64_t k;
    if (!mesh_detail::parse_int(t, k) || k < 0) in.bad(t, "the corner count of face " + std::to_string(f));
    for (std::int64_t i = 0; i < k; ++i) {
      t = in.token_on_line();
      if (t.empty()) {
        if (in.at_end()) truncated();
        throw Error(ErrorCode::bad_token,
                    "face " + std::to_string(f) + " announces " + std::to_string(k) + " corners but its line has " +
                        std::to_string(i),
                    in.where());
      }
      std::int64_t idx;
      if (!mesh_detail::parse_int(t, idx)) in.bad(t, "a vertex index of face " + std::to_string(f));
      m.face_vertices.push_back(idx);
    }
    m.face_start.push_back(static_cast<std::int64_t>(m.face_vertices.size()));
    in.next_line();
  }
  t = in.token();
  if (!t.empty()) in.bad(t, "end of file after " + std::to_string(F) + " faces");
  return m;
}

}  // namespace pm
