// PLY reader: ascii, binary_little_endian and binary_big_endian 1.0. Any element and property
// order; elements other than "vertex" and "face", and properties other than x y z and the face
// list "vertex_indices" / "vertex_index", are skipped (list properties included). Scalar types:
// char uchar short ushort int uint float double and int8 uint8 int16 uint16 int32 uint32 float32
// float64. Coordinates may have any numeric type, face indices and list counts any integer type.
#include <climits>
#include <cstring>

#include "mesh/load.hpp"
#include "mesh/text_scan.hpp"

namespace pm {

namespace {

using mesh_detail::TextScanner;

enum class PlyType { i8, u8, i16, u16, i32, u32, f32, f64 };

bool ply_type_from_name(std::string_view s, PlyType& t) {
  static const struct {
    const char* name;
    PlyType type;
  } table[] = {{"char", PlyType::i8},     {"int8", PlyType::i8},     {"uchar", PlyType::u8},    {"uint8", PlyType::u8},
               {"short", PlyType::i16},   {"int16", PlyType::i16},   {"ushort", PlyType::u16},  {"uint16", PlyType::u16},
               {"int", PlyType::i32},     {"int32", PlyType::i32},   {"uint", PlyType::u32},    {"uint32", PlyType::u32},
               {"float", PlyType::f32},   {"float32", PlyType::f32}, {"double", PlyType::f64},  {"float64", PlyType::f64}};
  for (const auto& e : table)
    if (s == e.name) {
      t = e.type;
      return true;
    }
  return false;
}

int ply_size(PlyType t) {
  switch (t) {
    case PlyType::i8: case PlyType::u8: return 1;
    case PlyType::i16: case PlyType::u16: return 2;
    case PlyType::i32: case PlyType::u32: case PlyType::f32: return 4;
    case PlyType::f64: return 8;
  }
  return 1;
}
bool is_integer(PlyType t) { return t != PlyType::f32 && t != PlyType::f64; }

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::f32;  // of the items, for a list
  bool is_list = false;
  PlyType count_type = PlyType::u8;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyEncoding { ascii, little, big };

// Bounds-checked binary reads; on exhaustion the caller's `truncated` names what was missing.
class BinaryCursor {
 public:
  BinaryCursor(std::string_view data, bool big_endian) : data_(data), big_(big_endian) {}
  std::size_t remaining() const { return data_.size() - pos_; }
  bool has(std::size_t n) const { return n <= remaining(); }
  void skip(std::size_t n) { pos_ += n; }
  // Precondition: has(ply_size(t)).
  double read_double(PlyType t) {
    switch (t) {
      case PlyType::f32: { float v; load(&v, 4); return v; }
      case PlyType::f64: { double v; load(&v, 8); return v; }
      default: return static_cast<double>(read_int(t));
    }
  }
  std::int64_t read_int(PlyType t) {
    switch (t) {
      case PlyType::i8: { std::int8_t v; load(&v, 1); return v; }
      case PlyType::u8: { std::uint8_t v; load(&v, 1); return v; }
      case PlyType::i16: { std::int16_t v; load(&v, 2); return v; }
      case PlyType::u16: { std::uint16_t v; load(&v, 2); return v; }
      case PlyType::i32: { std::int32_t v; load(&v, 4); return v; }
      case PlyType::u32: { std::uint32_t v; load(&v, 4); return v; }
      default: return 0;  // float types are never read as integers (checked in the header)
    }
  }

