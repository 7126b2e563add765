#!/usr/bin/env bash
# cerberus-eval loc's command line: --help, bad arguments (exit 2 with a
# message), a short run's figure line, and that a seeded run repeats exactly.
set -u
O=${O:-build}
E="$O/bin/cerberus-eval"
T="${CB_TEST_TMP:-$O/tmp}/eval_loc_cli"
mkdir -p "$T"
passed=0
failed=0
check() { # name, status
  if [ "$2" = 0 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $1"; fi
}
"$E" loc --help | grep -q "^usage: cerberus-eval loc"; check "help" $?
for args in "--engine bogus" "--seed -1" "--seed x" "--duration 1" "--duration abc" "--bogus 1" "--seed"; do
  "$E" loc $args >/dev/null 2>"$T/err.txt"; rc=$?
  [ $rc = 2 ] && grep -q "^cerberus-eval loc: " "$T/err.txt"; check "bad args '$args' exit 2 with a message" $?
done
"$E" loc --config /nonexistent-dir --quiet >/dev/null 2>&1; [ $? = 1 ]; check "missing config exits 1" $?

num='-?[0-9]+(\.[0-9]+)?'
out=$("$E" loc --engine mcl --seed 5 --duration 3 --quiet); check "a 3 s run" $?
echo "$out" | grep -qE "^loc: engine=mcl seed=5 pos_err_med=$num pos_err_p95=$num head_err_med_deg=$num head_err_p95_deg=$num converge_s=$num kidnap_recover_s=$num mirrored_s=$num walk_head_err_med_deg=$num frames=45 falls=[0-9]+ sim_s=3.0 wall_s=$num$"
check "figure line with every key, 15 frames per second" $?
again=$("$E" loc --engine mcl --seed 5 --duration 3 --quiet)
[ "$(echo "$out" | sed 's/ wall_s=.*//')" = "$(echo "$again" | sed 's/ wall_s=.*//')" ]; check "same seed, same figures" $?
echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
