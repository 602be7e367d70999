// Cyclic curves y^n = prod (x - e_k)^{a_k} (hyperelliptic: n = 2, a = 1) as n-sheeted covers of
// the round sphere with a smooth conformal metric, refined by nested subdivision. Proofs:
// proofs/reference-surfaces.md, "Hyperelliptic covers on the sphere" and "Cyclic covers of the
// sphere".
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <numbers>
#include <queue>
#include <sstream>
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
  int sheets = 2;                ///< n
  double exponent = 1;           ///< q = 2 (n - 1) / n: g = ds_S^2 / prod sigma_k^q
  double zeta_constant = 0;      ///< log(4 n^2 / 2^q)
  std::vector<V3> branch;        ///< [B] branch points on S^2
  std::vector<Chart> charts;     ///< [B] charts centred at them
  std::vector<double> radius;    ///< [B] blending radius (chordal)

  /// zeta = z^{1/n} (principal branch; std::sqrt for n = 2).
  Cx root(Cx z) const {
    if (sheets == 2) return std::sqrt(z);
    return std::polar(std::pow(std::abs(z), 1.0 / sheets), std::arg(z) / sheets);
  }

  /// Length of the base segment p q in g = ds_S^2 / prod |V - P_k|^q (relative error
  /// O(|p-q|^4)). chart_p >= 0: zp is p's exact coordinate in the chart of branch point chart_p
  /// (points very near a branch point, whose 3-vector has lost the digits); same for q.
  /// only_chart >= 0: the segment ends at that branch point; its zeta chart alone is used (with
  /// zeta fans; the expansion in any chart where the metric is singular at an end is not valid).
  double length(V3 p, V3 q, int chart_p = -1, Cx zp_stored = {}, int chart_q = -1, Cx zq_stored = {},
                int only_chart = -1) const {
    V3 m = normalized(p + q);
    const int B = (int)branch.size();
    const double qe = exponent;
    double weight_sum = 0, blended = 0;
    for (int k = 0; k < B; ++k) {
      double w = only_chart < 0 ? smooth_step_down(chord(m, branch[k]) / radius[k]) : k == only_chart ? 1 : 0;
      if (w == 0) continue;
      weight_sum += w;
      // zeta chart of branch point k:
      // g = 4 n^2 2^-q |dzeta|^2 (1 + |zeta|^2n)^(q/2 - 2) / prod_{j != k} sigma_j^q.
      const Chart& c = charts[k];
      Cx zp = root(chart_p == k ? zp_stored : c.z(p)), zq = root(chart_q == k ? zq_stored : c.z(q));
      if (sheets == 2) {
        if ((zp * std::conj(zq)).real() < 0) zq = -zq;
      } else {  // the lift of q next to the lift of p: zq omega^j nearest to zp
        Cx best = zq;
        for (int j = 1; j < sheets; ++j) {
          Cx cand = zq * std::polar(1.0, 2 * std::numbers::pi * j / sheets);
          if ((zp * std::conj(cand)).real() > (zp * std::conj(best)).real()) best = cand;
        }
        zq = best;
      }
      auto phi = [&](Cx zeta) {
        Cx zn = zeta;
        double r = std::norm(zeta), rn = r;
        for (int i = 1; i < sheets; ++i) zn *= zeta, rn *= r;
        V3 V = c.point(zn);
        double lg = zeta_constant + (0.5 * qe - 2) * std::log1p(rn);
        for (int j = 0; j < B; ++j)
          if (j != k) lg -= qe * std::log(chord(V, branch[j]));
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
        double lg = std::log(4.0) + (0.5 * qe * B - 2) * std::log1p(std::norm(z));
        for (int k = 0; k < B; ++k) {
          if (std::abs(w[k]) > 1e12) continue;  // at the antipode: the factor tends to a constant
          lg += qe * (0.5 * std::log1p(std::norm(w[k])) - std::log(2.0) - std::log(std::abs(z - w[k])));
        }
        return 0.5 * lg;
      };
      blended += (1 - weight_sum) * conformal_distance(c.z(p), c.z(q), phi);
    }
    return blended;
  }
};

