// Writers. Doubles are printed with 17 significant digits ("%.17g"), which reads back to the
// same double (IEEE 754 binary64 needs at most 17).
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "mesh/exact_geometry.hpp"
#include "mesh/load.hpp"

namespace pm {

namespace {

using File = std::unique_ptr<FILE, int (*)(FILE*)>;

File open_for_writing(const std::string& path) {
  File f(std::fopen(path.c_str(), "wb"), std::fclose);
  if (!f) throw Error(ErrorCode::io, "cannot open the file for writing", path);
  return f;
}

void finish(File& f, const std::string& path) {
  if (std::ferror(f.get()) || std::fclose(f.release()) != 0) throw Error(ErrorCode::io, "cannot write the file", path);
}

void require_embedded(const Surface& s, const char* what) {
  if (!s.embedded()) throw Error(ErrorCode::usage, std::string(what) + " needs an embedded surface (positions)");
}

void print_double(FILE* f, double x) { std::fprintf(f, "%.17g", x); }

}  // namespace

void write_off(const std::string& path, const Surface& s) {
  require_embedded(s, "write_off");
  File f = open_for_writing(path);
  const Complex& c = s.complex;
  std::fprintf(f.get(), "OFF\n%d %d %d\n", c.num_vertices, c.num_faces(), c.num_edges());
  for (const auto& p : s.positions) {
    for (int k = 0; k < 3; ++k) {
      if (k) std::fputc(' ', f.get());
      print_double(f.get(), p[k]);
    }
    std::fputc('\n', f.get());
  }
  for (int t = 0; t < c.num_faces(); ++t)
    std::fprintf(f.get(), "3 %d %d %d\n", c.he_vertex[3 * t], c.he_vertex[3 * t + 1], c.he_vertex[3 * t + 2]);
  finish(f, path);
}

void write_obj(const std::string& path, const Surface& s) {
  require_embedded(s, "write_obj");
  File f = open_for_writing(path);
  const Complex& c = s.complex;
  for (const auto& p : s.positions) {
    std::fputs("v", f.get());
    for (int k = 0; k < 3; ++k) {
      std::fputc(' ', f.get());
      print_double(f.get(), p[k]);
    }
    std::fputc('\n', f.get());
  }
  for (int t = 0; t < c.num_faces(); ++t)
    std::fprintf(f.get(), "f %d %d %d\n", c.he_vertex[3 * t] + 1, c.he_vertex[3 * t + 1] + 1, c.he_vertex[3 * t + 2] + 1);
  finish(f, path);
}

void write_ply(const std::string& path, const Surface& s) {
  require_embedded(s, "write_ply");
  File f = open_for_writing(path);
  const Complex& c = s.complex;
  std::fprintf(f.get(),
               "ply\nformat binary_little_endian 1.0\ncomment periodmatrix\nelement vertex %d\n"
               "property double x\nproperty double y\nproperty double z\nelement face %d\n"
               "property list uchar int vertex_indices\nend_header\n",
               c.num_vertices, c.num_faces());
  auto put_le = [&](const void* p, int n) {
    unsigned char b[8];
    std::memcpy(b, p, n);
    const std::uint16_t probe = 1;
    if (*reinterpret_cast<const unsigned char*>(&probe) != 1)
      for (int i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    std::fwrite(b, 1, n, f.get());
  };
  for (const auto& p : s.positions)
    for (int k = 0; k < 3; ++k) put_le(&p[k], 8);
  for (int t = 0; t < c.num_faces(); ++t) {
    const unsigned char three = 3;
    std::fwrite(&three, 1, 1, f.get());
    for (int i = 0; i < 3; ++i) {
      const std::int32_t v = c.he_vertex[3 * t + i];
      put_le(&v, 4);
    }
  }
  finish(f, path);
}

void write_pmi(const std::string& path, const Surface& s) {
  const Complex& c = s.complex;
  if (!s.embedded() && static_cast<int>(s.edge_sq_lengths.size()) != c.num_edges())
    throw Error(ErrorCode::usage, "write_pmi needs positions or one squared length per edge");
  File f = open_for_writing(path);
  std::fprintf(f.get(), "PMI 1\n# vertices edges faces\n%d %d %d\n", c.num_vertices, c.num_edges(), c.num_faces());
  for (int e = 0; e < c.num_edges(); ++e) {
    std::fprintf(f.get(), "e %d %d ", c.edge_tail(e), c.edge_head(e));
    if (s.embedded()) {
      const std::string q = mesh_detail::exact_squared_distance_text(s.positions[c.edge_tail(e)], s.positions[c.edge_head(e)]);
      std::fprintf(f.get(), "L2=%s\n", q.c_str());
      continue;
    }
    const std::string text = s.edge_sq_length_text.empty() ? std::string() : s.edge_sq_length_text[e];
    if (text.rfind("L:", 0) == 0) std::fprintf(f.get(), "L=%s\n", text.c_str() + 2);
    else if (!text.empty()) std::fprintf(f.get(), "L2=%s\n", text.c_str());
    else {
      std::fputs("L2=", f.get());
      print_double(f.get(), s.edge_sq_lengths[e]);
      std::fputc('\n', f.get());
    }
  }
  for (int t = 0; t < c.num_faces(); ++t) {
    std::fputc('f', f.get());
    for (int i = 0; i < 3; ++i) {
      const int h = 3 * t + i;
      // Direction of traversal: by the endpoints (also right for the parallel twins of a
      // non-orientable complex); a loop's by the canonical half-edge.
      const int e = c.he_edge[h];
      const bool forward = c.tail(h) != c.head(h) ? c.tail(h) == c.edge_tail(e) : c.sign(h) > 0;
      std::fprintf(f.get(), " %c%d", forward ? '+' : '-', e);
    }
    std::fputc('\n', f.get());
  }
  finish(f, path);
}

}  // namespace pm
