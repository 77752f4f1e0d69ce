#!/bin/bash
# The study's impact sweep (docs/model.md §2) on the full-size bed (188 x 62 PD,
# 24 PD deep, ~300k particles): peak acceleration and penetration depth at
# impact speeds 0.5, 1, 1.4, 2, 3 m/s. The bed is prepared once (about an
# hour on 2 cores) and then loaded from the bed cache. Not part of CI.
#
#   scripts/impact_sweep.sh [BUILD_DIR] [OUT_DIR] [--set KEY=VALUE ...]
# e.g. a medium bed: scripts/impact_sweep.sh build runs/impact --set bed_length_pd=60 --set bed_width_pd=60
set -euo pipefail
BUILD=${1:-build}; OUT=${2:-runs/impact_sweep}; shift $(( $# >= 2 ? 2 : $# )) || true
SC=$BUILD/scincus
export SCINCUS_PLUGIN_PATH=${SCINCUS_PLUGIN_PATH:-$BUILD/plugins}
mkdir -p "$OUT"
echo "impact_speed_m_s,peak_acceleration_g,peak_time_s,penetration_depth_m,particles,packing_fraction,wall_s" > "$OUT/sweep.csv"
for v in 0.5 1 1.4 2 3; do
  "$SC" run scenes/impact_sphere.yaml --set bed_length_pd=188 --set bed_width_pd=62 --set fill_pd=24 \
    --set impact_speed_m_s=$v "$@" --out "$OUT/v$v" --quiet
  python3 - "$OUT/v$v/summary.json" "$v" >> "$OUT/sweep.csv" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print(",".join(str(x) for x in [sys.argv[2], s.get("peak_acceleration_g"), s.get("peak_acceleration_time_s"),
      s.get("penetration_depth_m"), s.get("particles"), s.get("packing_fraction"), s.get("wall_s")]))
PY
  tail -1 "$OUT/sweep.csv"
done
