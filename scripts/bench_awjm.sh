#!/usr/bin/env bash
# The skipping switches' gain and error, measured in one call: the default
# AWJM case and the paper's scene, each run with every skipping switch on
# (fem.mixed_time_integration, sph.numerics.ballistic_skip) and with every one
# off, one after the other on this machine; prints both wall times, their
# ratio, and the difference in depth, eroded volume, plastic work and energy
# residual. Not a test (about 45 minutes on 2 cores, the default case's two
# runs 20 minutes each; awjm_100MPa_viscous takes 6); docs/performance.md
# has its last tables.
#   scripts/bench_awjm.sh [--out DIR] [CASE ...]   default cases: awjm_100MPa awjm_paper_mesh
set -euo pipefail
cd "$(dirname "$0")/.."
out=out/bench_awjm
cases=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --out) [[ -n ${2:-} ]] || { echo "bench_awjm.sh: --out needs a directory" >&2; exit 2; }; out=$2; shift 2 ;;
    -h|--help) sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "bench_awjm.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) cases+=("$1"); shift ;;
  esac
done
[[ ${#cases[@]} -gt 0 ]] || cases=(awjm_100MPa awjm_paper_mesh)
mkdir -p "$out"

# The case with the switches on or off, written beside the runs: the blocks
# inserted where absent (max_ratio 8, tolerance 0) or removed.
variant() {  # variant CASE_FILE on|off > FILE
  /usr/bin/python3 - "$1" "$2" <<'EOF'
import re, sys
text, mode = open(sys.argv[1]).read(), sys.argv[2]
text = re.sub(r"\n[ \t]*mixed_time_integration \{[^}]*\}[^\n]*", "", text)
text = re.sub(r"[ \t]*ballistic_skip \{[^}]*\}", "", text)
if mode == "on":
    text, n = re.subn(r"^fem \{", "fem {\n  mixed_time_integration { max_ratio: 8 }", text, count=1, flags=re.M)
    if n == 0: sys.exit("bench_awjm.sh: %s has no fem section" % sys.argv[1])
    text, n = re.subn(r"^(  numerics \{[^\n]*?)[ \t]*\}[ \t]*$", r"\1 ballistic_skip { } }", text, count=1, flags=re.M)
    if n == 0:
        text = re.sub(r"^sph \{", "sph {\n  numerics { ballistic_skip { } }", text, count=1, flags=re.M)
sys.stdout.write(text)
EOF
}

report() {  # report DIR_ON DIR_OFF NAME
  /usr/bin/python3 - "$@" <<'EOF'
import json, sys
on, off, name = sys.argv[1:4]
def load(d):
    c = json.load(open(d + "/coupler_summary.json"))
    f = json.load(open(d + "/fem_solver_summary.json"))["results"]
    e = c["results"]["energy_balance"]
    return {"wall": c["wall_seconds"], "depth": f.get("penetration_depth", 0.0), "eroded": f["eroded_volume"],
            "plastic": f["plastic_work"], "residual": e["relative_error"]}
a, b = load(on), load(off)
def rel(k):
    return "n/a" if b[k] == 0 else "%+.2f %%" % (100 * (a[k] - b[k]) / abs(b[k]))
print("%s: switches on %.1f s, off %.1f s, ratio %.2f; on - off: depth %s (%.4g vs %.4g mm), eroded volume %s "
      "(%.4g vs %.4g mm^3), plastic work %s (%.4g vs %.4g mJ), energy residual %+.3f vs %+.3f %% of the energy brought"
      % (name, a["wall"], b["wall"], b["wall"] / a["wall"], rel("depth"), 1e3 * a["depth"], 1e3 * b["depth"],
         rel("eroded"), 1e9 * a["eroded"], 1e9 * b["eroded"], rel("plastic"), 1e3 * a["plastic"], 1e3 * b["plastic"],
         100 * a["residual"], 100 * b["residual"]))
EOF
}

lines=()
for c in "${cases[@]}"; do
  file=$c
  [[ -f $file ]] || file=cases/$c.textproto
  [[ -f $file ]] || { echo "bench_awjm.sh: no case $c (a file, or a name in cases/)" >&2; exit 2; }
  name=$(basename "$file" .textproto)
  for mode in on off; do
    variant "$file" $mode > "$out/$name.$mode.textproto"
    echo "bench_awjm.sh: $name, switches $mode (log: $out/$name.$mode.log)" >&2
    ./run_coupled.sh "$out/$name.$mode.textproto" --out "$out/$name.$mode" > "$out/$name.$mode.log" 2>&1 ||
      { echo "bench_awjm.sh: the run $name with switches $mode failed: see $out/$name.$mode.log" >&2; exit 1; }
  done
  lines+=("$(report "$out/$name.on" "$out/$name.off" "$name")")
done
printf '%s\n' "${lines[@]}"