 private:
  void load(void* out, int n) {
    unsigned char buf[8];
    std::memcpy(buf, data_.data() + pos_, n);
    if (big_)
      for (int i = 0; i < n / 2; ++i) std::swap(buf[i], buf[n - 1 - i]);
    std::memcpy(out, buf, n);
    pos_ += n;
  }
  std::string_view data_;
  std::size_t pos_ = 0;
  bool big_;
};

std::string element_item(const PlyElement& e, std::uint64_t i) {
  return e.name + " " + std::to_string(i) + " of " + std::to_string(e.count);
}

struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::ascii;
  std::vector<PlyElement> elements;
  std::size_t body_offset = 0;  // first byte after end_header's line
};

// Which element and properties hold the mesh.
struct PlyLayout {
  int vertex_el = -1, face_el = -1, list_prop = -1;
  int xyz[3] = {-1, -1, -1};
};

// ---- stage 1: the header, line by line
class HeaderLines {
 public:
  explicit HeaderLines(std::string_view data) : data_(data) {}
  bool next(std::string_view& line) {
    if (pos_ >= data_.size()) return false;
    std::size_t end = data_.find('\n', pos_);
    if (end == std::string_view::npos) end = data_.size();
    line = data_.substr(pos_, end - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end < data_.size() ? end + 1 : end;
    ++line_no_;
    return true;
  }
  [[noreturn]] void error(const std::string& msg) const {
    throw Error(ErrorCode::bad_token, msg, "line " + std::to_string(line_no_));
  }
  std::size_t position() const { return pos_; }

 private:
  std::string_view data_;
  std::size_t pos_ = 0;
  int line_no_ = 0;
};

PlyProperty parse_property(TextScanner& words, const HeaderLines& lines) {
  PlyProperty p;
  std::string_view t = words.token();
  if (t == "list") {
    p.is_list = true;
    if (!ply_type_from_name(words.token(), p.count_type) || !is_integer(p.count_type))
      lines.error("list count type must be an integer type");
    t = words.token();
  }
  if (!ply_type_from_name(t, p.type)) lines.error("unknown property type '" + std::string(t.substr(0, 40)) + "'");
  p.name = std::string(words.token());
  if (p.name.empty()) lines.error("property without a name");
  return p;
}

PlyHeader parse_header(std::string_view data) {
  HeaderLines lines(data);
  std::string_view line;
  lines.next(line);
  if (line != "ply") lines.error("a PLY file must start with the line 'ply'");
  PlyHeader h;
  bool have_format = false, have_end = false;
  while (!have_end && lines.next(line)) {
    TextScanner words(line, 0);
    std::string_view kw = words.token();
    if (kw.empty() || kw == "comment" || kw == "obj_info") continue;
    if (kw == "end_header") {
      have_end = true;
    } else if (kw == "format") {
      std::string_view enc = words.token(), ver = words.token();
      if (enc == "ascii") h.encoding = PlyEncoding::ascii;
      else if (enc == "binary_little_endian") h.encoding = PlyEncoding::little;
      else if (enc == "binary_big_endian") h.encoding = PlyEncoding::big;
      else lines.error("unknown PLY format '" + std::string(enc.substr(0, 40)) + "'");
      if (ver != "1.0") lines.error("unsupported PLY version '" + std::string(ver.substr(0, 20)) + "'");
      have_format = true;
    } else if (kw == "element") {
      PlyElement e;
      e.name = std::string(words.token());
      std::string_view c = words.token();
      std::int64_t n;
      if (e.name.empty() || !mesh_detail::parse_int(c, n) || n < 0) lines.error("bad element line");
      e.count = static_cast<std::uint64_t>(n);
      h.elements.push_back(std::move(e));
    } else if (kw == "property") {
      if (h.elements.empty()) lines.error("property before any element");
      h.elements.back().properties.push_back(parse_property(words, lines));
    } else {
      lines.error("unknown header keyword '" + std::string(kw.substr(0, 40)) + "'");
    }
  }
  if (!have_end) throw Error(ErrorCode::truncated_file, "file ends inside the PLY header (no end_header)", "header");
  if (!have_format) throw Error(ErrorCode::bad_token, "PLY header has no format line", "header");
  h.body_offset = lines.position();
  return h;
}

// ---- stage 2: locate the coordinates and the face list
PlyLayout locate(const PlyHeader& h) {
  PlyLayout l;
  for (int i = 0; i < (int)h.elements.size(); ++i) {
    if (h.elements[i].name == "vertex" && l.vertex_el < 0) l.vertex_el = i;
    if (h.elements[i].name == "face" && l.face_el < 0) l.face_el = i;
  }
  if (l.vertex_el < 0) throw Error(ErrorCode::bad_token, "PLY header has no vertex element", "header");
  const auto& vprops = h.elements[l.vertex_el].properties;
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    for (int j = 0; j < (int)vprops.size(); ++j)
      if (vprops[j].name == names[k] && !vprops[j].is_list) l.xyz[k] = j;
    if (l.xyz[k] < 0)
      throw Error(ErrorCode::bad_token, std::string("PLY vertex element has no scalar property ") + names[k], "header");
  }
  if (l.face_el >= 0) {
    const auto& fprops = h.elements[l.face_el].properties;
    for (int j = 0; j < (int)fprops.size(); ++j)
      if (fprops[j].is_list && (fprops[j].name == "vertex_indices" || fprops[j].name == "vertex_index")) l.list_prop = j;
    if (l.list_prop < 0) throw Error(ErrorCode::bad_token, "PLY face element has no vertex_indices list", "header");
    if (!is_integer(fprops[l.list_prop].type))
      throw Error(ErrorCode::bad_token, "PLY face indices must have an integer type", "header");
  }
  return l;
}

// ---- stage 3: bound every count by the bytes that remain, before allocating anything
void bound_counts(const PlyHeader& h, const PlyLayout& l, std::string_view body) {
  unsigned __int128 need = 0;
  const std::uint64_t available = h.encoding == PlyEncoding::ascii ? mesh_detail::max_tokens(body.size()) : body.size();
  for (const auto& e : h.elements) {
    std::uint64_t per = 0;
    for (const auto& p : e.properties) per += h.encoding == PlyEncoding::ascii ? 1 : ply_size(p.is_list ? p.count_type : p.type);
    need += static_cast<unsigned __int128>(e.count) * per;
    if (need > 2 * static_cast<unsigned __int128>(available))
      throw Error(ErrorCode::count_too_large,
                  "header claims " + std::to_string(e.count) + " " + e.name + " elements, more than twice the " +
                      std::to_string(body.size()) + " bytes after the header could hold",
                  "element " + e.name);
  }
  if (h.elements[l.vertex_el].count > INT_MAX || (l.face_el >= 0 && h.elements[l.face_el].count > INT_MAX))
    throw Error(ErrorCode::count_too_large, "more than 2^31-1 vertices or faces", "header");
}

// ---- stage 4a: ascii body
class AsciiBody {
 public:
  AsciiBody(const PlyHeader& h, const PlyLayout& l, std::string_view body, PolygonMesh& m, bool keep_text)
      : h_(h), l_(l), in_(body, 0), m_(m), keep_text_(keep_text) {}

