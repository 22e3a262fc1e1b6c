#!/usr/bin/python3
"""Mesh convergence of a coupled case's crater: the same case on meshes refined
by a constant ratio, and how much its depth, eroded volume and plastic work
change from one mesh to the next.

Sample runs:
    scripts/mesh_convergence.py                              # awjm_coarse_100MPa, 3 meshes, ratio 1.5
    scripts/mesh_convergence.py --case cases/awjm_100MPa.textproto --first-level -1 --levels 3
                                          # the default one mesh coarser, as it is, one finer: about 95 minutes
    scripts/mesh_convergence.py --case cases/awjm_100MPa.textproto --first-level -1 --levels 3 --check

How: mesh k (k = first .. first+levels-1, first = --first-level, default 0)
is the base case with every `cells: N` of its fem.mesh axes (`x { ... }`,
`y { ... }`, `z { ... }` lines, each with one `cells:`) replaced by
round(N ratio^k), so a graded axis keeps its size ratio and every cell
shrinks by about the ratio (k < 0 coarsens), and its title by <title>_m<k>. The
runs go one after the other through ./run_coupled.sh into OUT/runs/<title>/
(AWJ_BIN_DIR as for run_coupled.sh). From each fem_solver_summary.json: the
depth of penetration on the axis, the mean depth over the jet's footprint
(where fem.penetration has a footprint_radius), the eroded and crater volumes,
the eroded elements and the plastic work.

Printed and written to OUT/mesh_convergence.csv: each mesh's values and wall
time, and for each value the change from the mesh before, relative to the finer
value. With three meshes or more, the observed order of convergence of the last
three, p = ln(|f1 - f0| / |f2 - f1|) / ln(ratio) (Roache 1998, "Verification
and Validation in Computational Science and Engineering", ch. 5), where the
changes have one sign; "oscillating" where they do not.

--check runs nothing: it writes each mesh's case to OUT/cases/ and has
`coupler --check` (from AWJ_BIN_DIR, default build/bin) accept it, printing
each one's cells per axis.

Exit code: 0 all runs done (or, with --check, every case accepted), 1 a run
failed, 2 a bad argument or base case, or a case the checker refuses.
"""

import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
QUANTITIES = (("penetration_depth", "depth_mm", 1e3), ("mean_depth", "mean_depth_mm", 1e3),
              ("eroded_volume", "eroded_volume_mm3", 1e9),
              ("crater_volume", "crater_volume_mm3", 1e9), ("plastic_work", "plastic_work_J", 1.0))
AXIS_LINE = re.compile(r"^(\s*[xyz]\s*\{.*\bcells:\s*)(\d+)(.*)$")


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--case", default="cases/awjm_coarse_100MPa.textproto", help="base case (default %(default)s)")
    p.add_argument("--levels", type=int, default=3, help="number of meshes, >= 2 (default %(default)s)")
    p.add_argument("--first-level", type=int, default=0,
                   help="the coarsest mesh's level k, cells N ratio^k; < 0 coarsens the base case (default %(default)s)")
    p.add_argument("--check", action="store_true", help="write and check every mesh's case, run nothing")
    p.add_argument("--ratio", type=float, default=1.5, help="refinement ratio per level, > 1 (default %(default)s)")
    p.add_argument("--out", default="out/mesh_convergence", help="output folder (default %(default)s)")
    args = p.parse_args(argv)
    if args.levels < 2:
        p.exit(2, f"mesh_convergence.py: --levels {args.levels}: need at least 2 meshes\n")
    if not args.ratio > 1.0:
        p.exit(2, f"mesh_convergence.py: --ratio {args.ratio}: must be > 1\n")
    return args


def bad_base_case(why):
    """Exit code 2 for a base case the study cannot edit."""
    print(f"mesh_convergence.py: {why}", file=sys.stderr)
    raise SystemExit(2)


def axis_cells(text, path):
    """The cell counts of the base case's fem.mesh axes, in the order they stand."""
    cells = [int(m.group(2)) for m in map(AXIS_LINE.match, text.splitlines()) if m]
    if not cells:
        bad_base_case(f"{path}: no 'x|y|z {{ ... cells: N ... }}' line in a fem mesh; "
                      "the study refines a box mesh (fem.mesh)")
    return cells


def refined_cells(cells, level, ratio):
    return max(1, round(cells * ratio ** level))


def refined_case(text, level, ratio, path):
    """The base case text (with fem.mesh axes, axis_cells) with its cells and title changed for `level`."""
    lines = []
    for line in text.splitlines():
        m = AXIS_LINE.match(line)
        if m:
            line = f"{m.group(1)}{refined_cells(int(m.group(2)), level, ratio)}{m.group(3)}"
        lines.append(line)
    out = "\n".join(lines) + "\n"
    title = re.search(r'^title:\s*"([^"]*)"', out, re.M)
    if not title:
        bad_base_case(f"{path}: no 'title: \"...\"' line")
    name = f"{title.group(1)}_m{level}"
    return name, out.replace(title.group(0), f'title: "{name}"', 1)