std::string point_text(const SpherePoint& p) {
  if (p.infinite) return "inf";
  std::ostringstream o;
  o.precision(17);
  o << p.x.real() << "," << p.x.imag();
  return o.str();
}

}  // namespace

BranchedCoverPlan plan_branched_cover(int branch_points, long long target_faces, int subdivisions, int sheets) {
  const int min_coarse = std::max(24, 3 * branch_points + 12);
  if (subdivisions < 0 || subdivisions > 10) throw Error(ErrorCode::usage, "subdivisions must be in [0, 10]");
  if (sheets < 2 || sheets > 64) throw Error(ErrorCode::usage, "--sheets must be in [2, 64]");
  const long long per = 1LL << (2 * subdivisions);
  const long long smallest = (long long)sheets * (2 * min_coarse - 4) * per;
  if (target_faces < smallest || target_faces > (1LL << 31))
    throw Error(ErrorCode::usage, "--faces must be in [" + std::to_string(smallest) + ", 2^31] for " +
                                      std::to_string(branch_points) + " branch points, " + std::to_string(sheets) +
                                      " sheets and " + std::to_string(subdivisions) + " subdivisions");
  BranchedCoverPlan plan;
  plan.subdivisions = subdivisions;
  plan.coarse_vertices =
      (int)std::max<long long>(min_coarse, std::llround((double(target_faces) / (double(sheets) * per) + 4) / 2));
  if (plan.coarse_vertices > 600000) throw Error(ErrorCode::usage, "--faces too large for this number of subdivisions");
  plan.faces = (long long)sheets * (2 * plan.coarse_vertices - 4) * per;
  return plan;
}

CyclicCurve cyclic_curve(const std::vector<SpherePoint>& points, const std::vector<int>& exponents, int n) {
  if (n < 2 || n > 64) throw Error(ErrorCode::usage, "--sheets must be in [2, 64]", std::to_string(n));
  if (points.size() > 200) throw Error(ErrorCode::usage, "at most 200 branch points");
  int finite = 0, inf_index = -1;
  for (int i = 0; i < (int)points.size(); ++i) {
    const SpherePoint& p = points[i];
    if (p.infinite) {
      if (inf_index >= 0) throw Error(ErrorCode::usage, "inf is listed more than once among the branch points");
      inf_index = i;
    } else if (!std::isfinite(p.x.real()) || !std::isfinite(p.x.imag())) {
      throw Error(ErrorCode::usage, "branch points must be finite numbers or inf");
    } else {
      ++finite;
    }
  }
  const bool per_point = exponents.size() == points.size(), per_finite = exponents.size() == (size_t)finite;
  if (!exponents.empty() && !per_point && !per_finite)
    throw Error(ErrorCode::usage, "give one exponent per listed branch point (or per finite one)",
                std::to_string(exponents.size()) + " exponents for " + std::to_string(points.size()) + " points");
  auto mod = [&](long long a) { return int(((a % n) + n) % n); };
  auto unit_or_throw = [&](int a, const SpherePoint& p, long long given) {
    if (std::gcd(a, n) != 1)
      throw Error(ErrorCode::usage,
                  "every branch point needs an exponent prime to the number of sheets (gcd(a, n) = 1)",
                  "point " + point_text(p) + ": exponent " + std::to_string(given) + ", n = " + std::to_string(n));
  };
  CyclicCurve c;
  c.sheets = n;
  long long sum = 0;
  for (int i = 0, f = 0; i < (int)points.size(); ++i) {
    if (points[i].infinite) continue;
    long long given = exponents.empty() ? 1 : per_point ? exponents[i] : exponents[f];
    ++f;
    int a = mod(given);
    unit_or_throw(a, points[i], given);
    c.points.push_back(points[i]);
    c.exponents.push_back(a);
    sum += a;
  }
  const int a_inf = mod(-sum);
  const SpherePoint inf{{0, 0}, true};
  if (inf_index >= 0) {
    if (per_point && mod(exponents[inf_index]) != a_inf)
      throw Error(ErrorCode::usage, "the exponents must sum to 0 mod n (inf's exponent is minus the sum of the others)",
                  "inf: exponent " + std::to_string(exponents[inf_index]) + ", expected " + std::to_string(a_inf) + " mod " +
                      std::to_string(n));
    if (a_inf == 0)
      throw Error(ErrorCode::usage, "inf is not a branch point of this curve (the finite exponents sum to 0 mod n)", "inf");
    unit_or_throw(a_inf, inf, a_inf);
    c.points.insert(c.points.begin() + inf_index, inf);
    c.exponents.insert(c.exponents.begin() + inf_index, a_inf);
  } else if (a_inf != 0) {
    unit_or_throw(a_inf, inf, a_inf);
    c.points.push_back(inf);
    c.exponents.push_back(a_inf);
  }
  const int B = (int)c.points.size();
  if (B > 200) throw Error(ErrorCode::usage, "at most 200 branch points (inf counted)");
  if (B < 3 || (n - 1) * (B - 2) < 2)
    throw Error(ErrorCode::usage, "the curve has genus 0: a cyclic cover needs genus (n - 1)(B - 2) / 2 >= 1",
                std::to_string(B) + " branch points (inf counted), n = " + std::to_string(n));
  std::vector<V3> s;
  for (auto& p : c.points) s.push_back(sphere_of(p));
  for (int i = 0; i < B; ++i)
    for (int j = 0; j < i; ++j)
      if (chord(s[i], s[j]) < 1e-9)
        throw Error(ErrorCode::usage, "branch points must be distinct",
                    "branch points " + point_text(c.points[j]) + " and " + point_text(c.points[i]));
  return c;
}

