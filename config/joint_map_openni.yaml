# skeleton_fusion: joint map from openni_tracker / openni2_tracker (their TF frames head_1,
# left_hand_1, ... without the user number) to the 15 joints. Both trackers run NiTE, whose 15
# joints are this package's: the map is the identity, name by name. Read by
# config/joint_map_file.h (loadJointMap).
#
# source_joints: the trackers' frame names, in the order the adapter hands them over. Required.
# confidence: min or mean (see config/joint_map_kinect_v2.yaml); one source per joint here, so
#   either gives the source's own confidence. Default min.
# joints: each of the 15 joints -> its source; every one is the same joint of NiTE.
source_joints: [head, neck, torso, left_shoulder, left_elbow, left_hand, right_shoulder,
                right_elbow, right_hand, left_hip, left_knee, left_foot, right_hip, right_knee,
                right_foot]
confidence: min
joints:
  head: [head]
  neck: [neck]
  torso: [torso]
  left_shoulder: [left_shoulder]
  left_elbow: [left_elbow]
  left_hand: [left_hand]          # NiTE's hand: the wrist
  right_shoulder: [right_shoulder]
  right_elbow: [right_elbow]
  right_hand: [right_hand]
  left_hip: [left_hip]
  left_knee: [left_knee]
  left_foot: [left_foot]          # NiTE's foot: the ankle
  right_hip: [right_hip]
  right_knee: [right_knee]
  right_foot: [right_foot]
