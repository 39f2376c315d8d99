# How the simulated NiTE user tracker errs (include/skeleton_fusion/sim/nite_error_model.h).
# Units: metres, seconds, degrees. Every key is optional; the values here are the defaults.
# The figures follow what is published about Kinect-class skeleton trackers (a few cm of
# jitter at 2 m, growing with depth squared; a few per cent of gross outliers; swaps when the
# person turns away; merged legs from the side), not the fusion.

# The other profiles (config/nite_error_model_<name>.yaml, docs/accuracy.md) set the keys this
# one leaves at 0: per-joint bias, jitter with a time constant, bursts, collapsing limbs.

jitter_at_2m: 0.015          # std of joint jitter per lateral axis at 2 m depth; times (z / 2 m)^2
jitter_axial_ratio: 1.0      # std along the optical axis / lateral std (1 = isotropic)
jitter_correlation: 0.5      # AR(1) coefficient of the jitter from frame to frame (0 = white)
jitter_time_constant: 0.0    # s; > 0: the coefficient is exp(-dt / this) for frames dt apart,
                             # whatever the rate (then leave jitter_correlation out)
outlier_probability: 0.02    # chance per joint and frame of a gross error ...
outlier_range: 0.3           # ... uniform within a cube of this half-size
# Per-joint bias of NiTE's joint centres against MoCap's, body frame: out (away from the
# mid-line), forward (where the torso faces), up. Fixed parts at the hips and shoulders:
bias_hip_out: 0.0            # m
bias_hip_forward: 0.0        # m
bias_hip_up: 0.0             # m
bias_shoulder_out: 0.0       # m
bias_shoulder_forward: 0.0   # m
bias_shoulder_up: 0.0        # m
bias_common_std: 0.0         # m, per-axis std of a random offset per joint shared by every
                             # sensor of a run (drawn from the run's seed)
bias_sensor_std: 0.0         # m, per-axis std of each sensor's own random offset per joint
bias_other_joints_ratio: 1.0 # the two stds at joints other than hips and shoulders, times this
burst_rate: 0.0              # 1/s, onsets of bursts of outliers per hand and per foot
burst_min_duration: 0.1      # s, a burst lasts uniform in min..max ...
burst_max_duration: 0.5      # s
burst_offset: 0.3            # m, ... with the joint moved by a length in [this / 2, this]
occlusion_margin: 0.15       # a joint is hidden when the depth at its pixel is nearer by this
hidden_stick_weight: 0.6     # a hidden joint moves this fraction towards the nearest visible one
hidden_collapse_weight: 0.0  # then a hidden elbow, hand, knee or foot this fraction to the torso
hidden_drift: 0.01           # per-frame random walk (std per axis) of a hidden joint
hidden_confidence: 0.5       # NiTE's confidence for an inferred joint
mirror_facing_angle: 110.0   # the torso faces away when its facing is this far from the sensor
mirror_probability: 0.7      # chance, each time the person turns away, that left/right swap
side_view_band: 20.0         # within 90 +- this the person is side-on: far leg collapses
collapse_confidence: 0.5     # confidence of the collapsed leg's knee and foot
reacquire_delay: 1.0         # time in view before a lost person is tracked again (new id)
# Several people (no published figures that we know of: what NiTE 2 / OpenNI user trackers are
# seen to do with several people). Each sensor numbers its users itself: the same person has
# other ids in other sensors, and a new id each time they are found again.
detection_delay: 1.0         # s in view before a person who entered is tracked (NiTE segments
                             # a new user and fits its skeleton over some frames: 0.5-2 s)
occlusion_lost_fraction: 0.2 # a person of whom less than this share of the pixels is in front of
                             # the others is mostly hidden ...
occlusion_lost_time: 0.3     # s ... and loses tracking after this long (NiTE keeps a user
                             # through a brief occlusion)
merge_distance: 0.5          # m between two torsos within which one sensor may see one user
merge_rate: 0.3              # 1/s, onsets of such a merge while they are that close
merge_mean_duration: 1.5     # s, a merge ends at the rate 1 / this (or when they move apart)
merge_blend: 0.3             # the merged user's skeleton: the more visible person's joints
                             # moved this fraction of the way to the other's
clock_offset_max: 0.005      # each sensor's clock is off by a constant uniform in +-this
stamp_jitter: 0.001          # std of each frame's stamp error
depth_noise_at_2m: 0.006     # per-pixel depth std at 2 m; times (z / 2 m)^2
edge_flip_probability: 0.25  # chance that a pixel on the user mask's edge flips
