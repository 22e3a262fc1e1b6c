#!/usr/bin/python3
"""Run time against error: the coupled cases over their resolution and
skipping settings, each run's error against the finest run, and the Pareto
front of wall time against error (docs/performance.md, "Run time against
error").

Sample runs:
    scripts/run_time_vs_error.py                        # both cases, about 25 minutes on 2 cores
    scripts/run_time_vs_error.py --case jet_on_plate    # about 8 minutes
    scripts/run_time_vs_error.py --docs                 # and write the table into docs/performance.md
    scripts/run_time_vs_error.py --reuse                # run again only what changed in OUT
    scripts/run_time_vs_error.py --check                # only write every case and have the coupler check it

What runs, for each case (one setting changed at a time from the case as it
stands, then every resolution setting at its finest at once):
  default            the case file
  spread             the nozzle moved by 1 nm: the round-off spread, below
                     which a difference is not resolved
  finer spacing      the jet's particle spacing / 1.5 (jet_on_plate), and
                     0.1125 mm for the AWJM case (its grains must fit in
                     h = 1.6 spacings)
  cells x 1.5        every fem.mesh axis's cell count (the grading kept)
  window x 2, / 2    coupling.window.scale
  CFL 0.1, 0.3       sph.numerics.cfl (the cases use 0.2)
  penalty scale 1    coupling.contact.penalty_scale (the cases use 0.1)
  mixed time integration, ballistic skip    the skipping switches on
  finest             finer spacing, cells x 1.5, CFL 0.1, window / 2

The quantities (the finest run is the reference):
  awjm_coarse_100MPa  depth of penetration on the axis and mean depth under
                      the jet, eroded volume, plastic work, the impulse on
                      the target
  jet_on_plate        the steady normal force (as JetOnPlate takes it) and
                      the impulse on the plate
and for both the coupled energy residual (per cent of the jet's kinetic
energy lost), which is an error in itself and is reported, not compared.
A run's error is the largest relative difference of its quantities from the
finest run's. The round-off spread is the largest difference between the case
and the case with its nozzle 1 nm higher (relative to the finest run's
values): differences below it are not resolved. The Pareto front: the
settings that no other setting beats in both wall time and error.

Written to OUT (default out/run_time_vs_error): run_time_vs_error.csv,
run_time_vs_error.png (wall time against error, the front marked, one panel
per case), and the runs under OUT/runs/<case>/<setting>/. The table is
printed; with --docs it replaces the one between the markers in
docs/performance.md.

--check runs nothing: it writes each setting's case to OUT/cases/ and has
`coupler --check` (from AWJ_BIN_DIR, default build/bin) accept it, and
checks that every setting but the case itself changed the case's text.

Exit code: 0 all runs done (or all cases accepted), 1 a run failed, 2 a bad
argument, or a case that cannot be edited or that the checker refuses.
"""

import argparse
import csv
import json
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from mesh_convergence import refined_case  # noqa: E402  (the cell refinement of a box mesh)

CASES = ("jet_on_plate", "awjm_coarse_100MPa")
DOCS_BEGIN = "<!-- run_time_vs_error table: begin -->"
DOCS_END = "<!-- run_time_vs_error table: end -->"
RATIO = 1.5
# The finer jet spacing of each case. The AWJM case's grains must fit in the
# water's smoothing length (h = 1.6 spacings >= the 0.18 mm grain: the case
# checker), so 0.1125 mm is the finest it takes at its h / spacing.
SPACING_FACTOR = {"awjm_coarse_100MPa": 0.1125 / 0.1275, "jet_on_plate": 1 / RATIO}


class CaseError(Exception):
    pass


def sub_once(text, pattern, repl, what):
    out, n = re.subn(pattern, repl, text, count=1, flags=re.M)
    if n != 1:
        raise CaseError(f"no {what} line to change (pattern {pattern!r})")
    return out


def number_of(text, pattern, what):
    m = re.search(pattern, text, re.M)
    if not m:
        raise CaseError(f"no {what} in the case")
    return float(m.group(1))


def spacing(text, factor):
    s = number_of(text, r"^\s*spacing:\s*([-0-9.eE+]+)", "jet spacing")
    return sub_once(text, r"^(\s*spacing:\s*)[-0-9.eE+]+", rf"\g<1>{s * factor:.6g}", "jet spacing")


def cells(text, ratio):
    return refined_case(text, 1, ratio, "case")[1]


