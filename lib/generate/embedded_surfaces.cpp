// Embedded reference surfaces: torus of revolution, rounded slabs of genus g, planar annulus.
// Proofs: proofs/reference-surfaces.md.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "core/error.hpp"
#include "generate/reference_surfaces.hpp"

namespace pm {
namespace {

constexpr double kPi = std::numbers::pi;

Surface embedded_surface(std::vector<std::array<double, 3>> positions, const std::vector<std::array<int, 3>>& faces) {
  Surface s;
  s.complex = build_complex(static_cast<int>(positions.size()), faces);
  s.complex.check_invariants();
  s.positions = std::move(positions);
  s.input_vertex.resize(s.positions.size());
  std::iota(s.input_vertex.begin(), s.input_vertex.end(), 0);
  s.input_face.resize(faces.size());
  std::iota(s.input_face.begin(), s.input_face.end(), 0);
  return s;
}

double dist2(const std::array<double, 2>& p, const std::array<double, 2>& q) {
  return (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]);
}

/// Appends the two counter-clockwise triangles of the quad p00 (s, j), p10 (s+1, j),
/// p11 (s+1, j+1), p01 (s, j+1) of a polar grid (s angular, j radial: (e_r, e_theta) is
/// positively oriented), split along its shorter diagonal (ties: p00-p11).
void add_polar_quad(std::vector<std::array<int, 3>>& faces, const std::vector<std::array<double, 2>>& xy,
                    int p00, int p10, int p11, int p01) {
  if (dist2(xy[p00], xy[p11]) <= dist2(xy[p10], xy[p01])) {
    faces.push_back({p00, p01, p11});
    faces.push_back({p00, p11, p10});
  } else {
    faces.push_back({p00, p01, p10});
    faces.push_back({p10, p01, p11});
  }
}

}  // namespace

