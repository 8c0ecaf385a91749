#!/usr/bin/env bash
# PIV's accuracy against its cost on the thesis's case A: the synthetic camera recording of the
# validation case pseudo2d-A-measured (validation/scripts/measure_case.sh writes DIR/camera.h5),
# one piv run per setting, each vector against the near-wall beads' truth (sfb-camera-compare),
# beside the wall time per image pair. Prints a Markdown table.
# Usage: bench/piv_on_case_a.sh BIN_DIR DIR   (OMP_NUM_THREADS sets piv's threads)
set -u
bin=$1 dir=$2
[ -f "$dir/camera.h5" ] || { echo "piv_on_case_a.sh: no $dir/camera.h5 (run the case first)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "| windows | passes | mode | vectors compared | v_x rms [m/s] | v_z bias [m/s] | v_z rms [m/s] | wall ms per pair |"
echo "|---|---|---|---|---|---|---|---|"
while read -r windows passes mode; do
  options=(--window "$windows" --passes "$passes")
  [ "$mode" = deform ] && options+=(--deform)
  start=$(date +%s.%N)
  "$bin/piv" "$dir/camera.h5:/images/front" -o "$out/piv.h5" -q --force "${options[@]}" >"$out/piv.log" ||
    { echo "piv_on_case_a.sh: piv ${options[*]} failed" >&2; exit 1; }
  wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.6f", b - a }')
  pairs=$(h5dump -H -d /measurements/piv/displacement/time "$out/piv.h5" |
    sed -n 's/.*SIMPLE { ( \([0-9]*\) ).*/\1/p')
  "$bin/sfb-camera-compare" "$dir/camera.h5" --piv "$out/piv.h5" >"$out/compare.txt"
  awk -v w="$windows" -v p="$passes" -v m="$mode" -v wall="$wall" -v pairs="$pairs" '
    $1 == "v_x" { vx = $6 }
    $1 == "v_z" { bz = $3; vz = $6; n = $(NF - 1); sub(/^\(/, "", n) }
    END { printf "| %s | %s | %s | %s | %.4f | %+.4f | %.4f | %.1f |\n", w, p, m, n, vx, bz, vz,
          1e3 * wall / pairs }' "$out/compare.txt"
done <<'SETTINGS'
32 1 offset
32 2 offset
32 3 deform
64 1 offset
64,32 2 offset
64,32 2 deform
SETTINGS
