#!/usr/bin/python3
"""The stability matrix (docs/stability.md): the coupled cases over the
settings the case checker accepts, one setting at a time around each base
case, and for every run whether it is a correct run or a clear stop.

What: runs cases/jet_on_plate over the coupling window scale, the penalty
scale, the SPH CFL number, the FEM step scale, the jet speed, the artificial
viscosity and the particle spacing, and cases/awjm_coarse_100MPa over the
window scale and, for its abrasive grains, the pump pressure, the grain
diameter, the penalty scale, the SPH CFL, the grains' contact damping, the
spread reaction, the artificial viscosity and the target model, and both
over the skipping switches at their limits, each through
./run_coupled.sh; then writes one table.

Sample runs:
    scripts/stability_matrix.py                     # every row, about 20 minutes on 2 cores
    scripts/stability_matrix.py --only "SPH CFL"    # the rows of the axes whose name holds the text
    scripts/stability_matrix.py --case awjm_coarse_100MPa  # the rows of one case
    scripts/stability_matrix.py --list              # the rows, without running them

Outputs: OUT/stability.csv and OUT/stability.md (default OUT: out/stability),
one row per run: the axis and value, what the run did (completed, stopped by a
run-time guard with its reason, or refused by the case checker), the signed
energy residual and the energy created (coupler_summary.json, energy_balance,
against the energy the run brought), the fastest particle relative to the jet,
the particles found inside the target by more than their radius, the steady
normal force against rho A v^2 where the scene has one, the wall time, and the
verdict: "correct" (completed, energy residual and growth within 5 %, no
particle through, force within 5 %), "clear stop" (refused with exit 2 and a
file:line, or stopped with exit 1 and a reason), or "SILENTLY WRONG" (exit 0
with any of those checks failed). --docs also writes the table into
docs/stability.md between its two "stability-matrix" marker lines and the CSV
to docs/stability.csv; with --only or --case the rows not run keep their
documented lines (a new row goes at the end).

Exit code: 0 every row is correct or a clear stop, 1 a row is silently wrong,
2 a bad argument.
"""

import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIRST_PORT = 24400  # below the Linux ephemeral port range 32768-60999; run i binds FIRST_PORT + i
ENERGY_BOUND = 0.05  # coupling.guard.energy_growth's default: what "correct" allows
FORCE_BOUND = 0.05   # JetOnPlate.SteadyNormalForceEqualsMomentumFluxRhoAV2's tolerance
COLUMNS = ("case", "axis", "value", "outcome", "reason", "energy_residual_pct", "energy_created_pct",
           "max_speed_over_jet", "particles_behind", "force_error_pct", "windows", "wall_s", "verdict")


def jet_on_plate_text():
    with open(os.path.join(ROOT, "cases", "jet_on_plate.textproto")) as f:
        return f.read()


def replace_once(text, pattern, replacement):
    new, count = re.subn(pattern, replacement, text, count=1)
    if count != 1:
        raise SystemExit(f"stability_matrix: the base case has no match for {pattern!r}")
    return new


