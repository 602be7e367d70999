// STL reader, ASCII and binary, told apart by content (stl_is_binary). STL is a triangle soup:
// the reader gives every facet three fresh vertices (vertex 3k+i is corner i of facet k) and
// load_surfaces welds them (weld_vertices). Facets are the faces, in file order.
//
// Binary: an 80-byte header, a little-endian uint32 facet count n, then n records of 50 bytes
// (normal, three corners: 12 little-endian IEEE binary32; a uint16 attribute count, ignored).
// The file size must be exactly 84 + 50 n.
// ASCII (keywords in any case):
//   solid [name]
//     facet normal nx ny nz
//       outer loop
//         vertex x y z        (exactly three)
//       endloop
//     endfacet
//   endsolid [name]
// Several solids may follow one another; their facets are concatenated. Normals are parsed and
// ignored. Corners that are NaN or infinite are rejected here (non_finite_coordinate, naming
// the facet): a soup vertex has no numbering of its own to report.
#include <cctype>
#include <cmath>
#include <cstring>

#include "mesh/load.hpp"
#include "mesh/text_scan.hpp"

namespace pm {

using mesh_detail::TextScanner;

namespace {

constexpr std::size_t kHeader = 84, kRecord = 50;

std::uint32_t le_u32(const char* p) {
  const auto* b = reinterpret_cast<const unsigned char*>(p);
  return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
         static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

float le_float(const char* p) {
  const std::uint32_t bits = le_u32(p);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

bool starts_with_solid(std::string_view data) {
  std::size_t i = 0;
  while (i < data.size() && (data[i] == ' ' || data[i] == '\t' || data[i] == '\r' || data[i] == '\n')) ++i;
  if (data.size() - i < 5) return false;
  for (int k = 0; k < 5; ++k)
    if (std::tolower(static_cast<unsigned char>(data[i + k])) != "solid"[k]) return false;
  return i + 5 == data.size() || std::isspace(static_cast<unsigned char>(data[i + 5]));
}

bool is_text(std::string_view data) {
  for (char c : data) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x7f || (u < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v')) return false;
  }
  return true;
}

bool keyword_is(std::string_view token, const char* word) {
  const std::size_t n = std::strlen(word);
  if (token.size() != n) return false;
  for (std::size_t i = 0; i < n; ++i)
    if (std::tolower(static_cast<unsigned char>(token[i])) != word[i]) return false;
  return true;
}

std::string facet_name(std::int64_t k) { return "facet " + std::to_string(k); }

void check_finite(const std::array<double, 3>& p, std::int64_t facet, int corner, const std::string& shown) {
  if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) return;
  throw Error(ErrorCode::non_finite_coordinate,
              "corner " + std::to_string(corner) + " (" + shown + ") is not finite", facet_name(facet));
}

void add_facet_vertices(PolygonMesh& m) {
  const std::int64_t base = static_cast<std::int64_t>(m.positions.size()) - 3;
  for (int i = 0; i < 3; ++i) m.face_vertices.push_back(base + i);
  m.face_start.push_back(static_cast<std::int64_t>(m.face_vertices.size()));
}

PolygonMesh read_binary(std::string_view data) {
  if (data.size() < kHeader)
    throw Error(ErrorCode::truncated_file,
                "binary STL of " + std::to_string(data.size()) + " bytes is shorter than its 84-byte header", "header");
  const std::uint64_t n = le_u32(data.data() + 80);
  const std::uint64_t available = data.size() - kHeader;
  if (n == 0 && available == 0) throw Error(ErrorCode::empty_file, "the binary STL has no facets");
  // count_too_large when the claim needs more than twice the bytes present (text_scan.hpp).
  mesh_detail::check_count(static_cast<unsigned __int128>(kRecord) * n, available, std::to_string(n) + " facets");
  if (kRecord * n > available)
    throw Error(ErrorCode::truncated_file,
                "binary STL claims " + std::to_string(n) + " facets (" + std::to_string(kHeader + kRecord * n) +
                    " bytes) but has " + std::to_string(data.size()) + " bytes",
                facet_name(static_cast<std::int64_t>(available / kRecord)));
  if (kRecord * n < available)
    throw Error(ErrorCode::bad_token,
                "binary STL of " + std::to_string(data.size()) + " bytes is not 84 + 50 n for its facet count n = " +
                    std::to_string(n) + " (" + std::to_string(available - kRecord * n) + " bytes too many)",
                "byte " + std::to_string(kHeader + kRecord * n));
  PolygonMesh m;
  m.positions.reserve(3 * n);
  m.face_start.reserve(n + 1);
  m.face_vertices.reserve(3 * n);
  for (std::uint64_t k = 0; k < n; ++k) {
    const char* record = data.data() + kHeader + kRecord * k;
    for (int i = 0; i < 3; ++i) {
      const char* corner = record + 12 + 12 * i;
      std::array<double, 3> p{le_float(corner), le_float(corner + 4), le_float(corner + 8)};
      check_finite(p, static_cast<std::int64_t>(k), i,
                   std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]));
      m.positions.push_back(p);
    }
    add_facet_vertices(m);
  }
  return m;
}

class AsciiStl {
 public:
  AsciiStl(std::string_view data, bool keep_text) : in_(data, 0), keep_text_(keep_text) {}

