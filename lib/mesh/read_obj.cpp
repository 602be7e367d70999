// OBJ reader: "v x y z [w | r g b]" and "f a b c ..." lines; face corners "a", "a/b", "a//c",
// "a/b/c" (only the vertex index a is used); indices are 1-based, negative ones relative to the
// vertices defined so far (-1 = the last). Every other line (vt, vn, g, o, s, l, usemtl, ...) and
// '#' comments are ignored. Indices are converted to 0-based here.
#include <climits>

#include "mesh/load.hpp"
#include "mesh/text_scan.hpp"

namespace pm {

using mesh_detail::TextScanner;

PolygonMesh read_obj(std::string_view data, bool keep_text) {
  TextScanner in(data, '#');
  PolygonMesh m;
  bool any_token = false;
  while (!in.at_end()) {
    std::string_view kw = in.token_on_line();
    if (kw.empty()) {
      in.next_line();
      continue;
    }
    any_token = true;
    if (kw == "v") {
      const std::int64_t v = static_cast<std::int64_t>(m.positions.size());
      if (v >= INT_MAX) throw Error(ErrorCode::count_too_large, "more than 2^31-1 vertices", in.where());
      std::array<double, 3> p;
      std::array<std::string, 3> text;
      for (int k = 0; k < 3; ++k) {
        std::string_view t = in.token_on_line();
        if (t.empty()) {
          if (in.at_end())
            throw Error(ErrorCode::truncated_file, "file ends in vertex " + std::to_string(v), "vertex " + std::to_string(v));
          throw Error(ErrorCode::bad_token, "vertex " + std::to_string(v) + " has fewer than 3 coordinates", in.where());
        }
        if (!mesh_detail::parse_double(t, p[k])) in.bad(t, "a coordinate of vertex " + std::to_string(v));
        if (keep_text) text[k] = std::string(t);
      }
      m.positions.push_back(p);
      if (keep_text) m.position_text.push_back(std::move(text));
    } else if (kw == "f") {
      const std::int64_t f = m.num_faces();
      const std::int64_t defined = static_cast<std::int64_t>(m.positions.size());
      int corners = 0;
      for (;;) {
        std::string_view t = in.token_on_line();
        if (t.empty()) break;
        std::string_view first = t.substr(0, t.find('/'));
        std::int64_t idx;
        if (!mesh_detail::parse_int(first, idx)) in.bad(t, "a vertex index of face " + std::to_string(f));
        std::int64_t zero_based;
        if (idx > 0) {
          zero_based = idx - 1;  // checked against the final vertex count by validation
        } else if (idx < 0 && -idx <= defined) {
          zero_based = defined + idx;
        } else {
          throw Error(ErrorCode::index_out_of_range,
                      "OBJ vertex index " + std::string(first) + " of face " + std::to_string(f) + " refers to no vertex (" +
                          std::to_string(defined) + " defined so far)",
                      "face " + std::to_string(f) + " (vertex index " + std::string(first) + ")");
        }
        m.face_vertices.push_back(zero_based);
        ++corners;
      }
      if (corners < 3 && in.at_end() && !data.empty() && data.back() != '\n')
        throw Error(ErrorCode::truncated_file, "file ends in face " + std::to_string(f), "face " + std::to_string(f));
      m.face_start.push_back(static_cast<std::int64_t>(m.face_vertices.size()));
      if (m.num_faces() >= INT_MAX) throw Error(ErrorCode::count_too_large, "more than 2^31-1 faces", in.where());
    }
    in.next_line();
  }
  if (!any_token) throw Error(ErrorCode::empty_file, "the OBJ file has no content");
  return m;
}

}  // namespace pm
