// Writers. Doubles are printed with 17 significant digits ("%.17g"), which reads back to the
// same double (IEEE 754 binary64 needs at most 17).
#include <cctype>
#include <cfloat>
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

namespace {

void put_le32(FILE* f, std::uint32_t bits) {
  const unsigned char b[4] = {static_cast<unsigned char>(bits), static_cast<unsigned char>(bits >> 8),
                              static_cast<unsigned char>(bits >> 16), static_cast<unsigned char>(bits >> 24)};
  std::fwrite(b, 1, 4, f);
}

void put_float(FILE* f, double x, const std::string& path) {
  if (!(std::fabs(x) <= FLT_MAX)) throw Error(ErrorCode::usage, "coordinate beyond the float range of binary STL", path);
  const float v = static_cast<float>(x);
  std::uint32_t bits;
  std::memcpy(&bits, &v, 4);
  put_le32(f, bits);
}

std::array<double, 3> unit_normal(const std::array<double, 3>& a, const std::array<double, 3>& b,
                                  const std::array<double, 3>& c) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  std::array<double, 3> n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (len > 0 && std::isfinite(len))
    for (double& x : n) x /= len;
  else
    n = {0, 0, 0};
  return n;
}

}  // namespace

void write_stl(const std::string& path, const Surface& s, StlEncoding encoding) {
  require_embedded(s, "write_stl");
  const Complex& c = s.complex;
  File f = open_for_writing(path);
  const auto corner = [&](int t, int i) -> const std::array<double, 3>& { return s.positions[c.he_vertex[3 * t + i]]; };
  if (encoding == StlEncoding::ascii) {
    std::fputs("solid periodmatrix\n", f.get());
    for (int t = 0; t < c.num_faces(); ++t) {
      const auto n = unit_normal(corner(t, 0), corner(t, 1), corner(t, 2));
      std::fprintf(f.get(), "facet normal %.9g %.9g %.9g\n outer loop\n", n[0], n[1], n[2]);
      for (int i = 0; i < 3; ++i) {
        std::fputs("  vertex", f.get());
        for (int k = 0; k < 3; ++k) {
          std::fputc(' ', f.get());
          print_double(f.get(), corner(t, i)[k]);
        }
        std::fputc('\n', f.get());
      }
      std::fputs(" endloop\nendfacet\n", f.get());
    }
    std::fputs("endsolid periodmatrix\n", f.get());
  } else {
    char header[80] = {};
    std::snprintf(header, sizeof header, "binary STL written by periodmatrix");
    std::fwrite(header, 1, 80, f.get());
    put_le32(f.get(), static_cast<std::uint32_t>(c.num_faces()));
    for (int t = 0; t < c.num_faces(); ++t) {
      for (double x : unit_normal(corner(t, 0), corner(t, 1), corner(t, 2))) put_float(f.get(), x, path);
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) put_float(f.get(), corner(t, i)[k], path);
      const unsigned char attribute[2] = {0, 0};
      std::fwrite(attribute, 1, 2, f.get());
    }
  }
  finish(f, path);
}

void write_mesh(const std::string& path, const Surface& s) {
  std::string ext;
  const std::size_t dot = path.rfind('.');
  if (dot != std::string::npos && path.find('/', dot) == std::string::npos)
    for (char ch : path.substr(dot + 1)) ext += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext == "pmi") return write_pmi(path, s);
  if (ext != "off" && ext != "obj" && ext != "ply" && ext != "stl")
    throw Error(ErrorCode::usage, "output must end in .off, .obj, .ply, .stl or .pmi", path);
  if (!s.embedded()) throw Error(ErrorCode::usage, "an intrinsic surface can only be written as .pmi", path);
  if (ext == "off") write_off(path, s);
  else if (ext == "obj") write_obj(path, s);
  else if (ext == "ply") write_ply(path, s);
  else write_stl(path, s);
}

}  // namespace pm
