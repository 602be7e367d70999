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

}  // namespace

PolygonMesh read_ply(std::string_view data) {
  if (data.empty()) throw Error(ErrorCode::empty_file, "the PLY file is empty");
  // ---- header, line by line
  std::size_t pos = 0;
  int line_no = 0;
  auto next_header_line = [&](std::string_view& line) {
    if (pos >= data.size()) return false;
    std::size_t end = data.find('\n', pos);
    if (end == std::string_view::npos) end = data.size();
    line = data.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = end < data.size() ? end + 1 : end;
    ++line_no;
    return true;
  };
  auto header_error = [&](const std::string& msg) {
    throw Error(ErrorCode::bad_token, msg, "line " + std::to_string(line_no));
  };
  std::string_view line;
  next_header_line(line);
  if (line != "ply") header_error("a PLY file must start with the line 'ply'");
  PlyEncoding encoding = PlyEncoding::ascii;
  bool have_format = false, have_end = false;
  std::vector<PlyElement> elements;
  while (next_header_line(line)) {
    TextScanner words(line, 0);
    std::string_view kw = words.token();
    if (kw.empty() || kw == "comment" || kw == "obj_info") continue;
    if (kw == "end_header") {
      have_end = true;
      break;
    }
    if (kw == "format") {
      std::string_view enc = words.token(), ver = words.token();
      if (enc == "ascii") encoding = PlyEncoding::ascii;
      else if (enc == "binary_little_endian") encoding = PlyEncoding::little;
      else if (enc == "binary_big_endian") encoding = PlyEncoding::big;
      else header_error("unknown PLY format '" + std::string(enc.substr(0, 40)) + "'");
      if (ver != "1.0") header_error("unsupported PLY version '" + std::string(ver.substr(0, 20)) + "'");
      have_format = true;
    } else if (kw == "element") {
      PlyElement e;
      e.name = std::string(words.token());
      std::string_view c = words.token();
      std::int64_t n;
      if (e.name.empty() || !mesh_detail::parse_int(c, n) || n < 0) header_error("bad element line");
      e.count = static_cast<std::uint64_t>(n);
      elements.push_back(std::move(e));
    } else if (kw == "property") {
      if (elements.empty()) header_error("property before any element");
      PlyProperty p;
      std::string_view t = words.token();
      if (t == "list") {
        p.is_list = true;
        if (!ply_type_from_name(words.token(), p.count_type) || !is_integer(p.count_type))
          header_error("list count type must be an integer type");
        t = words.token();
      }
      if (!ply_type_from_name(t, p.type)) header_error("unknown property type '" + std::string(t.substr(0, 40)) + "'");
      p.name = std::string(words.token());
      if (p.name.empty()) header_error("property without a name");
      elements.back().properties.push_back(std::move(p));
    } else {
      header_error("unknown header keyword '" + std::string(kw.substr(0, 40)) + "'");
    }
  }
  if (!have_end) throw Error(ErrorCode::truncated_file, "file ends inside the PLY header (no end_header)", "header");
  if (!have_format) throw Error(ErrorCode::bad_token, "PLY header has no format line", "header");

  // ---- locate what we need
  int vertex_el = -1, face_el = -1, xyz[3] = {-1, -1, -1}, list_prop = -1;
  for (int i = 0; i < (int)elements.size(); ++i) {
    if (elements[i].name == "vertex" && vertex_el < 0) vertex_el = i;
    if (elements[i].name == "face" && face_el < 0) face_el = i;
  }
  if (vertex_el < 0) throw Error(ErrorCode::bad_token, "PLY header has no vertex element", "header");
  {
    const auto& props = elements[vertex_el].properties;
    const char* names[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      for (int j = 0; j < (int)props.size(); ++j)
        if (props[j].name == names[k] && !props[j].is_list) xyz[k] = j;
      if (xyz[k] < 0) throw Error(ErrorCode::bad_token, std::string("PLY vertex element has no scalar property ") + names[k], "header");
    }
  }
  if (face_el >= 0) {
    const auto& props = elements[face_el].properties;
    for (int j = 0; j < (int)props.size(); ++j)
      if (props[j].is_list && (props[j].name == "vertex_indices" || props[j].name == "vertex_index")) list_prop = j;
    if (list_prop < 0) throw Error(ErrorCode::bad_token, "PLY face element has no vertex_indices list", "header");
    if (!is_integer(props[list_prop].type)) throw Error(ErrorCode::bad_token, "PLY face indices must have an integer type", "header");
  }

  // ---- bound every count by the bytes that remain, before allocating anything
  const std::string_view body = data.substr(pos);
  {
    unsigned __int128 need = 0;
    for (const auto& e : elements) {
      std::uint64_t per = 0;
      for (const auto& p : e.properties)
        per += encoding == PlyEncoding::ascii ? 1 : ply_size(p.is_list ? p.count_type : p.type);
      need += static_cast<unsigned __int128>(e.count) * per;
      const std::uint64_t available =
          encoding == PlyEncoding::ascii ? mesh_detail::max_tokens(body.size()) : body.size();
      if (need > 2 * static_cast<unsigned __int128>(available))
        throw Error(ErrorCode::count_too_large,
                    "header claims " + std::to_string(e.count) + " " + e.name + " elements, more than twice the " +
                        std::to_string(body.size()) + " bytes after the header could hold",
                    "element " + e.name);
    }
    if (elements[vertex_el].count > INT_MAX || (face_el >= 0 && elements[face_el].count > INT_MAX))
      throw Error(ErrorCode::count_too_large, "more than 2^31-1 vertices or faces", "header");
  }

  PolygonMesh m;
  const std::int64_t V = static_cast<std::int64_t>(elements[vertex_el].count);
  m.positions.resize(V);
  if (encoding == PlyEncoding::ascii) m.position_text.resize(V);
  if (face_el >= 0) {
    m.face_start.reserve(elements[face_el].count + 1);
    m.face_vertices.reserve(3 * elements[face_el].count);
  }

  if (encoding == PlyEncoding::ascii) {
    TextScanner in(body, 0);
    for (int ei = 0; ei < (int)elements.size(); ++ei) {
      const PlyElement& e = elements[ei];
      for (std::uint64_t i = 0; i < e.count; ++i) {
        auto next = [&]() {
          std::string_view t = in.token();
          if (t.empty())
            throw Error(ErrorCode::truncated_file, "file ends in " + element_item(e, i), e.name + " " + std::to_string(i));
          return t;
        };
        for (int pj = 0; pj < (int)e.properties.size(); ++pj) {
          const PlyProperty& p = e.properties[pj];
          if (p.is_list) {
            std::string_view t = next();
            std::int64_t n;
            if (!mesh_detail::parse_int(t, n) || n < 0) in.bad(t, "a list count in " + element_item(e, i));
            const bool keep = ei == face_el && pj == list_prop;
            for (std::int64_t k = 0; k < n; ++k) {
              std::string_view item = next();
              std::int64_t iv;
              double dv;
              if (is_integer(p.type) ? !mesh_detail::parse_int(item, iv) : !mesh_detail::parse_double(item, dv))
                in.bad(item, "a list item in " + element_item(e, i));
              if (keep) m.face_vertices.push_back(iv);
            }
            if (keep) m.face_start.push_back(static_cast<std::int64_t>(m.face_vertices.size()));
          } else {
            std::string_view t = next();
            double dv;
            std::int64_t iv;
            if (is_integer(p.type)) {
              if (!mesh_detail::parse_int(t, iv)) in.bad(t, "an integer in " + element_item(e, i));
              dv = static_cast<double>(iv);
            } else if (!mesh_detail::parse_double(t, dv)) {
              in.bad(t, "a number in " + element_item(e, i));
            }
            if (ei == vertex_el)
              for (int k = 0; k < 3; ++k)
                if (pj == xyz[k]) {
                  m.positions[i][k] = dv;
                  m.position_text[i][k] = std::string(t);
                }
          }
        }
      }
    }
    std::string_view extra = in.token();
    if (!extra.empty()) in.bad(extra, "end of file after the last element");
    return m;
  }

  BinaryCursor in(body, encoding == PlyEncoding::big);
  for (int ei = 0; ei < (int)elements.size(); ++ei) {
    const PlyElement& e = elements[ei];
    auto truncated = [&](std::uint64_t i) {
      throw Error(ErrorCode::truncated_file, "file ends in " + element_item(e, i), e.name + " " + std::to_string(i));
    };
    bool fixed = true;
    std::uint64_t size = 0;
    for (const auto& p : e.properties) {
      fixed = fixed && !p.is_list;
      size += ply_size(p.type);
    }
    if (fixed && ei != vertex_el) {  // skip the whole element at once
      if (size > 0 && e.count > in.remaining() / size) truncated(in.remaining() / size);
      in.skip(size * e.count);
      continue;
    }
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (int pj = 0; pj < (int)e.properties.size(); ++pj) {
        const PlyProperty& p = e.properties[pj];
        if (p.is_list) {
          if (!in.has(ply_size(p.count_type))) truncated(i);
          std::int64_t n = in.read_int(p.count_type);
          if (n < 0)
            throw Error(ErrorCode::bad_token, "negative list count in " + element_item(e, i), e.name + " " + std::to_string(i));
          const std::size_t item = ply_size(p.type);
          if (static_cast<std::uint64_t>(n) > in.remaining() / item) truncated(i);
          if (ei == face_el && pj == list_prop) {
            for (std::int64_t k = 0; k < n; ++k) m.face_vertices.push_back(in.read_int(p.type));
            m.face_start.push_back(static_cast<std::int64_t>(m.face_vertices.size()));
          } else {
            in.skip(item * n);
          }
        } else {
          if (!in.has(ply_size(p.type))) truncated(i);
          if (ei == vertex_el) {
            double v = in.read_double(p.type);
            for (int k = 0; k < 3; ++k)
              if (pj == xyz[k]) m.positions[i][k] = v;
          } else {
            in.skip(ply_size(p.type));
          }
        }
      }
    }
  }
  // Trailing bytes after the last element are tolerated in binary files (some writers pad).
  return m;
}

}  // namespace pm