  void read() {
    for (int ei = 0; ei < (int)h_.elements.size(); ++ei)
      for (std::uint64_t i = 0; i < h_.elements[ei].count; ++i)
        for (int pj = 0; pj < (int)h_.elements[ei].properties.size(); ++pj) {
          if (h_.elements[ei].properties[pj].is_list) list(ei, i, pj);
          else scalar(ei, i, pj);
        }
    std::string_view extra = in_.token();
    if (!extra.empty()) in_.bad(extra, "end of file after the last element");
  }

 private:
  std::string_view next(const PlyElement& e, std::uint64_t i) {
    std::string_view t = in_.token();
    if (t.empty()) throw Error(ErrorCode::truncated_file, "file ends in " + element_item(e, i), e.name + " " + std::to_string(i));
    return t;
  }

  void list(int ei, std::uint64_t i, int pj) {
    const PlyElement& e = h_.elements[ei];
    const PlyProperty& p = e.properties[pj];
    std::string_view t = next(e, i);
    std::int64_t n;
    if (!mesh_detail::parse_int(t, n) || n < 0) in_.bad(t, "a list count in " + element_item(e, i));
    const bool keep = ei == l_.face_el && pj == l_.list_prop;
    for (std::int64_t k = 0; k < n; ++k) {
      std::string_view item = next(e, i);
      std::int64_t iv = 0;
      double dv;
      if (is_integer(p.type) ? !mesh_detail::parse_int(item, iv) : !mesh_detail::parse_double(item, dv))
        in_.bad(item, "a list item in " + element_item(e, i));
      if (keep) m_.face_vertices.push_back(iv);
    }
    if (keep) m_.face_start.push_back(static_cast<std::int64_t>(m_.face_vertices.size()));
  }

  void scalar(int ei, std::uint64_t i, int pj) {
    const PlyElement& e = h_.elements[ei];
    std::string_view t = next(e, i);
    double dv;
    std::int64_t iv;
    if (is_integer(e.properties[pj].type)) {
      if (!mesh_detail::parse_int(t, iv)) in_.bad(t, "an integer in " + element_item(e, i));
      dv = static_cast<double>(iv);
    } else if (!mesh_detail::parse_double(t, dv)) {
      in_.bad(t, "a number in " + element_item(e, i));
    }
    if (ei != l_.vertex_el) return;
    for (int k = 0; k < 3; ++k)
      if (pj == l_.xyz[k]) {
        m_.positions[i][k] = dv;
        if (keep_text_) m_.position_text[i][k] = std::string(t);
      }
  }

