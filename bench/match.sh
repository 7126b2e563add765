#!/usr/bin/env bash
# The match (platform/ode_sim/sim_match.c): real-time factors of a default
# match, 2 v 2, and of a 3 v 3 one, on one core, with where the CPU time goes
# (physics = the ODE steps, render = the camera frames, cognition =
# cb_player_cognition after the frame is rendered, motion = cb_player_motion):
# shares of the process CPU time and milliseconds of CPU per simulated
# second. rtf is wall clock (noisy on a shared machine), cpu_rtf simulated
# time over the process CPU time, the one-core figure.
# Short for make bench: 2 x MATCH_BENCH_HALF_MINUTES (default 2) minutes;
# the full-length figures (2 x 10 min, README "The match") come from
# MATCH_BENCH_HALF_MINUTES=10, whose first minutes run a little faster than
# the whole (more robots down and removed later on).
# Then MATCH_BENCH_GAMES short seeded games (2 x MATCH_BENCH_SHORT_MINUTES)
# for crashes, stuck robots and balls lost outside the world.
set -eu
O=${O:-build}
HALF=${MATCH_BENCH_HALF_MINUTES:-2}
GAMES=${MATCH_BENCH_GAMES:-10}
SHORT=${MATCH_BENCH_SHORT_MINUTES:-1}
field() { echo "$1" | sed -E "s/.* $2=([0-9.-]+).*/\1/"; }
ms() { awk -v c="$1" -v s="$2" -v t="$3" 'BEGIN { printf "%.1f", 1000 * c * s / t }'; } # cpu_s share sim_s
for n in 2 3; do
  line=$("$O/bin/cerberus-sim" --scenario match --robots "$n" --half-minutes "$HALF" --seed 5001 --quiet | grep '^result: ')
  cpu=$(field "$line" cpu_s) sim=$(field "$line" sim_s)
  ps=$(field "$line" physics_share) rs=$(field "$line" render_share) cs=$(field "$line" cognition_share)
  echo "bench: name=match_${n}v${n} half_minutes=$HALF sim_s=$sim rtf=$(field "$line" rtf) cpu_rtf=$(field "$line" cpu_rtf)" \
    "physics_share=$ps render_share=$rs cognition_share=$cs motion_share=$(field "$line" motion_share)" \
    "physics_ms_per_s=$(ms "$cpu" "$ps" "$sim") render_ms_per_s=$(ms "$cpu" "$rs" "$sim")" \
    "cognition_ms_per_s=$(ms "$cpu" "$cs" "$sim") score=$(field "$line" score) falls=$(field "$line" falls)" \
    "crashes=$(field "$line" crashes)"
done
# Repeatable on a shared machine: instructions (callgrind) of the first
# MATCH_BENCH_CALLGRIND_S (default 30; 0: skip) simulated seconds of the
# 2 v 2 match, per simulated second and per camera frame (15 per second and
# robot; nobody is removed that early); render = the camera hook.
# Where the time goes (first 30 s of seed 5001, callgrind): 15.5e9
# instructions, render 6.7e9 (43 %, 3.7e6 a frame: carpet and floor ~1.5e6,
# mostly one texel lookup a pixel; solids 0.9e6; walls and ceiling 0.7e6;
# shading into YUYV with noise 0.6e6), physics 6.4e9 (41 %; dWorldQuickStep
# 5.9e9, of which the solver's row loop 3.5e9), cognition 1.8e9 (11 %,
# localization over half of it), motion 0.14e9. Before this session's
# renderer changes: 17.0e9, render 8.2e9 (4.6e6 a frame). Physics is now
# about as large as render and is left as walking needs it (12 iterations,
# four contacts a sole, two friction directions).
CG=${MATCH_BENCH_CALLGRIND_S:-30}
if [ "$CG" != 0 ] && command -v valgrind >/dev/null; then
  out=$(mktemp "$O/tmp/callgrind.XXXXXX")
  valgrind --tool=callgrind --callgrind-out-file="$out" "$O/bin/cerberus-sim" --scenario match --seed 5001 \
    --duration "$CG" --quiet >/dev/null 2>&1
  ann=$(callgrind_annotate --inclusive=yes "$out" 2>/dev/null)
  rm -f "$out"
  # a function's inclusive count: the largest of its lines (callgrind_annotate
  # lists it per source path, with and without the inlined intrinsics)
  incl() {
    echo "$ann" | awk -v f="$1" '{ for (i = 2; i <= NF; i++) if ($i ~ (":" f "$")) { n = $1; gsub(",", "", n);
      if (n + 0 > m) m = n + 0 } } END { printf "%.0f\n", m }'
  }
  total=$(echo "$ann" | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1; exit}')
  render=$(incl sim_camera_frame) physics=$(incl physics_step) cognition=$(incl cb_player_cognition)
  per() { awk -v a="${1:-0}" -v b="$2" 'BEGIN { printf "%.0f", a / b }'; }
  echo "bench: name=match_2v2_instr sim_s=$CG instr_per_sim_s=$(per "$total" "$CG")" \
    "physics_per_sim_s=$(per "$physics" "$CG") render_per_sim_s=$(per "$render" "$CG")" \
    "cognition_per_sim_s=$(per "$cognition" "$CG") render_per_frame=$(per "$render" $((CG * 60)))"
fi
t=$("$O/bin/cerberus-sim" --scenario tournament --games "$GAMES" --half-minutes "$SHORT" --seed 6000 --jobs 1 | grep '^result: ')
echo "bench: name=match_robustness games=$GAMES half_minutes=$SHORT crashes=$(field "$t" crashes)" \
  "stuck=$(field "$t" stuck) ball_lost=$(field "$t" ball_lost) falls=$(field "$t" falls)"
