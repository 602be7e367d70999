// STL: ASCII and binary reading (told apart by content), exact and tolerance welding, errors,
// and the writer's round trip.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "mesh_test_util.hpp"

using namespace pm;
using namespace mesh_test;

namespace {

const double P[4][3] = {{0.1, 0.2, 0.3}, {1.7, 0.2, 0.3}, {0.1, 2.9, 0.3}, {0.1, 0.2, -4.05}};
const int T[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

std::string tetra_ascii() {
  // keywords in mixed case, the facets split over two solids
  std::string s = "solid tetra\n";
  for (int f = 0; f < 4; ++f) {
    if (f == 2) s += "endsolid tetra\nSOLID second\n";
    s += "  facet normal 0 0 0\n    outer loop\n";
    for (int i = 0; i < 3; ++i) {
      char line[128];
      std::snprintf(line, sizeof line, "      Vertex %.17g %.17g %.17g\n", P[T[f][i]][0], P[T[f][i]][1], P[T[f][i]][2]);
      s += line;
    }
    s += "    endloop\n  ENDFACET\n";
  }
  return s + "endsolid second\n";
}

std::string binary_stl(const std::vector<std::array<std::array<float, 3>, 3>>& facets, const std::string& header,
                       std::uint32_t claimed) {
  std::string s = header.substr(0, 80);
  s.resize(80, ' ');
  put(s, claimed, false);
  for (const auto& f : facets) {
    for (int k = 0; k < 3; ++k) put(s, 0.0f, false);
    for (const auto& p : f)
      for (float x : p) put(s, x, false);
    put(s, std::uint16_t{0}, false);
  }
  return s;
}

std::vector<std::array<std::array<float, 3>, 3>> tetra_facets() {
  std::vector<std::array<std::array<float, 3>, 3>> out;
  for (const auto& t : T) {
    std::array<std::array<float, 3>, 3> f;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) f[i][k] = static_cast<float>(P[t[i]][k]);
    out.push_back(f);
  }
  return out;
}

// Corner positions of face t, bitwise.
std::array<std::array<double, 3>, 3> corners(const Surface& s, int t) {
  return {s.positions[s.complex.he_vertex[3 * t]], s.positions[s.complex.he_vertex[3 * t + 1]],
          s.positions[s.complex.he_vertex[3 * t + 2]]};
}

// A torus of revolution, n x m quads split in two: a closed surface, chi = 0.
Surface torus(int n, int m) {
  std::vector<std::array<double, 3>> p;
  std::vector<std::array<int, 3>> f;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
      p.push_back({(2 + std::cos(v)) * std::cos(u), (2 + std::cos(v)) * std::sin(u), std::sin(v)});
    }
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * n + i, b = j * n + (i + 1) % n, c = ((j + 1) % m) * n + i, d = ((j + 1) % m) * n + (i + 1) % n;
      f.push_back({a, b, d});
      f.push_back({a, d, c});
    }
  auto s = surfaces_from_triangles(p, f);
  REQUIRE(s.size() == 1);
  return s[0];
}

}  // namespace

TEST_CASE("STL: ASCII and binary tetrahedron, welded exactly, with a note") {
  const std::string ascii = tetra_ascii();
  CHECK_FALSE(stl_is_binary(ascii));
  PolygonMesh soup = read_stl(ascii);
  CHECK(soup.positions.size() == 12);
  CHECK(soup.num_faces() == 4);
  auto s = load_surfaces_from_bytes(ascii, MeshFormat::stl);
  REQUIRE(s.size() == 1);
  const Complex& c = s[0].complex;
  c.check_invariants();
  CHECK(c.num_vertices == 4);
  CHECK(c.num_edges() == 6);
  CHECK(c.num_faces() == 4);
  // vertices numbered by first occurrence: 0, 2, 1, 3 of P
  const int first_seen[4] = {0, 2, 1, 3};
  for (int v = 0; v < 4; ++v)
    for (int k = 0; k < 3; ++k) CHECK(std::memcmp(&s[0].positions[v][k], &P[first_seen[v]][k], sizeof(double)) == 0);
  REQUIRE(s[0].notes.size() == 1);
  CHECK(s[0].notes[0].find("welded 12 facet corners with equal coordinates into 4 vertices (8 merged)") !=
        std::string::npos);

  // Binary, with a header that starts with "solid" as some exporters write it.
  const std::string bin = binary_stl(tetra_facets(), "solid exported by a CAD tool", 4);
  CHECK(stl_is_binary(bin));
  CHECK(detect_format("no_extension", bin) == MeshFormat::stl);
  CHECK(detect_format("no_extension", ascii) == MeshFormat::stl);
  auto b = load_surfaces_from_bytes(bin, MeshFormat::stl);
  REQUIRE(b.size() == 1);
  CHECK(b[0].complex.num_vertices == 4);
  CHECK(b[0].complex.he_vertex == c.he_vertex);
  for (int v = 0; v < 4; ++v)
    for (int k = 0; k < 3; ++k) CHECK(b[0].positions[v][k] == static_cast<double>(static_cast<float>(P[first_seen[v]][k])));
}

