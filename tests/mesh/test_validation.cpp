// Validation: the broken-file corpus (one file per problem, each with its specific code and
// named element), orientation repair (majority rule), non-orientable surfaces, round trips.
#include <algorithm>
#include <cmath>

#include "../fuzz/mesh_invariants.hpp"
#include "core/halfedge_order.hpp"
#include "mesh_test_util.hpp"

using namespace pm;
using namespace mesh_test;

namespace {

std::string broken(const std::string& name) { return std::string(PM_TEST_DATA_DIR) + "/broken/" + name; }

struct Case {
  const char* file;
  ErrorCode code;
  const char* element;  // must occur in the error's element
};

}  // namespace

TEST_CASE("broken corpus: each file fails with its own code and names the element") {
  const Case cases[] = {
      {"empty.off", ErrorCode::empty_file, ""},
      {"truncated.off", ErrorCode::truncated_file, "vertex 2"},
      {"truncated.obj", ErrorCode::truncated_file, "face 0"},
      {"truncated_ascii.ply", ErrorCode::truncated_file, "face 0"},
      {"truncated_binary.ply", ErrorCode::truncated_file, "face 0"},
      {"bad_token.off", ErrorCode::bad_token, "line 4"},
      {"index_out_of_range.off", ErrorCode::index_out_of_range, "face 0 (vertex index 7)"},
      {"quad_face.off", ErrorCode::non_triangular_face, "face 0"},
      {"repeated_index.off", ErrorCode::repeated_index, "face 0"},
      {"duplicate_face.off", ErrorCode::duplicate_face, "face 1 and face 4"},
      {"nan_coordinate.off", ErrorCode::non_finite_coordinate, "vertex 1"},
      {"inf_coordinate.obj", ErrorCode::non_finite_coordinate, "vertex 3"},
      {"zero_area.off", ErrorCode::degenerate_face, "face 1"},
      {"non_manifold_edge.off", ErrorCode::non_manifold_edge, "edge (0, 1)"},
      {"non_manifold_vertex.off", ErrorCode::non_manifold_vertex, "vertex 0"},
      {"mobius.off", ErrorCode::non_orientable, "face"},
      {"huge_count.off", ErrorCode::count_too_large, "header"},
      {"huge_count.ply", ErrorCode::count_too_large, "element vertex"},
      {"bad_triangle.pmi", ErrorCode::degenerate_face, "face 0"},
      {"unchained.pmi", ErrorCode::bad_token, "face 0"},
      {"invalid_length.pmi", ErrorCode::invalid_length, "edge 1"},
      {"stl_bad_size.stl", ErrorCode::bad_token, "byte 184"},
      {"stl_huge_count.stl", ErrorCode::count_too_large, "header"},
      {"stl_truncated.stl", ErrorCode::truncated_file, "facet 1"},
      {"stl_quad_facet.stl", ErrorCode::non_triangular_face, "facet 1"},
      {"stl_bad_token.stl", ErrorCode::bad_token, "line 4"},
      {"stl_nan.stl", ErrorCode::non_finite_coordinate, "facet 0"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.file);
    std::string el = expect_error([&] { load_surfaces(broken(c.file)); }, c.code);
    CHECK(el.find(c.element) != std::string::npos);
    // validate_file reports the same problem first
    auto all = validate_file(broken(c.file));
    REQUIRE(!all.empty());
    CHECK(all.front().code() == c.code);
  }
}

TEST_CASE("fuzzer regressions load or fail with a pm::Error") {
  // The minimised libFuzzer corpus (tests/fuzz/README.md). Each file is a fuzzer input: its first
  // byte selects the format (value % 5: OFF, OBJ, PLY, PMI, STL), as in fuzz_readers.cpp, and it is
  // loaded with the fuzzer's two option sets. Whatever loads must satisfy the mesh invariants.
  const auto dir = std::filesystem::path(PM_TEST_DATA_DIR) / "broken" / "fuzz";
  REQUIRE(std::filesystem::is_directory(dir));
  const MeshFormat formats[5] = {MeshFormat::off, MeshFormat::obj, MeshFormat::ply, MeshFormat::pmi, MeshFormat::stl};
  int n = 0, loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    CAPTURE(entry.path().string());
    const std::string bytes = read_file_bytes(entry.path().string());
    if (bytes.empty()) continue;
    for (int variant = 0; variant < 2; ++variant) {
      LoadOptions options;
      options.triangulate = options.allow_nonorientable = variant == 1;
      options.weld_tolerance = variant == 1 ? 1e-3 : 0;
      try {
        auto surfaces = load_surfaces_from_bytes(std::string_view(bytes).substr(1),
                                                 formats[static_cast<unsigned char>(bytes[0]) % 5], options);
        for (const Surface& s : surfaces) CHECK(pm_fuzz::mesh_invariant_violation(s) == "");
        ++loaded;
      } catch (const Error& e) {
        CHECK(e.code() != ErrorCode::internal);
      }
    }
    ++n;
  }
  CHECK(n >= 20);
  CHECK(loaded > 0);  // the corpus holds valid meshes too, whose invariants were checked
}

