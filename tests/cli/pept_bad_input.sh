#!/usr/bin/env bash
# Bad input to pept-process ends with exit status 2, one message naming the file and place,
# and no output file left behind. Usage: pept_bad_input.sh BIN_DIR SOURCE_DIR
set -u
bin=$1 src=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/expect_lib.sh"
expect() { expect_tool pept-process "$@"; }  # expect STATUS PATTERN -- ARGS...

header='Birmingham Positron Imaging Centre
Columns are formatted as [t, x1, y1, x2, y2]

Separation=   600
f(opt) :  0.050      Displacement parameters :    300,   400,  1500
Fixed slices:    250 events/slice,    1 locations/slice
'
: >"$dir/empty.csv"
printf '0,1,2,3,4,5\n0.1,1,2,3,4,5\n' >"$dir/six.csv"
printf 't,x,y,z\n0,0.1,0.2,0.3\n0.2,0.1,0.2,0.3\n0.1,0.1,0.2,0.3\n' >"$dir/unsorted.csv"
printf '0,0.1,0.2,0.3\n0.1,0.1,nan,0.3\n' >"$dir/nan.csv"
printf 'f(opt) :  0.050\nFixed slices:    250 events/slice\n\n0.0\t190.0\t168.7\t346.3\t142.8\n' >"$dir/nosep.txt"
{ printf '%s\n' "$header"; echo "0.0 190.0 168.7 346.3"; } >"$dir/adac4.txt"
{ printf '%s\n' "$header"; for i in $(seq 1 10); do echo "$i.0 190.0 168.7 346.3 142.8"; done; } >"$dir/short.txt"
{ printf '%s\n' "$header"; for i in $(seq 1 600); do
    echo "$i.0 $((200 + i % 97)).0 $((150 + i % 89)).0 $((300 - i % 83)).0 $((250 - i % 79)).0"; done; } >"$dir/good.txt"
# Lines all perpendicular to the screens: parallel, so no two meet (no cutpoint, no point).
{ printf '%s\n' "$header"; for i in $(seq 1 600); do
    echo "$i.0 $((200 + i % 97)).0 $((150 + i % 89)).0 $((200 + i % 97)).0 $((150 + i % 89)).0"; done; } >"$dir/parallel.txt"
{ for i in $(seq 0 99); do echo "0.0$((i / 10))$((i % 10)),0.1,0.2,0.$((10 + i % 7))"; done; } >"$dir/pos.csv"
echo "not hdf5" >"$dir/fake.h5"