def jet_rows():
    """(axis, value label, case text, jet dict) of cases/jet_on_plate's rows."""
    base = jet_on_plate_text()
    jet = {"speed": 300.0, "diameter": 1e-3, "length": 10e-3, "spacing": 0.1e-3, "tip": 0.3e-3, "rho": 1000.0}
    rows = []

    def row(axis, label, edits, **jet_changes):
        text = base
        for pattern, replacement in edits:
            text = replace_once(text, pattern, replacement)
        rows.append((axis, label, text, dict(jet, **jet_changes)))

    for s in (1, 2, 4, 8, 16):
        row("window scale", str(s), [(r"window \{ scale: 2 \}", f"window {{ scale: {s} }}")])
    for s in (0.01, 0.1, 0.5, 1.0):
        row("penalty scale", str(s), [(r"penalty_scale: 0\.1", f"penalty_scale: {s}")])
    for c in (0.1, 0.2, 0.3, 0.4, 0.5, 1.0):
        row("SPH CFL", str(c), [(r"cfl: 0\.2", f"cfl: {c}")])
    for f in (0.3, 0.9, 1.0):
        row("FEM step scale", str(f), [(r"fem \{", f"fem {{\n  time_step_scale: {f}")])
    for v in (100.0, 300.0, 600.0, 1000.0):
        # The run lasts as long in jet lengths as the case's 32 us at 300 m/s.
        end = 32e-6 * 300.0 / v
        row("jet speed", f"{v:g} m/s", [(r"speed: 300", f"speed: {v:g}"), (r"end_time: 32e-6", f"end_time: {end:.6g}")],
            speed=v)
    row("jet speed x window", "1000 m/s, scale 16",
        [(r"speed: 300", "speed: 1000"), (r"end_time: 32e-6", f"end_time: {32e-6 * 0.3:.6g}"),
         (r"window \{ scale: 2 \}", "window { scale: 16 }")], speed=1000.0)
    for alpha in (0.01, 0.1, 1.0):
        numerics = f"alpha: {alpha} beta: {0.0 if alpha < 1 else 2.0}"
        if alpha < 1:
            numerics += " density_diffusion: 0.1"
        row("artificial viscosity", f"alpha {alpha}", [(r"alpha: 1\.0 beta: 2\.0", numerics)])
    # The surface support (docs/stability.md), with the water taking no tension.
    support = [(r"contact \{ penalty_scale: 0\.1 \}", "contact { penalty_scale: 0.1 surface_support: true }"),
               (r"  numerics \{", "  water { pressure_cutoff: 0 }\n  numerics {")]
    for alpha in (0.1, 1.0):
        numerics = f"alpha: {alpha} beta: {0.0 if alpha < 1 else 2.0} density_diffusion: 0.1"
        row("surface support", f"alpha {alpha}", support + [(r"alpha: 1\.0 beta: 2\.0", numerics)])
    row("surface support", "Riemann SPH", support + [(r"alpha: 1\.0 beta: 2\.0", "alpha: 1.0 beta: 2.0 scheme: RIEMANN")])
    # Around the supported jet at alpha 0.1: speed, windows, penalty, CFL, spacing.
    low = support + [(r"alpha: 1\.0 beta: 2\.0", "alpha: 0.1 beta: 0 density_diffusion: 0.1")]
    for v in (100.0, 1000.0):
        end = 32e-6 * 300.0 / v
        row("supported, jet speed", f"{v:g} m/s", low + [(r"speed: 300", f"speed: {v:g}"),
                                                        (r"end_time: 32e-6", f"end_time: {end:.6g}")], speed=v)
    row("supported, window scale", "16", low + [(r"window \{ scale: 2 \}", "window { scale: 16 }")])
    row("supported, penalty scale", "1", low + [(r"penalty_scale: 0\.1 surface", "penalty_scale: 1 surface")])
    row("supported, SPH CFL", "0.5", low + [(r"cfl: 0\.2", "cfl: 0.5")])
    row("supported, particle spacing", "0.2 mm", low + [(r"spacing: 0\.1e-3", "spacing: 0.2e-3")], spacing=0.2e-3)
    for dp in (0.2e-3, 0.1e-3, 0.0667e-3):
        row("particle spacing", f"{dp * 1e3:g} mm", [(r"spacing: 0\.1e-3", f"spacing: {dp:g}")], spacing=dp)
    # The skipping switches at the ends of what the checker accepts.
    row("skipping switches", "mixed time integration 64", [(r"fem \{", "fem {\n  mixed_time_integration { max_ratio: 64 }")])
    row("skipping switches", "ballistic skip 1 m/s",
        [(r"alpha: 1\.0 beta: 2\.0", "alpha: 1.0 beta: 2.0 ballistic_skip { velocity_tolerance: 1 }")])
    return rows


def awjm_rows():
    with open(os.path.join(ROOT, "cases", "awjm_coarse_100MPa.textproto")) as f:
        base = f.read()
    rows = []
    for s in (1, 4, 16):
        text = re.sub(r"(window \{[^}]*scale: )[0-9.]+", rf"\g<1>{s}", base, count=1)
        if text == base and s != 1:
            text = replace_once(base, r"coupling \{", f"coupling {{\n  window {{ scale: {s} }}")
        rows.append(("window scale", str(s), text, None))
    # The abrasive grains (the case carries them) at the ends of what the
    # checker accepts, and the contact and target options around them.
    def grains(axis, label, edits):
        text = base
        for pattern, replacement in edits:
            text = replace_once(text, pattern, replacement)
        rows.append(("grains, " + axis, label, text, None))
    grains("pump pressure", "690 MPa", [(r"pump_pressure: 100e6", "pump_pressure: 690e6")])
    for d in ("0.05e-3", "0.39e-3"):  # at 0.01 mm the 6 mm column holds 213 562 grains
        grains("grain diameter", f"{float(d) * 1e3:g} mm", [(r"grain_diameter: 0\.18e-3", f"grain_diameter: {d}")])
    grains("penalty scale", "1", [(r"penalty_scale: 0\.1", "penalty_scale: 1")])
    grains("SPH CFL", "0.5", [(r"cfl: 0\.2", "cfl: 0.5")])
    grains("solid damping ratio", "1", [(r"penalty_scale: 0\.1", "penalty_scale: 0.1 solid_damping_ratio: 1")])
    grains("spread reaction", "off", [(r"penalty_scale: 0\.1", "penalty_scale: 0.1 spread_reaction: false")])
    grains("stiffness mass", "the face nodes'", [
        (r" stiffness_mass: PARTICLE_MASS solid_stiffness_mass: PARTICLE_MASS", "")])
    # The case's low-dissipation jet against the viscous one it replaced, and
    # without the surface support that its alpha needs (refused).
    grains("artificial viscosity", "alpha 1, beta 2", [
        (r"alpha: 0\.05 beta: 0 density_diffusion: 0\.1 shifting: 2", "alpha: 1.0 beta: 2.0")])
    grains("surface support", "off", [(r"surface_support: true", "surface_support: false")])
    grains("target model", "Johnson-Cook", [(r"  plastic \{ \}", "  johnson_cook { }")])
    # The skipping switches at the ends of what the checker accepts.
    rows.append(("skipping switches", "mixed time integration 64",
                 replace_once(base, r"fem \{", "fem {\n  mixed_time_integration { max_ratio: 64 }"), None))
    rows.append(("skipping switches", "ballistic skip 1 m/s",
                 replace_once(base, r"shifting: 2 \}", "shifting: 2 ballistic_skip { velocity_tolerance: 1 } }"), None))
    return rows


