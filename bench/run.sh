#!/usr/bin/env bash
# Throughput of pair_style mca side by side with LAMMPS's own granular styles on the same
# configuration, 1 and 2 MPI ranks, in one invocation.
#   bench/run.sh [path/to/lmp]       (default: build/lmp)
# Styles: mca (elastic), mca_plastic (with fix mca/plasticity, past yield), mca_full (plasticity
# and fix mca/bond), gran/hooke/history,
# granular (hooke + linear_history). Prints automaton-steps per second per core for each and
# the ratios MCA / peer.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
lmp=${1:-$here/../build/lmp}
nsteps=${MCA_BENCH_STEPS:-1000}
repeat=${MCA_BENCH_REPEAT:-3}    # best of R runs (shared machines are noisy)
export OMP_NUM_THREADS=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$here"
declare -A rate
for np in 1 2; do
  for style in mca mca_plastic mca_full hooke granular; do
    best=
    for r in $(seq "$repeat"); do
      log="$work/log.$style.$np.$r"
      mpirun --oversubscribe --allow-run-as-root -np $np "$lmp" -in in.block2d -var style $style \
        -var nsteps "$nsteps" -log "$log" -screen none
      # last "Loop time of T on P procs for N steps with A atoms"
      tr=$(grep "^Loop time" "$log" | tail -n1 | awk '{print $4}')
      if [ -z "$best" ] || awk -v a="$tr" -v b="$best" 'BEGIN{exit !(a < b)}'; then best=$tr; bestlog=$log; fi
    done
    log=$bestlog
    read -r t p n a < <(grep "^Loop time" "$log" | tail -n1 | awk '{print $4, $6, $9, $12}')
    rss=$(grep -m1 "Per MPI rank memory" "$log" | awk '{print $(NF-5)}' || echo "?")
    rate[$style.$np]=$(awk -v t="$t" -v p="$p" -v n="$n" -v a="$a" 'BEGIN{printf "%.4g", a*n/t/p}')
    printf "%-10s np=%d  %7d automata  %5d steps  %8.3f s  %10s automaton-steps/s/core  (%s MB/rank)\n" \
      "$style" "$np" "$a" "$n" "$t" "${rate[$style.$np]}" "$rss"
  done
done
for np in 1 2; do
  for peer in hooke granular; do
    awk -v m="${rate[mca.$np]}" -v g="${rate[$peer.$np]}" -v np=$np -v peer=$peer \
      'BEGIN{printf "np=%d  mca / %-9s = %.2f\n", np, peer, m/g}'
  done
done
for np in 1 2; do
  for m in mca_plastic mca_full; do
    awk -v m="${rate[$m.$np]}" -v g="${rate[granular.$np]}" -v np=$np -v s=$m \
      'BEGIN{printf "np=%d  %-11s / granular = %.2f\n", np, s, m/g}'
  done
done
awk -v a="${rate[mca.1]}" -v b="${rate[mca.2]}" 'BEGIN{printf "mca 2-rank speedup = %.2f\n", 2*b/a}'
awk -v a="${rate[mca_plastic.1]}" -v b="${rate[mca_plastic.2]}" 'BEGIN{printf "mca_plastic 2-rank speedup = %.2f\n", 2*b/a}'
awk -v a="${rate[mca_full.1]}" -v b="${rate[mca_full.2]}" 'BEGIN{printf "mca_full 2-rank speedup = %.2f\n", 2*b/a}'