TEST_CASE("quad faces load with triangulate, with a note") {
  LoadOptions o;
  o.triangulate = true;
  auto s = load_surfaces(broken("quad_face.off"), o);
  REQUIRE(s.size() == 1);
  CHECK(s[0].complex.num_faces() == 2);
  CHECK(s[0].input_face == std::vector<std::int64_t>{0, 0});
  CHECK(s[0].complex.euler_characteristic() == 1);
  REQUIRE(s[0].notes.size() == 1);
  CHECK(s[0].notes[0].find("triangulated 1") != std::string::npos);
}

TEST_CASE("orientation repair keeps the majority, ties keep the first face") {
  // Octahedron whose face 0 is reversed: BFS from face 0 flips the 7 others, the majority rule
  // undoes that and flips face 0 alone.
  auto s = load_surfaces(broken("inconsistent_orientation.off"));
  REQUIRE(s.size() == 1);
  REQUIRE(s[0].notes.size() == 1);
  CHECK(s[0].notes[0].find("reoriented 1 faces (input faces 0)") != std::string::npos);
  CHECK(s[0].complex.euler_characteristic() == 2);
  // The repaired face is face 0 with two corners swapped; the others are as in the input.
  CHECK(s[0].complex.he_vertex[0] == 0);
  CHECK(s[0].complex.he_vertex[1] == 4);
  CHECK(s[0].complex.he_vertex[2] == 2);
  s[0].complex.check_invariants();

  // Tie: tetrahedron with faces 2 and 3 reversed (2 against 2): face 0's orientation wins.
  std::vector<std::array<double, 3>> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  auto t = surfaces_from_triangles(p, {{0, 2, 1}, {0, 1, 3}, {0, 2, 3}, {1, 3, 2}});
  REQUIRE(t.size() == 1);
  REQUIRE(t[0].notes.size() == 1);
  CHECK(t[0].notes[0].find("reoriented 2 faces (input faces 2, 3)") != std::string::npos);
  // and the other way round: faces 0, 1 reversed -> faces 2, 3 flipped (face 0 keeps its own)
  auto u = surfaces_from_triangles(p, {{0, 1, 2}, {0, 3, 1}, {0, 3, 2}, {1, 2, 3}});
  REQUIRE(u[0].notes.size() == 1);
  CHECK(u[0].notes[0].find("input faces 2, 3") != std::string::npos);
  // Each result is consistently oriented: every twin pair reversed.
  for (const Surface* x : {&t[0], &u[0]}) {
    const Complex& c = x->complex;
    for (int h = 0; h < c.num_halfedges(); ++h) CHECK(c.tail(c.he_twin[h]) == c.head(h));
  }
}

TEST_CASE("Möbius strip: non_orientable, or kept with allow_nonorientable") {
  LoadOptions o;
  o.allow_nonorientable = true;
  auto s = load_surfaces(broken("mobius.off"), o);
  REQUIRE(s.size() == 1);
  CHECK_FALSE(s[0].complex.orientable);
  s[0].complex.check_invariants();
  CHECK(s[0].complex.euler_characteristic() == 0);
  int boundary = 0;
  for (int e = 0; e < s[0].complex.num_edges(); ++e) boundary += s[0].complex.is_boundary_edge(e);
  CHECK(boundary == 5);
}

