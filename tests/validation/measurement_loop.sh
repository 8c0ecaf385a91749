#!/usr/bin/env bash
# The like-for-like loop end to end: a validation case with `measurements = true` on the small
# spout bed runs through validation/Snakefile (dpm-run, then validation/scripts/measure_case.sh:
# sfb-camera -> particle-detect, piv; pept-process synth -> track), and its summary holds every
# technique quantity as a finite number within the bounds below (set from the techniques' own
# verification, docs/particle-detect.md, docs/piv.md, docs/pept-process.md).
# Usage: measurement_loop.sh BIN_DIR SOURCE_DIR
set -u
bin=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
command -v snakemake >/dev/null || { echo "skipped: snakemake is not installed"; exit 77; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
quantities=(detection_eps_2d_rms detection_eps_3d_bias detection_eps_3d_rms piv_v_x_rms
  piv_v_z_bias piv_v_z_rms eps_s_vs_field_bias eps_s_vs_field_rms flux_vs_field_bias
  flux_vs_field_rms wall_eps_s_vs_field_rms wall_flux_vs_field_rms pept_map_v_z_rms
  pept_window_v_z_rms)
{
  cat <<TOML
format = "sfb-validation 1"
[[case]]
name = "loop"
scene = "$src/scenes/small_spout.toml"
set = ["run.duration=0.8 s", "output.particles=250 Hz", "output.particles_after=0.2 s",
       "output.fields=250 Hz", "output.average_after=0.2 s"]
measurements = true
skip = "0.2 s"
TOML
  for q in "${quantities[@]}"; do printf '[[quantity]]\ncase = "loop"\nname = "%s"\n' "$q"; done
} >cases.toml
snakemake --snakefile "$src/validation/Snakefile" --cores 2 -j 1 -d "$dir" "$dir/summaries/loop.toml" \
  --config cases="$dir/cases.toml" bin="$bin" runs="$dir/runs" summaries="$dir/summaries" \
  csv="$dir/results.csv" doc="$dir/doc.md" cost_doc= >snakemake.log 2>&1 ||
  { tail -30 snakemake.log; cat runs/loop/measure_log.txt 2>/dev/null | tail; echo "FAIL: the workflow"; exit 1; }
for f in camera detection piv; do
  "$bin/sfb-inspect" "runs/loop/$f.h5" >/dev/null || { echo "FAIL: $f.h5 fails the schema check"; exit 1; }
done
python3 - summaries/loop.toml "${quantities[@]}" <<'PY'
import math, sys, tomllib
with open(sys.argv[1], "rb") as f:
    s = tomllib.load(f)
values = {v["name"]: v for v in s.get("value", [])}
bounds = {"detection_eps_2d_rms": 0.15, "detection_eps_3d_bias": 0.05, "detection_eps_3d_rms": 0.15,
          "piv_v_z_rms": 0.5, "piv_v_x_rms": 0.5, "eps_s_vs_field_rms": 0.2,
          "pept_map_v_z_rms": 0.5}
fail = 0 if s["status"] == "complete" else 1
for q in sys.argv[2:]:
    v = values.get(q, {})
    x, u = v.get("value", math.nan), v.get("uncertainty", math.nan)
    print(f"  {q:22} {x!r} +- {u!r} {v.get('unit', '')} {v.get('note', '')}")
    if not (isinstance(x, float) and math.isfinite(x) and isinstance(u, float) and math.isfinite(u)):
        print(f"FAIL: {q} is not measured"); fail += 1
    elif q in bounds and abs(x) > bounds[q]:
        print(f"FAIL: {q} = {x} beyond {bounds[q]}"); fail += 1
sys.exit(1 if fail else 0)
PY
