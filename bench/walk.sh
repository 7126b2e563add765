#!/usr/bin/env bash
# The motion figures of issue 6, one result line each (long: minutes).
# Seeds 101.. are not used by the tests. O=build by default.
set -u
O=${O:-build}
SIM="$O/bin/cerberus-sim --quiet"
echo "== walk forward, 120 s (cpg, sine, static; cpg with the report's own constants)"
for e in cpg sine static; do $SIM --scenario walk --engine $e --seed 101; done
$SIM --scenario walk --engine cpg --walk-config config/walk_report.ini --seed 101
echo "== odometry without the yaw gyro (motion.ini gyro_yaw 0: the legs' kinematics turn the heading), forward 120 s"
nogyro=$(mktemp -d)
cp -r config/. "$nogyro"
sed -i 's/^gyro_yaw = 1 /gyro_yaw = 0 /' "$nogyro/motion.ini"
$SIM --config "$nogyro" --scenario walk --engine cpg --seed 101
rm -rf "$nogyro"
echo "== walk sideways (left, right) and turning (left, right), 60 s"
$SIM --scenario walk --vx 0 --vy 1 --duration 60 --seed 102
$SIM --scenario walk --vx 0 --vy -1 --duration 60 --seed 102
$SIM --scenario walk --vx 0 --vturn 1 --duration 60 --seed 103
$SIM --scenario walk --vx 0 --vturn -1 --duration 60 --seed 103
echo "== 10 simulated minutes, a new command every 5 s"
$SIM --scenario walk --change-every 5 --duration 600 --seed 104
echo "== getup, 10 seeds (front and back each)"
up=0; fail=0
for s in $(seq 201 210); do
  line=$($SIM --scenario getup --seed $s); echo "$line"
  u=$(echo "$line" | sed -n 's/.* upright_s=\([0-9.]*\).*/\1/p'); f=$(echo "$line" | sed -n 's/.* failures=\([0-9]*\).*/\1/p')
  up=$(awk -v a="$up" -v b="$u" 'BEGIN{print (b > a) ? b : a}'); fail=$((fail + f))
done
echo "getup: seeds=10 upright_s_max=$up failures=$fail of=20"
echo "== kick"
$SIM --scenario kick --kick-leg left --seed 301
$SIM --scenario kick --kick-leg right --seed 302
echo "== targets"
$SIM --scenario targets --seed 401
