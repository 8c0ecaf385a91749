#!/usr/bin/env bash
# The validation campaign is reproducible: the short versions of its first cases and of the
# like-for-like loop (validation/short_cases.toml) run through validation/Snakefile into a
# temporary folder, and every value and uncertainty of their summaries equals the committed one
# (validation/summaries/short) to round-off (relative 1e-9). Minutes on 2 threads (validate tier).
# Usage: reproducible_short_cases.sh BIN_DIR SOURCE_DIR
set -u
bin=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
command -v snakemake >/dev/null || { echo "skipped: snakemake is not installed"; exit 77; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
cases=(umf-2.49mm-short pseudo2d-A-short pseudo2d-A-measured-short)
targets=()
for c in "${cases[@]}"; do targets+=("$dir/summaries/$c.toml"); done
snakemake --snakefile "$src/validation/Snakefile" --cores 2 -j 1 -d "$dir" "${targets[@]}" \
  --config cases="$src/validation/short_cases.toml" bin="$bin" runs="$dir/runs" \
  summaries="$dir/summaries" csv="$dir/results.csv" doc="$dir/doc.md" cost_doc= \
  >"$dir/snakemake.log" 2>&1 || { tail -30 "$dir/snakemake.log"; echo "FAIL: the workflow"; exit 1; }
python3 - "$src/validation/summaries/short" "$dir/summaries" "${cases[@]}" <<'PY'
import math, sys, tomllib
committed, fresh, names = sys.argv[1], sys.argv[2], sys.argv[3:]
fail = 0
for name in names:
    with open(f"{committed}/{name}.toml", "rb") as f:
        want = {v["name"]: v for v in tomllib.load(f).get("value", [])}
    with open(f"{fresh}/{name}.toml", "rb") as f:
        got = {v["name"]: v for v in tomllib.load(f).get("value", [])}
    if sorted(want) != sorted(got):
        print(f"FAIL: {name}: quantities {sorted(got)}, committed {sorted(want)}")
        fail += 1
        continue
    for q, w in want.items():
        g = got[q]
        for key in ("value", "uncertainty"):
            a, b = g.get(key, math.nan), w.get(key, math.nan)
            same = (math.isnan(a) and math.isnan(b)) or abs(a - b) <= 1e-9 * max(abs(b), 1e-300)
            if not same:
                print(f"FAIL: {name} {q} {key}: {a!r}, committed {b!r}")
                fail += 1
        if g.get("label", "") != w.get("label", ""):
            print(f"FAIL: {name} {q} label: {g.get('label')!r}, committed {w.get('label')!r}")
            fail += 1
    print(f"{name}: {len(want)} quantities compared")
sys.exit(1 if fail else 0)
PY
