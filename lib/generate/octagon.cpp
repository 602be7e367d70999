// The regular octagon with opposite sides glued (genus 2, the Bolza curve).
// Proofs: proofs/reference-surfaces.md, "Regular octagon".
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "generate/lifted_mesh.hpp"
#include "generate/reference_surfaces.hpp"

namespace pm {

Surface regular_octagon_surface(int refinement, double grading) {
  if (refinement < 0 || refinement > 10) throw Error(ErrorCode::usage, "octagon refinement must be in [0, 10]");
  if (!(grading >= 1.0 && grading <= 16.0)) throw Error(ErrorCode::usage, "octagon grading must be in [1, 16]");
  constexpr double pi = std::numbers::pi;
  const int N = 1 << refinement;  // segments per spoke and per side
  std::array<std::array<double, 2>, 8> corner;
  for (int k = 0; k < 8; ++k) corner[k] = {std::cos((2 * k + 1) * pi / 8), std::sin((2 * k + 1) * pi / 8)};
  const double side = 2 * std::sin(pi / 8);
  const double grading_radius = 0.45 * side;  // the corner disks are disjoint and miss the centre

  generate_detail::LiftedMesh lift;
  // Lifted vertices: centre; spoke s at step r = 1..N (r = N is corner s); sector interiors.
  lift.coords.push_back({0.0, 0.0});
  for (int s = 0; s < 8; ++s)
    for (int r = 1; r <= N; ++r) lift.coords.push_back({corner[s][0] * r / N, corner[s][1] * r / N});
  auto spoke = [&](int s, int r) { return 1 + (s % 8) * N + (r - 1); };
  std::vector<std::vector<int>> interior(8, std::vector<int>((N + 1) * (N + 1), -1));
  for (int k = 0; k < 8; ++k)
    for (int i = 1; i < N; ++i)
      for (int j = 1; i + j <= N; ++j) {
        interior[k][i * (N + 1) + j] = (int)lift.coords.size();
        const auto &A = corner[k], &B = corner[(k + 1) % 8];
        lift.coords.push_back({(i * A[0] + j * B[0]) / N, (i * A[1] + j * B[1]) / N});
      }
  // Point i A_k + j A_{k+1} (over N) of sector k, shared along the spokes.
  auto point = [&](int k, int i, int j) {
    if (j == 0) return i == 0 ? 0 : spoke(k, i);
    if (i == 0) return spoke(k + 1, j);
    return interior[k][i * (N + 1) + j];
  };
  for (int k = 0; k < 8; ++k)
    for (int i = 0; i < N; ++i)
      for (int j = 0; i + j < N; ++j) {
        lift.faces.push_back({point(k, i, j), point(k, i + 1, j), point(k, i, j + 1)});
        if (i + j + 1 < N) lift.faces.push_back({point(k, i + 1, j), point(k, i + 1, j + 1), point(k, i, j + 1)});
      }
  // Side k (from corner k to corner k+1) is glued to side k+4 by the translation
  // -(A_k + A_{k+1}), which maps A_k to A_{k+5} and A_{k+1} to A_{k+4}.
  for (int k = 0; k < 4; ++k)
    for (int t = 0; t < N; ++t)
      lift.gluing.push_back({{{point(k, N - t, t), point(k, N - t - 1, t + 1)},
                              {point(k + 4, t + 1, N - t - 1), point(k + 4, t, N - t)}}});

  if (grading > 1.0) {
    for (auto& p : lift.coords)
      for (const auto& A : corner) {
        double dx = p[0] - A[0], dy = p[1] - A[1], d = std::hypot(dx, dy);
        if (d < grading_radius) {
          double factor = std::pow(d / grading_radius, grading - 1.0);
          p = {A[0] + dx * factor, A[1] + dy * factor};
          break;
        }
      }
  }
  return generate_detail::glue_lifted_mesh(lift).surface;
}

}  // namespace pm
