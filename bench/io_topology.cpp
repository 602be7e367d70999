// Benchmark: mesh reading/validation and exact topology (homology, symplectic basis).
//
// Each invocation measures ONE mesh in a fresh process, so the peak resident set (VmHWM) belongs
// to that mesh alone. bench/run_io_topology.sh drives it (3 runs per size, minimum reported);
// results and the commands to reproduce them are in bench/RESULTS.md.
//
//   bench_io_topology generate <genus> <resolution> <out.ply>
//       pm::genus_surface(genus, resolution) written as binary PLY; prints V F.
//   bench_io_topology measure <mesh file>
//       times, in this order, on one file:
//         read      read_file_bytes + read_ply/read_off/read_obj (raw polygon soup, no checks)
//         load      load_surfaces: read + validate + build the Δ-complex (the full input stage)
//         homology  compute_homology on each component
//         lengths   edge lengths sqrt(squared_lengths_double()) (the basis' input)
//         basis     compute_symplectic_basis (closed components only; open ones are doubled by
//                   the pipeline first, which is outside this benchmark)
//       and prints one line of key=value pairs that the driver parses: <stage>_s wall seconds,
//       <stage>_cpu process CPU seconds, *_mib MiB. VmHWM is
//       read after each stage (it is monotone), so peak_* show where the peak is reached.
//       A mesh that validation rejects prints status=rejected with the error code instead.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#include "core/complex.hpp"
#include "core/error.hpp"
#include "generate/reference_surfaces.hpp"
#include "homology/homology.hpp"
#include "mesh/load.hpp"
#include "topology/symplectic.hpp"

namespace {

/// Wall clock and this process' CPU time. The library is single-threaded here, so on a shared
/// machine the CPU time is the undisturbed cost and wall - cpu the time spent waiting for a core.
struct Stamp {
  std::chrono::steady_clock::time_point wall;
  double cpu;
};

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

Stamp now() { return {std::chrono::steady_clock::now(), process_cpu_seconds()}; }

/// Elapsed time of one stage, accumulated over components.
struct Elapsed {
  double wall = 0, cpu = 0;
  void add_since(const Stamp& start) {
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start.wall).count();
    cpu += process_cpu_seconds() - start.cpu;
  }
};

/// Peak resident set size of this process in MiB (VmHWM of /proc/self/status), or -1.
double peak_rss_mib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;  // kB
  return -1;
}

/// Number of boundary loops: on a validated manifold every boundary vertex has exactly two
/// boundary edges, so the loops are the connected components of the boundary-edge graph.
int boundary_loops(const pm::Complex& c) {
  std::vector<int> parent(c.num_vertices);
  for (int v = 0; v < c.num_vertices; ++v) parent[v] = v;
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<char> on_boundary(c.num_vertices, 0);
  for (int e = 0; e < c.num_edges(); ++e) {
    if (!c.is_boundary_edge(e)) continue;
    const int a = find(c.edge_tail(e)), b = find(c.edge_head(e));
    on_boundary[c.edge_tail(e)] = on_boundary[c.edge_head(e)] = 1;
    if (a != b) parent[a] = b;
  }
  int loops = 0;
  for (int v = 0; v < c.num_vertices; ++v) loops += on_boundary[v] && find(v) == v;
  return loops;
}

int generate(int genus, int resolution, const std::string& path) {
  const Stamp start = now();
  pm::Surface s = pm::genus_surface(genus, resolution);
  Elapsed t_generate;
  t_generate.add_since(start);
  pm::write_ply(path, s);
  std::printf("genus=%d resolution=%d V=%d F=%d generate_s=%.3f path=%s\n", genus, resolution,
              s.complex.num_vertices, s.complex.num_faces(), t_generate.wall, path.c_str());
  return 0;
}