def steady_force_error(history, jet):
    """Time-averaged normal force over the steady phase (as the JetOnPlate test
    takes it) against rho A v^2, or None when the run did not reach it."""
    v, d = jet["speed"], jet["diameter"]
    t_hit = (jet["tip"] - jet["spacing"] / 2) / v
    t0, t1 = t_hit + 4 * d / v, t_hit + jet["length"] / v - 2 * d / v
    num = span = 0.0
    for t, w, f in zip(history["time"], history["window"], history["force_z"]):
        a, b = max(t, t0), min(t + w, t1)
        if b > a:
            num += -f * (b - a)
            span += b - a
    if span < 0.9 * (t1 - t0):
        return None
    expected = jet["rho"] * math.pi * d * d / 4 * v * v
    return num / span / expected - 1


def read_history(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in (rows[0].keys() if rows else [])}


def run_one(case_name, axis, label, text, jet, work, bin_env, port):
    name = re.sub(r"[^A-Za-z0-9]+", "_", f"{case_name}_{axis}_{label}").strip("_")
    run_dir = os.path.join(work, name)
    os.makedirs(run_dir, exist_ok=True)
    case_path = os.path.join(run_dir, "case.textproto")
    with open(case_path, "w") as f:
        f.write(text)
    out = os.path.join(run_dir, "out")
    start = time.time()
    p = subprocess.run([os.path.join(ROOT, "run_coupled.sh"), case_path, "--out", out,
                        "--bind", f"tcp://127.0.0.1:{port}"], capture_output=True, text=True, env=bin_env)
    wall = time.time() - start
    console = p.stdout + p.stderr
    with open(os.path.join(run_dir, "run_coupled.out"), "w") as f:
        f.write(console)
    row = dict.fromkeys(COLUMNS, "")
    row.update(case=case_name, axis=axis, value=label, wall_s=f"{wall:.1f}")
    summary_path = os.path.join(out, "coupler_summary.json")
    summary = {}
    if os.path.exists(summary_path):
        with open(summary_path) as f:
            summary = json.load(f)
    if p.returncode == 2:
        where = re.search(r"case\.textproto:\d+", console)
        row.update(outcome="refused", reason=first_error(console))
        row["verdict"] = "clear stop" if where else "SILENTLY WRONG (refused without file:line)"
        return row
    results = summary.get("results", {})
    balance = results.get("energy_balance", {})
    if balance:
        row["energy_residual_pct"] = f"{100 * balance['relative_error']:+.2f}"
        row["energy_created_pct"] = f"{100 * balance['relative_growth']:+.2f}"
    row["particles_behind"] = str(results.get("particles_behind", ""))
    row["windows"] = str(summary.get("windows", ""))
    history_path = os.path.join(out, "coupler_history.csv")
    history = read_history(history_path) if os.path.exists(history_path) else {}
    jet_speed = jet["speed"] if jet else 0.0
    if history.get("max_particle_speed") and jet_speed > 0:
        row["max_speed_over_jet"] = f"{max(history['max_particle_speed']) / jet_speed:.2f}"
    force_error = steady_force_error(history, jet) if jet and history.get("time") else None
    if force_error is not None:
        row["force_error_pct"] = f"{100 * force_error:+.2f}"
    if p.returncode != 0:
        reason = summary.get("reason") or first_error(console)
        row.update(outcome=f"stopped (exit {p.returncode})", reason=reason)
        row["verdict"] = "clear stop" if reason else "SILENTLY WRONG (stopped without a reason)"
        return row
    row["outcome"] = "completed"
    problems = []
    if not balance:
        problems.append("no energy balance")
    else:
        if abs(balance["relative_error"]) > ENERGY_BOUND:
            problems.append("energy residual")
        if balance["relative_growth"] > ENERGY_BOUND:
            problems.append("energy created")
    if results.get("particles_behind", 0):
        problems.append("particles through")
    if jet is not None and (force_error is None or abs(force_error) > FORCE_BOUND):
        problems.append("force")
    row["verdict"] = "correct" if not problems else "SILENTLY WRONG (" + ", ".join(problems) + ")"
    return row


