# skeleton_fusion: BVH joint map for the CMU mocap clips in the 3dsMax-friendly naming
# (LeftHip, LeftShoulder, Chest, Chest2, lowerneck, Neck ...; e.g. 131_01..131_03).
# Load with BvhLoadOptions::joint_map_file (include/skeleton_fusion/sim/bvh_loader.h). The
# loader has the same table built in (src/sim/bvh_loader.cpp) and uses it when no file is given;
# a test checks that both give the same motion, so change them together.
#
# Format: each of the 15 skeleton joints (head .. right_foot, core::jointName) maps to a list of
# BVH joint names whose world positions are averaged; "X/end" is the End Site of joint X.
# A BVH joint's position is its origin: "LeftKnee" is the knee, "LeftAnkle" the ankle.
# Beware: this naming's "Neck" is the MotionBuilder naming's "Neck1" (the upper neck joint),
# and "LeftShoulder" is the upper-arm root (MotionBuilder's "LeftArm").
#
# Chosen to resemble NiTE's skeleton (numbers from 131_01..03, frame by frame):
#  - head: Head, the base of the head bone. It is rigid with neck (0.090 m, constant) and
#    0.09 m below the head top (Head/end), i.e. about the centre of the head; the mean of Head
#    and Head/end would sit only 4.5 cm below the top and move up to 2 mm against the neck.
#  - neck: Neck, at the shoulders' line (1 cm above the shoulder centre), where NiTE puts its
#    neck. lowerneck coincides with Chest2 and the collar roots, 8 cm below the shoulders, and
#    is not rigid with the head (up to 14 mm).
#  - torso: Chest, halfway up the trunk: (torso - hip centre) along (neck - hip centre) is 0.50
#    of the way on average (0.48-0.51 per frame); lowerback is at 0.23, Chest2 at 0.78.
#  - shoulders: LeftShoulder/RightShoulder (upper-arm roots; LeftCollar is the clavicle root).
#  - elbows: LeftElbow/RightElbow; hands: LeftWrist/RightWrist.
#  - hips: LeftHip/RightHip; knees: LeftKnee/RightKnee; feet: LeftAnkle/RightAnkle.
head: [Head]
neck: [Neck]
torso: [Chest]
left_shoulder: [LeftShoulder]
left_elbow: [LeftElbow]
left_hand: [LeftWrist]
right_shoulder: [RightShoulder]
right_elbow: [RightElbow]
right_hand: [RightWrist]
left_hip: [LeftHip]
left_knee: [LeftKnee]
left_foot: [LeftAnkle]
right_hip: [RightHip]
right_knee: [RightKnee]
right_foot: [RightAnkle]
