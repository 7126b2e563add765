#!/usr/bin/env bash
# A tournament through GNU parallel: the same seeded games as
# `cerberus-sim --scenario tournament`, each `cerberus-sim --scenario match
# --json` run by parallel (here, or over many hosts with --sshlogin), their
# JSON lines aggregated into the same figures.
#   scripts/tournament.sh [--games G] [--seed S] [--half-minutes M] [--robots N]
#                         [--home market|chaser] [--away market|chaser] [--loss P] [--ready-seconds S]
#                         [--away-config DIR] [--jobs N] [--sshlogin LOGINS] [--out FILE]
# Remote hosts need the same checkout at the same path (parallel runs the
# command there with --workdir .). Prints "game:" lines and one
# "result: scenario=tournament games=... win_rate=... draw_rate=...
# goal_diff_mean=... goal_diff_se=... loss=... crashes=..." line.
set -u
O=${O:-build}
SIM="$O/bin/cerberus-sim"
games=10 seed=1000 half=10 robots=2 home=market away=chaser loss=0 jobs=1 ssh="" out="" ready=20 away_cfg=()
while [ $# -gt 0 ]; do
  case "$1" in
    --games) games=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --half-minutes) half=$2; shift 2 ;;
    --robots) robots=$2; shift 2 ;;
    --home) home=$2; shift 2 ;;
    --away) away=$2; shift 2 ;;
    --loss) loss=$2; shift 2 ;;
    --ready-seconds) ready=$2; shift 2 ;;
    --away-config) away_cfg=(--away-config "$2"); shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --sshlogin) ssh=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "tournament.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
  esac
done
command -v parallel >/dev/null || { echo "tournament.sh: GNU parallel is missing (scripts/deps.sh)" >&2; exit 1; }
[ -x "$SIM" ] || { echo "tournament.sh: $SIM not built (make all)" >&2; exit 1; }
mkdir -p "$O/tmp"
results=${out:-$O/tmp/tournament.$$.jsonl}
remote=()
[ -n "$ssh" ] && remote=(--sshlogin "$ssh" --workdir .)
# One JSON line per game; a game that fails prints {"seed":S,"failed":1}.
seq "$seed" $((seed + games - 1)) | parallel --will-cite -j "$jobs" "${remote[@]}" \
  "$SIM --scenario match --seed {} --half-minutes $half --robots $robots --home $home --away $away --loss $loss --ready-seconds $ready ${away_cfg[*]} --json --quiet || echo '{\"seed\":{},\"failed\":1}'" \
  > "$results"
awk -v loss="$loss" -v home="$home" -v away="$away" -v half="$half" '
  function val(key,   m) { if (match($0, "\"" key "\":[-0-9.]+")) return substr($0, RSTART + length(key) + 3, RLENGTH - length(key) - 3); return "" }
  { print "game: " $0
    n++
    if (val("failed") != "" || val("crashes") + 0 > 0) { crashes++; next }
    h = val("goals_home") + 0; a = val("goals_away") + 0
    d[++k] = h - a; wins += h > a; draws += h == a }
  END {
    s = 0; for (i = 1; i <= k; i++) s += d[i]; mean = k ? s / k : 0
    q = 0; for (i = 1; i <= k; i++) q += (d[i] - mean) ^ 2
    se = k > 1 ? sqrt(q / (k - 1)) / sqrt(k) : 0
    printf "result: scenario=tournament games=%d home=%s away=%s half_minutes=%s win_rate=%.3f draw_rate=%.3f goal_diff_mean=%.3f goal_diff_se=%.3f loss=%.2f crashes=%d runner=parallel\n",
      n, home, away, half, n ? wins / n : 0, n ? draws / n : 0, mean, se, loss, crashes }' "$results"
[ -z "$out" ] && rm -f "$results"
exit 0