int measure(const std::string& path) {
  // read: bytes + parse into a polygon soup, without validation (freed before the next stage).
  Elapsed t_read;
  {
    const Stamp start = now();
    const std::string bytes = pm::read_file_bytes(path);
    pm::PolygonMesh raw;
    switch (pm::detect_format(path, bytes)) {
      case pm::MeshFormat::ply: raw = pm::read_ply(bytes); break;
      case pm::MeshFormat::off: raw = pm::read_off(bytes); break;
      case pm::MeshFormat::obj: raw = pm::read_obj(bytes); break;
      case pm::MeshFormat::pmi: (void)pm::read_pmi(bytes); break;
    }
    t_read.add_since(start);
  }
  const double peak_read = peak_rss_mib();

  std::vector<pm::Surface> surfaces;
  Elapsed t_load;
  const Stamp start_load = now();
  try {
    surfaces = pm::load_surfaces(path);
  } catch (const pm::Error& e) {
    t_load.add_since(start_load);
    std::string element = e.element();  // one token for the driver: "edge (3, 17)" -> "edge_(3,_17)"
    for (char& ch : element)
      if (ch == ' ') ch = '_';
    std::printf("status=rejected read_s=%.4f read_cpu=%.4f load_s=%.4f load_cpu=%.4f code=%s element=%s peak_mib=%.1f\n",
                t_read.wall, t_read.cpu, t_load.wall, t_load.cpu, pm::error_code_name(e.code()),
                element.c_str(), peak_rss_mib());
    return 0;
  }
  t_load.add_since(start_load);
  const double peak_load = peak_rss_mib();

  long long V = 0, F = 0;
  int genus_sum = 0, boundary_edges = 0, closed_components = 0;
  std::string genera;
  Elapsed t_homology, t_lengths, t_basis;
  for (const pm::Surface& s : surfaces) {
    const pm::Complex& c = s.complex;
    V += c.num_vertices;
    F += c.num_faces();
    int component_boundary = 0;
    for (int e = 0; e < c.num_edges(); ++e) component_boundary += c.is_boundary_edge(e);
    boundary_edges += component_boundary;

    Stamp start = now();
    const pm::HomologyGroups h = pm::compute_homology(c);
    t_homology.add_since(start);
    // Connected orientable, b boundary loops: b1 = 2g (closed), 2g + b - 1 (b > 0). Closed
    // components get their genus from the basis too (cross-checked below).
    if (!genera.empty()) genera += ",";
    if (component_boundary == 0) {
      genera += std::to_string(h.betti[1] / 2);
    } else {
      const int loops = boundary_loops(c);
      genera += std::to_string((h.betti[1] - loops + 1) / 2) + "(b=" + std::to_string(loops) + ")";
      continue;
    }

    start = now();
    std::vector<double> lengths = s.squared_lengths_double();
    for (double& x : lengths) x = std::sqrt(x);
    t_lengths.add_since(start);

    start = now();
    const pm::SymplecticBasis basis = pm::compute_symplectic_basis(c, lengths);
    t_basis.add_since(start);
    ++closed_components;
    genus_sum += basis.genus;
    if (2 * basis.genus != h.betti[1] || !basis.canonical) {
      std::fprintf(stderr, "inconsistent: b1=%d, basis genus %d, canonical %d\n", h.betti[1],
                   basis.genus, basis.canonical ? 1 : 0);
      return 1;
    }
  }
  std::printf(
      "status=ok V=%lld F=%lld components=%zu closed=%d boundary_edges=%d genus=%s "
      "read_s=%.4f load_s=%.4f homology_s=%.4f lengths_s=%.4f basis_s=%.4f "
      "read_cpu=%.4f load_cpu=%.4f homology_cpu=%.4f lengths_cpu=%.4f basis_cpu=%.4f "
      "peak_read_mib=%.1f peak_load_mib=%.1f peak_mib=%.1f\n",
      V, F, surfaces.size(), closed_components, boundary_edges, genera.c_str(), t_read.wall,
      t_load.wall, t_homology.wall, t_lengths.wall, t_basis.wall, t_read.cpu, t_load.cpu,
      t_homology.cpu, t_lengths.cpu, t_basis.cpu, peak_read, peak_load, peak_rss_mib());
  (void)genus_sum;
  return 0;
}

int usage() {
  std::fprintf(stderr,
               "usage: bench_io_topology generate <genus> <resolution> <out.ply>\n"
               "       bench_io_topology measure <mesh file>\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "generate" && argc == 5) return generate(std::atoi(argv[2]), std::atoi(argv[3]), argv[4]);
    if (mode == "measure" && argc == 3) return measure(argv[2]);
    return usage();
  } catch (const pm::Error& e) {
    std::fprintf(stderr, "error %s: %s [%s]\n", pm::error_code_name(e.code()), e.what(), e.element().c_str());
    return e.exit_status();
  }
}
