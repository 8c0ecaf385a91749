#!/usr/bin/env bash
# One validation case (validation/Snakefile, rule case): the case's run as a sweep point
# (workflows/scripts/run_point.sh: dpm-run, continued from a checkpoint or kept if complete,
# then sapdf --regime), for a case with measurements the lab's techniques on it
# (measure_case.sh; BED is its scene's bed, - for none), then the case's summary.
# Usage: run_case.sh BIN CASES NAME SCENE RUN_DIR SUMMARY SKIP U_MF THREADS BED [--set K=V] [--sapdf OPT]...
set -u
bin=$1 cases=$2 name=$3 scene=$4 dir=$5 summary=$6 skip=$7 u_mf=$8 threads=$9 bed=${10}
shift 10
here=$(cd "$(dirname "$0")" && pwd)
bash "$here/../../workflows/scripts/run_point.sh" "$bin" "$scene" "$dir" "$name" 1 "$skip" "$u_mf" \
  "$threads" "$@" || exit $?
measurements=()
if [ "$bed" != - ] && h5dump -d /parameters/status "$dir/run.h5" 2>/dev/null | grep -q '"complete'; then
  bash "$here/measure_case.sh" "$bin" "$scene" "$dir" "$skip" "$threads" "$bed" "$@" || exit 1
  measurements=(--measurements "$dir")
fi
exec "$bin/sfb-validate" -q case "$cases" "$name" --run "$dir/run.h5" \
  --spectrum "$dir/spectrum.h5" --threads "$threads" -o "$summary" --force \
  ${measurements[@]+"${measurements[@]}"}