int branch_point_count(const std::vector<SpherePoint>& branch_points) {
  return (int)cyclic_curve(branch_points, {}, 2).points.size();
}

Surface hyperelliptic_sphere_cover(const std::vector<SpherePoint>& branch_points, long long target_faces) {
  return cyclic_sphere_cover(cyclic_curve(branch_points, {}, 2), target_faces);
}

Surface hyperelliptic_sphere_cover(const std::vector<SpherePoint>& branch_points, int coarse_vertices, int subdivisions) {
  return cyclic_sphere_cover(cyclic_curve(branch_points, {}, 2), coarse_vertices, subdivisions);
}

Surface cyclic_sphere_cover(const CyclicCurve& input, long long target_faces) {
  const CyclicCurve curve = cyclic_curve(input.points, input.exponents, input.sheets);
  BranchedCoverPlan plan = plan_branched_cover((int)curve.points.size(), target_faces, 0, curve.sheets);
  return cyclic_sphere_cover(curve, plan.coarse_vertices, plan.subdivisions);
}

Surface cyclic_sphere_cover(const CyclicCurve& input, int coarse_vertices, int subdivisions) {
  constexpr double pi = std::numbers::pi;
  const CyclicCurve curve = cyclic_curve(input.points, input.exponents, input.sheets);
  const std::vector<SpherePoint>& bp = curve.points;
  const int sheets = curve.sheets;
  // n >= 3: coarse triangles at a branch point are subdivided uniformly in zeta (S7).
  const bool zeta_fans = sheets >= 3;
  const int B = (int)bp.size();
  if (subdivisions < 0 || subdivisions > 10) throw Error(ErrorCode::usage, "subdivisions must be in [0, 10]");
  if (coarse_vertices < B + 4 || coarse_vertices > 600000)
    throw Error(ErrorCode::usage, "coarse vertex count must be in [#branch + 4, 600000]");
  if (double(sheets) * (2.0 * coarse_vertices - 4) * std::pow(4.0, subdivisions) > 2147483647.0 / 6)
    throw Error(ErrorCode::usage, "cyclic cover too large");

  CoverGeometry geo;
  geo.sheets = sheets;
  geo.exponent = 2.0 * (sheets - 1) / sheets;
  geo.zeta_constant = std::log(4.0 * sheets * sheets / std::pow(2.0, geo.exponent));
  for (auto& p : bp) geo.branch.push_back(sphere_of(p));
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

  // Coarse points: branch points, then Fibonacci filler points away from them. With zeta fans
  // (n >= 3, S7) each branch point P_k first gets a regular hexagon of coarse points at chordal
  // radius rho_k = min(0.35 d_k, 1.7 spacing) (d_k: distance to the nearest other branch point), and
  // the Fibonacci points keep out of the hexagon's Delaunay caps (radius rho_k / cos(pi / 6)), so
  // the fan at P_k is six large, equal triangles (bench/RESULTS.md: 66x smaller errors than the
  // Fibonacci neighbourhood at 75k faces).
  std::vector<V3> pts = geo.branch;
  const double spacing = std::sqrt(4 * pi / coarse_vertices);
  std::vector<V3> filler;
  const int needed = coarse_vertices - B;
  constexpr int kRing = 6;
  std::vector<double> keep_out(B, 0.6 * spacing);
  if (zeta_fans && kRing > 0 && needed >= 2 * kRing * B) {
    for (int k = 0; k < B; ++k) {
      double d = 2;
      for (int j = 0; j < B; ++j)
        if (j != k) d = std::min(d, chord(geo.branch[k], geo.branch[j]));
      const double rho = std::min(0.35 * d, 1.7 * spacing);
      const double r = rho / std::sqrt(4 - rho * rho);  // its radius in the chart of P_k
      for (int j = 0; j < kRing; ++j) filler.push_back(geo.charts[k].point(std::polar(r, 2 * pi * j / kRing)));
      // The cap through P_k and two neighbouring hexagon points reaches rho / cos(pi / 6) from P_k.
      keep_out[k] = std::max(keep_out[k], 1.1 * rho / std::cos(pi / kRing));
    }
  }
  const int ring_points = (int)filler.size();
  auto min_branch_distance = [&](V3 p) {
    double d = 2;
    for (auto& q : geo.branch) d = std::min(d, chord(p, q));
    return d;
  };
  auto kept_out = [&](V3 p) {
    for (int k = 0; k < B; ++k)
      if (chord(p, geo.branch[k]) < keep_out[k]) return false;
    return true;
  };
  for (int M = std::max(1, needed - ring_points), tries = 0; tries < 200; ++tries) {
    filler.resize(ring_points);
    const double golden = pi * (3 - std::sqrt(5.0));
    for (int i = 0; i < M; ++i) {
      double z = 1 - (2 * i + 1.0) / M, r = std::sqrt(std::max(0.0, 1 - z * z));
      V3 p{r * std::cos(golden * i), r * std::sin(golden * i), z};
      if (kept_out(p)) filler.push_back(p);
    }
    if ((int)filler.size() >= needed) break;
    M += std::max(1, needed - (int)filler.size());
  }
  // Exactly `needed`: drop the Fibonacci points nearest to the branch points (ties: the later one).
  while ((int)filler.size() > needed) {
    int worst = ring_points;
    for (int i = ring_points + 1; i < (int)filler.size(); ++i)
      if (min_branch_distance(filler[i]) <= min_branch_distance(filler[worst])) worst = i;
    filler.erase(filler.begin() + worst);
  }
  if ((int)filler.size() != needed) throw Error(ErrorCode::internal, "cyclic_sphere_cover: filler points");
  for (auto& p : filler) pts.push_back(p);
  const int V0 = (int)pts.size();
  std::vector<std::array<int, 3>> coarse;
  Complex coarse_complex;
  // With zeta fans no coarse edge may join two branch points: such an edge's midpoint replaces
  // the filler point nearest to it (the midpoint lies in every small cap through both ends, so
  // the edge is no longer Delaunay), and the sphere is triangulated again.
  for (int round = 0;; ++round) {
    // Pole of the planar projection: the point farthest from the branch points.
    int pole = B;
    double best = -1;
    for (int i = B; i < V0; ++i) {
      double d = 2;
      for (auto& q : geo.branch) d = std::min(d, chord(pts[i], q));
      if (d > best) best = d, pole = i;
    }
    if (V0 <= B) pole = 0;
    coarse = sphere_triangulation(pts, pole);
    if ((int)coarse.size() != 2 * V0 - 4)
      throw Error(ErrorCode::internal, "cyclic_sphere_cover: the coarse triangulation is not a sphere");
    coarse_complex = build_complex(V0, coarse);
    if (!zeta_fans) break;
    int joined = -1;
    for (int e = 0; e < coarse_complex.num_edges() && joined < 0; ++e) {
      int h = coarse_complex.edge_halfedge[e];
      if (coarse_complex.tail(h) < B && coarse_complex.head(h) < B) joined = h;
    }
    if (joined < 0) break;
    const int a = coarse_complex.tail(joined), b = coarse_complex.head(joined);
    if (round >= 4 * B || V0 <= B)
      throw Error(ErrorCode::usage, "two branch points are adjacent in the coarse mesh: give more --faces",
                  "branch points " + point_text(bp[std::min(a, b)]) + " and " + point_text(bp[std::max(a, b)]));
    const V3 mid = normalized(pts[a] + pts[b]);
    int nearest = B;
    for (int i = B + 1; i < V0; ++i)
      if (chord(pts[i], mid) < chord(pts[nearest], mid)) nearest = i;
    pts[nearest] = mid;
  }

  auto mod = [&](long long x) { return int(((x % sheets) + sheets) % sheets); };

  // Cuts: the sheet shifts by c_k = a_0 + ... + a_k (mod n) across the shortest edge path (chordal)
  // from branch point k to k + 1, summed where paths share edges. Value: shift along min -> max.
  // (n = 2, a = 1: c_k = 1 for even k, the slits pairing 2i with 2i+1.)
  std::map<std::pair<int, int>, int> coarse_shift;
  {
    std::vector<std::vector<std::pair<int, double>>> adj(V0);
    for (int e = 0; e < coarse_complex.num_edges(); ++e) {
      int h = coarse_complex.edge_halfedge[e], a = coarse_complex.tail(h), b = coarse_complex.head(h);
      double w = chord(pts[a], pts[b]);
      adj[a].push_back({b, w});
      adj[b].push_back({a, w});
    }
    long long cut = 0;
    for (int k = 0; k + 1 < B; ++k) {
      cut = mod(cut + curve.exponents[k]);
      if (cut == 0) continue;
      int from = k, to = k + 1;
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
      for (int v = to; v != from; v = prev[v]) {  // the path crosses prev[v] -> v
        auto key = std::make_pair(std::min(v, prev[v]), std::max(v, prev[v]));
        coarse_shift[key] = mod(coarse_shift[key] + (prev[v] < v ? cut : -cut));
      }
    }
  }

  // Nested subdivision: 2^K segments per coarse edge; each point computed once.
  const int n = 1 << subdivisions;
  std::vector<V3> fine = pts;
  // Points placed in a zeta fan keep their exact coordinate in the branch point's chart. Every
  // branch point (any n) has coordinate exactly 0 in its own chart: computed from its 3-vector
  // it is ~1e-17, whose n-th root displaces the branch vertex by ~1e-17^(1/n) in zeta at every
  // level (3e-9 for n = 2), a bias of the limit (proofs/reference-surfaces.md §8 S5).
  std::vector<int> fine_chart(pts.size(), -1);
  std::vector<Cx> fine_z(pts.size());
  for (int k = 0; k < B; ++k) fine_chart[k] = k, fine_z[k] = 0;
  std::map<std::array<int, 3>, int> edge_point;  // (lower vertex, upper vertex, steps from lower)
  std::vector<std::array<int, 3>> fine_faces;
  std::map<std::pair<int, int>, int> fine_shift;
  // Central projection of the planar subdivision: smooth on each coarse triangle, and every
  // level-K point keeps its position at level K + 1 (its barycentric coordinates are dyadic).
  // With zeta fans, a coarse triangle (P, A, B) at branch point P puts lambda at chart radius
  // t^n of the central projection of lambda_A A + lambda_B B, t = 1 - lambda_P (S7): uniform in
  // zeta = z^{1/n}, equal to the central projection on A B, a function of P, A on the edge P A.
  struct Placed {
    V3 point;
    int chart = -1;
    Cx z;
  };
  auto position = [&](const std::array<int, 3>& f, const std::array<double, 3>& lam) -> Placed {
    int apex = -1;
    if (zeta_fans)
      for (int c = 0; c < 3; ++c)
        if (f[c] < B) apex = c;
    if (apex < 0 || lam[apex] == 0) return {normalized(lam[0] * pts[f[0]] + lam[1] * pts[f[1]] + lam[2] * pts[f[2]]), -1, {}};
    const int a = (apex + 1) % 3, b = (apex + 2) % 3;
    const double t = 1 - lam[apex];
    double tn = 1;
    for (int i = 0; i < sheets; ++i) tn *= t;
    const Chart& c = geo.charts[f[apex]];
    Cx z = tn * c.z(normalized(lam[a] * pts[f[a]] + lam[b] * pts[f[b]]));
    return {c.point(z), f[apex], z};
  };
  auto add_point = [&](const Placed& p) {
    fine.push_back(p.point);
    fine_chart.push_back(p.chart);
    fine_z.push_back(p.z);
    return (int)fine.size() - 1;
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
      int id = add_point(position(f, lam));
      edge_point[key] = id;
      return id;
    }
    return add_point(position(f, lam));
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
      auto it = coarse_shift.find({std::min(a, b), std::max(a, b)});
      if (it == coarse_shift.end() || !it->second) continue;
      const int along = a < b ? it->second : mod(-it->second);  // shift along a -> b
      // Fine vertices along the coarse edge a -> b.
      std::vector<int> chain;
      for (int t = 0; t <= n; ++t) {
        if (e == 0) chain.push_back(grid[t][0]);
        else if (e == 1) chain.push_back(grid[n - t][t]);
        else chain.push_back(grid[0][n - t]);
      }
      for (int t = 0; t < n; ++t)
        fine_shift[{std::min(chain[t], chain[t + 1]), std::max(chain[t], chain[t + 1])}] =
            chain[t] < chain[t + 1] ? along : mod(-along);
    }
  }
  Complex sphere = build_complex((int)fine.size(), fine_faces);
  std::vector<double> sq(sphere.num_edges(), 0.0);
  for (int e = 0; e < sphere.num_edges(); ++e) {
    int h = sphere.edge_halfedge[e], a = sphere.tail(h), b = sphere.head(h);
    const int only_chart = !zeta_fans ? -1 : a < B ? a : b < B ? b : -1;  // ids < B: the branch points
    double l = geo.length(fine[a], fine[b], fine_chart[a], fine_z[a], fine_chart[b], fine_z[b], only_chart);
    if (!(l > 0) || !std::isfinite(l)) throw Error(ErrorCode::internal, "cyclic_sphere_cover: bad edge length");
    sq[e] = l * l;
  }
  for (int f = 0; f < sphere.num_faces(); ++f) {
    double l[3];
    for (int k = 0; k < 3; ++k) l[k] = std::sqrt(sq[sphere.he_edge[3 * f + k]]);
    if (!(l[0] < l[1] + l[2] && l[1] < l[0] + l[2] && l[2] < l[0] + l[1])) {
      throw Error(ErrorCode::usage,
                  "the mesh is too coarse for these branch points (a triangle violates the triangle inequality): "
                  "give more --faces, or branch points farther apart",
                  "face " + std::to_string(f));
    }
  }
  std::vector<int> shift(3 * sphere.num_faces(), 0);
  for (int h = 0; h < (int)shift.size(); ++h) {
    int a = sphere.tail(h), b = sphere.head(h);
    auto it = fine_shift.find({std::min(a, b), std::max(a, b)});
    if (it != fine_shift.end()) shift[h] = a < b ? it->second : mod(-it->second);
  }
  return generate_detail::cyclic_cover(sphere, shift, sheets, sq);
}

}  // namespace pm
