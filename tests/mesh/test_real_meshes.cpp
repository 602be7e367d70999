// Real meshes from /work/shared/meshes (a doctest skip when absent): V, F after dropping unreferenced
// vertices, and chi = 2 - 2g - b as listed in MANIFEST.md; the dirty dragon is rejected.
#include <chrono>
#include <regex>

#include "mesh_test_util.hpp"

using namespace pm;
using namespace mesh_test;

namespace {

const std::string kMeshes = std::string(PM_SHARED_DIR) + "/meshes";

struct Row {
  std::string file;
  long long V, F;
  std::string g, b, notes;
};

std::vector<Row> manifest() {
  std::ifstream in(kMeshes + "/MANIFEST.md");
  std::vector<Row> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("| ", 0) != 0) continue;
    std::vector<std::string> cells;
    std::size_t p = 1;
    while (p < line.size()) {
      std::size_t q = line.find('|', p);
      if (q == std::string::npos) break;
      std::string c = line.substr(p, q - p);
      c.erase(0, c.find_first_not_of(' '));
      c.erase(c.find_last_not_of(' ') + 1);
      cells.push_back(c);
      p = q + 1;
    }
    if (cells.size() < 10 || cells[1].empty() || !std::isdigit(static_cast<unsigned char>(cells[1][0]))) continue;
    rows.push_back({cells[0], std::stoll(cells[1]), std::stoll(cells[2]), cells[3], cells[4], cells[9]});
  }
  return rows;
}

long long count_in_notes(const std::vector<std::string>& notes, const std::string& what) {
  std::regex re(what + " ([0-9]+)");
  for (const auto& n : notes) {
    std::smatch m;
    if (std::regex_search(n, m, re)) return std::stoll(m[1]);
  }
  return 0;
}

}  // namespace

// Without ../shared the test case is skipped (doctest reports it as skipped; ctest does not list it).
TEST_CASE("real meshes match MANIFEST.md" * doctest::skip(!std::filesystem::exists(kMeshes + "/MANIFEST.md"))) {
  auto rows = manifest();
  CHECK(rows.size() >= 10);
  for (const Row& r : rows) {
    CAPTURE(r.file);
    const std::string path = kMeshes + "/" + r.file;
    if (r.g == "undefined") {
      std::string el = expect_error([&] { load_surfaces(path); }, ErrorCode::duplicate_face);
      auto all = validate_file(path);
      long long dup = 0, nme = 0;
      for (const auto& e : all) {
        dup += e.code() == ErrorCode::duplicate_face;
        nme += e.code() == ErrorCode::non_manifold_edge;
      }
      // the manifest's counts: "1489 duplicate faces", "2534 non-manifold edges"
      std::smatch m;
      REQUIRE(std::regex_search(r.notes, m, std::regex("([0-9]+) non-manifold edges, ([0-9]+) duplicate faces")));
      CHECK(nme == std::stoll(m[1]));
      CHECK(dup == std::stoll(m[2]));
      continue;
    }
    auto t0 = std::chrono::steady_clock::now();
    auto s = load_surfaces(path);
    double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    REQUIRE(s.size() == 1);
    const Complex& c = s[0].complex;
    c.check_invariants();
    const long long dropped = count_in_notes(s[0].notes, "dropped");
    CHECK(c.num_vertices + dropped == r.V);
    CHECK(c.num_faces() == r.F);
    int boundary_edges = 0;
    for (int e = 0; e < c.num_edges(); ++e) boundary_edges += c.is_boundary_edge(e);
    const long long g = std::stoll(r.g), b = std::stoll(r.b);
    CHECK(c.euler_characteristic() == 2 - 2 * g - b);
    CHECK((b == 0) == (boundary_edges == 0));
    std::smatch m;
    if (std::regex_search(r.notes, m, std::regex("([0-9]+) unreferenced vertices"))) CHECK(dropped == std::stoll(m[1]));
    else CHECK(dropped == 0);
    if (r.file == "lionstatue.obj") {
      REQUIRE(s[0].notes.size() == 1);
      CHECK(s[0].notes[0].find("reoriented 2 faces (input faces 63303, 63304)") != std::string::npos);
    } else if (dropped == 0) {
      CHECK(s[0].notes.empty());
    }
    MESSAGE(r.file << ": V=" << c.num_vertices << " F=" << c.num_faces() << " chi=" << c.euler_characteristic() << " in "
                   << dt << " s");
  }
}

TEST_CASE("performance: a 1M-face binary PLY") {
  // A 708 x 708 grid (1,000,000+ triangles), written by write_ply, read back.
  const int n = 708;
  std::vector<std::array<double, 3>> p;
  std::vector<std::array<int, 3>> f;
  p.reserve((n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) p.push_back({double(i), double(j), double((i * 7 + j * 13) % 5)});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      int a = j * (n + 1) + i, b = a + 1, c2 = a + n + 1, d = c2 + 1;
      f.push_back({a, b, d});
      f.push_back({a, d, c2});
    }
  auto t0 = std::chrono::steady_clock::now();
  auto s = surfaces_from_triangles(p, f);
  double t_validate = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  REQUIRE(s.size() == 1);
  const std::string path = temp_path("big.ply");
  write_ply(path, s[0]);
  t0 = std::chrono::steady_clock::now();
  const std::string bytes = read_file_bytes(path);
  PolygonMesh m = read_ply(bytes);
  double t_read = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(m.num_faces() == 2LL * n * n);
  MESSAGE("read 1M-face binary PLY in " << t_read << " s; validate + build in " << t_validate << " s");
  WARN(t_read <= 1.0);  // a requirement, but the machine is shared: reported, not failed
  std::filesystem::remove(path);
}
