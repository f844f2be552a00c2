#!/usr/bin/env bash
# What TKC and MUSCL cost over plain CSPH, per loop: instructions (valgrind callgrind, repeatable
# on a shared machine) of the periodic random-state box of bench_scene.c (RK2, one thread) with
# plain CSPH, TKC alone, MUSCL alone and TKC-MUSCL, for 2D and 3D gas and elastic boxes, split
# into the pair loop (flux_*), the gradient pre-pass (gradient_*), the neighbour search (the
# rebuilds: their number depends on the flow, so it is reported apart) and the rest, each per
# particle and right-hand side (two per RK2 step). The working tree, built the default way
# (build.sh; MESON_ARGS adds options).
#   [MESON_ARGS=...] bash benchmarks/callgrind/terms.sh [SIDE_2D SIDE_3D STEPS]   (default 48 16 4)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=build.sh
. "$here/build.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
side2=${1:-48} side3=${2:-16} steps=${3:-4}
build_bench "$here/../.." "$work/build"
for dim in 2 3; do
  side=$side2; [ "$dim" = 3 ] && side=$side3
  for material in gas elastic; do
    for scheme in plain tkc muscl tkc-muscl; do
      out="$work/cg"
      valgrind --tool=callgrind --callgrind-out-file="$out" "$work/build/bench" "$dim" "$material" "$scheme" "$side" "$steps" \
        >"$work/stdout" 2>/dev/null
      echo "@ $dim $material $scheme $side $steps $(awk '{print $4}' "$work/stdout")"
      callgrind_annotate --threshold=100 "$out" 2>/dev/null
    done
  done
done | python3 "$here/terms_table.py"
