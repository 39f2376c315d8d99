# skeleton_fusion: joint map from the Microsoft Kinect v2 SDK's 25 body joints to the 15 joints
# (NiTE's set, msg/Skeleton.msg). Read by config/joint_map_file.h (loadJointMap); the importer's
# config/import_format_kinect_v2_keraal.yaml uses it.
#
# source_joints: the source's joint names in its order (JointType 0..24 of the Kinect v2 SDK);
#   a recording's columns or an adapter's vectors come in this order. Required.
# confidence: how a joint made of several sources gets its confidence: min (the smallest of its
#   sources'; one missing source leaves the joint out) or mean (the mean, a missing source
#   counting 0). Positions are always the mean of the valid sources. Default: min. Every joint
#   below has a single source, so the rule changes nothing here.
# joints: each of the 15 joints -> the source joint(s) averaged to make it; [] = the source cannot
#   give it (confidence 0 always). All 15 must be there.
source_joints: [SpineBase, SpineMid, Neck, Head, ShoulderLeft, ElbowLeft, WristLeft, HandLeft,
                ShoulderRight, ElbowRight, WristRight, HandRight, HipLeft, KneeLeft, AnkleLeft,
                FootLeft, HipRight, KneeRight, AnkleRight, FootRight, SpineShoulder,
                HandTipLeft, ThumbLeft, HandTipRight, ThumbRight]
confidence: min
joints:
  # NiTE's head is the centre of the head; Kinect v2's Head is there too (above Neck).
  head: [Head]
  # NiTE's neck lies on the line between the shoulders (where this package's simulator and BVH
  # maps put it). Kinect v2's SpineShoulder is that point; its Neck is higher, at the base of
  # the skull (half-way to the head).
  neck: [SpineShoulder]
  # NiTE's torso is the middle of the spine, half-way from the hips' centre to the neck:
  # Kinect v2's SpineMid (SpineBase is the pelvis, at the hips' line).
  torso: [SpineMid]
  # The shoulder and elbow joints are the same anatomical points in both.
  left_shoulder: [ShoulderLeft]
  left_elbow: [ElbowLeft]
  # NiTE's "hand" is the wrist (the forearm's end; the BVH maps take the wrist too). Kinect v2
  # has both: WristLeft is the wrist, HandLeft the middle of the palm about 8 cm on, and
  # HandTip/Thumb the fingers, which jitter most.
  left_hand: [WristLeft]
  right_shoulder: [ShoulderRight]
  right_elbow: [ElbowRight]
  right_hand: [WristRight]
  # NiTE's hips are the hip joints (the femurs' heads), below and beside the pelvis; Kinect v2's
  # HipLeft/HipRight are those points (SpineBase is their centre).
  left_hip: [HipLeft]
  left_knee: [KneeLeft]
  # NiTE's "foot" is the ankle (the shin's end; the BVH maps take the ankle too): Kinect v2's
  # AnkleLeft, not FootLeft (the instep, about 10 cm forward and lower).
  left_foot: [AnkleLeft]
  right_hip: [HipRight]
  right_knee: [KneeRight]
  right_foot: [AnkleRight]
