#!/usr/bin/env bash
# Writes the 1.66M-face genus-2 OFF mesh of issue 9's benchmarks (periodmatrix topology/period):
#   bench/make_big_mesh.sh [periodmatrix binary] [output]
# default output /work/big/pretzel_1.66M.off (outside the repository). genus_surface(2, R) has
# about 37.6 R^2 faces; R = 210 gives about 1.66M faces and half as many vertices. The file is written
# under a temporary name and renamed, so a concurrent reader never sees a partial file; an
# existing file is kept.
set -euo pipefail
PM=${1:-build/bin/periodmatrix}
OUT=${2:-/work/big/pretzel_1.66M.off}
RES=${PM_BIG_RESOLUTION:-210}
if [[ -s $OUT ]]; then echo "$OUT exists; kept" >&2; exit 0; fi
mkdir -p "$(dirname "$OUT")"
TMP=$(mktemp --suffix=.off "$(dirname "$OUT")/.pretzel.XXXXXX")
trap 'rm -f "$TMP"' EXIT
"$PM" generate genus --genus 2 --resolution "$RES" -o "$TMP"
mv -n "$TMP" "$OUT"  # -n: a file another process wrote meanwhile wins
head -2 "$OUT" | tail -1 >&2
