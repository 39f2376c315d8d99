# skeleton_fusion: parameters of the fusion core (FusionParams in
# include/skeleton_fusion/core/fusion_engine.h). fusion.launch loads it (params:=FILE), fuse_bag
# reads it (--params FILE). Units: metres, seconds. Every value is checked against its bounds
# wherever it is read (this file, the parameter server, dynamic_reconfigure), e.g. window
# 1..1000, mu 0..1, sigma above 0 up to 10: README.md, "Bounds of the parameters and files"
# lists them all. A value out of bounds, not finite or of the wrong type, an unknown key and a
# key given twice are refused naming the key and its line.

# kalman0 | kalman1 | viterbi_only | full (the paper's hypotheses with the package's noise terms,
# majority start and coasting limit) | full_mirror (full + mirrored sensor skeletons and the
# labelling cues) | paper (exactly the paper's method, see fusion_method.h). Default: full_mirror.
method: full_mirror

# Viterbi window M (frames) and lag of the smoothed output (frames, 0 <= lag < window).
window: 10
lag: 5

# Observation model (paper eq. 6): expected normalised XOR of a right skeleton and its spread.
mu: 0.1      # default 0.1
sigma: 0.1   # default 0.1

# Dynamic model (paper eq. 7): per-joint RMS speed per axis (m/s), times sigma_scale, plus the
# noise of both hypotheses in quadrature (see dynamic_model.h). Order: head, neck, torso,
# l_shoulder, l_elbow, l_hand, r_shoulder, r_elbow, r_hand, l_hip, l_knee, l_foot, r_hip,
# r_knee, r_foot.
joint_speed_sigmas: [0.35, 0.35, 0.35, 0.40, 0.60, 0.90, 0.40, 0.60, 0.90,
                     0.35, 0.55, 0.80, 0.35, 0.55, 0.80]
sigma_scale: 1.0            # default 1.0
dynamic_noise_floor: 0.02   # m, least noise of any hypothesis; default 0.02
sensor_jitter_at_2m: 0.02   # m, per-axis joint noise of a sensor at 2 m, grows with depth^2; default 0.02

# Kalman filter with rejection (paper section 3.6); values hold for a step of reference_step
# seconds and are rescaled to the real step.
kalman:
  reference_step: 0.05          # s, the paper's 20 Hz
  position_process_noise: 0.1   # m (paper: 100 mm)
  velocity_process_noise: 2.0   # m/s (paper: 100 mm per step)
  # m (paper: 200 mm). 70 mm measured best for full_mirror on scripts/benchmark_accuracy (all
  # 13 motions): 200 mm lets swapped and far-off joints into the filter (it averages them).
  measurement_noise: 0.07
  velocity_decay: 0.8           # per reference step (paper: 0.8)
  gate: 2.0                     # Mahalanobis gate g: 1, 2 or 3 (paper: 2)
# full_mirror only: each sensor's joint enters the filter with its own noise, measurement_noise
# times (z / 2 m)^measurement_depth_exponent (z: the joint's depth in that sensor, clamped at
# 0.5 m; Kinect-class depth error grows with z^2), times inferred_noise_scale for a joint NiTE
# inferred (confidence below 0.75) rather than tracked. 0 and 1 give the paper's single R.
measurement_depth_exponent: 2.0   # default 2
inferred_noise_scale: 10.0        # default 10
# Kalman hypothesis in the trellis: updated (the filter's estimate) or predicted.
kalman_hypothesis: updated

# Masks wider than this are shrunk by an integer factor before scoring (paper: 160x120).
render_width: 160
# A gap longer than max_gap re-initialises the filters; a stamp more than max_jump_back older
# than the last one (a bag looping) resets everything.
max_gap: 1.0        # s
max_jump_back: 1.0  # s
# With no sensor skeleton at all for longer than max_coast there is no estimate, and the filters
# start afresh from the sensors that see the person next (a prediction drifts, and would carry
# a wrong left/right labelling across the gap). Default 0.3 s.
max_coast: 0.3      # s

# full_mirror only. NiTE assumes a user who faces it, so a skeleton it mirrors faces its sensor:
# a sensor skeleton facing more than back_view_angle away from its sensor is a back view in the
# true left/right labelling. Hypotheses labelled against such a view cost labelling_cost each
# (the trellis), and a Kalman filter such views keep contradicting is mirrored.
# back_view_angle: 180 turns it off. Defaults 120 degrees, 50.
back_view_angle: 120.0  # degrees
labelling_cost: 50.0
# full_mirror only. Knees bend forward: a sensor skeleton whose knees are both bent by more
# than knee_flexion (m, along its facing) is labelled as it is, one with both bent as far
# backward is mirrored; either steers the labelling as a back view does. Side-on views are not
# judged. 0 turns it off. Default 0.04 m.
knee_flexion: 0.04  # m
# full_mirror only. People bend forward far more than they lean back: a sensor skeleton whose
# neck is more than trunk_lean (m, horizontal, along its facing) ahead of its hips is labelled
# as it is, one whose neck is as far behind them is mirrored (bending to the floor, squatting,
# reaching); when its knees say otherwise, neither counts. Side-on views are not judged. 0 turns
# it off. Default 0.25 m (about 30 degrees of a 0.5 m trunk).
trunk_lean: 0.25  # m
# full_mirror only. A view within side_on_angle of square to the torso is side-on (its knees are
# not judged). A Kalman filter is mirrored once the references' votes against its labelling (one
# per reference and frame, less one for each in favour, kept at relabel_decay per frame) exceed
# relabel_votes: about four frames of one back view. Defaults 60 degrees, 3, 0.8.
side_on_angle: 60.0  # degrees
relabel_votes: 3.0
relabel_decay: 0.8
# full_mirror only. 1: once the fusion follows a labelling, the knees are judged on the mean of
# the sensors' skeletons put in that labelling, so that one sensor's constant joint bias (NiTE
# places hips and knees a few cm off, differently per view) cannot pass for bent knees; 0: on
# each sensor's skeleton. Default 1.
knees_of_consensus: 1

# Several people (core/person_fusion.h): each sensor's skeletons are matched to the tracks on
# the joints whose label cannot swap (head, neck, torso, shoulder and hip centres).
tracking:
  # m; mean distance of those joints at most this for a skeleton to join a track, and for
  # several sensors' skeletons to be one new person. Default 0.4 m.
  association_gate: 0.4
  # Sensors that must agree for a new track to start; 0: a majority of the sensors in whose
  # image and range (0.5-4.5 m) the person stands, at least 1. Default 0.
  min_sensors_to_start: 0
  # Successive frames they must agree first. Default 2.
  start_frames: 2
  # s; a track with no sensor skeleton for longer ends, and its id is never reused. Default 1.0 s.
  track_max_coast: 1.0
  # The most people tracked at once (one fusion engine each). Default 8.
  max_tracks: 8
