#!/usr/bin/env bash
# The library is usable by others: `cmake --install`, then find_package(periodmatrix) in a fresh
# project builds (1) the exact example of README.md's "Use as a library" section, whose Ω at 256
# bits must equal, digit for digit, the CLI's `period --json --precision 256`, and (2) a consumer
# whose pm::to_json of the analyses must be the CLI's `period --json` document (timings aside).
set -euo pipefail
cli=$1
data=${3:-}
build=$(cd "$(dirname "$cli")/.." && pwd)
readme="$(dirname "$0")/../../README.md"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
mkdir -p "$work/consumer"
cat > "$work/consumer/CMakeLists.txt" <<'CM'
cmake_minimum_required(VERSION 3.25)
project(consumer CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(periodmatrix REQUIRED)
add_executable(example example.cpp)
target_link_libraries(example PRIVATE periodmatrix::periodmatrix)
add_executable(to_json to_json.cpp)
target_link_libraries(to_json PRIVATE periodmatrix::periodmatrix)
CM
# The README's example, exactly: the first ```cpp block of the "Use as a library" section.
awk '/^## Use as a library/{s=1} s&&/^```cpp/{c=1;next} c&&/^```/{exit} c{print}' "$readme" > "$work/consumer/example.cpp"
grep -q "pm::analyze" "$work/consumer/example.cpp" || { echo "FAIL: no example in README.md"; exit 1; }
cat > "$work/consumer/to_json.cpp" <<'CPP'
#include <iostream>
#include <periodmatrix/periodmatrix.hpp>
int main(int argc, char** argv) {
  std::vector<pm::Analysis> all;
  for (const pm::Surface& s : pm::load_surfaces(argv[1])) all.push_back(pm::analyze(s));
  std::cout << pm::to_json(all, argv[1]) << "\n";
}
CPP
cmake -S "$work/consumer" -B "$work/consumer/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/consumer/build" -j2 >/dev/null
# nlohmann is private to the library: no installed header includes it.
if grep -rlE "#include *<nlohmann" "$work/prefix/include" >/dev/null; then echo "FAIL: an installed header includes nlohmann"; exit 1; fi
"$cli" generate genus --genus 2 --resolution 6 -o "$work/g2.off" 2>/dev/null
"$cli" period "$work/g2.off" --json --precision 256 > "$work/cli256.json"
"$work/consumer/build/example" "$work/g2.off" > "$work/example.out"
cat "$work/example.out"
/usr/bin/python3 - "$work/cli256.json" "$work/example.out" <<'PY'
import json, re, sys
doc = json.load(open(sys.argv[1]))
want = {}
for c in doc["components"]:
    pm = c["period_matrix"]
    for i, row in enumerate(pm["re"]):
        for k, x in enumerate(row):
            want[(c["index"], i, k)] = (x, pm["im"][i][k])
got, comp = {}, None
for line in open(sys.argv[2]):
    m = re.match(r"component (\d+): genus (\d+), (\d+) correct digits", line)
    if m:
        comp = int(m.group(1))
        assert int(m.group(3)) >= 20, line
    m = re.match(r"Omega\[(\d+)\]\[(\d+)\] = (\S+) \+ (\S+) i", line)
    if m:
        got[(comp, int(m.group(1)), int(m.group(2)))] = (m.group(3), m.group(4))
assert len(want) == 4, want
assert got == want, (got, want)
print("ok: README example gives the CLI's 256-bit Omega digit for digit")
PY
# to_json of the typed analyses is the CLI's document (timings are wall clock).
"$cli" period "$work/g2.off" --json > "$work/cli.json"
"$work/consumer/build/to_json" "$work/g2.off" > "$work/api.json"
# (the lines strictly inside every "timings" object: the CLI's also lists the file's read/validate)
strip() {
  awk 'depth > 0 { depth += gsub(/\{/, "{") - gsub(/\}/, "}"); if (depth > 0) next }
       /"timings": \{/ { depth = 1 } { print }' "$1"
}
diff <(strip "$work/cli.json") <(strip "$work/api.json") && echo "ok: pm::to_json is the CLI's --json"
