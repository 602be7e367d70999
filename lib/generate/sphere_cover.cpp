// Hyperelliptic curves as double covers of the round sphere with a smooth conformal metric,
// refined by nested subdivision. Proofs: proofs/reference-surfaces.md, "Hyperelliptic covers on
// the sphere".
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <queue>
#include <string>

#include "core/error.hpp"
#include "generate/double_cover.hpp"
#include "generate/planar_delaunay.hpp"
#include "generate/reference_surfaces.hpp"

namespace pm {
namespace {

using V3 = std::array<double, 3>;
using Cx = std::complex<double>;

V3 operator+(V3 a, V3 b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V3 operator-(V3 a, V3 b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 operator*(double s, V3 a) { return {s * a[0], s * a[1], s * a[2]}; }
double dot(V3 a, V3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(V3 a, V3 b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double norm(V3 a) { return std::sqrt(dot(a, a)); }
V3 normalized(V3 a) { return (1.0 / norm(a)) * a; }
double chord(V3 a, V3 b) { return norm(a - b); }

/// x = (X + iY) / (1 + Z): the inverse, infinity at the south pole.
V3 sphere_of(const SpherePoint& p) {
  if (p.infinite) return {0, 0, -1};
  double r2 = std::norm(p.x);
  return {2 * p.x.real() / (1 + r2), 2 * p.x.imag() / (1 + r2), (1 - r2) / (1 + r2)};
}

/// Stereographic chart centred at P (projection from -P onto the plane through 0 orthogonal to
/// P, frame (u, v) with u x v = P): orientation-preserving for the outward normal, round metric
/// 4|dz|^2 / (1 + |z|^2)^2, |V - P| = 2|z| / sqrt(1 + |z|^2).
struct Chart {
  V3 P, u, v;
  explicit Chart(V3 p) : P(p) {
    V3 t = std::fabs(p[0]) < 0.6 ? V3{1, 0, 0} : V3{0, 1, 0};
    u = normalized(t - dot(t, p) * p);
    v = cross(p, u);
  }
  Cx z(V3 V) const { return Cx(dot(V, u), dot(V, v)) / (1 + dot(V, P)); }
  V3 point(Cx z) const {
    double r2 = std::norm(z);
    return (1 / (1 + r2)) * ((2 * z.real()) * u + (2 * z.imag()) * v + (1 - r2) * P);
  }
};

/// Mobius normalisation: rotations and dilations of the chart centred at the centroid's
/// direction until the centroid of the points is (numerically) the origin (conformal
/// barycentre). Deterministic: a fixed number of bisection steps per round.
void conformal_barycentre(std::vector<V3>& pts) {
  for (int round = 0; round < 40; ++round) {
    V3 m{0, 0, 0};
    for (auto& p : pts) m = m + p;
    m = (1.0 / pts.size()) * m;
    if (norm(m) < 1e-12) return;
    Chart c(normalized(m));
    std::vector<Cx> z;
    for (auto& p : pts) z.push_back(c.z(p));
    // Dilation z -> t z moves every point away from P (t > 1); the component along P of the
    // centroid decreases in t.
    auto along = [&](double lt) {
      double s = 0;
      for (auto w : z) s += dot(c.point(std::exp(lt) * w), c.P);
      return s;
    };
    double lo = 0, hi = 30;
    for (int k = 0; k < 80; ++k) {
      double mid = 0.5 * (lo + hi);
      (along(mid) > 0 ? lo : hi) = mid;
    }
    double t = std::exp(0.5 * (lo + hi));
    for (size_t k = 0; k < pts.size(); ++k) pts[k] = c.point(t * z[k]);
  }
}

/// Spherical Delaunay triangulation (convex hull) through the planar one: project from pts[pole]
/// and add the fan of the pole over the hull edges. Faces counter-clockwise seen from outside.
std::vector<std::array<int, 3>> sphere_triangulation(const std::vector<V3>& pts, int pole) {
  Chart c(-1.0 * pts[pole]);  // chart centred at the antipode: the pole goes to infinity
  std::vector<std::array<double, 2>> plane(pts.size(), {0, 0});
  std::vector<int> order;
  for (int i = 0; i < (int)pts.size(); ++i) {
    if (i == pole) continue;
    Cx z = c.z(pts[i]);
    plane[i] = {z.real(), z.imag()};
    order.push_back(i);
  }
  // Index pole keeps a dummy far point that is never inserted; triangulate the others.
  std::vector<std::array<double, 2>> sub;
  std::vector<int> id;
  for (int i : order) {
    sub.push_back(plane[i]);
    id.push_back(i);
  }
  auto tri = generate_detail::delaunay_triangulation(sub);
  std::map<std::pair<int, int>, int> directed;
  std::vector<std::array<int, 3>> out;
  for (auto& t : tri) {
    std::array<int, 3> f{id[t[0]], id[t[1]], id[t[2]]};
    out.push_back(f);
    for (int k = 0; k < 3; ++k) directed[{f[k], f[(k + 1) % 3]}] = 1;
  }
  for (auto& [e, one] : directed)
    if (!directed.count({e.second, e.first})) out.push_back({e.second, e.first, pole});
  for (auto& f : out)
    if (dot(pts[f[0]], cross(pts[f[1]], pts[f[2]])) < 0) std::swap(f[1], f[2]);
  return out;
}

double smooth_step_down(double t) {  // 1 on t <= 1/2, 0 on t >= 1, C-infinity
  if (t <= 0.5) return 1;
  if (t >= 1) return 0;
  double s = 2 * (t - 0.5);
  double a = std::exp(-1 / s), b = std::exp(-1 / (1 - s));
  return b / (a + b);
}

/// Geodesic distance between the ends of a short chart segment z_p -> z_q of the conformal
/// metric e^{2 phi} |dz|^2: l e^{phi(m)} (1 + l^2/24 (phi_ss + phi_s^2 - phi_n^2)) + O(l^5)
/// (m the chart midpoint, s along and n across the segment; proofs/reference-surfaces.md,
/// "Hyperelliptic covers on the sphere", Lemma L). Derivatives by central differences.
template <class Phi>
double conformal_distance(Cx zp, Cx zq, const Phi& phi) {
  Cx d = zq - zp, m = 0.5 * (zp + zq);
  double l = std::abs(d);
  Cx s = d / l, nrm = Cx(0, 1) * s;
  const double step = 1e-4;
  double p0 = phi(m), ps = phi(m + step * s), pm = phi(m - step * s), pn = phi(m + step * nrm), pnm = phi(m - step * nrm);
  double phi_s = (ps - pm) / (2 * step), phi_ss = (ps - 2 * p0 + pm) / (step * step), phi_n = (pn - pnm) / (2 * step);
  return l * std::exp(p0) * (1 + l * l / 24 * (phi_ss + phi_s * phi_s - phi_n * phi_n));
}

struct CoverGeometry {
  std::vector<V3> branch;        ///< [B] branch points on S^2
  std::vector<Chart> charts;     ///< [B] charts centred at them
  std::vector<double> radius;    ///< [B] blending radius (chordal)

  /// Length of the base segment p q in g = ds_S^2 / prod |V - P_k| (relative error O(|p-q|^4)).
  double length(V3 p, V3 q) const {
    V3 m = normalized(p + q);
    const int B = (int)branch.size();
    double weight_sum = 0, blended = 0;
    for (int k = 0; k < B; ++k) {
      double w = smooth_step_down(chord(m, branch[k]) / radius[k]);
      if (w == 0) continue;
      weight_sum += w;
      // zeta chart of branch point k: g = 8 |dzeta|^2 / ((1 + |zeta|^4)^(3/2) prod_{j != k} sigma_j).
      const Chart& c = charts[k];
      Cx zp = std::sqrt(c.z(p)), zq = std::sqrt(c.z(q));
      if ((zp * std::conj(zq)).real() < 0) zq = -zq;
      auto phi = [&](Cx zeta) {
        V3 V = c.point(zeta * zeta);
        double r4 = std::norm(zeta) * std::norm(zeta), lg = std::log(8.0) - 1.5 * std::log1p(r4);
        for (int j = 0; j < B; ++j)
          if (j != k) lg -= std::log(chord(V, branch[j]));
        return 0.5 * lg;
      };
      blended += w * conformal_distance(zp, zq, phi);
    }
    if (weight_sum < 1) {
      // Stereographic chart centred at the midpoint: p, q at -z, z; branch points at w_k.
      Chart c(m);
      std::vector<Cx> w;
      for (auto& b : branch) w.push_back(c.z(b));
      auto phi = [&](Cx z) {
        double lg = std::log(4.0) + (0.5 * B - 2) * std::log1p(std::norm(z));
        for (int k = 0; k < B; ++k) {
          if (std::abs(w[k]) > 1e12) continue;  // at the antipode: the factor tends to a constant
          lg += 0.5 * std::log1p(std::norm(w[k])) - std::log(2.0) - std::log(std::abs(z - w[k]));
        }
        return 0.5 * lg;
      };
      blended += (1 - weight_sum) * conformal_distance(c.z(p), c.z(q), phi);
    }
    return blended;
  }
};

}  // namespace

BranchedCoverPlan plan_branched_cover(int branch_points, long long target_faces, int subdivisions) {
  const int min_coarse = std::max(24, 3 * branch_points + 12);
  if (subdivisions < 0 || subdivisions > 10) throw Error(ErrorCode::usage, "subdivisions must be in [0, 10]");
  const long long per = 1LL << (2 * subdivisions);
  const long long smallest = 2LL * (2 * min_coarse - 4) * per;
  if (target_faces < smallest || target_faces > (1LL << 31))
    throw Error(ErrorCode::usage, "--faces must be in [" + std::to_string(smallest) + ", 2^31] for " +
                                      std::to_string(branch_points) + " branch points and " +
                                      std::to_string(subdivisions) + " subdivisions");
  BranchedCoverPlan plan;
  plan.subdivisions = subdivisions;
  plan.coarse_vertices = (int)std::max<long long>(min_coarse, std::llround((double(target_faces) / (2.0 * per) + 4) / 2));
  if (plan.coarse_vertices > 600000) throw Error(ErrorCode::usage, "--faces too large for this number of subdivisions");
  plan.faces = 2LL * (2 * plan.coarse_vertices - 4) * per;
  return plan;
}

int branch_point_count(const std::vector<SpherePoint>& branch_points) {
  int b = (int)branch_points.size();
  bool has_inf = std::any_of(branch_points.begin(), branch_points.end(), [](auto& p) { return p.infinite; });
  return !has_inf && b % 2 == 1 ? b + 1 : b;
}

Surface hyperelliptic_sphere_cover(const std::vector<SpherePoint>& branch_points, long long target_faces) {
  BranchedCoverPlan plan = plan_branched_cover(branch_point_count(branch_points), target_faces, 0);
  return hyperelliptic_sphere_cover(branch_points, plan.coarse_vertices, plan.subdivisions);
}

Surface hyperelliptic_sphere_cover(const std::vector<SpherePoint>& input, int coarse_vertices, int subdivisions) {
  constexpr double pi = std::numbers::pi;
  std::vector<SpherePoint> bp = input;
  int infinities = 0;
  for (auto& p : bp) {
    if (p.infinite) ++infinities;
    else if (!std::isfinite(p.x.real()) || !std::isfinite(p.x.imag()))
      throw Error(ErrorCode::usage, "branch points must be finite numbers or inf");
  }
  if (infinities > 1) throw Error(ErrorCode::usage, "inf is listed more than once among the branch points");
  if (infinities == 0 && bp.size() % 2 == 1) bp.push_back(SpherePoint{{0, 0}, true});
  if (bp.size() % 2 == 1)
    throw Error(ErrorCode::usage, "with inf listed, the number of finite branch points must be odd");
  const int B = (int)bp.size();
  if (B < 4 || B > 200) throw Error(ErrorCode::usage, "hyperelliptic cover needs 4..200 branch points (inf counted)");
  if (subdivisions < 0 || subdivisions > 10) throw Error(ErrorCode::usage, "subdivisions must be in [0, 10]");
  if (coarse_vertices < B + 4 || coarse_vertices > 600000)
    throw Error(ErrorCode::usage, "coarse vertex count must be in [#branch + 4, 600000]");
  if (2.0 * (2.0 * coarse_vertices - 4) * std::pow(4.0, subdivisions) > 2147483647.0 / 6)
    throw Error(ErrorCode::usage, "hyperelliptic cover too large");

  CoverGeometry geo;
  for (auto& p : bp) geo.branch.push_back(sphere_of(p));
  for (int i = 0; i < B; ++i)
    for (int j = 0; j < i; ++j)
      if (chord(geo.branch[i], geo.branch[j]) < 1e-9)
        throw Error(ErrorCode::usage, "branch points must be distinct",
                    "branch points " + std::to_string(j) + " and " + std::to_string(i));
  conformal_barycentre(geo.branch);
  double closest = 2;
  for (int i = 0; i < B; ++i) {
    double d = 2;
    for (int j = 0; j < B; ++j)
      if (j != i) d = std::min(d, chord(geo.branch[i], geo.branch[j]));
    geo.radius.push_back(std::min(1.0, 0.5 * d));
    geo.charts.emplace_back(geo.branch[i]);
    closest = std::min(closest, d);
  }
  if (closest < 1e-6) throw Error(ErrorCode::usage, "branch points too close together after normalisation");

  // Coarse points: branch points, then Fibonacci filler points away from them.
  std::vector<V3> pts = geo.branch;
  const double spacing = std::sqrt(4 * pi / coarse_vertices);
  std::vector<V3> filler;
  const int needed = coarse_vertices - B;
  auto min_branch_distance = [&](V3 p) {
    double d = 2;
    for (auto& q : geo.branch) d = std::min(d, chord(p, q));
    return d;
  };
  for (int M = std::max(1, needed), tries = 0; tries < 200; ++tries) {
    filler.clear();
    const double golden = pi * (3 - std::sqrt(5.0));
    for (int i = 0; i < M; ++i) {
      double z = 1 - (2 * i + 1.0) / M, r = std::sqrt(std::max(0.0, 1 - z * z));
      V3 p{r * std::cos(golden * i), r * std::sin(golden * i), z};
      if (min_branch_distance(p) >= 0.6 * spacing) filler.push_back(p);
    }
    if ((int)filler.size() >= needed) break;
    M += std::max(1, needed - (int)filler.size());
  }
  // Exactly `needed`: drop the points nearest to the branch points (ties: the later one).
  while ((int)filler.size() > needed) {
    int worst = 0;
    for (int i = 1; i < (int)filler.size(); ++i)
      if (min_branch_distance(filler[i]) <= min_branch_distance(filler[worst])) worst = i;
    filler.erase(filler.begin() + worst);
  }
  if ((int)filler.size() != needed) throw Error(ErrorCode::internal, "hyperelliptic_sphere_cover: filler points");
  for (auto& p : filler) pts.push_back(p);
  const int V0 = (int)pts.size();
  // Pole of the planar projection: the point farthest from the branch points.
  int pole = B;
  double best = -1;
  for (int i = B; i < V0; ++i) {
    double d = 2;
    for (auto& q : geo.branch) d = std::min(d, chord(pts[i], q));
    if (d > best) best = d, pole = i;
  }
  if (V0 <= B) pole = 0;
  auto coarse = sphere_triangulation(pts, pole);
  if ((int)coarse.size() != 2 * V0 - 4)
    throw Error(ErrorCode::internal, "hyperelliptic_sphere_cover: the coarse triangulation is not a sphere");
  Complex coarse_complex = build_complex(V0, coarse);

  // Slits: shortest edge paths (chordal) between branch points 2i and 2i+1, summed mod 2.
  std::map<std::pair<int, int>, char> coarse_slit;
  {
    std::vector<std::vector<std::pair<int, double>>> adj(V0);
    for (int e = 0; e < coarse_complex.num_edges(); ++e) {
      int h = coarse_complex.edge_halfedge[e], a = coarse_complex.tail(h), b = coarse_complex.head(h);
      double w = chord(pts[a], pts[b]);
      adj[a].push_back({b, w});
      adj[b].push_back({a, w});
    }
    for (int s = 0; s < B / 2; ++s) {
      int from = 2 * s, to = 2 * s + 1;
      std::vector<double> dist(V0, 1e300);
      std::vector<int> prev(V0, -1);
      using Item = std::pair<double, int>;
      std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
      dist[from] = 0;
      pq.push({0, from});
      while (!pq.empty()) {
        auto [d, u] = pq.top();
        pq.pop();
        if (d > dist[u]) continue;
        for (auto [w, len] : adj[u])
          if (d + len < dist[w]) dist[w] = d + len, prev[w] = u, pq.push({dist[w], w});
      }
      for (int v = to; v != from; v = prev[v]) {
        auto key = std::make_pair(std::min(v, prev[v]), std::max(v, prev[v]));
        coarse_slit[key] ^= 1;
      }
    }
  }

  // Nested subdivision: n = 2^K segments per coarse edge; each point computed once.
  const int n = 1 << subdivisions;
  std::vector<V3> fine = pts;
  std::map<std::array<int, 3>, int> edge_point;  // (lower vertex, upper vertex, steps from lower)
  std::vector<std::array<int, 3>> fine_faces;
  std::map<std::pair<int, int>, char> fine_slit;
  // Central projection of the planar subdivision: smooth on each coarse triangle, and every
  // level-K point keeps its position at level K + 1 (its barycentric coordinates are dyadic).
  auto position = [&](const std::array<int, 3>& f, const std::array<double, 3>& lam) {
    return normalized(lam[0] * pts[f[0]] + lam[1] * pts[f[1]] + lam[2] * pts[f[2]]);
  };
  auto vertex_at = [&](const std::array<int, 3>& f, int i, int j) {  // lambda = ((n-i-j), i, j)/n
    int c0 = n - i - j;
    if (c0 == n) return f[0];
    if (i == n) return f[1];
    if (j == n) return f[2];
    std::array<double, 3> lam{double(c0) / n, double(i) / n, double(j) / n};
    int a = -1, b = -1, t = 0;
    if (j == 0) a = f[0], b = f[1], t = i;
    else if (i == 0) a = f[0], b = f[2], t = j;
    else if (c0 == 0) a = f[1], b = f[2], t = j;
    if (a >= 0) {
      std::array<int, 3> key = a < b ? std::array<int, 3>{a, b, t} : std::array<int, 3>{b, a, n - t};
      auto it = edge_point.find(key);
      if (it != edge_point.end()) return it->second;
      int id = (int)fine.size();
      fine.push_back(position(f, lam));
      edge_point[key] = id;
      return id;
    }
    int id = (int)fine.size();
    fine.push_back(position(f, lam));
    return id;
  };
  for (const auto& f : coarse) {
    std::vector<std::vector<int>> grid(n + 1);
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) grid[i].push_back(vertex_at(f, i, j));
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        fine_faces.push_back({grid[i][j], grid[i + 1][j], grid[i][j + 1]});
        if (i + j + 1 < n) fine_faces.push_back({grid[i + 1][j], grid[i + 1][j + 1], grid[i][j + 1]});
      }
    for (int e = 0; e < 3; ++e) {
      int a = f[e], b = f[(e + 1) % 3];
      auto it = coarse_slit.find({std::min(a, b), std::max(a, b)});
      if (it == coarse_slit.end() || !it->second) continue;
      // Fine vertices along the coarse edge a -> b.
      std::vector<int> chain;
      for (int t = 0; t <= n; ++t) {
        if (e == 0) chain.push_back(grid[t][0]);
        else if (e == 1) chain.push_back(grid[n - t][t]);
        else chain.push_back(grid[0][n - t]);
      }
      for (int t = 0; t < n; ++t) fine_slit[{std::min(chain[t], chain[t + 1]), std::max(chain[t], chain[t + 1])}] = 1;
    }
  }
  Complex sphere = build_complex((int)fine.size(), fine_faces);
  std::vector<char> slit(sphere.num_edges(), 0);
  std::vector<double> sq(sphere.num_edges(), 0.0);
  for (int e = 0; e < sphere.num_edges(); ++e) {
    int h = sphere.edge_halfedge[e], a = sphere.tail(h), b = sphere.head(h);
    slit[e] = fine_slit.count({std::min(a, b), std::max(a, b)}) ? 1 : 0;
    double l = geo.length(fine[a], fine[b]);
    if (!(l > 0) || !std::isfinite(l)) throw Error(ErrorCode::internal, "hyperelliptic_sphere_cover: bad edge length");
    sq[e] = l * l;
  }
  for (int f = 0; f < sphere.num_faces(); ++f) {
    double l[3];
    for (int k = 0; k < 3; ++k) l[k] = std::sqrt(sq[sphere.he_edge[3 * f + k]]);
    if (!(l[0] < l[1] + l[2] && l[1] < l[0] + l[2] && l[2] < l[0] + l[1]))
      throw Error(ErrorCode::internal, "hyperelliptic_sphere_cover: a triangle violates the triangle inequality",
                  "face " + std::to_string(f));
  }
  return generate_detail::double_cover(sphere, slit, sq);
}

}  // namespace pm
