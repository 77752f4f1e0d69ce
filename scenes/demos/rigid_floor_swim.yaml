# Teaching demo: the study's robot on a rigid floor (docs/model.md §6.7), seen in
# perspective, with the overlay (running speed, wave efficiency, centre of
# mass x(t), joint angles). Isotropic friction: the body wave slips and the
# robot barely moves (it drifts backward); compare anisotropic friction with
#   scincus run scenes/demos/rigid_floor_swim.yaml --set forward_to_lateral=0.3
# Writes DIR/camera.mp4 (10 s, 30 fps, 1280x720) and DIR/camera/frame_*.png
# (every 30th frame: one still per simulated second).
name: rigid_floor_swim
params:
  frequency_hz: 0.5
  cycles: 5
  friction: 0.3
  forward_to_lateral: 1.0
world:
  dt_s: 1.0e-3
  duration_s: ${cycles / frequency_hz}
robot:
  type: segmented
  segments: 7
  motion: free_heave
  center_m: [0, 0, 0.027]
gait:
  type: traveling_wave
  frequency_hz: ${frequency_hz}
  A_over_lambda: 0.2
contacts:
  rigid_floor:
    friction: ${friction}
    forward_to_lateral: ${forward_to_lateral}
sensors:
  swim_summary: {rate_hz: 200}
  camera:
    rate_hz: 30
    view: perspective
    position_m: [0.05, -0.55, 0.42]
    target_m: [-0.02, 0, 0.0]
    fov_deg: 45
    video: true
    png_every: 30
    overlay_label: "rigid floor, isotropic friction"
  snapshots: {rate_hz: 30}
