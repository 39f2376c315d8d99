# skeleton_fusion: import format of the KERAAL dataset's MoCap files
# (G3-Vicon-<EX>-P1T1-Unknown-C-0.txt, see ../shared/data/real/keraal/README.md), ground truth:
#   rosrun skeleton_fusion import_skeletons --format config/import_format_vicon_keraal.yaml \
#       --input G3-Vicon-CTK-P1T1-Unknown-C-0.txt --output keraal.bag --append --duration 6.5
# One row per frame: 17 ART rigid targets x (x, y, z, qx, qy, qz, qw), 119 values separated by
# spaces, millimetres, the MoCap room's frame (z up); no header, no timestamps.
# Every key is described in config/import_format_kinect_v2_keraal.yaml.

kind: table          # a table laid out by the keys below
separator: spaces    # any run of spaces; a trailing CR is accepted
skip_lines: 0        # no title lines
header_row: false    # no column names
column_count: 119    # 17 targets x 7 values
columns:
  layout: stride     # target i's values start at column 7 i
  first: 0
  stride: 7          # x, y, z and the target's orientation quaternion (not read)
  x: 0
  y: 1
  z: 2
  confidence: none   # no tracking state in the files
untracked_when_zero: true  # a target at (0, 0, 0) is lost
units: mm
axes: [x, y, z]      # the MoCap frame is kept (z up); evaluate --align rigid fits it to world
rate: 60             # Hz, about twice the Kinect's rows; use --duration to align the two files
gap_factor: 1.5      # only used with timestamps, which these files have not
output: ground_truth # /mocap/skeletons, no TF
frame: mocap         # its frame_id (import_skeletons --frame overrides)
# The 17 targets are rigid bodies strapped on body segments, not joint centres: a joint is the
# mean of the targets around it, a few centimetres off the anatomical point (expect that much
# floor in any error against them). confidence: min: a joint is given only when all its targets
# are tracked (one target alone would sit mid-segment).
# Measured (a rigid fit of the Kinect's joints to these, rows matched by index, CTK/ELK/RTK):
# 89/123/119 mm mean residual with config/joint_map_kinect_v2.yaml; the hand and foot targets
# sit on the back of the hand and the instep, nearer Kinect's HandLeft and FootLeft than its
# wrist and ankle, and the shoulder targets' middle nearer Kinect's Neck than SpineShoulder (with
# those three: 73/122/99 mm). The Kinect map keeps NiTE's wrist, ankle and shoulder line.
# Joints no target can give have []: they are written with confidence 0, and the evaluation
# (src/eval: accuracy_metrics.cpp, truth_track.cpp) skips truth joints of confidence 0: they are
# neither scored nor counted as missed, so left_hip and right_hip are not evaluated at all.
joint_map:
  source_joints: [RightForearm, LeftForearm, RightArm, LeftArm, Chest, RightThigh, LeftThigh,
                  RightShoulder, LeftShoulder, RightHand, LeftHand, RightFoot, LeftFoot, Hips,
                  Head, RightTibia, LeftTibia]
  confidence: min
  joints:
    head: [Head]                         # the head target (a headband)
    neck: [LeftShoulder, RightShoulder]  # NiTE's neck is on the shoulders' line: their middle
    torso: [Chest, Hips]                 # NiTE's torso is mid-spine: between chest and pelvis
    left_shoulder: [LeftShoulder]        # the shoulder target, on the acromion
    left_elbow: [LeftArm, LeftForearm]   # upper-arm and forearm targets lie either side of it
    left_hand: [LeftHand]                # the hand target (back of the hand): near the wrist
    right_shoulder: [RightShoulder]
    right_elbow: [RightArm, RightForearm]
    right_hand: [RightHand]
    left_hip: []                         # no target near the hip joint (Hips is the pelvis centre,
    right_hip: []                        # the thigh targets mid-thigh): not given
    left_knee: [LeftThigh, LeftTibia]    # thigh and tibia targets lie either side of it
    left_foot: [LeftFoot]                # the foot target (instep): near the ankle
    right_knee: [RightThigh, RightTibia]
    right_foot: [RightFoot]
