#!/usr/bin/env bash
# Runs a case: the coupler and the solvers it needs, on this machine.
#   ./run_coupled.sh [CASE] [--out DIR] [--bind ENDPOINT] [--only LIST] [--restart DIR]
# CASE is a file (cases/awjm_100MPa.textproto) or a name in cases/ (awjm_100MPa);
# default awjm_100MPa.
#   --out DIR          output folder; default out/<case name>
#   --bind ENDPOINT    overrides the case's coupling.endpoint, e.g. tcp://0.0.0.0:5555, so
#                      that a solver started by hand elsewhere
#                      (sph_solver --connect tcp://HOST:5555) can join
#   --only LIST        starts only these here (e.g. coupler,fem_solver) and waits for the others
#   --restart DIR      continues the run of CASE whose output is in DIR from its last checkpoint
#                      (a case with coupling.checkpoint; docs/protocol.md, "Checkpoint and restart")
#                      and goes on writing there; the logs are appended to
#   -h, --help         this help
# Threads: SPH_THREADS, FEM_THREADS, COUPLER_THREADS override the defaults.
# One run per output folder: a second run into a busy one exits 2.
# Exit code: 0 done, 2 case or command line refused or folder busy, 1 any other failure or an interrupt.
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

case_arg="awjm_100MPa" out="" endpoint="" only="" restart=""
# An option's value, or exit 2 saying what it needs.
need() { [[ -n ${2:-} ]] || { echo "run_coupled.sh: $1 needs $3 (see --help)" >&2; exit 2; }; }
while (($#)); do
  case "$1" in
    --out) need "$1" "${2:-}" "a directory"; out=$2; shift 2 ;;
    --bind) need "$1" "${2:-}" "an endpoint"; endpoint=$2; shift 2 ;;
    --only) need "$1" "${2:-}" "a list of programs"; only=$2; shift 2 ;;
    --restart) need "$1" "${2:-}" "the output folder of the run to continue"; restart=$2; shift 2 ;;
    -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;;
    -*) echo "run_coupled.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) case_arg=$1; shift ;;
  esac
done

case_file=$case_arg
for c in "$case_arg" "$case_arg.textproto" "$root/cases/$case_arg" "$root/cases/$case_arg.textproto"; do
  if [[ -f $c ]]; then case_file=$c; break; fi
done
if [[ ! -f $case_file ]]; then
  echo "run_coupled.sh: no case '$case_arg': give a file, or a name from cases/ ($(cd "$root/cases" && ls *.textproto | sed 's/.textproto//' | tr '\n' ' '))" >&2
  exit 2
fi
name=$(basename "$case_file" .textproto)
if [[ -n $restart ]]; then
  if [[ -n $out && $out != "$restart" ]]; then
    echo "run_coupled.sh: --restart $restart goes on writing into $restart; leave out --out $out" >&2; exit 2
  fi
  if [[ ! -f $restart/checkpoint/coupler.h5 ]]; then
    echo "run_coupled.sh: --restart $restart: no checkpoint there ($restart/checkpoint/coupler.h5); a run writes one when its case has coupling.checkpoint" >&2
    exit 2
  fi
  out=$restart
fi
out=${out:-out/$name}
mkdir -p "$out"
# One run per output folder, before anything is written there: the lock is
# held as long as this script or a program it started (they inherit the
# descriptor) is alive, and the file names who holds it.
lock=$out/.run_coupled.lock
exec {lock_fd}>>"$lock"
if ! flock -n "$lock_fd"; then
  echo "run_coupled.sh: $out is in use by another run ($(cat "$lock" 2>/dev/null || echo "holder unknown")): give another --out, or wait for that run to end" >&2
  exit 2
fi
echo "run_coupled.sh pid $$ on $(hostname 2>/dev/null || echo this host), case $case_file" >"$lock"

