# skeleton_fusion: the paper's method with the paper's parameters (Masse et al., RFIA 2014), for
# comparison (scripts/benchmark_accuracy's "the paper (paper)" row). config/fusion.yaml
# is the package's default. Parameters of the fusion core (FusionParams in
# include/skeleton_fusion/core/fusion_engine.h). fusion.launch loads it (params:=FILE), fuse_bag
# reads it (--params FILE). Units: metres, seconds.

# kalman0 | kalman1 | viterbi_only | full (the paper's hypotheses with the package's noise terms,
# majority start and coasting limit) | full_mirror (full + mirrored sensor skeletons and the
# labelling cues) | paper (exactly the paper's method, see fusion_method.h). Default: full_mirror.
method: paper

# Viterbi window M (frames) and lag of the smoothed output (frames, 0 <= lag < window).
window: 10
lag: 5

# Observation model (paper eq. 6): expected normalised XOR of a right skeleton and its spread.
mu: 0.1      # default 0.1
sigma: 0.1   # default 0.1

# Dynamic model (paper eq. 7): per-joint RMS speed per axis (m/s), times sigma_scale (the
# paper method adds no noise terms). Order: head, neck, torso, l_shoulder, l_elbow, l_hand,
# r_shoulder, r_elbow, r_hand, l_hip, l_knee, l_foot, r_hip, r_knee, r_foot.
# Fitted on ground truth as the paper does, here on the six CMU clips of ../shared/data
# (real motion capture, 2446 frames at 30 Hz):
#   fit_joint_sigmas --motions 01_01.bvh,05_06.bvh,131_01.bvh,131_02.bvh,131_03.bvh,13_29_f1800-4592.bvh
# (fitting on your own MoCap recordings is better still).
joint_speed_sigmas: [0.442, 0.427, 0.403, 0.471, 0.615, 0.722, 0.461, 0.659, 0.777,
                     0.426, 0.572, 0.706, 0.435, 0.690, 0.791]
sigma_scale: 1.0            # default 1.0
dynamic_noise_floor: 0.02   # m, least noise of any hypothesis; default 0.02
sensor_jitter_at_2m: 0.02   # m, per-axis joint noise of a sensor at 2 m, grows with depth^2; default 0.02

# Kalman filter with rejection (paper section 3.6); values hold for a step of reference_step
# seconds and are rescaled to the real step.
kalman:
  reference_step: 0.05          # s, the paper's 20 Hz
  position_process_noise: 0.1   # m (paper: 100 mm)
  velocity_process_noise: 2.0   # m/s (paper: 100 mm per step)
  measurement_noise: 0.2        # m (paper: 200 mm)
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
trunk_lean: 0.25  # m, see config/fusion.yaml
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
