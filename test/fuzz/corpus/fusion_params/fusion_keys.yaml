method: full_mirror
window: 10
lag: 5
mu: 0.1
sigma: 0.1
joint_speed_sigmas: [0.35, 0.35, 0.35, 0.40, 0.60, 0.90, 0.40, 0.60, 0.90,
                     0.35, 0.55, 0.80, 0.35, 0.55, 0.80]
sigma_scale: 1.0
dynamic_noise_floor: 0.02
sensor_jitter_at_2m: 0.02
kalman:
  reference_step: 0.05
  position_process_noise: 0.1
  velocity_process_noise: 2.0
  measurement_noise: 0.07
  velocity_decay: 0.8
  gate: 2.0
measurement_depth_exponent: 2.0
inferred_noise_scale: 10.0
kalman_hypothesis: updated
render_width: 160
max_gap: 1.0
max_jump_back: 1.0
max_coast: 0.3
back_view_angle: 120.0
labelling_cost: 50.0
knee_flexion: 0.04
side_on_angle: 60.0
relabel_votes: 3.0
relabel_decay: 0.8
knees_of_consensus: 1
tracking:
  association_gate: 0.4
  min_sensors_to_start: 0
  start_frames: 2
  track_max_coast: 1.0
  max_tracks: 8