def first_error(console):
    for line in console.splitlines():
        if "error" in line or "refused" in line:
            # The case file by its name alone: where the run was is no result.
            return re.sub(r"\S*/(case\.textproto)", r"\1", line.strip())[:300]
    return ""


def markdown(rows):
    head = ("case", "axis", "value", "outcome", "energy residual %", "energy created %", "max speed / jet",
            "particles through", "force error %", "windows", "wall s", "verdict")
    keys = ("case", "axis", "value", "outcome", "energy_residual_pct", "energy_created_pct", "max_speed_over_jet",
            "particles_behind", "force_error_pct", "windows", "wall_s", "verdict")
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        lines.append("| " + " | ".join(r[k] for k in keys) + " |")
    stops = [r for r in rows if r["outcome"] != "completed"]
    if stops:
        lines += ["", "Why each stopped run stopped:", ""]
        for r in stops:
            lines.append(f"- {r['case']}, {r['axis']} {r['value']}: {r['reason']}")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default=os.path.join(ROOT, "out", "stability"))
    parser.add_argument("--only", default="", help="run only the rows of the axes whose name contains this text")
    parser.add_argument("--case", default="", help="run only the rows of this case (jet_on_plate, awjm_coarse_100MPa)")
    parser.add_argument("--list", action="store_true", help="list the rows and exit")
    parser.add_argument("--docs", action="store_true", help="write the table into docs/stability.md and .csv")
    args = parser.parse_args()
    rows = [("jet_on_plate",) + r for r in jet_rows()] + [("awjm_coarse_100MPa",) + r for r in awjm_rows()]
    if args.only or args.case:
        rows = [r for r in rows if args.only in r[1] and (not args.case or r[0] == args.case)]
        if not rows:
            print(f"stability_matrix: no rows on axis {args.only!r} of case {args.case!r}", file=sys.stderr)
            return 2
    if args.list:
        for case_name, axis, label, _, _ in rows:
            print(f"{case_name:20s} {axis:22s} {label}")
        return 0
    env = dict(os.environ)
    if "AWJ_BIN_DIR" not in env:
        subprocess.run([os.path.join(ROOT, "scripts", "setup.sh")], check=True)
        env["AWJ_BIN_DIR"] = os.path.join(ROOT, "build", "bin")
    os.makedirs(args.out, exist_ok=True)
    results, done = [], {}  # done: the row of each case text already run (the base recurs on every axis)
    for case_name, axis, label, text, jet in rows:
        if text in done:
            r = dict(done[text], axis=axis, value=label)
        else:
            r = run_one(case_name, axis, label, text, jet, os.path.join(args.out, "runs"), env,
                        FIRST_PORT + len(done))
            done[text] = r
        results.append(r)
        print(f"{case_name:20s} {axis:22s} {label:20s} {r['outcome']:18s} {r['verdict']}  ({r['wall_s']} s)",
              flush=True)
    with open(os.path.join(args.out, "stability.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
        w.writeheader()
        w.writerows(results)
    with open(os.path.join(args.out, "stability.md"), "w") as f:
        f.write(markdown(results))
    if args.docs:
        # With --only or --case, the rows not run keep their line of
        # docs/stability.csv, in the matrix's order.
        documented = results
        if args.only or args.case:
            key = lambda r: (r["case"], r["axis"], r["value"])
            fresh = {key(r): r for r in results}
            with open(os.path.join(ROOT, "docs", "stability.csv")) as f:
                documented = [fresh.pop(key(r), r) for r in csv.DictReader(f)] + list(fresh.values())
        table = markdown(documented)
        doc = os.path.join(ROOT, "docs", "stability.md")
        with open(doc) as f:
            text = f.read()
        begin, end = "<!-- stability-matrix: begin -->", "<!-- stability-matrix: end -->"
        if begin not in text or end not in text:
            print(f"stability_matrix: {doc} lacks the marker lines {begin} and {end}", file=sys.stderr)
            return 2
        text = text[:text.index(begin) + len(begin)] + "\n" + table + text[text.index(end):]
        with open(doc, "w") as f:
            f.write(text)
        with open(os.path.join(ROOT, "docs", "stability.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
            w.writeheader()
            w.writerows(documented)
    wrong = [r for r in results if r["verdict"].startswith("SILENTLY")]
    print(f"stability_matrix: {len(results)} runs, {len(wrong)} silently wrong; table in {args.out}/stability.md")
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main())
