# How the simulated NiTE user tracker errs (include/skeleton_fusion/sim/nite_error_model.h).
# Units: metres, seconds, degrees. Every key is optional; the values here are the defaults.
# The figures follow what is published about Kinect-class skeleton trackers (a few cm of
# jitter at 2 m, growing with depth squared; a few per cent of gross outliers; swaps when the
# person turns away; merged legs from the side), not the fusion.

jitter_at_2m: 0.015          # per-axis std of joint jitter at 2 m depth; times (z / 2 m)^2
jitter_correlation: 0.5      # AR(1) coefficient of the jitter from frame to frame (0 = white)
outlier_probability: 0.02    # chance per joint and frame of a gross error ...
outlier_range: 0.3           # ... uniform within a cube of this half-size
occlusion_margin: 0.15       # a joint is hidden when the depth at its pixel is nearer by this
hidden_stick_weight: 0.6     # a hidden joint moves this fraction towards the nearest visible one
hidden_drift: 0.01           # per-frame random walk (std per axis) of a hidden joint
hidden_confidence: 0.5       # NiTE's confidence for an inferred joint
mirror_facing_angle: 110.0   # the torso faces away when its facing is this far from the sensor
mirror_probability: 0.7      # chance, each time the person turns away, that left/right swap
side_view_band: 20.0         # within 90 +- this the person is side-on: far leg collapses
collapse_confidence: 0.5     # confidence of the collapsed leg's knee and foot
reacquire_delay: 1.0         # time in view before a lost person is tracked again (new id)
clock_offset_max: 0.005      # each sensor's clock is off by a constant uniform in +-this
stamp_jitter: 0.001          # std of each frame's stamp error
depth_noise_at_2m: 0.006     # per-pixel depth std at 2 m; times (z / 2 m)^2
edge_flip_probability: 0.25  # chance that a pixel on the user mask's edge flips