# The issue's four: wrong column count, unsorted times, an empty file, a screen separation missing.
expect 2 "six.csv: line 1: expected positions .*7 columns" -- track "$dir/six.csv" -o "$dir/out.h5"
expect 2 "unsorted.csv: line 4: expected increasing times" -- track "$dir/unsorted.csv" -o "$dir/out.h5"
expect 2 "empty.csv: expected a table of numbers" -- track "$dir/empty.csv" -o "$dir/out.h5"
printf '0,0.1,0.2,0.3\n' >"$dir/one.csv"
expect 2 "one.csv: expected a track of at least 2 positions, found 1" -- track "$dir/one.csv" -o "$dir/out.h5"
expect 2 "nosep.txt: header: expected a 'Separation= <mm>' line" -- locate "$dir/nosep.txt" -o "$dir/out.h5"
expect 2 "adac4.txt: line 8: expected 5 columns t x1 y1 x2 y2" -- locate "$dir/adac4.txt" -o "$dir/out.h5"
expect 2 "nan.csv: line 2, column 3: expected a finite number" -- track "$dir/nan.csv" -o "$dir/out.h5"
expect 2 "short.txt: no location: expected at least 250" -- locate "$dir/short.txt" -o "$dir/out.h5"
expect 2 "pos.csv: expected lines of response, found located positions" -- locate "$dir/pos.csv" -o "$dir/out.h5"
expect 2 "cannot open the file" -- track "$dir/missing.csv" -o "$dir/out.h5"
expect 2 "fake.h5: expected an HDF5 file" -- track "$dir/fake.h5:/measurements/pept/located" -o "$dir/out.h5"
expect 2 "name the group inside the file" -- track "$dir/fake.h5" -o "$dir/out.h5"
# Options.
expect 2 "\-\-axes: expected the lab axes" -- locate "$dir/good.txt" -o "$dir/out.h5" --axes xxz
expect 2 "\-\-fopt: expected a fraction" -- locate "$dir/good.txt" -o "$dir/out.h5" --fopt 0
expect 2 "\-\-overlap: expected an overlap smaller" -- locate "$dir/good.txt" -o "$dir/out.h5" --overlap 250
expect 2 "\-\-tracers: expected 2 to 6 tracers" -- locate "$dir/good.txt" -o "$dir/out.h5" --tracers 7
expect 2 "\-\-tracers: expected 2 to 6 tracers" -- locate "$dir/good.txt" -o "$dir/out.h5" --tracers 0
expect 2 "\-\-cluster-radius: expected a positive distance" -- locate "$dir/good.txt" -o "$dir/out.h5" --tracers 2 --cluster-radius 0
expect 2 "parallel.txt: no tracer found" -- locate "$dir/parallel.txt" -o "$dir/out.h5" --tracers 2
expect 2 "\-\-fov-z: expected ZMIN < ZMAX" -- track "$dir/pos.csv" -o "$dir/out.h5" --fov-z 0.3 0.1
expect 2 "\-\-box: expected XMIN < XMAX" -- track "$dir/pos.csv" -o "$dir/out.h5" --box 0 1 0 1 1 0
expect 2 "\-\-cutoff: expected a positive" -- track "$dir/pos.csv" -o "$dir/out.h5" --cutoff -1
expect 2 "\-\-hist-range: expected 0 < TMIN < TMAX" -- track "$dir/pos.csv" -o "$dir/out.h5" --hist-range 5 1
expect 2 "\-\-time-unit: expected a time unit" -- track "$dir/pos.csv" -o "$dir/out.h5" --time-unit kg
expect 2 "\-\-format: expected auto" -- track "$dir/pos.csv" -o "$dir/out.h5" --format xyz
expect 2 "\-\-cells: expected --box" -- track "$dir/pos.csv" -o "$dir/out.h5" --cells 2 2 2
expect 2 "expected the tracer's path as FILE.h5:/particles/GROUP" -- synth "$dir/pos.csv" -o "$dir/out.h5"
expect 2 "fake.h5: expected an HDF5 file" -- synth "$dir/fake.h5:/particles/all" --id 1 -o "$dir/out.h5"
expect 2 "required" -- track "$dir/pos.csv"
expect 2 "A subcommand is required" -- 
expect 2 "no/such/dir" -- track "$dir/pos.csv" -o "$dir/no/such/dir/out.h5"
expect 0 "" -- track "$dir/pos.csv" -o "$dir/out.h5" --no-cycles
expect 0 "" -- locate "$dir/good.txt" -o "$dir/out.h5" --sample 100
# compare needs a track result and a truth.
"$bin/pept-process" locate "$dir/good.txt" -o "$dir/loc.h5" --sample 100 -q >/dev/null
expect 2 "loc.h5: /measurements/pept: expected the output of pept-process track" -- compare "$dir/loc.h5" "$dir/loc.h5" -o "$dir/out.h5"
# An existing result is not replaced without --force, and is left intact.
"$bin/pept-process" track "$dir/pos.csv" -o "$dir/keep.h5" -q >/dev/null
before=$(md5sum <"$dir/keep.h5")
"$bin/pept-process" track "$dir/pos.csv" -o "$dir/keep.h5" >/dev/null 2>&1
status=$?
if [ "$status" -ne 2 ] || [ "$(md5sum <"$dir/keep.h5")" != "$before" ]; then
  echo "FAIL: overwrite without --force: status $status"; fail=$((fail + 1))
