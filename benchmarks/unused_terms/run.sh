#!/usr/bin/env bash
# Cost of terms a gas scene does not use: instructions (valgrind callgrind, repeatable on a
# shared machine) of the same gas workload built against this tree and against a revision from
# before strength existed (BASE, default 62e7e7e). Reports total instructions and those of the
# pair-loop functions, and their ratio. Both trees are built the same way: a tree that has the
# run-time dispatch option is built with -Ddispatch=disabled (and one with MPI without it), so that both run the baseline
# x86-64 code (the base, from before the dispatch, has only that; a later base with dispatch
# would otherwise run its AVX2 clones against the current tree's baseline ones).
#   bash benchmarks/unused_terms/run.sh [BASE]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
base=${1:-62e7e7e}
work=$(mktemp -d)
trap 'git -C "$repo" worktree remove --force "$work/base" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT
git -C "$repo" worktree add --detach "$work/base" "$base" >/dev/null 2>&1
count() { # $1 = source tree, $2 = label, then extra meson options
  local tree=$1 label=$2
  shift 2
  meson setup "$work/build-$label" "$tree" -Dpython=false --buildtype=release "$@" >/dev/null
  ninja -C "$work/build-$label" libcsph/libcsph.a >/dev/null
  cc -O2 -std=c99 -I"$repo/tests/c" -I"$tree/libcsph/include" -I"$work/build-$label/libcsph" \
     "$here/bench_gas_step.c" "$work/build-$label/libcsph/libcsph.a" -lm -fopenmp -o "$work/bench-$label"
  valgrind --tool=callgrind --callgrind-out-file="$work/cg-$label" "$work/bench-$label" 2>/dev/null
  local total pair
  total=$(callgrind_annotate "$work/cg-$label" 2>/dev/null | awk '/PROGRAM TOTALS/{gsub(",","",$1); print $1}')
  pair=$(callgrind_annotate --threshold=100 "$work/cg-$label" 2>/dev/null |
         awk '/flux_(range|variant|loop)_/{gsub(",","",$1); s+=$1} END{print s+0}')
  echo "$label total_Ir=$total pair_loop_Ir=$pair"
}
same_build() { # options that make every tree's build alike: no run-time dispatch, no MPI (the
  # benchmark links libcsph.a alone), for a tree that has the option
  if grep -q "option('dispatch'" "$1/meson.options" 2>/dev/null; then echo -Ddispatch=disabled; fi
  if grep -q "option('mpi'" "$1/meson.options" 2>/dev/null; then echo -Dmpi=disabled; fi
}
# shellcheck disable=SC2046
a=$(count "$work/base" base $(same_build "$work/base") | tail -1)
# shellcheck disable=SC2046
b=$(count "$repo" current $(same_build "$repo") | tail -1)
echo "$a"; echo "$b"
python3 - "$a" "$b" <<'PY'
import sys
def parse(s): return {k: float(v) for k, v in (w.split("=") for w in s.split()[1:])}
a, b = parse(sys.argv[1]), parse(sys.argv[2])
for k in a:
    print(f"{k}: current/base = {b[k] / a[k]:.4f}")
PY
