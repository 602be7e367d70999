// Readers on small hand-written inputs; the same mesh in every format must give the same
// complex and bitwise the same coordinates.
#include "mesh_test_util.hpp"

using namespace pm;
using namespace mesh_test;

namespace {

// A unit tetrahedron, outward-oriented, with coordinates that are not short binary fractions.
const double P[4][3] = {{0.1, 0.2, 0.3}, {1.7, 0.2, 0.3}, {0.1, 2.9, 0.3}, {0.1, 0.2, -4.05}};
const int T[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

std::string tetra_off() {
  return "# a comment line\nOFF\n# counts\n4 4 6\n0.1 0.2 0.3\n1.7 0.2 0.3 # trailing comment\n0.1 2.9 0.3\n"
         "0.1 0.2 -4.05\n3 0 2 1\n3 0 1 3 255 0 0\n3 0 3 2\n3 1 2 3\n";
}

void check_tetra(const std::vector<Surface>& s) {
  REQUIRE(s.size() == 1);
  const Surface& t = s[0];
  t.complex.check_invariants();
  CHECK(t.complex.num_vertices == 4);
  CHECK(t.complex.num_faces() == 4);
  CHECK(t.complex.num_edges() == 6);
  CHECK(t.complex.euler_characteristic() == 2);
  for (int v = 0; v < 4; ++v) {
    CHECK(t.input_vertex[v] == v);
    for (int k = 0; k < 3; ++k) CHECK(std::memcmp(&t.positions[v][k], &P[v][k], sizeof(double)) == 0);
  }
  for (int f = 0; f < 4; ++f)
    for (int i = 0; i < 3; ++i) CHECK(t.complex.he_vertex[3 * f + i] == T[f][i]);
  CHECK(t.notes.empty());
}

}  // namespace

TEST_CASE("OFF: header, comments, extra per-record values") {
  check_tetra(surfaces_from_polygons(read_off(tetra_off())));
  // without the OFF keyword, counts on the header line
  check_tetra(surfaces_from_polygons(read_off("4 4 0\n0.1 0.2 0.3\n1.7 0.2 0.3\n0.1 2.9 0.3\n0.1 0.2 -4.05\n"
                                              "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3")));
  auto m = read_off(tetra_off());
  CHECK(m.position_text[1][0] == "1.7");
  CHECK(m.position_text[3][2] == "-4.05");
}

TEST_CASE("OBJ: corner forms, negative indices, ignored lines") {
  const std::string obj =
      "# tetra\nmtllib x.mtl\no thing\nv 0.1 0.2 0.3\nv 1.7 0.2 0.3\nvt 0.5 0.5\nvn 0 0 1\n"
      "v 0.1 2.9 0.3\nv 0.1 0.2 -4.05 1.0\ns off\nusemtl m\n"
      "f 1/1/1 3/1/1 2/1/1\nf 1//1 2//1 4//1\nf -4/1 -1/1 -2/1\nf 2 3 4 # comment\nl 1 2\n";
  check_tetra(surfaces_from_polygons(read_obj(obj)));
  expect_error([] { read_obj("v 0 0 0\nf 1 -2 1\n"); }, ErrorCode::index_out_of_range);
  std::string el = expect_error([] { read_obj("v 0 0 0\nv 1 0 0\nf 1 2 0\n"); }, ErrorCode::index_out_of_range);
  CHECK(el.find("face 0") != std::string::npos);
  el = expect_error([] { surfaces_from_polygons(read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n")); },
                    ErrorCode::index_out_of_range);
  CHECK(el.find("face 1") != std::string::npos);
  CHECK(el.find("8") != std::string::npos);  // 1-based 9 is 0-based 8
}

namespace {

struct PlyLayout {
  bool big_endian;
  bool ascii;
};

// The tetrahedron as PLY, with an extra element before the vertices, the vertex properties in
// the order (extra list, z, flag, x, y), coordinates as double, and the face list with
// `count_type`/`index_type`, followed by a list of texture coordinates and an int.
std::string tetra_ply(const PlyLayout& layout, const std::string& count_type, const std::string& index_type,
                      const std::string& list_name) {
  std::string h = "ply\nformat ";
  h += layout.ascii ? "ascii" : (layout.big_endian ? "binary_big_endian" : "binary_little_endian");
  h += " 1.0\ncomment unusual order\nobj_info test\nelement camera 2\nproperty list uint8 float m\nproperty short q\n"
       "element vertex 4\nproperty list uchar int junk\nproperty double z\nproperty uchar flag\nproperty double x\n"
       "property double y\nelement face 4\nproperty int before\nproperty list " +
       count_type + " " + index_type + " " + list_name + "\nproperty list uchar float texcoord\nproperty int after\n" +
       "end_header\n";
  std::string b;
  const bool be = layout.big_endian;
  auto put_int = [&](const std::string& type, long long v) {
    if (layout.ascii) {
      b += std::to_string(v) + " ";
      return;
    }
    if (type == "uchar" || type == "uint8") put<std::uint8_t>(b, (std::uint8_t)v, be);
    else if (type == "char" || type == "int8") put<std::int8_t>(b, (std::int8_t)v, be);
    else if (type == "short" || type == "int16") put<std::int16_t>(b, (std::int16_t)v, be);
    else if (type == "ushort" || type == "uint16") put<std::uint16_t>(b, (std::uint16_t)v, be);
    else if (type == "int" || type == "int32") put<std::int32_t>(b, (std::int32_t)v, be);
    else if (type == "uint" || type == "uint32") put<std::uint32_t>(b, (std::uint32_t)v, be);
    else FAIL("bad type " << type);
  };
  auto put_real = [&](double v, bool as_float) {
    if (layout.ascii) {
      char s[40];
      std::snprintf(s, sizeof s, "%.17g ", v);
      b += s;
    } else if (as_float) {
      put<float>(b, (float)v, be);
    } else {
      put<double>(b, v, be);
    }
  };
  for (int c = 0; c < 2; ++c) {
    put_int("uint8", 2);
    put_real(1.5, true);
    put_real(-2.5, true);
    put_int("short", -7);
    if (layout.ascii) b += "\n";
  }
  for (int v = 0; v < 4; ++v) {
    put_int("uchar", v % 2);
    if (v % 2) put_int("int", 99);
    put_real(P[v][2], false);
    put_int("uchar", 1);
    put_real(P[v][0], false);
    put_real(P[v][1], false);
    if (layout.ascii) b += "\n";
  }
  for (int f = 0; f < 4; ++f) {
    put_int("int", -1);
    put_int(count_type, 3);
    for (int i = 0; i < 3; ++i) put_int(index_type, T[f][i]);
    put_int("uchar", 2);
    put_real(0.25, true);
    put_real(0.75, true);
    put_int("int", 12345);
    if (layout.ascii) b += "\n";
  }
  return h + b;
}

}  // namespace

TEST_CASE("PLY: three encodings, unusual property order, every list type") {
  const char* count_types[] = {"uchar", "uint8", "char", "int8", "ushort", "short", "int", "uint", "int16", "uint16", "int32", "uint32"};
  const char* index_types[] = {"int", "uint", "int32", "uint32", "short", "ushort", "int16", "uint16", "char", "uchar", "int8", "uint8"};
  for (PlyLayout layout : {PlyLayout{false, true}, PlyLayout{false, false}, PlyLayout{true, false}}) {
    for (int i = 0; i < 12; ++i) {
      for (const char* name : {"vertex_indices", "vertex_index"}) {
        CAPTURE(layout.ascii);
        CAPTURE(layout.big_endian);
        CAPTURE(count_types[i]);
        CAPTURE(index_types[i]);
        std::string data = tetra_ply(layout, count_types[i], index_types[(i + 5) % 12], name);
        PolygonMesh m = read_ply(data);
        CHECK(m.position_text.size() == (layout.ascii ? 4u : 0u));
        check_tetra(surfaces_from_polygons(m));
      }
    }
  }
}

TEST_CASE("PLY: float coordinates, CRLF header, truncation and counts") {
  std::string data = "ply\r\nformat binary_little_endian 1.0\r\nelement vertex 3\r\nproperty float x\r\nproperty float y\r\n"
                     "property float z\r\nelement face 1\r\nproperty list uchar uint vertex_indices\r\nend_header\r\n";
  for (float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) put<float>(data, x, false);
  put<std::uint8_t>(data, 3, false);
  for (std::uint32_t i : {0u, 1u, 2u}) put<std::uint32_t>(data, i, false);
  auto s = surfaces_from_polygons(read_ply(data));
  REQUIRE(s.size() == 1);
  CHECK(s[0].complex.num_faces() == 1);
  for (std::size_t cut = 1; cut < 13; ++cut) {
    std::string el = expect_error([&] { read_ply(data.substr(0, data.size() - cut)); }, ErrorCode::truncated_file);
    CHECK(el.find("face 0") != std::string::npos);
  }
  std::string el = expect_error([&] { read_ply(data.substr(0, data.size() - 13 - 4)); }, ErrorCode::truncated_file);
  CHECK(el.find("vertex 2") != std::string::npos);
}

TEST_CASE("PMI: torus with one vertex, loops, L and L2 forms") {
  // The square torus: a (bottom), b (left), c (diagonal); lower triangle +a +b -c, upper +c -a -b.
  const std::string pmi =
      "PMI 1\n# a one-vertex torus\n1 3 2\ne 0 0 L=1      # a\ne 0 0 L2=1/1   # b\ne 0 0 L2=2\nf +0 +1 -2\nf +2 -0 -1\n";
  auto s = surfaces_from_intrinsic(read_pmi(pmi));
  REQUIRE(s.size() == 1);
  const Surface& t = s[0];
  t.complex.check_invariants();
  CHECK(!t.embedded());
  CHECK(t.complex.num_vertices == 1);
  CHECK(t.complex.num_edges() == 3);
  CHECK(t.complex.euler_characteristic() == 0);
  CHECK(t.complex.orientable);
  CHECK(t.edge_sq_length_text == std::vector<std::string>{"L:1", "1/1", "2"});
  CHECK(t.edge_sq_lengths == std::vector<double>{1, 1, 2});
  for (int h = 0; h < 6; ++h) CHECK(t.complex.he_twin[h] >= 0);
  CHECK(t.notes.empty());

  // the same through the API
  std::vector<IntrinsicEdge> edges = {{0, 0, 1, "L:1"}, {0, 0, 1, "1/1"}, {0, 0, 2, "2"}};
  Surface api = make_intrinsic_surface(1, edges,
                                       {{encode_edge_ref(0, false), encode_edge_ref(1, false), encode_edge_ref(2, true)},
                                        {encode_edge_ref(2, false), encode_edge_ref(0, true), encode_edge_ref(1, true)}});
  CHECK(api.complex.he_vertex == t.complex.he_vertex);
  CHECK(api.complex.he_twin == t.complex.he_twin);
  CHECK(api.complex.he_edge == t.complex.he_edge);

  // the second face given with the other orientation is repaired (tie 1:1 -> face 0 wins)
  auto r = surfaces_from_intrinsic(read_pmi("PMI 1\n1 3 2\ne 0 0 L=1\ne 0 0 L=1\ne 0 0 L2=2\nf +0 +1 -2\nf +1 +0 -2\n"));
  REQUIRE(r.size() == 1);
  REQUIRE(r[0].notes.size() == 1);
  CHECK(r[0].notes[0].find("reoriented 1 faces (input faces 1)") != std::string::npos);
  CHECK(r[0].complex.orientable);
  r[0].complex.check_invariants();
}

TEST_CASE("PMI: a rational L2 is parsed to its nearest double, multi-edges are legal") {
  // Two triangles glued along all three edges: a sphere with 3 vertices, 3 edges, 2 faces.
  auto s = surfaces_from_intrinsic(
      read_pmi("PMI 1\n3 3 2\ne 0 1 L2=1/3\ne 1 2 L2=1/3\ne 2 0 L2=0.3333333333333333333333\nf +0 +1 +2\nf -2 -1 -0\n"));
  REQUIRE(s.size() == 1);
  CHECK(s[0].edge_sq_lengths[0] == 1.0 / 3.0);  // 1/3 correctly rounded equals the double quotient
  CHECK(s[0].complex.euler_characteristic() == 2);
  // exactly degenerate only in exact arithmetic: 1, 1, 4 (squared) is l = 1, 1, 2
  expect_error([] { surfaces_from_intrinsic(read_pmi("PMI 1\n3 3 1\ne 0 1 L2=1\ne 1 2 L2=1\ne 2 0 L2=4\nf +0 +1 +2\n")); },
               ErrorCode::degenerate_face);
  expect_error([] { read_pmi("PMI 1\n3 3 1\ne 0 1 L2=1\ne 1 2 L2=1\ne 2 0 L2=4\nf 0 +1 +2\n"); }, ErrorCode::bad_token);
  expect_error([] { surfaces_from_intrinsic(read_pmi("PMI 1\n3 3 1\ne 0 1 L2=0/1\ne 1 2 L2=1\ne 2 0 L2=1\nf +0 +1 +2\n")); },
               ErrorCode::invalid_length);
  expect_error([] { read_pmi("PMI 1\n3 3 1\ne 0 1 L2=1/0\ne 1 2 L2=1\ne 2 0 L2=1\nf +0 +1 +2\n"); }, ErrorCode::bad_token);
  expect_error([] { surfaces_from_intrinsic(read_pmi("PMI 1\n3 3 1\ne 0 1 L2=-1/2\ne 1 2 L2=1\ne 2 0 L2=1\nf +0 +1 +2\n")); },
               ErrorCode::invalid_length);
}

TEST_CASE("format detection") {
  CHECK(detect_format("a/b.OFF", "") == MeshFormat::off);
  CHECK(detect_format("x.Ply", "") == MeshFormat::ply);
  CHECK(detect_format("x.pmi", "") == MeshFormat::pmi);
  CHECK(detect_format("x.obj", "") == MeshFormat::obj);
  CHECK(detect_format("noext", "ply\nformat") == MeshFormat::ply);
  CHECK(detect_format("x.STL", "") == MeshFormat::stl);
  CHECK(detect_format("noext", "solid x\nendsolid x\n") == MeshFormat::stl);
  CHECK(detect_format("x.xyz", "solid") == MeshFormat::stl);  // by content
  expect_error([] { detect_format("x.xyz", "hello"); }, ErrorCode::unsupported_format);
  expect_error([] { load_surfaces("/nonexistent/dir/file.off"); }, ErrorCode::io);
}

TEST_CASE("decimal text is kept only when asked for (keep_decimal_text, for exact input)") {
  const std::string path = temp_path("text.off");
  std::ofstream(path) << tetra_off();
  auto plain = load_surfaces(path);
  REQUIRE(plain.size() == 1);
  CHECK(plain[0].position_text.empty());
  LoadOptions o;
  o.keep_decimal_text = true;
  auto with_text = load_surfaces(path, o);
  REQUIRE(with_text.size() == 1);
  REQUIRE(with_text[0].position_text.size() == 4);
  CHECK(with_text[0].position_text[1][0] == "1.7");
  CHECK(with_text[0].position_text[3][2] == "-4.05");
  CHECK(with_text[0].positions == plain[0].positions);
  CHECK(with_text[0].complex.he_vertex == plain[0].complex.he_vertex);
}
