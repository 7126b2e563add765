#!/usr/bin/env bash
# The match and the tournament (platform/ode_sim/sim_match*.c,
# sim_tournament.c, scripts/tournament.sh): a short match (6 s halves, 3 s
# READY) plays to the final whistle with the issue's result keys, the same
# seed gives the same match, the tournament's runners agree, the attack
# drill counts its trials, bad options exit 2.
set -u
O=${O:-build}
SIM="$O/bin/cerberus-sim"
mkdir -p "$O/tmp"
passed=0
failed=0
check() { # name, status
  if [ "$2" = 0 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $1"; fi
}
short="--half-minutes 0.1 --ready-seconds 3"
out=$("$SIM" --scenario match $short --seed 7 --quiet); rc=$?
check "short match runs" $rc
line=$(echo "$out" | grep '^result: ')
for k in scenario=match score= goals_home= goals_away= falls= loc_err_med= msgs_sent= crashes=0 finished=1 \
  physics_share= render_share= cognition_share= rtf= stuck=0 ball_lost=0; do
  echo "$line" | grep -q " $k"; check "match result has $k" $?
done
[ "$(echo "$out" | grep -c '^robot: ')" = 4 ]; check "one robot line per robot (2 v 2)" $?
echo "$out" | grep -q '^play: ball_home_half_s=[0-9]* ball_away_half_s=[0-9]* ball_still_s=[0-9]* ball_home_mouth_s=[0-9]* ball_away_mouth_s=[0-9]*$'; check "play line" $?
[ "$(echo "$out" | grep -c '^play_robot: .* touches=[0-9]* touches_fwd=[0-9]* push_m=.* kicks=[0-9]* kick_m=[-0-9.]* .* fallen_s=[0-9]* removed_s=[0-9]* lost_s=[0-9]*')" = 4 ]
check "one play_robot line per robot" $?
[ "$(echo "$out" | grep -c '^play_actions: team=[a-z]* number=[0-9]* [a-z_]*=[0-9]*')" = 4 ]
check "one play_actions line per robot" $?
# Where an up robot's time goes: its actions' seconds add up to its play_s
# less fallen_s (each printed to the second, actions under 0.5 s left out).
echo "$out" | awk '/^play_robot:/ { for (i = 2; i <= NF; i++) { split($i, kv, "="); f[kv[1]] = kv[2] }
    up[n++] = f["play_s"] - f["fallen_s"] }
  /^play_actions:/ { s = 0; for (i = 4; i <= NF; i++) { split($i, kv, "="); s += kv[2] }
    d = s - up[m++]; if (d < -4 || d > 4) bad = 1 }
  END { exit bad || m != 4 }'
check "action seconds add up to the time up in play" $?
echo "$out" | grep '^robot: team=home number=2' | grep -qv 'msgs_sent=0 '; check "market robots send team messages" $?
echo "$out" | grep '^robot: team=away number=2' | grep -q 'msgs_sent=0 '; check "chaser robots send none" $?
echo "$out" | grep '^robot: team=home number=1' | grep -q 'gc_ignored=[1-9]'; check "bad GC packets are ignored and counted" $?
sim_s=$(echo "$line" | sed -E 's/.* sim_s=([0-9]+)\..*/\1/')
[ "$(echo "$out" | grep -c "^robot: .* gc_returns=$((sim_s + 1))\$")" = 4 ]
check "every robot tells the referee it is alive once a second" $?
strip() { sed -E 's/ (wall_s|rtf|cpu_s|cpu_rtf|physics_share|render_share|cognition_share|motion_share)=[0-9.-]+//g'; }
again=$("$SIM" --scenario match $short --seed 7 --quiet | strip)
[ "$(echo "$out" | strip)" = "$again" ]; check "same seed, same match" $?
"$SIM" --scenario match --half-minutes 0.02 --ready-seconds 1 --seed 8 --quiet --log "$O/tmp/match_a.lcmlog" >/dev/null
"$SIM" --scenario match --half-minutes 0.02 --ready-seconds 1 --seed 8 --quiet --log "$O/tmp/match_b.lcmlog" >/dev/null
cmp -s "$O/tmp/match_a.lcmlog" "$O/tmp/match_b.lcmlog"; check "same seed, same log" $?
[ "$(stat -c %s "$O/tmp/match_a.lcmlog")" -gt 100000 ]; check "the log holds the match" $?
rm -f "$O/tmp/match_a.lcmlog" "$O/tmp/match_b.lcmlog"
json=$("$SIM" --scenario match $short --seed 7 --json --quiet)
echo "$json" | grep -q '^{"seed":7,"goals_home":[0-9]*,"goals_away":[0-9]*,.*"crashes":0'; check "json line" $?
t=$("$SIM" --scenario tournament --games 2 --half-minutes 0.05 --ready-seconds 2 --jobs 2 --seed 11)
tl=$(echo "$t" | grep '^result: ')
for k in games=2 win_rate= draw_rate= goal_diff_mean= goal_diff_se= loss=0.00 crashes=0 falls_home= own_goals_home= own_goals_away= mouth_home_s=; do
  echo "$tl" | grep -q " $k"; check "tournament result has $k" $?
