#!/usr/bin/env bash
# Work split of the pair loops and the gradient pre-pass: balanced (the library's: one contiguous
# range per thread with equal neighbour-list work) and the OpenMP schedules static, guided and
# dynamic over blocks, each a build of the C library (-DCSPH_PAIR_SCHEDULE=... for the OpenMP
# ones); the same 3D gas scenes
# (bench_schedule.c: a uniform box and a clustered one) on 1 and 2 threads. The builds take turns
# in every round, so that a burst of load on the shared machine hits all alike; the best wall
# time per build, scene and thread count is kept. Writes benchmarks/results/schedule.csv.
#   OMP_WAIT_POLICY=passive bash benchmarks/schedule/run.sh [SIDE_UNIFORM] [SIDE_CLUSTERED] [ROUNDS]
# (defaults 46 and 36: 97 336 and 81 648 particles)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
side_u=${1:-46}
side_c=${2:-36}
rounds=${3:-3}
out="$repo/benchmarks/results/schedule.csv"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
schedules="balanced static guided dynamic"
for s in $schedules; do
  define=-DCSPH_PAIR_SCHEDULE=$s
  [ "$s" = balanced ] && define=
  meson setup "$work/build-$s" "$repo" -Dpython=false --buildtype=release -Dc_args="$define" >/dev/null
  ninja -C "$work/build-$s" libcsph/libcsph.a >/dev/null
  cc -O2 -std=c99 -I"$repo/tests/c" -I"$repo/libcsph/include" -I"$work/build-$s/libcsph" \
     "$here/bench_schedule.c" "$work/build-$s/libcsph/libcsph.a" -lm -fopenmp -o "$work/bench-$s"
done
for r in $(seq "$rounds"); do
  for scene in uniform clustered; do
    side=$side_u
    [ "$scene" = clustered ] && side=$side_c
    for s in $schedules; do
      for t in 1 2; do
        wall=$("$work/bench-$s" "$scene" "$side" "$t" 5 3)
        echo "$scene $side $s $t $wall" >> "$work/times"
      done
    done
  done
done
python3 - "$work/times" "$out" <<'PY'
import csv, sys
best, sides = {}, {}
for line in open(sys.argv[1]):
    scene, side, sched, threads, wall = line.split()
    key = (scene, sched, int(threads))
    best[key] = min(best.get(key, float("inf")), float(wall))
    sides[scene] = int(side)
rows = []
for scene in ("uniform", "clustered"):
    for sched in ("balanced", "static", "guided", "dynamic"):
        w1, w2 = best[(scene, sched, 1)], best[(scene, sched, 2)]
        rows.append(dict(scene=scene, side=sides[scene], schedule=sched, wall_1=w1, wall_2=w2,
                         efficiency=round(w1 / (2 * w2), 3),
                         wall_2_over_static=round(w2 / best[(scene, "static", 2)], 3)))
        print(f"{scene:9s} {sched:8s} 1 thread {w1:.3f} s, 2 threads {w2:.3f} s, efficiency "
              f"{w1 / (2 * w2):.2f}, 2-thread time / static {rows[-1]['wall_2_over_static']:.3f}")
with open(sys.argv[2], "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
print("wrote", sys.argv[2])
PY
