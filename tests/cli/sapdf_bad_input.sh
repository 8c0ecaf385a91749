#!/usr/bin/env bash
# Bad input to sapdf ends with exit status 2, one message naming the file and place, and no
# output file left behind. Usage: sapdf_bad_input.sh BIN_DIR
set -u
bin=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/expect_lib.sh"
expect() { expect_tool sapdf "$@"; }  # expect STATUS PATTERN -- ARGS...

: >"$dir/empty.csv"
printf 'time,dp\n0,1\n0.001,abc\n' >"$dir/text.csv"
printf 'time,dp\n0,1\n0.001,nan\n' >"$dir/nan.csv"
{ echo "time,dp"; for i in $(seq 0 40); do echo "$i.0$((i % 3)),1"; done; } >"$dir/uneven.csv"
{ echo "time,dp"; for i in $(seq 0 9); do echo "0.00$i,1"; done; } >"$dir/short.csv"
{ for i in $(seq 0 99); do echo "$((i % 7))"; done; } >"$dir/onecol.txt"
{ echo "time,dp"; for i in $(seq 0 99); do echo "0.0$((i / 10))$((i % 10)),$((i % 7))"; done; } >"$dir/good.csv"
echo "not hdf5" >"$dir/fake.h5"

expect 2 "empty.csv: expected a table of numbers" -- "$dir/empty.csv" -o "$dir/out.h5"
expect 2 "text.csv: line 3, column 2: expected a number" -- "$dir/text.csv" -o "$dir/out.h5"
expect 2 "nan.csv: line 3, column 2: expected a finite number" -- "$dir/nan.csv" -o "$dir/out.h5"
expect 2 "uneven.csv: line .*uniformly sampled" -- "$dir/uneven.csv" -o "$dir/out.h5"
expect 2 "short.csv: expected at least 16 samples" -- "$dir/short.csv" -o "$dir/out.h5"
expect 2 "needs --rate" -- "$dir/onecol.txt" -o "$dir/out.h5"
expect 2 "cannot open the file" -- "$dir/missing.csv" -o "$dir/out.h5"
expect 2 "fake.h5: expected an HDF5 file" -- "$dir/fake.h5:/observables/x" -o "$dir/out.h5"
expect 2 "skipping" -- "$dir/good.csv" -o "$dir/out.h5" --skip 10
expect 2 "one of the two" -- "$dir/good.csv" -o "$dir/out.h5" --bin-width 1 --rescale-to 1
expect 2 "window" -- "$dir/good.csv" -o "$dir/out.h5" --segment 0.05 --window kaiser
expect 2 "overlap: expected --segment too" -- "$dir/good.csv" -o "$dir/out.h5" --overlap 0.3
# Without --segment the window applies to the whole record (it was silently rect).
"$bin/sapdf" "$dir/good.csv" -o "$dir/hann.h5" --window hann | grep -q "1 segment(s), hann window" ||
  { echo "FAIL: --window hann without --segment"; fail=$((fail + 1)); }
expect 2 "required" -- "$dir/good.csv"
# Option values out of range or not finite are refused, not taken as the default.
expect 2 "rate: expected a positive number, got '0'" -- "$dir/onecol.txt" -o "$dir/out.h5" --rate 0
expect 2 "rescale-to: expected a positive number" -- "$dir/good.csv" -o "$dir/out.h5" --rescale-to -7
expect 2 "fmax: expected a positive number" -- "$dir/good.csv" -o "$dir/out.h5" --fmax -5
expect 2 "column" -- "$dir/good.csv" -o "$dir/out.h5" --column 0
expect 2 "skip: expected a finite number, got 'inf'" -- "$dir/good.csv" -o "$dir/out.h5" --overlap 0.2 --skip inf
expect 2 "overlap: expected a finite number, got 'nan'" -- "$dir/good.csv" -o "$dir/out.h5" --overlap nan
expect 2 "no/such/dir" -- "$dir/good.csv" -o "$dir/no/such/dir/out.h5"
expect 0 "" -- "$dir/onecol.txt" -o "$dir/out.h5" --rate 100
# An existing result is not replaced without --force, and is left intact.
"$bin/sapdf" "$dir/good.csv" -o "$dir/keep.h5" -q >/dev/null
before=$(md5sum <"$dir/keep.h5")
"$bin/sapdf" "$dir/good.csv" -o "$dir/keep.h5" >/dev/null 2>&1
status=$?
if [ "$status" -ne 2 ] || [ "$(md5sum <"$dir/keep.h5")" != "$before" ]; then
  echo "FAIL: overwrite without --force: status $status"; fail=$((fail + 1))
else pass=$((pass + 1)); fi
"$bin/sapdf" "$dir/good.csv" -o "$dir/keep.h5" --force >/dev/null || { echo "FAIL: --force"; fail=$((fail + 1)); }
"$bin/sapdf" --version | grep -q "sfb" || { echo "FAIL: --version"; fail=$((fail + 1)); }
"$bin/sapdf" --help | grep -q "rescale-to" || { echo "FAIL: --help"; fail=$((fail + 1)); }
"$bin/sfb-inspect" "$dir/keep.h5" >/dev/null || { echo "FAIL: sfb-inspect on sapdf output"; fail=$((fail + 1)); }
"$bin/sfb-inspect" "$dir/fake.h5" >/dev/null 2>&1; [ $? -eq 2 ] || { echo "FAIL: sfb-inspect fake"; fail=$((fail + 1)); }

echo "sapdf bad input: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