Surface torus_of_revolution(double R, double r, int n_u, int n_v) {
  if (!(r > 0 && R > r && std::isfinite(R))) throw Error(ErrorCode::usage, "torus of revolution needs R > r > 0");
  if (n_u < 3 || n_v < 3) throw Error(ErrorCode::usage, "torus of revolution needs n_u, n_v >= 3");
  std::vector<std::array<double, 3>> pos(static_cast<size_t>(n_u) * n_v);
  auto id = [&](int i, int j) { return (j % n_v) * n_u + (i % n_u); };
  for (int j = 0; j < n_v; ++j)
    for (int i = 0; i < n_u; ++i) {
      double u = 2 * kPi * i / n_u, v = 2 * kPi * j / n_v;
      double rho = R + r * std::cos(v);
      pos[id(i, j)] = {rho * std::cos(u), rho * std::sin(u), r * std::sin(v)};
    }
  std::vector<std::array<int, 3>> faces;
  faces.reserve(2 * pos.size());
  for (int j = 0; j < n_v; ++j)
    for (int i = 0; i < n_u; ++i) {
      // (u, v) is positively oriented for the outward normal: d/du x d/dv = (R + r cos v) r N.
      faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return embedded_surface(std::move(pos), faces);
}

Surface planar_annulus(double r1, double r2, int n_radial, int n_angular) {
  if (!(r1 > 0 && r2 > r1 && std::isfinite(r2))) throw Error(ErrorCode::usage, "annulus needs 0 < r1 < r2");
  if (n_radial < 1 || n_angular < 3) throw Error(ErrorCode::usage, "annulus needs n_radial >= 1, n_angular >= 3");
  std::vector<std::array<double, 2>> xy;
  auto id = [&](int s, int j) { return j * n_angular + (s % n_angular); };
  for (int j = 0; j <= n_radial; ++j) {
    double radius = j == 0 ? r1 : j == n_radial ? r2 : r1 * std::pow(r2 / r1, double(j) / n_radial);
    for (int s = 0; s < n_angular; ++s) {
      double theta = 2 * kPi * s / n_angular;
      xy.push_back({radius * std::cos(theta), radius * std::sin(theta)});
    }
  }
  std::vector<std::array<int, 3>> faces;
  for (int j = 0; j < n_radial; ++j)
    for (int s = 0; s < n_angular; ++s) add_polar_quad(faces, xy, id(s, j), id(s + 1, j), id(s + 1, j + 1), id(s, j + 1));
  std::vector<std::array<double, 3>> pos;
  for (auto& p : xy) pos.push_back({p[0], p[1], 0.0});
  return embedded_surface(std::move(pos), faces);
}

// Rounded slab over D = [0, 2g] x [-1, 1] minus g disks of radius 1/2 (see the header).
Surface genus_surface(int genus, int resolution) {
  if (genus < 1 || genus > 1000) throw Error(ErrorCode::usage, "genus_surface needs 1 <= genus <= 1000");
  if (resolution < 2 || resolution > 5000) throw Error(ErrorCode::usage, "genus_surface needs 2 <= resolution <= 5000");
  const int n = resolution;           // rays per side of each unit cell
  const int rays = 4 * n;             // rays per cell, angle step pi / (2n)
  const double half_width = 1.0, hole_radius = 0.5, slab = 0.25, corner_radius = 0.5;
  // Geometric radial layers with log step ~ the angle step (ln(R / rho) is 0.69 .. 1.04).
  const int layers = std::max(2, (int)std::lround(0.85 * 2 * n / kPi));
  const int wall_hole = std::max(2, n);  // half-circle steps of the hole walls (step ~ hole spacing)
  const int wall_outer = std::max(2, (int)std::lround(0.36 * n));

  // Planar domain mesh.
  std::vector<std::array<double, 2>> xy;
  std::vector<char> on_hole;  // boundary vertex of a hole (else: outer boundary or interior)
  std::vector<std::array<int, 3>> planar;
  std::vector<int> previous_ids, ids;  // [rays * (layers + 1)] of the previous / current cell
  const int normal_x[4] = {1, 0, -1, 0}, normal_y[4] = {0, 1, 0, -1};
  for (int k = 0; k < genus; ++k) {
    const double cx = 2 * k + 1, cy = 0;
    ids.assign(rays * (layers + 1), -1);
    auto cell_id = [&](int s, int j) -> int& { return ids[j * rays + (s % rays)]; };
    for (int s = 0; s < rays; ++s) {
      const int side = s / n, i = s % n;
      const int twice_offset = 2 * i - n;  // local angle alpha = twice_offset * pi / (4n)
      const double alpha = twice_offset * kPi / (4.0 * n);
      const double tan_alpha = i == 0 ? -1.0 : std::tan(alpha);
      const double theta = side * kPi / 2 + alpha;
      // Perimeter point: on the side's line, at w tan(alpha) along its tangent; near the four
      // corners of the rectangle, on their rounding circles (radius corner_radius) instead.
      double px = cx + half_width * (normal_x[side] - tan_alpha * normal_y[side]);
      double py = cy + half_width * (normal_y[side] + tan_alpha * normal_x[side]);
      const int corner = (twice_offset < 0 ? side : side + 1) % 4;  // 0 BR, 1 TR, 2 TL, 3 BL
      const bool outer_corner = (corner <= 1 && k == genus - 1) || (corner >= 2 && k == 0);
      if (outer_corner && std::fabs(tan_alpha) > 1 - corner_radius / half_width + 1e-12) {
        const double corner_angle = corner * kPi / 2 - kPi / 4;
        const double mx = (half_width - corner_radius) * std::sqrt(2.0) * std::cos(corner_angle),
                     my = (half_width - corner_radius) * std::sqrt(2.0) * std::sin(corner_angle);
        const double dx = std::cos(theta), dy = std::sin(theta), dm = dx * mx + dy * my;
        const double t = dm + std::sqrt(dm * dm - (mx * mx + my * my) + corner_radius * corner_radius);
        px = cx + t * dx, py = cy + t * dy;
      }
      const double perimeter_radius = std::hypot(px - cx, py - cy);
      for (int j = 0; j <= layers; ++j) {
        if (j == layers) {
          // Left side (s in [2n, 3n]) of cell k > 0 is the right side (3n - s) of cell k - 1.
          if (k > 0 && s >= 2 * n && s <= 3 * n) {
            cell_id(s, j) = previous_ids[layers * rays + (3 * n - s) % rays];
            continue;
          }
          cell_id(s, j) = (int)xy.size();
          xy.push_back({px, py});
          on_hole.push_back(0);
          continue;
        }
        double radius = j == 0 ? hole_radius : hole_radius * std::pow(perimeter_radius / hole_radius, double(j) / layers);
        cell_id(s, j) = (int)xy.size();
        xy.push_back({cx + radius * std::cos(theta), cy + radius * std::sin(theta)});
        on_hole.push_back(j == 0);
      }
    }
    for (int s = 0; s < rays; ++s)
      for (int j = 0; j < layers; ++j)
        add_polar_quad(planar, xy, cell_id(s, j), cell_id(s + 1, j), cell_id(s + 1, j + 1), cell_id(s, j + 1));
    previous_ids = ids;
  }
  const int VD = (int)xy.size();

  // Boundary of D: directed edges without their reverse; D lies to their left.
  std::vector<std::pair<int, int>> directed;
  for (auto& t : planar)
    for (int c = 0; c < 3; ++c) directed.push_back({t[c], t[(c + 1) % 3]});
  std::sort(directed.begin(), directed.end());
  std::vector<int> boundary_next(VD, -1), boundary_prev(VD, -1);
  std::vector<std::pair<int, int>> boundary_edges;
  for (auto& edge : directed) {
    if (std::binary_search(directed.begin(), directed.end(), std::make_pair(edge.second, edge.first))) continue;
    if (boundary_next[edge.first] >= 0 || boundary_prev[edge.second] >= 0)
      throw Error(ErrorCode::internal, "genus_surface: planar boundary is not a set of simple loops");
    boundary_next[edge.first] = edge.second;
    boundary_prev[edge.second] = edge.first;
    boundary_edges.push_back(edge);
  }

  // Vertices: top copy [0, VD), bottom copy [VD, 2 VD), then the wall vertices.
  std::vector<std::array<double, 3>> pos;
  pos.reserve(2 * VD);
  for (auto& p : xy) pos.push_back({p[0], p[1], slab});
  for (auto& p : xy) pos.push_back({p[0], p[1], -slab});
  // Each boundary vertex carries one or more wall columns (half circles of radius `slab`
  // in the vertical plane of an outward normal). A convex corner of D (turning by more than
  // pi/4, i.e. the rectangle's corners) gets a fan of columns whose normals rotate from the
  // incoming to the outgoing edge normal, so the rim is rounded there too.
  auto wall_steps = [&](int v) { return on_hole[v] ? wall_hole : wall_outer; };
  auto right_normal = [&](int a, int b) {
    double dx = xy[b][0] - xy[a][0], dy = xy[b][1] - xy[a][1], len = std::hypot(dx, dy);
    return std::array<double, 2>{dy / len, -dx / len};
  };
  std::vector<std::vector<int>> column_start(VD);  // per column: its level-1 vertex
  for (int v = 0; v < VD; ++v) {
    if (boundary_next[v] < 0) continue;
    if (boundary_prev[v] < 0) throw Error(ErrorCode::internal, "genus_surface: open boundary chain");
    auto n_in = right_normal(boundary_prev[v], v), n_out = right_normal(v, boundary_next[v]);
    double turn = std::atan2(n_in[0] * n_out[1] - n_in[1] * n_out[0], n_in[0] * n_out[0] + n_in[1] * n_out[1]);
    const int K = wall_steps(v);
    std::vector<std::array<double, 2>> normals;
    if (turn > kPi / 4) {
      int fan = std::max(1, (int)std::lround(turn * K / kPi));  // angular step ~ the profile step
      double start = std::atan2(n_in[1], n_in[0]);
      for (int c = 0; c <= fan; ++c) {
        double angle = start + turn * c / fan;
        normals.push_back({std::cos(angle), std::sin(angle)});
      }
    } else {
      double nx = n_in[0] + n_out[0], ny = n_in[1] + n_out[1], len = std::hypot(nx, ny);
      normals.push_back({nx / len, ny / len});
    }
    for (auto [nx, ny] : normals) {
      column_start[v].push_back((int)pos.size());
      for (int level = 1; level < K; ++level) {
        double phi = kPi * level / K;
        pos.push_back({xy[v][0] + slab * std::sin(phi) * nx, xy[v][1] + slab * std::sin(phi) * ny, slab * std::cos(phi)});
      }
    }
  }
  // Level `level` of column `column` of boundary vertex v: level 0 is the top copy of v, level K
  // the bottom copy (shared by all columns of v).
  auto wall_vertex = [&](int v, int column, int level) {
    if (level == 0) return v;
    if (level == wall_steps(v)) return VD + v;
    return column_start[v][column] + level - 1;
  };

  std::vector<std::array<int, 3>> faces;
  faces.reserve(2 * planar.size() + 4 * boundary_edges.size() * wall_hole);
  for (auto& t : planar) faces.push_back(t);                                     // top: +z outward
  for (auto& t : planar) faces.push_back({VD + t[0], VD + t[2], VD + t[1]});    // bottom: reversed
  // A wall strip from column (a, ca) to column (b, cb), in the direction of the boundary of D.
  // The top face has a->b, so the strip starts with b->a; the bottom face has b'->a', so the
  // strip ends with a'->b'. Between two columns of one vertex the first and last triangles
  // collapse and are left out (a fan at the top and bottom copies).
  auto add_strip = [&](int a, int ca, int b, int cb) {
    const int K = wall_steps(a);
    if (wall_steps(b) != K) throw Error(ErrorCode::internal, "genus_surface: boundary edge joins two loops");
    for (int level = 0; level < K; ++level) {
      int a0 = wall_vertex(a, ca, level), a1 = wall_vertex(a, ca, level + 1), b0 = wall_vertex(b, cb, level),
          b1 = wall_vertex(b, cb, level + 1);
      if (a0 != b0) faces.push_back({b0, a0, a1});
      if (a1 != b1) faces.push_back({b0, a1, b1});
    }
  };
  for (int v = 0; v < VD; ++v)
    for (int c = 0; c + 1 < (int)column_start[v].size(); ++c) add_strip(v, c, v, c + 1);
  for (auto [a, b] : boundary_edges) add_strip(a, (int)column_start[a].size() - 1, b, 0);
  return embedded_surface(std::move(pos), faces);
}

Surface default_genus2_surface() { return genus_surface(2, 10); }

}  // namespace pm

namespace pm {

Surface mobius_invert(const Surface& s, const std::array<double, 3>& c) {
  if (!s.embedded()) throw Error(ErrorCode::usage, "mobius_invert needs an embedded surface");
  std::vector<std::array<double, 3>> pos;
  for (const auto& p : s.positions) {
    double d[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
    double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if (!(r2 > 0)) throw Error(ErrorCode::usage, "mobius_invert: a vertex lies at the centre");
    pos.push_back({c[0] + d[0] / r2, c[1] + d[1] / r2, c[2] + d[2] / r2});
  }
  std::vector<std::array<int, 3>> faces;
  const Complex& cx = s.complex;
  for (int f = 0; f < cx.num_faces(); ++f) faces.push_back({cx.he_vertex[3 * f], cx.he_vertex[3 * f + 2], cx.he_vertex[3 * f + 1]});
  Surface out;
  out.complex = build_complex(cx.num_vertices, faces);
  out.positions = std::move(pos);
  out.input_vertex = s.input_vertex;
  out.input_face = s.input_face;
  return out;
}

}  // namespace pm