  PolygonMesh read() {
    std::string_view t = in_.token();
    if (t.empty()) throw Error(ErrorCode::empty_file, "the STL file has no content");
    while (!t.empty()) {
      if (!keyword_is(t, "solid")) in_.bad(t, "'solid' starting a solid");
      in_.next_line();  // the name
      read_solid();
      t = in_.token();
    }
    return std::move(m_);
  }

 private:
  std::int64_t facet() const { return m_.num_faces(); }

  std::string_view next(const char* what) {
    std::string_view t = in_.token();
    if (t.empty())
      throw Error(ErrorCode::truncated_file, std::string("file ends before ") + what + " in " + facet_name(facet()),
                  facet_name(facet()));
    return t;
  }

  void expect(const char* word) {
    std::string_view t = next(word);
    if (!keyword_is(t, word)) in_.bad(t, std::string("'") + word + "' in " + facet_name(facet()));
  }

  double number(const char* what, std::string* text) {
    std::string_view t = next(what);
    double x;
    if (!mesh_detail::parse_double(t, x)) in_.bad(t, std::string(what) + " of " + facet_name(facet()));
    if (text) *text = std::string(t);
    return x;
  }

  void read_solid() {
    for (;;) {
      std::string_view t = in_.token();
      if (t.empty()) throw Error(ErrorCode::truncated_file, "file ends before 'endsolid'", facet_name(facet()));
      if (keyword_is(t, "endsolid")) {
        in_.next_line();  // the name
        return;
      }
      if (!keyword_is(t, "facet")) in_.bad(t, "'facet' or 'endsolid' after " + std::to_string(facet()) + " facets");
      expect("normal");
      for (int k = 0; k < 3; ++k) number("a normal component", nullptr);
      expect("outer");
      expect("loop");
      int corners = 0;
      for (;;) {
        t = next("'endloop'");
        if (keyword_is(t, "endloop")) break;
        if (!keyword_is(t, "vertex")) in_.bad(t, "'vertex' or 'endloop' in " + facet_name(facet()));
        if (corners == 3)
          throw Error(ErrorCode::non_triangular_face, "the facet has more than 3 vertices", facet_name(facet()));
        std::array<double, 3> p;
        std::array<std::string, 3> text;
        for (int k = 0; k < 3; ++k) p[k] = number("a vertex coordinate", keep_text_ ? &text[k] : nullptr);
        check_finite(p, facet(), corners,
                     keep_text_ ? text[0] + " " + text[1] + " " + text[2]
                                : std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]));
        m_.positions.push_back(p);
        if (keep_text_) m_.position_text.push_back(std::move(text));
        ++corners;
      }
      if (corners < 3)
        throw Error(ErrorCode::non_triangular_face, "the facet has " + std::to_string(corners) + " vertices",
                    facet_name(facet()));
      expect("endfacet");
      add_facet_vertices(m_);
    }
  }

  TextScanner in_;
  bool keep_text_;
  PolygonMesh m_;
};

}  // namespace

bool stl_is_binary(std::string_view data) {
  const bool solid = starts_with_solid(data);
  if (!solid) return true;
  // Starts with "solid": binary only if the size is exactly 84 + 50 n and the bytes are not all
  // text (binary exporters that write "solid" into the header; an ASCII file of that exact size
  // would need n >= 0x20202020, i.e. 27 GB, and contains no control or high bytes).
  if (data.size() < kHeader) return false;
  const std::uint64_t n = le_u32(data.data() + 80);
  return data.size() - kHeader == kRecord * n && !is_text(data);
}

PolygonMesh read_stl(std::string_view data, bool keep_text) {
  if (data.empty()) throw Error(ErrorCode::empty_file, "the STL file has no content");
  return stl_is_binary(data) ? read_binary(data) : AsciiStl(data, keep_text).read();
}

}  // namespace pm
