# The paper's trial (scenarios/paper_trial.yaml) in the short corridor, at QVGA: for tests only.
name: short_trial
world: short_corridor.yaml
robot: ../../../worlds/robots/pioneer2at.yaml
lighting: ../../../scenarios/lighting/daylight.yaml
kinect:
  resolution: qvga
  rate_hz: 15  # half the paper's rate: half the perception work per simulated second
navigation:
  follow_wall: {side: right, target_distance_m: 0.3, corridor_width_m: 2.5, look_ahead_m: 1.6}
  velocity: {max_linear_mps: 0.75}
start: {x_m: 0.8, y_m: -0.65, yaw_deg: 0}
success: {time_limit_s: 20, stuck_time_s: 8, stuck_progress_m: 0.2}
seed: 1
randomise:
  start_x_jitter_m: 0.2
  start_y_jitter_m: 0.05
  heading_jitter_deg: 3
  box_jitter_m: 0.1