TEST_CASE("components, unreferenced vertices and input numbering") {
  // two triangles far apart plus an unused vertex 3 between them
  std::vector<std::array<double, 3>> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {9, 9, 9}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}};
  auto s = surfaces_from_triangles(p, {{4, 5, 6}, {0, 1, 2}});
  REQUIRE(s.size() == 2);
  CHECK(s[0].input_face == std::vector<std::int64_t>{0});
  CHECK(s[0].input_vertex == std::vector<std::int64_t>{4, 5, 6});
  CHECK(s[1].input_vertex == std::vector<std::int64_t>{0, 1, 2});
  for (const auto& x : s) {
    REQUIRE(x.notes.size() == 1);
    CHECK(x.notes[0].find("dropped 1 unreferenced vertices (input vertices 3)") != std::string::npos);
  }
}

TEST_CASE("validate_all lists every problem in stage order") {
  PolygonMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {NAN, 0, 0}, {2, 0, 0}};
  m.face_vertices = {0, 1, 2, /*repeated*/ 0, 0, 1, /*out of range*/ 0, 1, 9, /*nan*/ 0, 1, 3, /*zero area*/ 0, 1, 4,
                     /*duplicate*/ 2, 1, 0};
  m.face_start = {0, 3, 6, 9, 12, 15, 18};
  auto all = validate_all(m);
  std::vector<ErrorCode> codes;
  for (const auto& e : all) codes.push_back(e.code());
  CHECK(codes == std::vector<ErrorCode>{ErrorCode::repeated_index, ErrorCode::index_out_of_range,
                                        ErrorCode::non_finite_coordinate, ErrorCode::degenerate_face,
                                        ErrorCode::duplicate_face});
  std::string el = expect_error([&] { surfaces_from_polygons(m); }, ErrorCode::repeated_index);
  CHECK(el.find("face 1") != std::string::npos);
}

TEST_CASE("exact collinearity: a face that double arithmetic would call flat is kept") {
  // b = (1 + 2^-52, 1), c = (1, 1 - 2^-53): the cross product's z is 2^-53 - 2^-105 exactly,
  // but both of its products round to 1 in double, so a naive double test would call it flat.
  const double x1 = 1 + std::ldexp(1.0, -52), y2 = 1 - std::ldexp(1.0, -53);
  CHECK(x1 * y2 - 1.0 * 1.0 == 0.0);  // the naive evaluation
  std::vector<std::array<double, 3>> p = {{0, 0, 0}, {x1, 1, 0}, {1, y2, 0}};
  CHECK(surfaces_from_triangles(p, {{0, 1, 2}}).size() == 1);
  const double e = std::ldexp(1.0, -30);
  std::vector<std::array<double, 3>> q = {{0, 0, 0}, {1 + e, 1 + e, 1 + e}, {3, 3, 3}};
  expect_error([&] { surfaces_from_triangles(q, {{0, 1, 2}}); }, ErrorCode::degenerate_face);
}

namespace {

Surface grid_torus_like_disc(int n) {
  // an n x n grid of the unit square with irrational-looking coordinates: a disc
  std::vector<std::array<double, 3>> p;
  std::vector<std::array<int, 3>> f;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) p.push_back({i / 3.0, j / 7.0, std::sin(i * 0.37 + j * 1.1)});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      f.push_back({a, b, d});
      f.push_back({a, d, c});
    }
  auto s = surfaces_from_triangles(p, f);
  REQUIRE(s.size() == 1);
  return s[0];
}

void check_same(const Surface& a, const Surface& b) {
  CHECK(a.complex.num_vertices == b.complex.num_vertices);
  CHECK(a.complex.he_vertex == b.complex.he_vertex);
  CHECK(a.complex.he_twin == b.complex.he_twin);
  CHECK(a.complex.he_edge == b.complex.he_edge);
  CHECK(a.complex.edge_halfedge == b.complex.edge_halfedge);
  REQUIRE(a.positions.size() == b.positions.size());
  CHECK(std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(a.positions[0])) == 0);
}

}  // namespace

TEST_CASE("round trips: OFF, OBJ, PLY give the same complex and bitwise the same coordinates") {
  Surface s = grid_torus_like_disc(6);
  write_off(temp_path("rt.off"), s);
  write_obj(temp_path("rt.obj"), s);
  write_ply(temp_path("rt.ply"), s);
  for (const char* name : {"rt.off", "rt.obj", "rt.ply"}) {
    CAPTURE(name);
    auto r = load_surfaces(temp_path(name));
    REQUIRE(r.size() == 1);
    check_same(s, r[0]);
  }
}