def window_scale(text, factor):
    m = re.search(r"window \{([^}]*)\}", text)
    if not m:
        raise CaseError("no coupling.window block on one line")
    body = m.group(1)
    old = re.search(r"scale:\s*([-0-9.eE+]+)", body)
    scale = float(old.group(1)) if old else 1.0
    new_body = (re.sub(r"scale:\s*[-0-9.eE+]+", f"scale: {scale * factor:g}", body) if old
                else body.rstrip() + f" scale: {scale * factor:g} ")
    return text[:m.start(1)] + new_body + text[m.end(1):]


def cfl(text, value):
    return sub_once(text, r"(numerics \{[^}\n]*\bcfl:\s*)[-0-9.eE+]+", rf"\g<1>{value:g}", "sph.numerics cfl")


def penalty(text, value):
    return sub_once(text, r"(\bpenalty_scale:\s*)[-0-9.eE+]+", rf"\g<1>{value:g}", "coupling.contact penalty_scale")


def in_numerics(text, block):
    return sub_once(text, r"(^\s*numerics \{[^\n]*?)\s*\}\s*$", rf"\g<1> {block} }}", "sph.numerics line")


def in_fem(text, block):
    return sub_once(text, r"^fem \{\s*$", f"fem {{\n  {block}", "top-level 'fem {' line")


def nudge(text):
    # The nozzle (awjm: cutting.nozzle_exit) or the jet's tip (jet_on_plate) 1 nm higher.
    return sub_once(text, r"^(\s*(?:nozzle_exit|tip) \{[^}\n]*z:\s*)([-0-9.eE+]+)",
                    lambda m: f"{m.group(1)}{float(m.group(2)) + 1e-9:.10g}", "nozzle_exit or tip")


def finest(text, case):
    return cfl(window_scale(cells(spacing(text, SPACING_FACTOR[case]), RATIO), 0.5), 0.1)


SETTINGS = (
    ("default", "the case", lambda t, c: t),
    ("spread", "nozzle +1 nm", lambda t, c: nudge(t)),
    ("spacing", "finer spacing", lambda t, c: spacing(t, SPACING_FACTOR[c])),
    ("cells", "cells x 1.5", lambda t, c: cells(t, RATIO)),
    ("window_x2", "window x 2", lambda t, c: window_scale(t, 2.0)),
    ("window_half", "window / 2", lambda t, c: window_scale(t, 0.5)),
    ("cfl_0.1", "CFL 0.1", lambda t, c: cfl(t, 0.1)),
    ("cfl_0.3", "CFL 0.3", lambda t, c: cfl(t, 0.3)),
    ("penalty_1", "penalty scale 1", lambda t, c: penalty(t, 1)),
    ("mixed", "mixed time integration 8", lambda t, c: in_fem(t, "mixed_time_integration { max_ratio: 8 }")),
    ("ballistic", "ballistic skip 1 m/s",
     lambda t, c: in_numerics(t, "ballistic_skip { velocity_tolerance: 1 }")),
    ("finest", "finest (reference)", finest),
)


def read_json(path):
    with open(path) as f:
        return json.load(f)


def steady_force(run_dir, text):
    """The jet's steady normal force on the plate, as JetOnPlate takes it:
    the window-weighted mean of -force_z from 4 D / v after the jet's front
    arrives to 2 D / v before its tail does."""
    d = number_of(text, r"^\s*diameter:\s*([-0-9.eE+]+)", "jet diameter")
    length = number_of(text, r"^\s*length:\s*([-0-9.eE+]+)", "jet length")
    v = number_of(text, r"^\s*speed:\s*([-0-9.eE+]+)", "jet speed")
    dp = number_of(text, r"^\s*spacing:\s*([-0-9.eE+]+)", "jet spacing")
    tip = number_of(text, r"^\s*tip \{[^}\n]*z:\s*([-0-9.eE+]+)", "jet tip")
    hit = (tip - dp / 2) / v
    a0, b0 = hit + 4 * d / v, hit + length / v - 2 * d / v
    total = span = 0.0
    with open(os.path.join(run_dir, "coupler_history.csv")) as f:
        for row in csv.DictReader(f):
            t, w = float(row["time"]), float(row["window"])
            a, b = max(t, a0), min(t + w, b0)
            if b > a:
                total += -float(row["force_z"]) * (b - a)
                span += b - a
    return total / span if span > 0 else float("nan")


