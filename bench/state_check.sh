#!/usr/bin/env bash
# Does an optimisation change the results? Runs 400 steps of the 2D block (60 x 40) with
# mca, mca_plastic and mca_full and of the 3D block (8 x 6 x 6) with mca and mca_full on two
# builds of liblammps, dumps every automaton's x, v and omega with 17 digits, and prints for
# each case "bitwise identical" or the largest differences (bench/README.md).
#   bench/state_check.sh DIR_A DIR_B     each DIR holds a liblammps.so.0 (a copy of build/'s)
# Environment: AB_LMP (build/lmp).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
lmp=$(readlink -f "${AB_LMP:-$here/../build/lmp}")
[ $# -eq 2 ] || { sed -n '2,7p' "$0"; exit 2; }
for d in "$1" "$2"; do
  [ -e "$d/liblammps.so.0" ] || { echo "state_check.sh: no liblammps.so.0 in $d" >&2; exit 2; }
done
A=$(readlink -f "$1") B=$(readlink -f "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$here"
dump='write_dump all custom DUMP id x y z vx vy vz omegax omegay omegaz modify format float %.17g sort id'
run_case() {    # deck style libdir out vars...
  local deck=$1 style=$2 lib=$3 out=$4
  shift 4
  sed "s|^run             \${nsteps}|&\n${dump/DUMP/$out}|" "$deck" >"$work/in.deck"
  LD_LIBRARY_PATH=$lib "$lmp" -in "$work/in.deck" -var style "$style" -var nsteps 400 "$@" \
    -log none -screen none
}
for c in "in.block2d mca" "in.block2d mca_plastic" "in.block2d mca_full" "in.block3d mca" \
  "in.block3d mca_full"; do
  read -r deck style <<<"$c"
  vars=(-var nx 60 -var ny 40)
  [ "$deck" = in.block3d ] && vars=(-var nx 8 -var ny 6 -var nz 6)
  run_case "$deck" "$style" "$A" "$work/a.txt" "${vars[@]}"
  run_case "$deck" "$style" "$B" "$work/b.txt" "${vars[@]}"
  if cmp -s "$work/a.txt" "$work/b.txt"; then
    echo "$deck $style: bitwise identical"
  else
    paste -d' ' <(sed '1,9d' "$work/a.txt") <(sed '1,9d' "$work/b.txt") | awk -v c="$deck $style" '
      function abs(v) { return v < 0 ? -v : v }
      { for (k = 2; k <= 10; k++) { d = abs($k - $(k + 10)); g = (k < 5) ? 1 : (k < 8 ? 2 : 3)
          if (d > m[g]) m[g] = d; if (abs($k) > s[g]) s[g] = abs($k) } }
      END { printf "%s: max |dx| %.3g m, max |dv| %.3g m/s (of %.3g), max |domega| %.3g 1/s (of %.3g)\n",
            c, m[1], m[2], s[2], m[3], s[3] }'
  fi
done
