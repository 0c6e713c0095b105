#!/usr/bin/env bash
# A/B timing of two (or more) builds of liblammps on one benchmark deck, alternating the
# builds in every round so that both sample the same phases of a shared host's load; prints
# the best "Loop time" of each (bench/README.md, "What was done for speed").
#   bench/ab.sh DIR_A DIR_B [...]      each DIR holds a liblammps.so.0 (a copy of build/'s)
# Environment: AB_STYLE (mca), AB_DECK (in.block2d), AB_STEPS (100), AB_ROUNDS (10),
# AB_VARS (more -var settings, e.g. "-var nx 60 -var ny 40"), AB_LMP (build/lmp; its RUNPATH
# is overridden by LD_LIBRARY_PATH).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
lmp=$(readlink -f "${AB_LMP:-$here/../build/lmp}")
[ $# -ge 1 ] || { sed -n '2,8p' "$0"; exit 2; }
dirs=()
for d in "$@"; do
  [ -e "$d/liblammps.so.0" ] || { echo "ab.sh: no liblammps.so.0 in $d" >&2; exit 2; }
  dirs+=("$(readlink -f "$d")")
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$here"
declare -A best
for r in $(seq "${AB_ROUNDS:-10}"); do
  for d in "${dirs[@]}"; do
    # shellcheck disable=SC2086
    LD_LIBRARY_PATH=$d "$lmp" -in "${AB_DECK:-in.block2d}" -var style "${AB_STYLE:-mca}" \
      -var nsteps "${AB_STEPS:-100}" ${AB_VARS:-} -log "$work/log" -screen none
    t=$(grep "^Loop time" "$work/log" | tail -n1 | awk '{print $4}')
    if [ -z "${best[$d]:-}" ] || awk -v a="$t" -v b="${best[$d]}" 'BEGIN{exit !(a < b)}'; then
      best[$d]=$t
    fi
  done
done
for d in "${dirs[@]}"; do echo "$d ${AB_STYLE:-mca} best ${best[$d]} s"; done