def quantities(case, run_dir, text):
    coupler = read_json(os.path.join(run_dir, "coupler_summary.json"))
    results = coupler["results"]
    balance = results["energy_balance"]
    q = {"impulse_Ns": abs(results["impulse_on_surface"][2])}
    if case == "jet_on_plate":
        q["steady_force_N"] = steady_force(run_dir, text)
    else:
        fem = read_json(os.path.join(run_dir, "fem_solver_summary.json"))["results"]
        q["depth_mm"] = 1e3 * fem["penetration_depth"]
        q["mean_depth_mm"] = 1e3 * fem["mean_depth"]
        q["eroded_volume_mm3"] = 1e9 * fem["eroded_volume"]
        q["plastic_work_mJ"] = 1e3 * fem["plastic_work"]
    lost = balance["jet_kinetic_energy_lost"]
    q["residual_percent"] = 100 * balance["residual"] / lost if lost else float("nan")
    q["wall_s"] = coupler["wall_seconds"]
    return q


def run_case(case, text, run_dir, port, reuse):
    os.makedirs(os.path.dirname(run_dir), exist_ok=True)
    case_path = run_dir + ".textproto"
    if reuse and os.path.isfile(case_path) and open(case_path).read() == text:
        try:
            if read_json(os.path.join(run_dir, "coupler_summary.json")).get("ok"):
                return 0, "reused"
        except (OSError, ValueError):
            pass
    with open(case_path, "w") as f:
        f.write(text)
    r = subprocess.run([os.path.join(ROOT, "run_coupled.sh"), case_path, "--out", run_dir,
                        "--bind", f"tcp://127.0.0.1:{port}"], capture_output=True, text=True)
    return r.returncode, (r.stdout + r.stderr)[-2000:]


def compared(rows):
    """Adds each row's relative differences from the finest run, and its error."""
    ref = next(r for r in rows if r["setting"] == "finest")
    keys = [k for k in ref if k not in ("case", "setting", "label", "wall_s", "residual_percent")]
    for r in rows:
        diffs = [abs(r[k] - ref[k]) / abs(ref[k]) if ref[k] else float("nan") for k in keys]
        for k, d in zip(keys, diffs):
            r[k + "_error"] = d
        r["error"] = max(diffs)
    # The front among the settings (the reference and the nudged case are not settings).
    candidates = [r for r in rows if r["setting"] not in ("finest", "spread")]
    for r in rows:
        r["pareto"] = r in candidates and not any(
            o is not r and o["wall_s"] <= r["wall_s"] and o["error"] <= r["error"]
            and (o["wall_s"] < r["wall_s"] or o["error"] < r["error"]) for o in candidates)
    return keys


def spread_of(rows, keys):
    """The round-off spread: the largest difference of the nudged case from
    the case, relative to the finest run's value."""
    ref = next(r for r in rows if r["setting"] == "finest")
    case = next(r for r in rows if r["setting"] == "default")
    nudged = next((r for r in rows if r["setting"] == "spread"), None)
    return max(abs(nudged[k] - case[k]) / abs(ref[k]) for k in keys) if nudged else float("nan")


def table(case, rows, keys):
    spread = spread_of(rows, keys)
    head = "| setting | wall | " + " | ".join(keys) + " | residual | error | front |"
    lines = [f"**{case}**", "", head, "|" + "---|" * (len(keys) + 5)]
    for r in rows:
        vals = " | ".join(f"{r[k]:.4g}" for k in keys)
        err = "reference" if r["setting"] == "finest" else f"{100 * r['error']:.1f} %"
        lines.append(f"| {r['label']} | {r['wall_s']:.1f} s | {vals} | {r['residual_percent']:+.2f} % | {err} | "
                     f"{'yes' if r['pareto'] else ''} |")
    lines += ["", f"Round-off spread (the case against the nozzle 1 nm higher): {100 * spread:.1f} %."]
    return "\n".join(lines)


def plot(by_case, keys_of, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(by_case), figsize=(6 * len(by_case), 4.5), squeeze=False)
    for ax, (case, rows) in zip(axes[0], by_case.items()):
        shown = [r for r in rows if r["setting"] != "finest"]
        for r in shown:
            ax.plot(r["wall_s"], 100 * r["error"], "o", color="tab:red" if r["pareto"] else "tab:gray")
            ax.annotate(r["label"], (r["wall_s"], 100 * r["error"]), fontsize=7, xytext=(3, 3),
                        textcoords="offset points")
        front = sorted((r for r in shown if r["pareto"]), key=lambda r: r["wall_s"])
        ax.plot([r["wall_s"] for r in front], [100 * r["error"] for r in front], "-", color="tab:red",
                label="Pareto front")
        spread = spread_of(rows, keys_of[case])
        ax.axhline(100 * spread, ls=":", color="k", label="round-off spread (the case, nozzle +1 nm)")
        ax.set_xscale("log")
        ax.set_xlabel("wall time (s)")
        ax.set_ylabel("largest relative error against the finest run (%)")
        ax.set_title(case)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def write_docs(text_block):
    path = os.path.join(ROOT, "docs", "performance.md")
    doc = open(path).read()
    if DOCS_BEGIN not in doc or DOCS_END not in doc:
        raise CaseError(f"{path}: no '{DOCS_BEGIN}' ... '{DOCS_END}' markers")
    head, rest = doc.split(DOCS_BEGIN, 1)
    _, tail = rest.split(DOCS_END, 1)
    with open(path, "w") as f:
        f.write(head + DOCS_BEGIN + "\n" + text_block + "\n" + DOCS_END + tail)


