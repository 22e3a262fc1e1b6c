#!/usr/bin/env bash
# The line run_coupled.sh ends a finished run with: wall time, depth of
# penetration (mm and um), the deepest it reached and the mean under the jet,
# eroded and crater volume, plastic
# work, where the energy the run brought went (the target, the jet's heat, the
# contact), the signed energy residual against it
# (coupler/coupling/energy_balance.hpp), energy created said as such,
# particles that got through the contact, the abrasive's impacts, the
# coupler's warning, and a warning when the target's hourglass energy is above
# 10 % of its internal energy.
#   scripts/summary_line.sh OUT_DIR      reads OUT_DIR/*_summary.json, prints to stdout
set -uo pipefail
out=${1:?usage: summary_line.sh OUT_DIR}
value() { [[ -f $1 ]] && sed -n "s/.*\"$2\": \([-+0-9.eE]*\).*/\1/p" "$1" | head -n 1; }
wall=$(value "$out/coupler_summary.json" wall_seconds)
depth=$(value "$out/fem_solver_summary.json" penetration_depth)
deepest=$(value "$out/fem_solver_summary.json" penetration_depth_max)
mean=$(value "$out/fem_solver_summary.json" mean_depth)
volume=$(value "$out/fem_solver_summary.json" eroded_volume)
crater=$(value "$out/fem_solver_summary.json" crater_volume)
plastic=$(value "$out/fem_solver_summary.json" plastic_work)
target=$(value "$out/coupler_summary.json" target_energy_gained)
heat=$(value "$out/coupler_summary.json" jet_internal_energy_gained)
error=$(value "$out/coupler_summary.json" relative_error)
growth=$(value "$out/coupler_summary.json" relative_growth)
scale=$(value "$out/coupler_summary.json" energy_scale)
contact=$(value "$out/coupler_summary.json" contact_energy)
behind=$(value "$out/coupler_summary.json" particles_behind)
line="run_coupled.sh: done in $(awk -v w="${wall:-0}" 'BEGIN { printf "%.1f", w }') s"
[[ -n $depth ]] && line+=$(awk -v d="$depth" 'BEGIN { printf ", depth of penetration %.4g mm (%.4g um)", 1e3 * d, 1e6 * d }')
[[ -n $deepest ]] && line+=$(awk -v d="$deepest" 'BEGIN { printf ", deepest %.4g mm", 1e3 * d }')
[[ -n $mean ]] && line+=$(awk -v d="$mean" 'BEGIN { printf ", mean depth under the jet %.4g mm", 1e3 * d }')
[[ -n $volume ]] && line+=$(awk -v v="$volume" 'BEGIN { printf ", eroded volume %.4g mm^3", 1e9 * v }')
[[ -n $crater ]] && line+=$(awk -v v="$crater" 'BEGIN { printf ", crater volume %.4g mm^3", 1e9 * v }')
[[ -n $plastic ]] && line+=$(awk -v w="$plastic" 'BEGIN { printf ", plastic work %.4g mJ", 1e3 * w }')
# Where the energy went, in shares of what the run brought.
if [[ -n $scale && -n $target && -n $heat ]]; then
  line+=$(awk -v s="$scale" -v t="$target" -v h="$heat" -v c="${contact:-0}" 'BEGIN {
    if (s > 0) printf ", of the energy brought %.1f %% went into the target, %.1f %% into the jet'"'"'s heat, %.1f %% into the contact", 100 * t / s, 100 * h / s, 100 * c / s }')
fi
if [[ -n $error ]]; then
  line+=$(awk -v e="$error" -v s="${scale:-0}" 'BEGIN { printf ", energy balance residual %+.2f %% of the %.4g J brought", 100 * e, s }')
  line+=$(awk -v c="${contact:-0}" -v s="${scale:-0}" 'BEGIN { if (c < 0) printf ", the contact CREATED %.4g J (%.2f %%)", -c, (s > 0 ? -100 * c / s : 0) }')
  # Above 0.1 %: below, the sum of the two participants' round-off and time-integration error.
  line+=$(awk -v g="${growth:-0}" 'BEGIN { if (g > 1e-3) printf ", ENERGY CREATED %+.2f %%", 100 * g }')
fi
[[ -n $behind && $behind != 0 ]] && line+=", $behind particle-windows behind the surface"
# The abrasive's first contacts (sph_solver_summary.json, abrasive_impacts).
impacts=$(value "$out/sph_solver_summary.json" count)
normal=$(value "$out/sph_solver_summary.json" mean_normal_speed)
ratio=$(value "$out/sph_solver_summary.json" mean_normal_speed_over_mixture_velocity)
if [[ -n $impacts ]]; then
  line+=$(awk -v n="$impacts" -v u="${normal:-0}" -v r="${ratio:-}" 'BEGIN {
    printf ", %d abrasive impacts", n
    if (n > 0) { printf " at a mean normal speed of %.4g m/s", u; if (r != "") printf " (%.2f of the mixture velocity)", r } }')
fi
echo "$line"
warning=$(sed -n 's/.*"warning": "\(.*\)".*/\1/p' "$out/coupler_summary.json" 2>/dev/null | head -n 1 || true)
[[ -n $warning ]] && echo "run_coupled.sh: WARNING: $warning"
# The target's hourglass energy against its internal energy, eroded elements
# included: above 10 % (the LS-DYNA guideline) the one-point bricks' hourglass
# control, not the material, has taken a share of the work that sets the answer.
fem="$out/fem_solver_summary.json"
hourglass=$(value "$fem" hourglass_energy_final) internal=$(value "$fem" internal_energy_final)
if [[ -n $hourglass && -n $internal ]]; then
  awk -v h="$hourglass" -v eh="$(value "$fem" eroded_hourglass_energy)" -v i="$internal" \
      -v ei="$(value "$fem" eroded_internal_energy)" 'BEGIN {
    hg = h + eh; ie = i + ei
    if (ie > 0 && hg > 0.1 * ie)
      printf "run_coupled.sh: WARNING: the target'"'"'s hourglass energy is %.0f %% of its internal energy (above 10 %%, the LS-DYNA guideline): the hourglass control of its one-point bricks took work that the material would have; integrate the struck elements fully (fem.full_integration, docs/cases.md)\n", 100 * hg / ie }'
fi
exit 0
