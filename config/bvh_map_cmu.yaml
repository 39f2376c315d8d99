# skeleton_fusion: BVH joint map for the CMU mocap clips in the MotionBuilder-friendly naming
# (cgspeed's 2010 release: LeftUpLeg, LeftArm, Spine1, Neck1 ...; e.g. 01_01, 05_06, 13_29).
# Load with BvhLoadOptions::joint_map_file (include/skeleton_fusion/sim/bvh_loader.h). The
# loader has the same table built in (src/sim/bvh_loader.cpp) and uses it when no file is given;
# a test checks that both give the same motion, so change them together.
#
# Format: each of the 15 skeleton joints (head .. right_foot, core::jointName) maps to a list of
# BVH joint names whose world positions are averaged; "X/end" is the End Site of joint X.
# A BVH joint's position is its origin: "LeftLeg" is the knee, "LeftFoot" the ankle.
#
# Chosen to resemble NiTE's skeleton (numbers from the clips, frame by frame):
#  - head: Head, the base of the head bone. It is rigid with neck (0.100 m, constant) and
#    0.10 m below the head top (Head/end), i.e. about the centre of the head; the mean of Head
#    and Head/end would sit only 5 cm below the top, move up to 3 mm against the neck, and
#    05_06's Head End Site has a zero offset.
#  - neck: Neck1, at the shoulders' line (2-5 cm above the shoulder centre), where NiTE puts its
#    neck. CMU's lower neck joint ("Neck" here) coincides with Spine1 and the clavicle roots,
#    6-7 cm below the shoulders, and is not rigid with the head (up to 23 mm).
#  - torso: Spine, halfway up the trunk: (torso - hip centre) along (neck - hip centre) is 0.50
#    of the way on average (0.40-0.52 per frame); LowerBack is at 0.23, Spine1 at 0.77.
#  - shoulders: LeftArm/RightArm (upper-arm roots; LeftShoulder is the clavicle root).
#  - elbows: LeftForeArm/RightForeArm; hands: LeftHand/RightHand (the wrists).
#  - hips: LeftUpLeg/RightUpLeg; knees: LeftLeg/RightLeg; feet: LeftFoot/RightFoot (ankles).
head: [Head]
neck: [Neck1]
torso: [Spine]
left_shoulder: [LeftArm]
left_elbow: [LeftForeArm]
left_hand: [LeftHand]
right_shoulder: [RightArm]
right_elbow: [RightForeArm]
right_hand: [RightHand]
left_hip: [LeftUpLeg]
left_knee: [LeftLeg]
left_foot: [LeftFoot]
right_hip: [RightUpLeg]
right_knee: [RightLeg]
right_foot: [RightFoot]
