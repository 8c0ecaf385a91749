#!/usr/bin/env bash
# dpm-run end to end: a run interrupted by SIGINT and restarted equals the uninterrupted run;
# 1 and 2 threads give identical files; bad scenes exit 2 with nothing written.
# Usage: dpm_run_cli.sh BIN_DIR SCENE_DIR
set -u
bin=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
pass=0
check() { if eval "$2"; then pass=$((pass + 1)); else echo "FAIL: $1"; fail=$((fail + 1)); fi; }

cat >"$dir/small.toml" <<'TOML'
format = "sfb-scene 1"
seed = 3
[run]
duration = "0.5 s"
[effects]
gas = false
collisions = "soft"
[domain]
size = ["0.03 m", "0.015 m", "0.06 m"]
[walls]
x_min = "aluminium"
x_max = "aluminium"
y_min = "glass_wall"
y_max = "polycarbonate"
z_min = "aluminium"
z_max = "aluminium"
[[species]]
name = "beads"
diameter = "2.49 mm"
density = "2526 kg/m3"
count = 300
[output]
particles = "500 Hz"
checkpoint_every = "0.05 s"
TOML
cd "$dir"
same() {  # same A B: identical particle data and energies
  h5diff -q "$1" "$2" /particles /particles >/dev/null 2>&1 &&
    h5diff -q "$1" "$2" /observables/kinetic_energy /observables/kinetic_energy >/dev/null 2>&1
}

OMP_NUM_THREADS=1 "$bin/dpm-run" -q small.toml -o full.h5
check "uninterrupted run" "[ -f full.h5 ] && [ -f full.xdmf2 ]"
OMP_NUM_THREADS=2 "$bin/dpm-run" -q small.toml -o two.h5
check "1 and 2 threads identical" "same full.h5 two.h5"

# Waits (at most 60 s) until the run of pid $1 has written its first checkpoint $2.
await_checkpoint() {
  for _ in $(seq 600); do
    [ -f "$2" ] && return 0
    kill -0 "$1" 2>/dev/null || return 1
    sleep 0.1
  done
  return 1
}

# Interrupt part-way with SIGINT, then restart.
OMP_NUM_THREADS=1 "$bin/dpm-run" -q small.toml -o cut.h5 2>interrupt.err &
pid=$!
await_checkpoint $pid cut.h5.checkpoint.h5
kill -INT $pid
wait $pid
status=$?
check "SIGINT exits 0 (status $status)" "[ $status -eq 0 ]"
check "the hint to continue keeps the -o" "grep -q 'continue with: dpm-run small.toml -o cut.h5 --restart' interrupt.err"
check "interrupted file says so" "h5dump -d /parameters/status cut.h5 2>/dev/null | grep -q interrupted"
OMP_NUM_THREADS=1 "$bin/dpm-run" -q small.toml -o cut.h5 --restart
check "restart completes" "h5dump -d /parameters/status cut.h5 | grep -q complete"
check "restarted run equals the uninterrupted one" "same full.h5 cut.h5"

# Killed outright (no chance to checkpoint): restart from the last periodic checkpoint.
OMP_NUM_THREADS=1 "$bin/dpm-run" -q small.toml -o killed.h5 &
pid=$!
await_checkpoint $pid killed.h5.checkpoint.h5
kill -KILL $pid
wait $pid 2>/dev/null
check "a killed run leaves a readable partial file" "h5ls killed.h5.partial/particles/all >/dev/null"
OMP_NUM_THREADS=1 "$bin/dpm-run" -q small.toml -o killed.h5 --restart
check "killed then restarted equals the uninterrupted run" "same full.h5 killed.h5"

# With gas: 1 and 2 threads identical; interrupted and restarted identical, pressure signal,
# fields and their averages included.
sed -e 's/duration = "0.5 s"/duration = "0.16 s"/' -e 's/average_after = "0.2 s"/average_after = "0.05 s"/' \
  -e 's/^\[output\]/[output]\ncheckpoint_every = "0.04 s"/' "$2/small_spout.toml" >spout.toml
same_gas() {
  same "$1" "$2" && for g in /observables/pressure_drop /fields /observables/particle_reynolds_distribution; do
    h5diff -q "$1" "$2" $g $g >/dev/null 2>&1 || return 1
  done
}
OMP_NUM_THREADS=1 "$bin/dpm-run" -q spout.toml -o gas_full.h5
check "gas run writes pressure drop and fields" "h5ls gas_full.h5/observables/pressure_drop >/dev/null && h5ls gas_full.h5/fields/porosity_mean >/dev/null"
OMP_NUM_THREADS=2 "$bin/dpm-run" -q spout.toml -o gas_two.h5
check "gas run: 1 and 2 threads identical" "same_gas gas_full.h5 gas_two.h5"
OMP_NUM_THREADS=1 "$bin/dpm-run" -q spout.toml -o gas_cut.h5 &
pid=$!
await_checkpoint $pid gas_cut.h5.checkpoint.h5
kill -INT $pid
wait $pid
check "gas run interrupted" "h5dump -d /parameters/status gas_cut.h5 2>/dev/null | grep -q interrupted"
OMP_NUM_THREADS=1 "$bin/dpm-run" -q spout.toml -o gas_cut.h5 --restart
check "gas run: restarted equals uninterrupted" "same_gas gas_full.h5 gas_cut.h5"

