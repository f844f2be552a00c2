"""Reads terms.sh's stream (a line `@ dim material scheme side steps rebuilds` before each scene's
callgrind_annotate listing) and prints the per-loop instructions per particle and right-hand side,
and each scheme's pair loop + pre-pass over plain's."""
import re
import sys

GROUPS = (("pair loop", re.compile(r"flux_(range|variant)_")),
          ("pre-pass", re.compile(r"gradient_(range|variant)_")),
          ("neighbours", re.compile(r"scan_cells|csph_grid_|make_search_grid|csph_neighbors_|csph_fields_permute")))
LINE = re.compile(r"^\s*([\d,]+)\s+\([\s\d.]+%\)\s+(.*)$")


def scenes(stream):
    scene, sums = None, None
    for line in stream:
        if line.startswith("@ "):
            if scene:
                yield scene, sums
            dim, material, scheme, side, steps, rebuilds = line.split()[1:]
            scene = dict(dim=int(dim), material=material, scheme=scheme, n=int(side) ** int(dim),
                         steps=int(steps), rebuilds=int(rebuilds))
            sums = dict.fromkeys([g for g, _ in GROUPS] + ["rest", "total"], 0.0)
            continue
        m = LINE.match(line)
        if not m or scene is None:
            continue
        ir, name = float(m.group(1).replace(",", "")), m.group(2)
        if "PROGRAM TOTALS" in name:
            sums["total"] = ir
            continue
        group = next((g for g, pattern in GROUPS if pattern.search(name)), "rest")
        sums[group] += ir
    if scene:
        yield scene, sums


def main():
    rows = list(scenes(sys.stdin))
    for _, sums in rows:  # functions below the listing's threshold: the rest of the total
        sums["rest"] = sums["total"] - sum(sums[g] for g, _ in GROUPS)
    print("| scene | scheme | pair loop | pre-pass | neighbours (rebuilds) | rest | pair + pre-pass / plain's |")
    print("|---|---|---:|---:|---:|---:|---:|")
    plain = {}
    for s, sums in rows:
        per = {k: v / (s["n"] * 2 * s["steps"]) for k, v in sums.items()}  # per particle and rhs
        key = (s["dim"], s["material"])
        work = per["pair loop"] + per["pre-pass"]
        plain.setdefault(key, work)
        print(f"| {s['dim']}D {s['material']} | {s['scheme']} | {per['pair loop']:.0f} | {per['pre-pass']:.0f} | "
              f"{per['neighbours']:.0f} ({s['rebuilds']}) | {per['rest']:.0f} | {work / plain[key]:.2f} |")
    print(f"\n(instructions per particle and right-hand side; {rows[0][0]['steps']} RK2 steps)")


if __name__ == "__main__":
    main()