TEST_CASE("STL: round trip of a torus, ASCII bitwise, binary through floats") {
  const Surface s = torus(9, 7);
  for (StlEncoding encoding : {StlEncoding::ascii, StlEncoding::binary}) {
    const bool ascii = encoding == StlEncoding::ascii;
    CAPTURE(ascii);
    const std::string path = temp_path(ascii ? "rt_ascii.stl" : "rt_binary.stl");
    write_stl(path, s, encoding);
    CHECK(stl_is_binary(read_file_bytes(path)) == !ascii);
    auto r = load_surfaces(path);
    REQUIRE(r.size() == 1);
    r[0].complex.check_invariants();
    CHECK(r[0].complex.num_vertices == s.complex.num_vertices);
    CHECK(r[0].complex.num_edges() == s.complex.num_edges());
    CHECK(r[0].complex.num_faces() == s.complex.num_faces());
    CHECK(r[0].complex.euler_characteristic() == 0);
    CHECK(r[0].complex.he_twin == s.complex.he_twin);  // same facet order, same corner order
    bool same = true;
    for (int t = 0; t < s.complex.num_faces(); ++t) {
      auto a = corners(s, t), b = corners(r[0], t);
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) {
          const double want = ascii ? a[i][k] : static_cast<double>(static_cast<float>(a[i][k]));
          same &= std::memcmp(&want, &b[i][k], sizeof(double)) == 0;
        }
    }
    CHECK(same);
  }
  // write_mesh dispatches by extension (binary STL)
  write_mesh(temp_path("rt_dispatch.STL"), s);
  CHECK(stl_is_binary(read_file_bytes(temp_path("rt_dispatch.STL"))));
  expect_error([&] { write_mesh(temp_path("rt.xyz"), s); }, ErrorCode::usage);
}

TEST_CASE("STL: broken files fail with their own code and name the facet") {
  const auto facets = tetra_facets();
  struct Case {
    const char* what;
    std::string bytes;
    ErrorCode code;
    const char* element;
  };
  std::string bad_size = binary_stl(facets, "x", 4) + "zz";
  std::string truncated = binary_stl(facets, "x", 4);
  truncated.resize(84 + 50 * 2 + 17);
  std::string nan_bin = binary_stl(facets, "x", 4);
  const float nan = std::nanf("");
  std::memcpy(&nan_bin[84 + 50 * 3 + 12 + 12 + 4], &nan, 4);  // facet 3, corner 1, y
  std::string ascii = tetra_ascii();
  auto replace = [&](std::string s, const std::string& from, const std::string& to) {
    const std::size_t at = s.find(from);
    REQUIRE(at != std::string::npos);
    return s.replace(at, from.size(), to);
  };
  const std::string fourth = "      Vertex 5 5 5\n    endloop";
  const Case cases[] = {
      {"size not 84 + 50 n", bad_size, ErrorCode::bad_token, "byte 284"},
      {"count the file cannot hold", binary_stl(facets, "x", 1000000), ErrorCode::count_too_large, "header"},
      {"truncated binary", truncated, ErrorCode::truncated_file, "facet 2"},
      {"shorter than the header", std::string(40, 'x'), ErrorCode::truncated_file, "header"},
      {"NaN in binary", nan_bin, ErrorCode::non_finite_coordinate, "facet 3"},
      {"bad ASCII token", replace(ascii, "outer loop", "outer lop"), ErrorCode::bad_token, "line 3"},
      {"bad ASCII number", replace(ascii, "Vertex 0.10000000000000001", "Vertex 0.1x"), ErrorCode::bad_token, "line 4"},
      {"facet of four vertices", replace(ascii, "    endloop", fourth), ErrorCode::non_triangular_face, "facet 0"},
      {"facet of two vertices", replace(ascii, "      Vertex 0.10000000000000001 2.8999999999999999 0.29999999999999999\n", ""),
       ErrorCode::non_triangular_face, "facet 0"},
      {"inf in ASCII", replace(ascii, "-4.0499999999999998", "inf"), ErrorCode::non_finite_coordinate, "facet 1"},
      {"truncated ASCII", ascii.substr(0, ascii.size() / 2), ErrorCode::truncated_file, "facet"},
      {"binary without facets", binary_stl({}, "x", 0), ErrorCode::empty_file, ""},
      {"ASCII without facets", "solid empty\nendsolid empty\n", ErrorCode::empty_file, ""},
  };
  for (const Case& c : cases) {
    CAPTURE(c.what);
    std::string el = expect_error([&] { load_surfaces_from_bytes(c.bytes, MeshFormat::stl); }, c.code);
    CHECK(el.find(c.element) != std::string::npos);
  }
}