# Build the three programs if one is missing or a source is newer than the
# oldest of them (a cheap check: no CMake call on an up-to-date tree).
# AWJ_BIN_DIR points at ready binaries instead (e.g. from the tests).
bin=${AWJ_BIN_DIR:-}
if [[ -z $bin ]]; then
  bin=$root/build/bin
  programs=(coupler sph_solver fem_solver)
  stale=""
  for p in "${programs[@]}"; do [[ -x $bin/$p ]] || stale=1; done
  if [[ -z $stale ]]; then
    oldest=$(ls -t "${programs[@]/#/$bin/}" | tail -n 1)
    newer=$(find "$root/CMakeLists.txt" "$root/protocol" "$root/sph_solver" "$root/fem_solver" "$root/coupler" \
                 \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.proto' -o -name 'CMakeLists.txt' \) \
                 -newer "$oldest" -print -quit)
    [[ -n $newer ]] && stale=1
  fi
  # make relinks only the programs a change reaches; the others, now known
  # to be up to date, are touched so that the next check finds none stale.
  if [[ -n $stale ]]; then "$root/scripts/setup.sh" "${programs[@]}" || exit 1; touch "${programs[@]/#/$bin/}"; fi
fi

kind=$("$bin/coupler" --case "$case_file" --check) || exit 2
if [[ -z $endpoint ]]; then
  endpoint=$(sed -n 's/^[[:space:]]*endpoint:[[:space:]]*"\(.*\)".*/\1/p' "$case_file" | head -n 1)
  endpoint=${endpoint:-tcp://127.0.0.1:5555}
fi
connect=${endpoint/\/\/0.0.0.0:/\/\/127.0.0.1:}
connect=${connect/\/\/\*:/\/\/127.0.0.1:}

# Threads: the coupler computes contact while both solvers wait, so it may use
# every core; the SPH solver (the heavier) too; the FEM solver half of them.
# Idle OpenMP threads sleep (PASSIVE) so that they leave the cores to the others.
# SPH_THREADS, FEM_THREADS, COUPLER_THREADS override.
cores=$(nproc 2>/dev/null || echo 2)
half=$((cores / 2 > 0 ? cores / 2 : 1))
declare -A threads=([coupler]=${COUPLER_THREADS:-$cores} [sph_solver]=${SPH_THREADS:-$cores}
                    [fem_solver]=${FEM_THREADS:-$([[ $kind == coupled ]] && echo $half || echo $cores)})
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}

names=() pids=()
start() {  # start NAME ARGS...
  local n=$1; shift
  if [[ -n $only && ",$only," != *",$n,"* ]]; then return; fi
  if [[ -n $restart ]]; then
    echo "--- restart from the last checkpoint" >>"$out/$n.log"
    OMP_NUM_THREADS=${threads[$n]} "$bin/$n" "$@" >>"$out/$n.log" 2>&1 &
  else
    OMP_NUM_THREADS=${threads[$n]} "$bin/$n" "$@" >"$out/$n.log" 2>&1 &
  fi
  names+=("$n"); pids+=($!)
}
stop_all() {
  local p
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for _ in 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20; do
    local alive=0
    for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    ((alive)) || break
    sleep 0.1
  done
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null; done
  wait 2>/dev/null
}
trap 'echo; echo "run_coupled.sh: interrupted, stopping all" >&2; stop_all; exit 1' INT TERM

rm -f "$out/progress.txt"
start coupler --case "$case_file" --bind "$endpoint" --out "$out" --quiet ${restart:+--restart}
[[ $kind != fem ]] && start sph_solver --connect "$connect" --out "$out"
[[ $kind != sph ]] && start fem_solver --connect "$connect" --out "$out"
for i in "${!names[@]}"; do echo "${names[$i]} ${pids[$i]}"; done >"$out/processes.txt"
echo "run_coupled.sh: case $case_file ($kind) on $endpoint, output in $out" >&2

tty=0; [[ -t 2 ]] && tty=1
last_print=0 failed="" rc_failed=0
declare -A done_rc=()
while ((${#done_rc[@]} < ${#pids[@]})); do
  for i in "${!pids[@]}"; do
    [[ -n ${done_rc[$i]:-} ]] && continue
    if ! kill -0 "${pids[$i]}" 2>/dev/null; then
      wait "${pids[$i]}"; rc=$?
      done_rc[$i]=$rc
      if ((rc != 0)) && [[ -z $failed ]]; then failed=${names[$i]}; rc_failed=$rc; fi
    fi
  done
  [[ -n $failed ]] && break
  if [[ -f $out/progress.txt ]]; then
    now=$SECONDS
    if ((tty)); then
      printf '\r%s' "$(tr -d '\n' <"$out/progress.txt")" >&2
    elif ((now - last_print >= 5)); then
      cat "$out/progress.txt" >&2; last_print=$now
    fi
  fi
  sleep 0.2
done
((tty)) && echo >&2

if [[ -n $failed ]]; then
  # The others should notice and stop by themselves within seconds; then make sure.
  for _ in $(seq 1 50); do
    alive=0
    for i in "${!pids[@]}"; do
      [[ -n ${done_rc[$i]:-} ]] && continue
      if kill -0 "${pids[$i]}" 2>/dev/null; then alive=1; else wait "${pids[$i]}"; done_rc[$i]=$?; fi
    done
    ((alive)) || break
    sleep 0.1
  done
  stop_all
  # The cause first: a process killed by a signal, then the first that failed.
  for i in "${!pids[@]}"; do
    rc=${done_rc[$i]:-}
    if [[ -n $rc ]] && ((rc > 128)); then
      echo "run_coupled.sh: ${names[$i]} was killed by signal $((rc - 128)) ($(kill -l $((rc - 128)) 2>/dev/null))" >&2
    fi
  done
  for i in "${!pids[@]}"; do
    rc=${done_rc[$i]:-}
    if [[ -n $rc ]] && ((rc > 0 && rc <= 128)); then
      why=$(grep -m1 -E "error" "$out/${names[$i]}.log" || tail -n 1 "$out/${names[$i]}.log")
      echo "run_coupled.sh: ${names[$i]} failed (exit $rc): $why" >&2
    fi
  done
  echo "run_coupled.sh: logs in $out/*.log" >&2
  # A restart the coupler refused (another case, no checkpoint) is bad input.
  [[ $failed == coupler && $rc_failed == 2 ]] && exit 2
  exit 1
fi
[[ -f $out/progress.txt ]] && cat "$out/progress.txt" >&2
[[ -f $out/coupler_summary.json ]] && cat "$out/coupler_summary.json"
# The figures an engineer reads first, from the summaries (docs/awjm.md).
"$root/scripts/summary_line.sh" "$out" >&2
for n in coupler sph_solver fem_solver; do
  [[ -f $out/${n}_summary.json ]] && echo "run_coupled.sh: summary in $out/${n}_summary.json" >&2
done
exit 0
