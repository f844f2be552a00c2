#!/usr/bin/env bash
# Instructions (valgrind callgrind: repeatable on a shared machine) of the whole run and of the
# pair loop (the self cost of every flux_range_* and flux_variant_* function: gcc inlines the range
# into its variant's OpenMP body in later trees) for 1D, 2D and 3D gas and elastic boxes, plain CSPH and
# TKC-MUSCL (bench_scene.c), for one or more source trees or revisions built the default way
# (`pip install .` options: release, run-time dispatch; without MPI; MESON_ARGS adds options to every build,
# e.g. MESON_ARGS=-Ddispatch=disabled compiles one instruction-set clone, three times faster).
# With two, prints the ratios to the first.
#   [MESON_ARGS=...] bash benchmarks/callgrind/run.sh [REV_OR_DIR ...]      (default: the working tree)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
# shellcheck source=build.sh
. "$here/build.sh"
work=$(mktemp -d)
cleanup() {
  for w in "$work"/tree-*; do [ -d "$w" ] && git -C "$repo" worktree remove --force "$w" >/dev/null 2>&1; done
  rm -rf "$work"
}
trap cleanup EXIT
[ $# -gt 0 ] || set -- "$repo"
scenes=("1 gas plain 400 40" "1 gas tkc-muscl 400 40" "1 elastic plain 400 40" "1 elastic tkc-muscl 400 40"
        "2 gas plain 40 10" "2 gas tkc-muscl 40 10" "2 elastic plain 40 10" "2 elastic tkc-muscl 40 10"
        "3 gas plain 12 4" "3 gas tkc-muscl 12 4" "3 elastic plain 12 4" "3 elastic tkc-muscl 12 4")
k=0
for src in "$@"; do
  k=$((k + 1))
  tree=$src
  if [ ! -d "$src" ]; then
    tree="$work/tree-$k"
    git -C "$repo" worktree add --detach "$tree" "$src" >/dev/null 2>&1
  fi
  build_bench "$tree" "$work/build-$k"
  for s in "${scenes[@]}"; do
    out="$work/cg-$k"
    # shellcheck disable=SC2086
    valgrind --tool=callgrind --callgrind-out-file="$out" "$work/build-$k/bench" $s >/dev/null 2>&1
    total=$(callgrind_annotate "$out" 2>/dev/null | awk '/PROGRAM TOTALS/{gsub(",","",$1); print $1}')
    pair=$(callgrind_annotate --threshold=100 "$out" 2>/dev/null | awk '/flux_(range|variant)_/{gsub(",","",$1); s+=$1} END{print s+0}')
    echo "$k|$src|$s|$total|$pair"
  done
done | python3 -c '
import sys
rows = [l.strip().split("|") for l in sys.stdin if l.count("|") == 4]
base = {r[2]: (float(r[3]), float(r[4])) for r in rows if r[0] == "1"}
print("| tree | scene (dim, material, scheme, side, steps) | total Ir | pair-loop Ir | total / first | pair / first |")
print("|---|---|---:|---:|---:|---:|")
for k, src, scene, total, pair in rows:
    t0, p0 = base[scene]
    print(f"| {src} | {scene} | {float(total):.4e} | {float(pair):.4e} | {float(total)/t0:.4f} | {float(pair)/p0:.4f} |")
'