else pass=$((pass + 1)); fi
"$bin/pept-process" track "$dir/pos.csv" -o "$dir/keep.h5" --force >/dev/null || { echo "FAIL: --force"; fail=$((fail + 1)); }
"$bin/pept-process" --version | grep -q "sfb" || { echo "FAIL: --version"; fail=$((fail + 1)); }
"$bin/pept-process" track --help | grep -q "cutoff" || { echo "FAIL: --help"; fail=$((fail + 1)); }
"$bin/sfb-inspect" "$dir/keep.h5" >/dev/null || { echo "FAIL: sfb-inspect on pept-process output"; fail=$((fail + 1)); }
# A last line cut off by the end of the file (a stopped acquisition) is dropped with a warning
# naming it; --strict refuses it. A bad line that is not the last, or ends with a line end, is
# refused either way.
{ cat "$dir/good.txt"; printf '601.0 250.0 17'; } >"$dir/cut.txt"
{ cat "$dir/good.txt"; printf '601.0 250.0 170.0 300.0 1e'; } >"$dir/cut2.txt"
{ cat "$dir/good.txt"; printf '601.0 250.0 17\n602.0 250.0 170.0 300.0 200.0\n'; } >"$dir/mid.txt"
expect 0 "cut.txt: line 608: the last line is incomplete (3 of 5 columns" -- locate "$dir/cut.txt" -o "$dir/out.h5" --sample 100
expect 0 "cut2.txt: line 608: the last line is incomplete (column 5 '1e'" -- locate "$dir/cut2.txt" -o "$dir/out.h5" --sample 100
expect 2 "cut.txt: line 608: expected 5 columns, found 3" -- locate "$dir/cut.txt" -o "$dir/out.h5" --sample 100 --strict
expect 2 "mid.txt: line 608: expected 5 columns, found 3" -- locate "$dir/mid.txt" -o "$dir/out.h5" --sample 100
{ cat "$dir/good.txt"; printf '601.0 250.0 17\n'; } >"$dir/ended.txt"
expect 2 "ended.txt: line 608: expected 5 columns, found 3" -- locate "$dir/ended.txt" -o "$dir/out.h5" --sample 100
# map: a slab outside the simulation's box, a species it does not hold, a skip past its end.
"$bin/dpm-run" -q "$src/scenes/small_spout.toml" -o "$dir/sim.h5" --set "run.duration=0.02 s" \
  --set "output.particles=500 Hz" >/dev/null 2>&1 || { echo "FAIL: dpm-run for map"; fail=$((fail + 1)); }
expect 2 "--box: expected a region that meets the simulation's box (y 0..0.01 m)" -- \
  map "$dir/sim.h5" -o "$dir/out.h5" --box 0 0.05 0.036 0.048 0 0.2
expect 2 "--species: expected one of the run's species 0, found 2" -- map "$dir/sim.h5" -o "$dir/out.h5" --species 2
expect 2 "--skip: expected frames after the skip" -- map "$dir/sim.h5" -o "$dir/out.h5" --skip 1
expect 2 "sim.h5: /particles/none/position: expected the particles' position frames" -- \
  map "$dir/sim.h5:/particles/none" -o "$dir/out.h5"
# compare-maps: maps on two grids, a file without a map; a good pair writes its PNG.
"$bin/pept-process" -q map "$dir/sim.h5" -o "$dir/map_a.h5" --cells 3 1 6 --box 0 0.03 0 0.01 0 0.06 >/dev/null
"$bin/pept-process" -q map "$dir/sim.h5" -o "$dir/map_b.h5" --cells 3 1 4 --box 0 0.03 0 0.01 0 0.06 >/dev/null
expect 2 "B: expected a map on the grid of A (3 x 1 x 6 cells" -- compare-maps "$dir/map_a.h5" "$dir/map_b.h5" -o "$dir/out.h5"
expect 2 "sim.h5: /measurements/pept" -- compare-maps "$dir/map_a.h5" "$dir/sim.h5" -o "$dir/out.h5"
"$bin/pept-process" -q compare-maps "$dir/map_a.h5" "$dir/map_a.h5" --plot "$dir/same.png" >/dev/null &&
  [ "$(head -c 8 "$dir/same.png" | od -An -tx1 | tr -d ' ')" = "89504e470d0a1a0a" ] ||
  { echo "FAIL: compare-maps --plot"; fail=$((fail + 1)); }
# Standard input.
"$bin/pept-process" track - -o "$dir/stdin.h5" -q <"$dir/pos.csv" >/dev/null || { echo "FAIL: stdin"; fail=$((fail + 1)); }

echo "pept-process bad input: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
