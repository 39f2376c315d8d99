# NiTE error model "literature": the errors published for Kinect v1-class skeleton trackers
# against marker-based MoCap, each set from these papers (see docs/accuracy.md):
#  [O12] Obdrzalek et al., "Accuracy and robustness of Kinect pose estimation in the context of
#        coaching of elderly population", EMBC 2012 (Kinect v1 skeleton vs PhaseSpace MoCap);
#  [G14] Galna et al., "Accuracy of the Microsoft Kinect sensor for measuring movement in people
#        with Parkinson's disease", Gait & Posture 2014 (Kinect v1 vs Vicon);
#  [W15] Wang, Kurillo et al., "Evaluation of pose tracking accuracy in the first and second
#        generations of Microsoft Kinect", ICHI 2015 (Kinect v1/v2 vs Impulse MoCap, 3 views).
# The papers give the kinds of error and their orders of magnitude (centimetres of systematic
# offset at the hips and shoulders, a Gaussian core with uniform outliers, worse extremities,
# worse away from frontal views); a value below is chosen within the reported range, not one
# figure of one table. Keys left out keep config/nite_error_model.yaml's defaults.
# Units: metres, seconds, degrees.

# Jitter: [W15] fits the joint offsets with a Gaussian core plus uniform outliers and reports
# larger spread along the depth axis for Kinect v1; Kinect depth noise grows with the square
# of the distance. NiTE smooths its output: correlated over 0.1-0.2 s (issue 11's figure).
jitter_at_2m: 0.015          # lateral std at 2 m, times (z / 2 m)^2
jitter_axial_ratio: 2.0      # twice as large along the optical axis
jitter_time_constant: 0.15   # s, AR(1) time constant (in 0.1-0.2 s)
outlier_probability: 0.02    # [W15]: a few per cent of uniform outliers
outlier_range: 0.3

# Bias: [O12] finds the Kinect skeleton's hip joints systematically higher and wider apart
# than the MoCap hip centres, and offsets of several cm at the shoulders; [W15] reports
# per-joint mean offsets of several cm that change with the viewpoint (the per-sensor part);
# [G14] reports systematic (bias) differences in spatial measures beside good timing.
bias_hip_out: 0.04           # m, hips 4 cm wider
bias_hip_forward: 0.0
bias_hip_up: 0.06            # m, hips 6 cm higher
bias_shoulder_out: 0.02      # m
bias_shoulder_forward: 0.0
bias_shoulder_up: 0.03       # m
bias_common_std: 0.02        # m, the same for every sensor of a run (subject, skeleton fit)
bias_sensor_std: 0.02        # m, each sensor's own (its viewpoint) [W15]
bias_other_joints_ratio: 0.5 # half as large at the other joints

# Bursts: [O12] and [W15] see hands and feet jump to wrong places for a few frames (the feet
# the noisiest joints in [G14]); issue 11 gives 0.1-0.5 s.
burst_rate: 0.2              # 1/s per hand and per foot
burst_min_duration: 0.1
burst_max_duration: 0.5
burst_offset: 0.3            # m

# Occlusion: [O12] shows a limb NiTE cannot see inferred close to the body, with the low
# confidence NiTE gives inferred joints (0.5).
hidden_collapse_weight: 0.5
hidden_confidence: 0.5

# Back views: [O12] reports left/right confusions when the person turns away; some back views
# are kept (mirror_probability < 1).
mirror_probability: 0.7

# Several people: the papers above watch one person; these are the default profile's values
# (what NiTE 2 is seen to do, no published figures), set here so that the profile shows them.
detection_delay: 1.0         # s in view before a person who entered is tracked
occlusion_lost_fraction: 0.2 # mostly hidden below this share of the person's pixels ...
occlusion_lost_time: 0.3     # s ... for this long: tracking lost
merge_distance: 0.5          # m between torsos: two people may be one user
merge_rate: 0.3              # 1/s, onsets of a merge while that close
merge_mean_duration: 1.5     # s, mean duration of a merge
merge_blend: 0.3             # the merged skeleton pulled this fraction towards the other person