TEST_CASE("STL: tolerance welding merges exactly the chains of pairs within T") {
  // Points near a coarse lattice with jitter of the order of the tolerance, so that many close
  // pairs straddle cell boundaries; the classes must equal those of the brute-force graph
  // "computed |difference| <= T in every coordinate".
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-3e-3, 3e-3);
  std::uniform_int_distribution<int> lattice(-6, 6);
  const double t = 2e-3;
  PolygonMesh m;
  const int n = 1500;
  for (int v = 0; v < n; ++v)
    m.positions.push_back({lattice(rng) * 0.01 + jitter(rng), lattice(rng) * 0.01 + jitter(rng), jitter(rng)});
  for (int v = 0; v + 2 < n; v += 3) {
    for (int i = 0; i < 3; ++i) m.face_vertices.push_back(v + i);
    m.face_start.push_back(static_cast<std::int64_t>(m.face_vertices.size()));
  }
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x];
    return x;
  };
  long long close_pairs = 0;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      bool close = true;
      for (int k = 0; k < 3; ++k) close &= std::fabs(m.positions[a][k] - m.positions[b][k]) <= t;
      if (!close) continue;
      ++close_pairs;
      const int ra = find(a), rb = find(b);
      if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
    }
  REQUIRE(close_pairs > 100);  // the test exercises merging
  std::vector<int> root(n), new_id(n, -1);
  int classes = 0;
  for (int v = 0; v < n; ++v) {
    root[v] = find(v);
    if (root[v] == v) new_id[v] = classes++;
  }
  PolygonMesh w = m;
  weld_vertices(w, t);
  CHECK(static_cast<int>(w.positions.size()) == classes);
  bool same = true;
  for (int v = 0; v < n - n % 3; ++v) {
    same &= w.face_vertices[v] == new_id[root[v]];
    same &= w.positions[w.face_vertices[v]] == m.positions[root[v]];  // the smallest member's position
  }
  CHECK(same);
  // exact welding merges nothing here; the order of the input does not change the classes
  PolygonMesh e = m;
  weld_vertices(e, 0);
  CHECK(e.positions.size() == m.positions.size());
  expect_error([&] { weld_vertices(e, -1); }, ErrorCode::usage);
  expect_error([&] { weld_vertices(e, std::nan("")); }, ErrorCode::usage);
  expect_error([&] { weld_vertices(e, 1e-300); }, ErrorCode::usage);  // beyond 2^52 cells
}

TEST_CASE("STL: weld_tolerance through load_surfaces welds a jittered soup") {
  // The tetrahedron's facets with every corner moved by a different amount below 1e-9.
  std::string s = "solid j\n";
  int k = 0;
  for (const auto& t : T) {
    s += "facet normal 0 0 0\nouter loop\n";
    for (int i = 0; i < 3; ++i, ++k) {
      char line[160];
      const double d = (k % 5) * 2e-10;
      std::snprintf(line, sizeof line, "vertex %.17g %.17g %.17g\n", P[t[i]][0] + d, P[t[i]][1] - d, P[t[i]][2] + d);
      s += line;
    }
    s += "endloop\nendfacet\n";
  }
  s += "endsolid j\n";
  PolygonMesh exact = read_stl(s);
  weld_vertices(exact, 0);
  CHECK(exact.positions.size() > 4);  // exact welding leaves the moved corners apart
  LoadOptions o;
  o.weld_tolerance = 1e-9;
  auto welded = load_surfaces_from_bytes(s, MeshFormat::stl, o);
  REQUIRE(welded.size() == 1);
  CHECK(welded[0].complex.num_vertices == 4);
  CHECK(welded[0].complex.euler_characteristic() == 2);
}
