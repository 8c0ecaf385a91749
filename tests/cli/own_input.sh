#!/usr/bin/env bash
# No tool replaces one of its own inputs, or a device or folder, not even with --force: exit
# status 2, the input intact, nothing left behind. A folder given as an input is named as one.
# Usage: own_input.sh BIN_DIR SCENE
set -u
bin=$1
scene=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
pass=0

# refuses PATTERN FILE TOOL ARGS...: exit 2, stderr matching PATTERN, FILE unchanged, no .partial.
refuses() {
  local pattern=$1 file=$2 before err status
  shift 2
  before=$(md5sum <"$file")
  err=$("$bin/$1" "${@:2}" 2>&1 >/dev/null)
  status=$?
  if [ "$status" -ne 2 ] || ! grep -q -- "$pattern" <<<"$err"; then
    echo "FAIL: $* -> status $status, stderr: $err"; fail=$((fail + 1))
  elif [ "$(md5sum <"$file")" != "$before" ] || ls "$dir"/*.partial >/dev/null 2>&1; then
    echo "FAIL: $* changed $file or left a .partial"; fail=$((fail + 1))
  else pass=$((pass + 1)); fi
}

"$bin/sfb-synth-signal" -o "$dir/dp.csv" --duration 2 --sine 3.2 150 >/dev/null
cp "$scene" "$dir/scene.toml"
{ for i in $(seq 0 99); do echo "0.0$((i / 10))$((i % 10)),0.1,0.2,0.$((10 + i % 7))"; done; } >"$dir/pos.csv"
mkdir "$dir/folder"

mine="is an input of this run"
refuses "$mine" "$dir/dp.csv" sapdf -q --force "$dir/dp.csv" -o "$dir/dp.csv"
refuses "$mine" "$dir/dp.csv" sapdf -q --force "$dir/dp.csv" -o "$dir/./dp.csv"
refuses "$mine" "$dir/scene.toml" dpm-run -q --force "$dir/scene.toml" -o "$dir/scene.toml"
refuses "$mine" "$dir/pos.csv" pept-process -q --force track "$dir/pos.csv" -o "$dir/pos.csv"
refuses "not a regular file" "$dir/dp.csv" sapdf -q --force "$dir/dp.csv" -o "$dir/folder"
refuses "is a folder" "$dir/dp.csv" sapdf -q "$dir/folder" -o "$dir/out.h5"
refuses "is a folder" "$dir/dp.csv" dpm-run -q "$dir/folder" -o "$dir/out.h5"

echo "own input: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
