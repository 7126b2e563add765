#!/usr/bin/env bash
# cerberus-eval's landmark figures (issue 5): every `vision: object=NAME`
# line with the keys the issue names, and fit-distance writing a distance
# file that loads, the same from the same seed.
set -u
O=${O:-build}
E="$O/bin/cerberus-eval"
T="${CB_TEST_TMP:-$O/tmp}/eval_landmarks"
mkdir -p "$T"
passed=0
failed=0
check() { # name, status
  if [ "$2" = 0 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $1"; fi
}
num='[0-9]+(\.[0-9]+)?'
out=$("$E" vision --seed 11 --frames 20 2>/dev/null); check "vision runs" $?
for name in post_blue_left post_blue_right post_yellow_left post_yellow_right circle corner_l corner_t goal_target; do
  echo "$out" | grep -qE "^vision: object=$name percepts=[0-9]+ true=[0-9]+ in_view=[0-9]+ range_m=$num precision=$num recall=$num recall_decidable=$num dist_rel_med=$num bearing_deg_med=$num$"
  check "$name line" $?
done
echo "$out" | grep -qE "^vision: object=line percepts=[0-9]+ true=[0-9]+ in_view=[0-9]+ precision=$num recall_3m=$num angle_deg_med=$num$"
check "line line" $?
echo "$out" | grep -qE "^vision: object=post matched=[0-9]+ behind_goal_line=[0-9]+ identity_error=$num dist_rel_med=$num bearing_deg_med=$num$"
check "post identity line" $?
"$E" fit-distance --seed 7 --frames 60 --out "$T/a.ini" > "$T/fit.txt" 2>/dev/null; check "fit-distance runs" $?
[ "$(grep -cE "^fit: model=(post_width|post_height|ball_radius) pairs=[0-9]+ inliers=[0-9]+ fitted=[01] a=" "$T/fit.txt")" = 3 ]
check "three model lines" $?
for sec in post_width post_height ball_radius; do grep -q "^\[$sec\]" "$T/a.ini"; check "section $sec" $?; done
# The written file is a valid config/distance.ini: a config directory with it loads.
rm -rf "$T/cfg" && cp -r config "$T/cfg" && cp "$T/a.ini" "$T/cfg/distance.ini"
"$E" vision --seed 3 --frames 1 --config "$T/cfg" >/dev/null 2>&1; check "written file loads as config" $?
"$E" fit-distance --seed 7 --frames 60 --out "$T/b.ini" >/dev/null 2>&1
cmp -s "$T/a.ini" "$T/b.ini"; check "fit-distance is reproducible" $?
"$E" fit-distance --seed 7 >/dev/null 2>&1; [ $? = 2 ]; check "fit-distance without --frames exits 2" $?
echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
