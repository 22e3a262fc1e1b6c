#!/usr/bin/env bash
# Run time against accuracy of the coupling window (docs/performance.md):
# runs cases/jet_on_plate with windows of 1, 2 and 4 times the larger stable
# step and prints, for each, the windows, wall time, coupling overhead and the
# steady normal force against rho A v^2.
#   scripts/window_study.sh [SCALE ...]     default: 1 2 4
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
export AWJ_BIN_DIR=${AWJ_BIN_DIR:-$root/build/bin}
base=$root/cases/jet_on_plate.textproto
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The jet as the case gives it (one jet; SI numbers on their own lines).
value() { sed -n "s/^[[:space:]]*$1:[[:space:]]*\([-0-9.eE+]*\).*/\1/p" "$base" | head -n 1; }
d=$(value diameter) len=$(value length) v=$(value speed) dp=$(value spacing)
tip=$(sed -n 's/^[[:space:]]*tip {.*z: *\([-0-9.eE+]*\).*/\1/p' "$base" | head -n 1)

printf '%-6s %8s %8s %10s %10s %9s\n' scale windows wall_s overhead force_N error_%
for scale in "${@:-1 2 4}"; do
  for s in $scale; do
    sed "s/window { scale: [0-9.]* }/window { scale: $s }/" "$base" >"$work/case_$s.textproto"
    "$root/run_coupled.sh" "$work/case_$s.textproto" --out "$work/out_$s" --bind tcp://127.0.0.1:5590$((RANDOM % 10)) \
      >"$work/log_$s" 2>&1 || { echo "scale $s failed, see its log:" >&2; tail -n 5 "$work/log_$s" >&2; exit 1; }
    summary=$work/out_$s/coupler_summary.json
    windows=$(sed -n 's/^  "windows": \([0-9]*\).*/\1/p' "$summary")
    wall=$(sed -n 's/.*"window_loop_seconds": \([-0-9.eE+]*\).*/\1/p' "$summary")
    overhead=$(sed -n 's/.*"coupling_overhead": \([-0-9.eE+]*\).*/\1/p' "$summary")
    # Steady phase as JetOnPlate.SteadyNormalForceEqualsMomentumFluxRhoAV2 takes it.
    awk -F, -v d="$d" -v len="$len" -v v="$v" -v dp="$dp" -v tip="$tip" -v s="$s" -v n="$windows" \
        -v wall="$wall" -v oh="$overhead" '
      NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
      { t = $col["time"]; w = $col["window"]; hit = (tip - dp / 2) / v
        a = (t > hit + 4 * d / v) ? t : hit + 4 * d / v; b = (t + w < hit + len / v - 2 * d / v) ? t + w : hit + len / v - 2 * d / v
        if (b > a) { sum += -$col["force_z"] * (b - a); span += b - a } }
      # rho0 = 1000 kg/m^3: the water of Wang et al. 2010, Table 2, as the case has it.
      END { f = sum / span; ref = 1000 * 3.14159265358979 * d * d / 4 * v * v
            printf "%-6s %8d %8.1f %9.1f%% %10.3f %+8.2f%%\n", s, n, wall, 100 * oh, f, 100 * (f / ref - 1) }' \
        "$work/out_$s/coupler_history.csv"
  done
done