  const PlyHeader& h_;
  const PlyLayout& l_;
  TextScanner in_;
  PolygonMesh& m_;
  bool keep_text_;
};

// ---- stage 4b: binary body
class BinaryBody {
 public:
  BinaryBody(const PlyHeader& h, const PlyLayout& l, std::string_view body, PolygonMesh& m)
      : h_(h), l_(l), in_(body, h.encoding == PlyEncoding::big), m_(m) {}

  void read() {
    for (int ei = 0; ei < (int)h_.elements.size(); ++ei) {
      const PlyElement& e = h_.elements[ei];
      bool fixed = true;
      std::uint64_t size = 0;
      for (const auto& p : e.properties) {
        fixed = fixed && !p.is_list;
        size += ply_size(p.type);
      }
      if (fixed && ei != l_.vertex_el) {  // skip the whole element at once
        if (size > 0 && e.count > in_.remaining() / size) truncated(e, in_.remaining() / size);
        in_.skip(size * e.count);
        continue;
      }
      for (std::uint64_t i = 0; i < e.count; ++i)
        for (int pj = 0; pj < (int)e.properties.size(); ++pj) {
          if (e.properties[pj].is_list) list(ei, i, pj);
          else scalar(ei, i, pj);
        }
    }
    // Trailing bytes after the last element are tolerated in binary files (some writers pad).
  }

 private:
  [[noreturn]] static void truncated(const PlyElement& e, std::uint64_t i) {
    throw Error(ErrorCode::truncated_file, "file ends in " + element_item(e, i), e.name + " " + std::to_string(i));
  }

  void list(int ei, std::uint64_t i, int pj) {
    const PlyElement& e = h_.elements[ei];
    const PlyProperty& p = e.properties[pj];
    if (!in_.has(ply_size(p.count_type))) truncated(e, i);
    const std::int64_t n = in_.read_int(p.count_type);
    if (n < 0)
      throw Error(ErrorCode::bad_token, "negative list count in " + element_item(e, i), e.name + " " + std::to_string(i));
    const std::size_t item = ply_size(p.type);
    if (static_cast<std::uint64_t>(n) > in_.remaining() / item) truncated(e, i);
    if (ei != l_.face_el || pj != l_.list_prop) {
      in_.skip(item * n);
      return;
    }
    for (std::int64_t k = 0; k < n; ++k) m_.face_vertices.push_back(in_.read_int(p.type));
    m_.face_start.push_back(static_cast<std::int64_t>(m_.face_vertices.size()));
  }

  void scalar(int ei, std::uint64_t i, int pj) {
    const PlyElement& e = h_.elements[ei];
    const PlyType type = e.properties[pj].type;
    if (!in_.has(ply_size(type))) truncated(e, i);
    if (ei != l_.vertex_el) {
      in_.skip(ply_size(type));
      return;
    }
    const double v = in_.read_double(type);
    for (int k = 0; k < 3; ++k)
      if (pj == l_.xyz[k]) m_.positions[i][k] = v;
  }

  const PlyHeader& h_;
  const PlyLayout& l_;
  BinaryCursor in_;
  PolygonMesh& m_;
};

}  // namespace

PolygonMesh read_ply(std::string_view data, bool keep_text) {
  if (data.empty()) throw Error(ErrorCode::empty_file, "the PLY file is empty");
  const PlyHeader header = parse_header(data);
  const PlyLayout layout = locate(header);
  const std::string_view body = data.substr(header.body_offset);
  bound_counts(header, layout, body);

  PolygonMesh m;
  const std::int64_t V = static_cast<std::int64_t>(header.elements[layout.vertex_el].count);
  m.positions.resize(V);
  const bool ascii = header.encoding == PlyEncoding::ascii;
  if (ascii && keep_text) m.position_text.resize(V);
  if (layout.face_el >= 0) {
    m.face_start.reserve(header.elements[layout.face_el].count + 1);
    m.face_vertices.reserve(3 * header.elements[layout.face_el].count);
  }
  if (ascii) AsciiBody(header, layout, body, m, keep_text).read();
  else BinaryBody(header, layout, body, m).read();
  return m;
}

}  // namespace pm