# With droplets (soft spheres: their restarts are bit for bit): interrupted and restarted
# identical, the droplet observables included.
sed -e 's/collisions = "hard"/collisions = "soft"/' -e 's/duration = "0.2 s"/duration = "0.12 s"/' \
  -e 's/^\[output\]/[output]\ncheckpoint_every = "0.03 s"/' "$2/granulator_small.toml" >gran.toml
OMP_NUM_THREADS=1 "$bin/dpm-run" -q gran.toml -o gran_full.h5
check "droplet run writes its observables" "h5ls gran_full.h5/observables/droplets/injected >/dev/null"
OMP_NUM_THREADS=1 "$bin/dpm-run" -q gran.toml -o gran_cut.h5 &
pid=$!
await_checkpoint $pid gran_cut.h5.checkpoint.h5
kill -INT $pid
wait $pid
OMP_NUM_THREADS=1 "$bin/dpm-run" -q gran.toml -o gran_cut.h5 --restart
check "droplet run: restarted equals uninterrupted" \
  "same_gas gran_full.h5 gran_cut.h5 && h5diff -q gran_full.h5 gran_cut.h5 /observables/droplets /observables/droplets"

# The drag closure's fitted range: counted, and said in the summary when much is outside it.
OMP_NUM_THREADS=1 "$bin/dpm-run" spout.toml -o validity.h5 >validity.out 2>&1
check "closure validity recorded and reported" \
  "h5ls validity.h5/observables/closure_validity/fraction_outside >/dev/null &&
   grep -q 'drag: koch-hill was used outside its fitted range' validity.out"

# --set: the same run as the edited file, recorded; a restart needs the same --set.
sed 's/duration = "0.5 s"/duration = "0.3 s"/' small.toml >short.toml
OMP_NUM_THREADS=1 "$bin/dpm-run" -q short.toml -o edited.h5
OMP_NUM_THREADS=1 "$bin/dpm-run" -q small.toml -o set.h5 --set "run.duration=0.3 s"
check "--set equals the edited scene" "same edited.h5 set.h5"
check "--set is recorded" "h5dump -d /parameters/overrides set.h5 | grep -q 'run.duration=0.3 s'"
OMP_NUM_THREADS=1 "$bin/dpm-run" -q small.toml -o setcut.h5 --set seed=5 2>setcut.err &
pid=$!
await_checkpoint $pid setcut.h5.checkpoint.h5
kill -INT $pid
wait $pid
check "the hint to continue keeps the --set" "grep -q -- '--set seed=5 --restart' setcut.err"
"$bin/dpm-run" -q small.toml -o setcut.h5 --restart 2>err.txt
check "a restart without the --set is refused ($?)" "grep -q 'other --set values (seed=5)' err.txt"
OMP_NUM_THREADS=1 "$bin/dpm-run" -q small.toml -o setcut.h5 --set seed=5 --restart
check "a restart with the --set completes" "h5dump -d /parameters/status setcut.h5 | grep -q complete"
"$bin/dpm-run" -q small.toml -o bad.h5 --set "species.beads.cout=3" 2>err.txt
check "an unknown --set key exits 2 naming the --set ($?)" \
  "grep -q 'small.toml: --set species.beads.cout=3: unknown key' err.txt && [ ! -e bad.h5 ]"

# [output] particles_after: the frames from that time on only, the same bits as the full run's.
OMP_NUM_THREADS=1 "$bin/dpm-run" -q small.toml -o after.h5 --set "output.particles_after=0.4 s"
first=$(h5dump -d /particles/all/position/time after.h5 | grep -o '(0): [0-9.e-]*' | cut -d' ' -f2)
check "particles_after keeps frames from 0.4 s (first at $first)" \
  "awk -v t=$first 'BEGIN { exit !(t >= 0.4 - 1e-9 && t < 0.4 + 0.002 + 1e-9) }'"
check "particles_after: the last frame as in the full run" \
  "h5dump -y -o a.txt -d /particles/all/position/value -s 250,0,0 -c 1,300,3 full.h5 >/dev/null &&
   h5dump -y -o b.txt -d /particles/all/position/value -s 50,0,0 -c 1,300,3 after.h5 >/dev/null &&
   [ -s a.txt ] && cmp -s a.txt b.txt"

# Bad input: exit 2, nothing written.
sed 's/count = 300/count = 300\nshape = "cube"/' small.toml >bad.toml
"$bin/dpm-run" -q bad.toml -o bad.h5 2>err.txt
status=$?
check "unknown key exits 2 ($status)" "[ $status -eq 2 ] && grep -q 'bad.toml: line' err.txt && [ ! -e bad.h5 ] && [ ! -e bad.h5.partial ]"
"$bin/dpm-run" -q small.toml -o full.h5 2>err.txt
check "no overwrite without --force" "[ $? -eq 2 ] && grep -q -- '--force' err.txt"
"$bin/dpm-run" -q missing.toml 2>/dev/null
check "missing scene exits 2" "[ $? -eq 2 ]"
"$bin/dpm-run" --check "$2/demo.toml" >/dev/null 2>&1
check "demo scene checks" "[ $? -eq 0 ]"

echo "dpm-run cli: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
