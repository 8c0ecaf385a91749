#!/usr/bin/env bash
# The like-for-like loop of a validation case (docs/validation.md "Measurement techniques on a
# known flow"): the lab's tools on the run's stretch after the skip, their files beside the run.
#   stagnant bed: the scene without gas, settled (0.5 s), the lab's calibration snapshot
#               (thesis 2.3.1)
#   camera:     sfb-camera, one frame per particle frame, with lamp flicker, uneven lighting,
#               noise and a white sheet; particle-detect corrected and calibrated on the stagnant
#               bed; piv with the particle flux (5.2)
#   PEPT:       16 tracers (ids spread over the bed), synthetic lines of response, located and
#               mapped on the gas grid by pept-process track
# Usage: measure_case.sh BIN SCENE DIR SKIP THREADS "PARTICLES DIAMETER DENSITY WIDTH DEPTH HEIGHT
#        NX NY NZ" [--set K=V] [--sapdf OPT]...   (the case's --set values but its run's length
#        and output go to the stagnant bed; --sapdf is ignored)
set -u
bin=$1 scene=$2 dir=$3 skip=$4 threads=$5
read -r particles diameter density width depth height nx ny nz <<<"$6"
shift 6
bed_sets=()
while [ $# -ge 2 ]; do
  case $1:$2 in
    --set:run.duration=* | --set:output.*) ;;
    --set:*) bed_sets+=(--set "$2") ;;
  esac
  shift 2
done
run=$dir/run.h5
log=$dir/measure_log.txt
export OMP_NUM_THREADS=$threads
: >"$log"
step() {  # step COMMAND...: run it into the log; stop the chain on failure
  echo "+ $*" >>"$log"
  "$@" -q --force >>"$log" 2>&1 || { echo "measure_case.sh: failed: $*" >&2; tail -5 "$log" >&2; exit 1; }
}
camera=(--pixel-size 5e-4 --area 16 --flicker 0.05 --lighting 0.3 --noise 1.5)

# The stagnant bed, settled: the calibration's snapshot (2.9, 2.13). Without a cap eps_max:
# capped at the packed fraction (2.10), a bed's packed areas can reach the target only whole,
# and the threshold falls to the background (docs/validation.md).
step "$bin/dpm-run" "$scene" -o "$dir/stagnant.h5" ${bed_sets[@]+"${bed_sets[@]}"} \
  --set effects.gas=false --set "run.duration=0.5 s" --set "output.particles=10 Hz"
step "$bin/sfb-camera" "$dir/stagnant.h5" -o "$dir/stagnant_camera.h5" --start 0.4 --duration 0.1 \
  --rate 250 "${camera[@]}"

step "$bin/sfb-camera" "$run" -o "$dir/camera.h5" --start "$skip" "${camera[@]}" --white-frames 20
step "$bin/particle-detect" "$dir/camera.h5:/images/front" -o "$dir/detection.h5" --area 16 \
  --white "$dir/camera.h5:/images/front_white" \
  --calibrate "$dir/stagnant_camera.h5:/images/front" \
  --particles "$particles" --particle-diameter "$diameter" --bed-width "$width" \
  --bed-depth "$depth"
step "$bin/piv" "$dir/camera.h5:/images/front" -o "$dir/piv.h5" --window 32 \
  --flux "$dir/detection.h5" --density "$density"

# The screens (0.59 x 0.47 m, 0.6 m apart) centred on the bed across and along, their lower edge
# 0.05 m below the distributor: a tracer at a screen's edge sends almost no pair into both.
offset=$(awk -v w="$width" -v d="$depth" 'BEGIN { printf "%.6g %.6g -0.05", w / 2 - 0.295, d / 2 - 0.3 }')
rm -f "$dir"/pept_*_synth.h5 "$dir"/pept_*_track.h5
for k in $(seq 0 15); do
  id=$(((2 * k + 1) * particles / 32))
  step "$bin/pept-process" synth "$run:/particles/all" --id "$id" --lors --start "$skip" \
    --offset $offset --seed $((k + 1)) -o "$dir/pept_${id}_synth.h5"
  step "$bin/pept-process" track "$dir/pept_${id}_synth.h5:/measurements/pept/lors" \
    -o "$dir/pept_${id}_track.h5" --box 0 "$width" 0 "$depth" 0 "$height" --cells "$nx" "$ny" "$nz"
done