done
[ "$(echo "$t" | grep -c '^game: ')" = 2 ]; check "one game line per game" $?
if command -v parallel >/dev/null; then
  p=$(O=$O scripts/tournament.sh --games 2 --half-minutes 0.05 --ready-seconds 2 --jobs 2 --seed 11 | grep '^result: ')
  for k in games=2 win_rate goal_diff_mean goal_diff_se crashes=0; do
    [ "$(echo "$p" | grep -o " $k=[0-9.]*")" = "$(echo "$tl" | grep -o " $k=[0-9.]*")" ]
    check "parallel runner agrees on $k" $?
  done
fi
rm -rf "$O/tmp/away_config" && cp -r config "$O/tmp/away_config"
same=$("$SIM" --scenario match $short --seed 7 --json --quiet --away-config "$O/tmp/away_config")
jstrip() { sed -E 's/"(wall_s|cpu_s|rtf|cpu_rtf)":[0-9.]+//g'; }
[ "$(echo "$same" | jstrip)" = "$(echo "$json" | jstrip)" ]; check "an away config equal to the home one gives the same match" $?
"$SIM" --scenario match $short --away-config "$O/tmp/no_such_dir" --quiet >/dev/null 2>"$O/tmp/match_err.txt"; rc=$?
[ $rc = 1 ] && grep -q "away team: .*no_such_dir" "$O/tmp/match_err.txt"; check "a missing away config is an error naming it" $?
ta=$("$SIM" --scenario tournament --games 1 --half-minutes 0.05 --ready-seconds 2 --seed 11 --away-config "$O/tmp/away_config" | grep '^result: ')
echo "$ta" | grep -q " away_config=$O/tmp/away_config"; check "the tournament names the away config" $?
rm -rf "$O/tmp/away_config"
# The attack drill: one robot, the trials end as goals, own goals or
# timeouts, the referee counts none of them, and the same seed drills alike.
drill="--drill 2 --drill-seconds 5 --ready-seconds 3 --seed 3"
d1=$("$SIM" --scenario match $drill 2>"$O/tmp/drill_err.txt"); rc=$?
check "drill runs" $rc
echo "$d1" | grep -q '^drill: trials=2 goals=[0-9] own_goals=[0-9] timeouts=[0-9] goal_rate=[0-9.]* goal_s_mean=[0-9.]* trial_s_mean=[0-9.]* trial_s=5$'
check "drill line" $?
echo "$d1" | awk '/^drill:/ { for (i = 2; i <= NF; i++) { split($i, kv, "="); f[kv[1]] = kv[2] }
  exit f["goals"] + f["own_goals"] + f["timeouts"] != 2 }'; check "every drill trial ends one way" $?
echo "$d1" | grep -q '^result: .* robots=2 .* score=0-0 '; check "the drill's referee counts no goal" $?
[ "$(grep -c '^trial: index=[01] spot=[-0-9.]*,[-0-9.]* result=[a-z_]* s=' "$O/tmp/drill_err.txt")" = 2 ]
check "one trial line per trial on stderr" $?
d2=$("$SIM" --scenario match $drill --quiet)
[ "$(echo "$d1" | grep '^drill:')" = "$(echo "$d2" | grep '^drill:')" ]; check "the same seed drills alike" $?
for args in "--robots 9" "--home nobody" "--loss 2" "--half-minutes 0" "--bogus 1" "--games 0" "--drill 0" \
  "--drill 2 --robots 2" "--drill 1.5" "--drill 2 --drill-seconds 0"; do
  "$SIM" --scenario match $args >/dev/null 2>"$O/tmp/match_err.txt"; rc=$?
  [ $rc = 2 ] && grep -q "cerberus-sim:" "$O/tmp/match_err.txt"; check "bad match args '$args' exit 2" $?
done
"$SIM" --scenario match --help | grep -q -- "--half-minutes"; check "match help" $?
echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
