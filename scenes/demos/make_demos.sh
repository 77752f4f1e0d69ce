#!/bin/sh
# Builds the teaching videos of docs/rendering.md: renders take seconds, the granular
# demos first run their reduced swims (about an hour each on one thread; scenes/demos/README.md).
#   scenes/demos/make_demos.sh [rigid_floor] [subsurface_top] [surface_vs_buried]
#                              [rigid_vs_granular] [impact_side]     (default: all)
# SCINCUS names the `scincus` program (default build/scincus); OUT the folder
# for runs and videos (default runs/demos). The granular runs take minutes
# each on 2 cores; their beds are prepared once and then come from the bed cache.
set -eu
SCINCUS=${SCINCUS:-build/scincus}
OUT=${OUT:-runs/demos}
mkdir -p "$OUT"
demos=${*:-rigid_floor subsurface_top surface_vs_buried rigid_vs_granular impact_side}

for demo in $demos; do
  echo "== $demo"
  case $demo in
    rigid_floor)
      # the camera sensor during the run: perspective, overlay, 10 s video
      "$SCINCUS" run scenes/demos/rigid_floor_swim.yaml --out "$OUT/rigid_floor"
      cp "$OUT/rigid_floor/camera.mp4" "$OUT/rigid_floor.mp4" ;;
    subsurface_top)
      # docs/model.md §6.1 seen from above: the particles above the robot cut away. The robot
      # buried 2 cm deep (its top; the study's depth is 4 cm): the run surface_vs_buried shares,
      # so the granular demos cost two reduced swims, not three
      [ -d "$OUT/buried" ] || "$SCINCUS" run scenes/subsurface_swim_reduced.yaml --set depth_m=0.02 \
        --set sensors.snapshots.rate_hz=30 --out "$OUT/buried"
      "$SCINCUS" render "$OUT/buried" --view top --cutaway hide --xray --no-png \
        --video "$OUT/subsurface_top.mp4" ;;
    surface_vs_buried)
      # docs/model.md §6.8: laid on the surface against buried 2 cm deep (less than the robot's height)
      [ -d "$OUT/surface" ] || "$SCINCUS" run scenes/surface_swim_reduced.yaml --set sensors.snapshots.rate_hz=30 \
        --out "$OUT/surface"
      [ -d "$OUT/buried" ] || "$SCINCUS" run scenes/subsurface_swim_reduced.yaml --set depth_m=0.02 \
        --set sensors.snapshots.rate_hz=30 --out "$OUT/buried"
      "$SCINCUS" render "$OUT/surface" "$OUT/buried" --view perspective --cutaway fade \
        --label "surface start" --label "buried 2 cm" --title "surface vs buried start" \
        --no-png --video "$OUT/surface_vs_buried.mp4" ;;
    rigid_vs_granular)
      # docs/model.md §6.6 against §6.7: the same gait on a rigid floor and on a granular surface
      "$SCINCUS" run scenes/rigid_floor_isotropic.yaml --set frequency_hz=1 --set cycles=3 \
        --set sensors.snapshots.rate_hz=30 --out "$OUT/rigid"
      [ -d "$OUT/surface" ] || "$SCINCUS" run scenes/surface_swim_reduced.yaml \
        --set sensors.snapshots.rate_hz=30 --out "$OUT/surface"
      "$SCINCUS" render "$OUT/rigid" "$OUT/surface" --view perspective \
        --label "rigid floor" --label "granular surface" --title "rigid floor vs granular surface" \
        --no-png --video "$OUT/rigid_vs_granular.mp4" ;;
    impact_side)
      # docs/model.md §2: the sphere hits the bed, side view cut through its centre, coloured by speed
      "$SCINCUS" run scenes/impact_sphere.yaml --set sensors.snapshots.rate_hz=2000 --out "$OUT/impact"
      "$SCINCUS" render "$OUT/impact" --view side --cutaway hide --color speed --speed-max 0.5 \
        --fps 25 --no-png --video "$OUT/impact_side.mp4" ;;
    *) echo "unknown demo '$demo'" >&2; exit 2 ;;
  esac
done
