#!/usr/bin/env bash
# The attack drill (platform/ode_sim/sim_drill.c): the market robot alone,
# balls at seeded random spots, each trial over at a goal or after 60 s.
# What a match shows only through the noise of a whole game: how fast one
# robot scores from anywhere. DRILL_BENCH_SEEDS (default "31 32 33 34")
# drills of DRILL_BENCH_TRIALS (default 60) trials each, two at a time;
# goal_rate over all trials, trial_s_mean (a timeout counted as its 60 s:
# the figure to lower) and the goal rate from the own half (spot x < 0),
# from the opponent half's first 1.5 m and from beyond.
set -eu
O=${O:-build}
SEEDS=${DRILL_BENCH_SEEDS:-31 32 33 34}
TRIALS=${DRILL_BENCH_TRIALS:-60}
mkdir -p "$O/tmp"
pids=()
for s in $SEEDS; do
  "$O/bin/cerberus-sim" --scenario match --drill "$TRIALS" --seed "$s" >"$O/tmp/drill_$s.out" 2>"$O/tmp/drill_$s.err" &
  pids+=($!)
  if [ ${#pids[@]} -ge 2 ]; then wait "${pids[0]}"; pids=("${pids[@]:1}"); fi
done
wait
for s in $SEEDS; do grep '^trial: ' "$O/tmp/drill_$s.err"; done | awk -v seeds="$SEEDS" '
  { split($3, sp, "[=,]"); x = sp[2] + 0; split($4, r, "="); split($5, t, "="); n++
    g = r[2] == "goal"; goals += g; s += g ? t[2] : 60
    z = x < 0 ? 1 : x < 1.5 ? 2 : 3; zn[z]++; zg[z] += g }
  END { gsub(" ", ",", seeds)
    printf "bench: name=drill seeds=%s trials=%d goals=%d goal_rate=%.3f trial_s_mean=%.1f", seeds, n, goals,
      n ? goals / n : 0, n ? s / n : 0
    printf " goal_rate_own_half=%.3f goal_rate_to_1_5m=%.3f goal_rate_beyond=%.3f\n", zn[1] ? zg[1] / zn[1] : 0,
      zn[2] ? zg[2] / zn[2] : 0, zn[3] ? zg[3] / zn[3] : 0 }'
for s in $SEEDS; do rm -f "$O/tmp/drill_$s.out" "$O/tmp/drill_$s.err"; done