TEST_CASE("round trip PMI: embedded surface as exact squared lengths, intrinsic as given") {
  Surface s = grid_torus_like_disc(3);
  write_pmi(temp_path("rt.pmi"), s);
  auto r = load_surfaces(temp_path("rt.pmi"));
  REQUIRE(r.size() == 1);
  CHECK(r[0].complex.he_vertex == s.complex.he_vertex);
  CHECK(r[0].complex.he_twin == s.complex.he_twin);
  CHECK(r[0].complex.he_edge == s.complex.he_edge);
  const auto from_positions = s.squared_lengths_double();
  REQUIRE(r[0].edge_sq_lengths.size() == from_positions.size());
  for (std::size_t e = 0; e < from_positions.size(); ++e) {
    // the file holds the exact value, read back to its nearest double; the double evaluation
    // from positions has relative error below 4 units of 2^-53 (5 rounded operations, each
    // term's error bounded by the sum of positive terms).
    CHECK(std::fabs(r[0].edge_sq_lengths[e] - from_positions[e]) <= 4 * std::ldexp(from_positions[e], -53));
    CHECK(r[0].edge_sq_length_text[e].find_first_not_of("0123456789/") == std::string::npos);
  }
  // intrinsic -> PMI -> intrinsic is the identity on texts
  write_pmi(temp_path("rt2.pmi"), r[0]);
  auto r2 = load_surfaces(temp_path("rt2.pmi"));
  REQUIRE(r2.size() == 1);
  CHECK(r2[0].edge_sq_length_text == r[0].edge_sq_length_text);
  CHECK(r2[0].edge_sq_lengths == r[0].edge_sq_lengths);
  CHECK(r2[0].complex.he_vertex == r[0].complex.he_vertex);
  CHECK(r2[0].complex.he_edge == r[0].complex.he_edge);
}

TEST_CASE("halfedges_by_edge_key is the sort by (min, max, index), build_complex_sorted glues as build_complex") {
  // Random triangles over few vertices (many equal keys, runs of every length).
  std::uint64_t state = 12345;
  auto next = [&](int n) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<int>((state >> 33) % n);
  };
  const int V = 40;
  std::vector<std::array<int, 3>> faces;
  while (faces.size() < 500) {
    std::array<int, 3> t{next(V), next(V), next(V)};
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) faces.push_back(t);
  }
  std::vector<std::pair<std::uint64_t, int>> reference;
  for (int h = 0; h < 3 * static_cast<int>(faces.size()); ++h) {
    const std::uint64_t a = faces[h / 3][h % 3], b = faces[h / 3][(h % 3 + 1) % 3];
    reference.emplace_back(std::min(a, b) << 32 | std::max(a, b), h);
  }
  std::sort(reference.begin(), reference.end());
  const std::vector<int> order = halfedges_by_edge_key(V, faces);
  REQUIRE(order.size() == reference.size());
  bool same = true;
  for (std::size_t i = 0; i < order.size(); ++i) same &= order[i] == reference[i].second;
  CHECK(same);
  // An increasing renumbering (v -> 3v + 1 among 3V + 1 vertices) keeps the order.
  std::vector<std::array<int, 3>> spread = faces;
  for (auto& t : spread)
    for (int& v : t) v = 3 * v + 1;
  CHECK(halfedges_by_edge_key(3 * V + 1, spread) == order);
  // On a manifold surface the sorted path and build_complex agree.
  Surface s = grid_torus_like_disc(5);
  std::vector<std::array<int, 3>> tri;
  for (int t = 0; t < s.complex.num_faces(); ++t)
    tri.push_back({s.complex.he_vertex[3 * t], s.complex.he_vertex[3 * t + 1], s.complex.he_vertex[3 * t + 2]});
  const Complex a = build_complex(s.complex.num_vertices, tri);
  const Complex b = build_complex_sorted(s.complex.num_vertices, tri, halfedges_by_edge_key(s.complex.num_vertices, tri));
  CHECK(a.he_twin == b.he_twin);
  CHECK(a.he_edge == b.he_edge);
  CHECK(a.edge_halfedge == b.edge_halfedge);
  CHECK(a.he_twin == s.complex.he_twin);
  std::vector<int> shuffled = halfedges_by_edge_key(s.complex.num_vertices, tri);
  std::reverse(shuffled.begin(), shuffled.end());
  expect_error([&] { build_complex_sorted(s.complex.num_vertices, tri, shuffled); }, ErrorCode::internal);
}
