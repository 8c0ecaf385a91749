#!/usr/bin/env bash
# The granulation quantities of the validation campaign (Table 7.5, section 7.4.1, Fig. 7.5) on
# the small granulator: sfb-validate's mean and sigma of the diameters at the end and their
# changes over the run, no_growth_fraction and growth_share_first_3cm equal what granulate
# computes from the same run (its PSD, its per-particle diameters and its exact deposition map)
# to round-off.
# Usage: granulation_quantities.sh BIN_DIR SOURCE_DIR
set -u
bin=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
fail=0
cat >cases.toml <<TOML
format = "sfb-validation 1"
[[case]]
name = "gran"
scene = "$src/scenes/granulator_small.toml"
TOML
for q in mean_diameter_end sigma_diameter_end mean_diameter_growth sigma_diameter_change \
  no_growth_fraction growth_share_first_3cm; do
  printf '[[quantity]]\ncase = "gran"\nname = "%s"\n' "$q" >>cases.toml
done
"$bin/dpm-run" -q "$src/scenes/granulator_small.toml" -o run.h5 >/dev/null 2>&1 &&
  "$bin/granulate" -q run.h5 -o growth.h5 >/dev/null &&
  "$bin/sfb-validate" -q case cases.toml gran --run run.h5 -o summary.toml ||
  { echo "FAIL: the run, granulate or sfb-validate"; exit 1; }
values() {  # values DATASET: granulate's numbers, one per line
  local out="v_${1//\//_}.txt"
  h5dump -y -m %.17g -o "$out" -d "/measurements/granulation/$1" growth.h5 >/dev/null &&
    tr -s ', ' '\n\n' <"$out" | grep -v '^$'
}
summary() {  # summary NAME: sfb-validate's value
  awk -v q="\"$1\"" '$1 == "name" { n = $3 } n == q && $1 == "value" { print $3; exit }' summary.toml
}
close() {  # close WHAT A B: equal to a relative 1e-9
  if awk -v a="$2" -v b="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; m = (b < 0 ? -b : b);
      exit !(a != "" && b != "" && d <= 1e-9 * (m > 1e-300 ? m : 1e-300) + 1e-15) }'; then
    echo "  $1: $2 (granulate $3)"
  else
    echo "FAIL: $1: sfb-validate $2, granulate $3"; fail=$((fail + 1))
  fi
}
mm() { awk '{ printf "%.17g", 1e3 * $1 }'; }  # granulate writes m, the summary mm
close sigma_diameter_end "$(summary sigma_diameter_end)" "$(values psd/sd_after | mm)"
close mean_diameter_end "$(summary mean_diameter_end)" "$(values psd/mean_after | mm)"
difference() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.17g", a - b }'; }
close mean_diameter_growth "$(summary mean_diameter_growth)" \
  "$(difference "$(values psd/mean_after | mm)" "$(values psd/mean_before | mm)")"
close sigma_diameter_change "$(summary sigma_diameter_change)" \
  "$(difference "$(values psd/sd_after | mm)" "$(values psd/sd_before | mm)")"
paste <(values per_particle/diameter_initial) <(values per_particle/diameter_final) >d.txt
close no_growth_fraction "$(summary no_growth_fraction)" \
  "$(awk '{ n++; if (!($2 > $1)) s++ } END { printf "%.17g", s / n }' d.txt)"
values droplets/z_edges >z.txt
values droplets/deposited_mass >m.txt
nx=$(($(wc -l <m.txt) / ($(wc -l <z.txt) - 1)))
share=$(awk -v nx="$nx" 'NR == FNR { z[NR - 1] = $1; next }
  { k = int((FNR - 1) / nx); all += $1; if (z[k + 1] <= 0.03 + 1e-12) below += $1 }
  END { printf "%.17g", below / all }' z.txt m.txt)
close growth_share_first_3cm "$(summary growth_share_first_3cm)" "$share"
[ "$fail" -eq 0 ] && echo "granulation quantities: all equal"
[ "$fail" -eq 0 ]
