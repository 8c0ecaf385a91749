#!/usr/bin/env bash
# Bad input to granulate ends with exit status 2, one message naming the file and place, and no
# output left behind; a good run passes the schema check. Usage: granulate_bad_input.sh BIN_DIR MAKER
set -u
bin=$1
maker=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../cli/expect_lib.sh"
expect() { expect_tool granulate "$@"; }  # expect STATUS PATTERN -- ARGS...

"$maker" "$dir/run.h5" || { echo "FAIL: make_growth_history"; exit 1; }
"$maker" "$dir/dry.h5" --no-droplets || { echo "FAIL: make_growth_history --no-droplets"; exit 1; }
echo "not hdf5" >"$dir/fake.h5"

expect 2 "dry.h5: /observables/droplets: .*no droplet observables" -- "$dir/dry.h5" -o "$dir/out.h5"
expect 2 "fake.h5: expected an HDF5 file" -- "$dir/fake.h5" -o "$dir/out.h5"
expect 2 "missing.h5" -- "$dir/missing.h5" -o "$dir/out.h5"
expect 2 "\-\-period: expected a positive multiple of the frame interval 0.002 s" -- "$dir/run.h5" -o "$dir/out.h5" --period 0.003
expect 2 "\-\-period: expected at most the record length" -- "$dir/run.h5" -o "$dir/out.h5" --period 1
expect 2 "\-\-compare-periods" -- "$dir/run.h5" -o "$dir/out.h5" --compare-periods 0.005
expect 2 "\-\-track: expected particle indices 0 .. 2, found 7" -- "$dir/run.h5" -o "$dir/out.h5" --track 7
expect 2 "\-\-cell" -- "$dir/run.h5" -o "$dir/out.h5" --cell 0 0.005
expect 2 "\-\-spout-x" -- "$dir/run.h5" -o "$dir/out.h5" --spout-x 0.01 0.005
expect 2 "required" -- "$dir/run.h5"
: >"$dir/plotsfile"
expect 2 "plotsfile: \-\-plots: expected a directory" -- "$dir/run.h5" -o "$dir/out.h5" --plots "$dir/plotsfile"
expect 0 "" -- "$dir/run.h5" -o "$dir/out.h5" --plots "$dir/out_plots"
# A good run: output passes the schema check, plots exist, existing output is kept without --force.
"$bin/granulate" "$dir/run.h5" -o "$dir/keep.h5" --plots "$dir/plots" -q >"$dir/summary.txt" ||
  { echo "FAIL: good run"; fail=$((fail + 1)); }
grep -q "balanced" "$dir/summary.txt" || { echo "FAIL: summary: $(cat "$dir/summary.txt")"; fail=$((fail + 1)); }
[ -s "$dir/plots/psd.png" ] && [ -s "$dir/plots/growth_fraction.png" ] ||
  { echo "FAIL: plots missing: $(ls "$dir/plots")"; fail=$((fail + 1)); }
"$bin/sfb-inspect" "$dir/keep.h5" >/dev/null || { echo "FAIL: sfb-inspect on granulate output"; fail=$((fail + 1)); }
"$bin/sfb-inspect" "$dir/run.h5" >/dev/null || { echo "FAIL: sfb-inspect on the droplet observables"; fail=$((fail + 1)); }
before=$(md5sum <"$dir/keep.h5")
"$bin/granulate" "$dir/run.h5" -o "$dir/keep.h5" >/dev/null 2>&1
status=$?
if [ "$status" -ne 2 ] || [ "$(md5sum <"$dir/keep.h5")" != "$before" ]; then
  echo "FAIL: overwrite without --force: status $status"; fail=$((fail + 1))
else pass=$((pass + 1)); fi
"$bin/granulate" "$dir/run.h5" -o "$dir/keep.h5" --force >/dev/null || { echo "FAIL: --force"; fail=$((fail + 1)); }
"$bin/granulate" --version | grep -q "sfb" || { echo "FAIL: --version"; fail=$((fail + 1)); }
"$bin/granulate" --help | grep -q "peak-rate" || { echo "FAIL: --help"; fail=$((fail + 1)); }

echo "granulate bad input: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
