"""Checks that gcc vectorises the lane loop of every compiled pair-loop variant of the x86-64-v3
clone (docs/performance.md, "Vectorised lane loops"): a branch or a short-circuit load in the pair
body leaves the loop scalar without any other sign (the results stay the same, only slower).

Recompiles the build's own command for flux_2d.c and flux_rz.c of the v3 clone (from the build
folder's compile_commands.json) with -fopt-info-vec-optimized, counts the "loop vectorized" notes
at the lane loop of flux_loop.inc (one per variant) and compares them with the variant lists of
csph_variants.h. The viscous variants (term VISC) are not expected to vectorise yet (their wall
branch), nor the r-z ones against a frictionless prescribed body (term FREESLIP: the slip
velocities chosen by which side of the pair is prescribed); every other one must. Exits 77 (skipped) without a dispatch build or with another compiler.

    python3 check_vectorised.py BUILD_ROOT SOURCE_ROOT
"""
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile

SKIP = 77


def lane_loop_line(source_root):
    """The line of the lane loop: the first `for (int l = ...` after the loop over list blocks."""
    path = os.path.join(source_root, "libcsph", "src", "flux_loop.inc")
    lines = open(path).read().splitlines()
    block = next(i for i, s in enumerate(lines) if re.search(r"for \(int64_t j0 = ", s))
    lane = next(i for i in range(block + 1, len(lines)) if re.search(r"for \(int l = ", lines[i]))
    return lane + 1  # 1-based


def term_bit(source_root, name):
    terms = open(os.path.join(source_root, "libcsph", "src", "terms.def")).read()
    return 1 << int(re.search(r"CSPH_TERM\(%s,\s*(\d+)" % name, terms).group(1))


def variants(build_root, name):
    text = open(os.path.join(build_root, "libcsph", "csph_variants.h")).read()
    line = re.search(r"#define %s\(X\)(.*)" % name, text).group(1)
    return [int(m) for m in re.findall(r"X\((\d+)\)", line)]


def vectorised_notes(entry, line):
    """How many lane loops the compile of one source file vectorises."""
    with tempfile.TemporaryDirectory() as tmp:
        args = shlex.split(entry["command"])
        out = args.index("-o")
        args[out + 1] = os.path.join(tmp, "x.o")
        args = [a for i, a in enumerate(args) if a not in ("-MD", "-MQ", "-MF") and args[i - 1] not in ("-MQ", "-MF")]
        notes = os.path.join(tmp, "vec.txt")
        subprocess.run(args + ["-fopt-info-vec-optimized=" + notes], cwd=entry["directory"], check=True)
        text = open(notes).read()
    return len(re.findall(r"flux_loop\.inc:%d:\d+: optimized: loop vectorized" % line, text))


def main():
    build_root, source_root = sys.argv[1:3]
    commands = json.load(open(os.path.join(build_root, "compile_commands.json")))
    entries = {os.path.basename(e["file"]): e for e in commands
               if "libcsph_flux_v3" in e.get("output", e["command"]) and e["file"].endswith((".c",))}
    if "flux_2d.c" not in entries:
        print("no x86-64-v3 clone in this build (dispatch off, -Dnative=true or not x86-64): skipped")
        return SKIP
    version = subprocess.run(shlex.split(entries["flux_2d.c"]["command"])[:1] + ["--version"],
                             capture_output=True, text=True).stdout
    if "Free Software Foundation" not in version or "clang" in version:
        print("not gcc: its vectoriser's notes are what this test reads; skipped")
        return SKIP
    line = lane_loop_line(source_root)
    exempt = term_bit(source_root, "VISC") | term_bit(source_root, "FREESLIP")
    failed = False
    for source, listname in (("flux_2d.c", "CSPH_FLUX_VARIANTS"), ("flux_rz.c", "CSPH_FLUX_VARIANTS_RZ")):
        masks = variants(build_root, listname)
        expected = sum(1 for m in masks if not m & exempt)
        got = vectorised_notes(entries[source], line)
        print(f"{source}: {got} lane loops vectorised of {len(masks)} variants "
              f"({expected} without viscosity or FREESLIP must be)")
        failed |= got < expected
    if failed:
        print("a pair-loop variant's lane loop is no longer vectorised: look for a branch or a && / || "
              "that guards a load in the pair body (gcc -fdump-tree-vect-details names the function)")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
