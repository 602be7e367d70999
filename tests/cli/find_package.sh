#!/usr/bin/env bash
# The library is usable by others: `cmake --install` then find_package(periodmatrix) in a fresh
# project, which builds a tetrahedron and a flat torus through the installed headers and
# libraries and checks their topology and period.
set -euo pipefail
cli=$1
build=$(cd "$(dirname "$cli")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
mkdir -p "$work/consumer"
cat > "$work/consumer/CMakeLists.txt" <<'CM'
cmake_minimum_required(VERSION 3.25)
project(consumer CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(periodmatrix REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE periodmatrix::periodmatrix)
CM
cat > "$work/consumer/main.cpp" <<'CPP'
#include <cmath>
#include <complex>
#include <cstdio>
#include "core/complex.hpp"
#include "generate/reference_surfaces.hpp"
#include "pipeline/analysis.hpp"
int main() {
  pm::Complex c = pm::build_complex(4, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
  if (c.euler_characteristic() != 2) return 1;
  pm::Surface torus = pm::flat_torus(0.25, 1.5, 6, 6);
  pm::JsonValue j = pm::period_json(torus, 0, pm::AnalysisOptions{});
  double re = std::stod(j.at("period_matrix").at("re").as_array()[0].as_array()[0].as_string());
  double im = std::stod(j.at("period_matrix").at("im").as_array()[0].as_array()[0].as_string());
  // The computed basis may differ from (1, tau) by SL(2,Z): compare in the fundamental domain.
  auto reduce = [](std::complex<double> t) {
    for (int i = 0; i < 100; ++i) {
      t -= std::round(t.real());
      if (std::abs(t) >= 1) break;
      t = -1.0 / t;
    }
    return t;
  };
  std::complex<double> got = reduce({re, im}), want = reduce({0.25, 1.5});
  std::printf("tau = %.15f + %.15f i (reduced %.15f + %.15f i)\n", re, im, got.real(), got.imag());
  return std::abs(got - want) < 1e-12 ? 0 : 2;
}
CPP
cmake -S "$work/consumer" -B "$work/consumer/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/consumer/build" -j2 >/dev/null
"$work/consumer/build/consumer"
