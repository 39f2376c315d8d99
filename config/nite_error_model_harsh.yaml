# NiTE error model "harsh": the literature profile (config/nite_error_model_literature.yaml,
# its sources [O12], [G14], [W15] cited there and in docs/accuracy.md) at the top of the
# ranges reported, and every back view mirrored: NiTE assumes a user who faces the sensor,
# so a person seen from behind is labelled left for right ([O12] on turned-away poses).
# Keys left out keep config/nite_error_model.yaml's defaults. Units: metres, seconds.

mirror_probability: 1.0      # every back view swapped

jitter_at_2m: 0.02           # lateral std at 2 m, times (z / 2 m)^2
jitter_axial_ratio: 2.5
jitter_time_constant: 0.2    # s, the long end of 0.1-0.2 s
outlier_probability: 0.03
outlier_range: 0.3

bias_hip_out: 0.05           # m [O12]: hips wider ...
bias_hip_up: 0.08            # m ... and higher than MoCap's hip centres
bias_shoulder_out: 0.03
bias_shoulder_up: 0.04
bias_common_std: 0.03
bias_sensor_std: 0.03        # [W15]: offsets that change with the viewpoint
bias_other_joints_ratio: 0.5

burst_rate: 0.5              # 1/s per hand and per foot
burst_min_duration: 0.1
burst_max_duration: 0.5      # s (issue 11: 0.1-0.5 s)
burst_offset: 0.4            # m

hidden_collapse_weight: 0.8  # a hidden limb folded onto the torso [O12]
hidden_confidence: 0.5

# Several people, at the bad end of what NiTE 2 is seen to do (no published figures): slow to
# find a newcomer, quick to drop a hidden person, merges more often, longer and more blended.
detection_delay: 2.0         # s in view before a person who entered is tracked
occlusion_lost_fraction: 0.3 # mostly hidden below this share of the person's pixels ...
occlusion_lost_time: 0.2     # s ... for this long: tracking lost
merge_distance: 0.6          # m between torsos: two people may be one user
merge_rate: 0.6              # 1/s, onsets of a merge while that close
merge_mean_duration: 2.5     # s, mean duration of a merge
merge_blend: 0.5             # the merged skeleton halfway between the two people