def edited(case, setting, edit, base):
    return re.sub(r'^title:\s*"[^"]*"', f'title: "{case}_{setting}"', edit(base, case), count=1, flags=re.M)


def check_cases(cases, out):
    coupler = os.path.join(os.environ.get("AWJ_BIN_DIR", os.path.join(ROOT, "build", "bin")), "coupler")
    os.makedirs(os.path.join(out, "cases"), exist_ok=True)
    bad = 0
    for case in cases:
        base = open(os.path.join(ROOT, "cases", case + ".textproto")).read()
        default = edited(case, "default", lambda t, c: t, base)
        for setting, label, edit in SETTINGS:
            try:
                text = edited(case, setting, edit, base)
            except CaseError as e:
                print(f"{case} {label}: cannot be made: {e}")
                bad += 1
                continue
            path = os.path.join(out, "cases", f"{case}_{setting}.textproto")
            with open(path, "w") as f:
                f.write(text)
            same = setting != "default" and text.replace(f"{case}_{setting}", f"{case}_default") == default
            r = subprocess.run([coupler, "--check", "--case", path], capture_output=True, text=True)
            if r.returncode != 0 or same:
                why = "changes nothing" if same else (r.stdout + r.stderr).strip().splitlines()[-1]
                print(f"{case} {label}: refused: {why}")
                bad += 1
            else:
                print(f"{case} {label}: accepted")
    return 2 if bad else 0


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--case", choices=CASES, action="append", help="only this case (repeatable; default both)")
    p.add_argument("--out", default="out/run_time_vs_error", help="output folder (default %(default)s)")
    p.add_argument("--docs", action="store_true", help="write the table into docs/performance.md")
    p.add_argument("--check", action="store_true", help="write and check every case, run nothing")
    p.add_argument("--reuse", action="store_true",
                   help="keep a run of OUT whose case is unchanged and that ended well, instead of running it again")
    args = p.parse_args(argv)
    out = os.path.abspath(args.out)
    if args.check:
        return check_cases(args.case or CASES, out)
    by_case, keys_of, blocks, all_rows = {}, {}, [], []
    for c, case in enumerate(args.case or CASES):
        base = open(os.path.join(ROOT, "cases", case + ".textproto")).read()
        rows = []
        for s, (setting, label, edit) in enumerate(SETTINGS):
            try:
                text = edited(case, setting, edit, base)
            except CaseError as e:
                print(f"run_time_vs_error.py: cases/{case}.textproto, setting {setting}: {e}", file=sys.stderr)
                return 2
            run_dir = os.path.join(out, "runs", case, setting)
            rc, tail = run_case(case, text, run_dir, 24200 + 20 * c + s, args.reuse)
            if rc == 2 and setting in ("mixed", "ballistic"):
                print(f"{case} {label}: refused by the case checker, left out:\n{tail}", flush=True)
                continue
            if rc != 0:
                print(f"run_time_vs_error.py: {case} {label} failed (exit {rc}):\n{tail}", file=sys.stderr)
                return 1
            row = {"case": case, "setting": setting, "label": label, **quantities(case, run_dir, text)}
            rows.append(row)
            print(f"{case} {label}: " + ", ".join(f"{k} {v:.5g}" for k, v in row.items()
                                                  if isinstance(v, float)), flush=True)
        keys = compared(rows)
        by_case[case], keys_of[case] = rows, keys
        blocks.append(table(case, rows, keys))
        all_rows += rows
    columns = []
    for r in all_rows:
        columns += [k for k in r if k not in columns]
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "run_time_vs_error.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns, lineterminator="\n")
        w.writeheader()
        w.writerows(all_rows)
    block = "\n\n".join(blocks)
    print(block)
    plot(by_case, keys_of, os.path.join(out, "run_time_vs_error.png"))
    print(f"table: {os.path.join(out, 'run_time_vs_error.csv')}\nplot:  {os.path.join(out, 'run_time_vs_error.png')}")
    if args.docs:
        try:
            write_docs(block)
        except CaseError as e:
            print(f"run_time_vs_error.py: {e}", file=sys.stderr)
            return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