def write_case(text, level, ratio, path, out):
    """Writes mesh `level`'s case to OUT/cases/; returns its name and path."""
    name, case = refined_case(text, level, ratio, path)
    case_path = os.path.join(out, "cases", name + ".textproto")
    with open(case_path, "w") as f:
        f.write(case)
    return name, case_path


def observed_order(values, ratio):
    f0, f1, f2 = values[-3:]
    d1, d2 = f1 - f0, f2 - f1
    if d1 == 0 or d2 == 0 or (d1 > 0) != (d2 > 0):
        return "oscillating"
    return f"{math.log(abs(d1) / abs(d2)) / math.log(ratio):.2f}"


def check_cases(text, levels, meshes, args, out):
    """Writes each mesh's case and has the coupler's checker accept it; 2 when one is refused."""
    coupler = os.path.join(os.environ.get("AWJ_BIN_DIR", os.path.join(ROOT, "build", "bin")), "coupler")
    refused = 0
    for level, mesh in zip(levels, meshes):
        name, path = write_case(text, level, args.ratio, args.case, out)
        cells = " x ".join(map(str, mesh))
        r = subprocess.run([coupler, "--check", "--case", path], capture_output=True, text=True)
        if r.returncode == 0:
            print(f"{name}: cells {cells}: accepted")
        else:
            refused += 1
            print(f"{name}: cells {cells}: refused: {(r.stdout + r.stderr).strip().splitlines()[-1]}")
    return 2 if refused else 0


def main(argv):
    args = parse_args(argv)
    base_path = os.path.join(ROOT, args.case) if not os.path.isabs(args.case) else args.case
    try:
        text = open(base_path).read()
    except OSError as e:
        print(f"mesh_convergence.py: --case {args.case}: {e.strerror}", file=sys.stderr)
        return 2
    out = os.path.abspath(args.out)
    os.makedirs(os.path.join(out, "cases"), exist_ok=True)
    levels = range(args.first_level, args.first_level + args.levels)
    meshes = [tuple(refined_cells(n, k, args.ratio) for n in axis_cells(text, args.case)) for k in levels]
    for k, (coarse, fine) in zip(levels, zip(meshes, meshes[1:])):
        if coarse == fine:
            print(f"mesh_convergence.py: --first-level {args.first_level} --ratio {args.ratio}: levels {k} and "
                  f"{k + 1} give the same cells, {' x '.join(map(str, fine))}; coarsen less or raise the ratio",
                  file=sys.stderr)
            return 2
    if args.check:
        return check_cases(text, levels, meshes, args, out)
    rows = []
    for index, level in enumerate(levels):
        name, case_path = write_case(text, level, args.ratio, args.case, out)
        run_dir = os.path.join(out, "runs", name)
        result = subprocess.run([os.path.join(ROOT, "run_coupled.sh"), case_path, "--out", run_dir,
                                 "--bind", f"tcp://127.0.0.1:{24100 + index}"],
                                capture_output=True, text=True)
        if result.returncode != 0:
            print(f"mesh_convergence.py: {name} failed (exit {result.returncode}):\n{result.stdout[-2000:]}"
                  f"{result.stderr[-2000:]}", file=sys.stderr)
            return 1
        fem = json.load(open(os.path.join(run_dir, "fem_solver_summary.json")))["results"]
        wall = json.load(open(os.path.join(run_dir, "coupler_summary.json"))).get("wall_seconds", float("nan"))
        row = {"mesh": name, "level": level, "elements_eroded": fem["eroded_elements"], "wall_s": wall}
        for key, column, scale in QUANTITIES:
            # mean_depth only where the case's fem.penetration has a footprint_radius.
            row[column] = fem[key] * scale if key in fem else float("nan")
        rows.append(row)
        print(f"{name}: " + ", ".join(f"{c} {row[c]:.5g}" for _, c, _ in QUANTITIES) + f", wall {wall:.1f} s",
              flush=True)
    for i in range(1, len(rows)):
        for _, column, _ in QUANTITIES:
            fine, coarse = rows[i][column], rows[i - 1][column]
            rows[i][column + "_change"] = (fine - coarse) / fine if fine != 0 else float("nan")
    columns = list(rows[-1].keys())
    with open(os.path.join(out, "mesh_convergence.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns, lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    for _, column, _ in QUANTITIES:
        changes = ", ".join(f"{100 * r[column + '_change']:+.1f} %" for r in rows[1:])
        order = observed_order([r[column] for r in rows], args.ratio) if len(rows) >= 3 else "n/a (two meshes)"
        print(f"{column}: change from the mesh before {changes}; observed order {order}")
    print(f"table: {os.path.join(out, 'mesh_convergence.csv')}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
