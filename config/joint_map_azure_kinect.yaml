# skeleton_fusion: joint map from the Azure Kinect Body Tracking SDK's 32 joints (k4abt_joint_id_t,
# SDK 1.x; also Orbbec Femto under the Azure Kinect SDK wrapper) to the 15 joints (NiTE's set,
# msg/Skeleton.msg). Read by config/joint_map_file.h (loadJointMap); the importer's
# config/import_format_azure_kinect_csv.yaml uses it, with CSV columns named <joint>_x etc.
#
# source_joints: K4ABT_JOINT_PELVIS (0) .. K4ABT_JOINT_EAR_RIGHT (31) in the SDK's order,
#   without the K4ABT_JOINT_ prefix. Required.
# confidence: min (the smallest of a joint's sources'; one missing source leaves the joint out)
#   or mean (their mean, a missing one counting 0). Positions are always the mean of the valid
#   sources. Default min. min here: neck and torso lie between two sources, and the one
#   source left when the other is missing is 5-15 cm off.
# joints: each of the 15 joints -> the source joint(s) averaged; [] = cannot be given. All 15.
source_joints: [PELVIS, SPINE_NAVEL, SPINE_CHEST, NECK, CLAVICLE_LEFT, SHOULDER_LEFT, ELBOW_LEFT,
                WRIST_LEFT, HAND_LEFT, HANDTIP_LEFT, THUMB_LEFT, CLAVICLE_RIGHT, SHOULDER_RIGHT,
                ELBOW_RIGHT, WRIST_RIGHT, HAND_RIGHT, HANDTIP_RIGHT, THUMB_RIGHT, HIP_LEFT,
                KNEE_LEFT, ANKLE_LEFT, FOOT_LEFT, HIP_RIGHT, KNEE_RIGHT, ANKLE_RIGHT, FOOT_RIGHT,
                HEAD, NOSE, EYE_LEFT, EAR_LEFT, EYE_RIGHT, EAR_RIGHT]
confidence: min
joints:
  # NiTE's head is the centre of the head: Azure's HEAD (NOSE, EYE_* and EAR_* are on the face
  # and sides and are often low-confidence when the person turns).
  head: [HEAD]
  # NiTE's neck lies on the shoulders' line. Azure's NECK is higher (the base of the skull) and
  # SPINE_CHEST lower (the sternum); the mean of the two shoulders is the point itself.
  neck: [SHOULDER_LEFT, SHOULDER_RIGHT]
  # NiTE's torso is the mid-spine, half-way from the hips' centre to the neck. Azure's
  # SPINE_NAVEL is about a third of the way up and SPINE_CHEST about two thirds: their mean.
  torso: [SPINE_NAVEL, SPINE_CHEST]
  # SHOULDER_* are the shoulder joints (CLAVICLE_* are the collar bones' inner ends).
  left_shoulder: [SHOULDER_LEFT]
  left_elbow: [ELBOW_LEFT]
  # NiTE's "hand" is the wrist: WRIST_LEFT, not HAND_LEFT (the palm) nor HANDTIP/THUMB.
  left_hand: [WRIST_LEFT]
  right_shoulder: [SHOULDER_RIGHT]
  right_elbow: [ELBOW_RIGHT]
  right_hand: [WRIST_RIGHT]
  # NiTE's hips are the hip joints: HIP_LEFT/HIP_RIGHT (PELVIS is their centre).
  left_hip: [HIP_LEFT]
  left_knee: [KNEE_LEFT]
  # NiTE's "foot" is the ankle: ANKLE_LEFT, not FOOT_LEFT (the toes' base).
  left_foot: [ANKLE_LEFT]
  right_hip: [HIP_RIGHT]
  right_knee: [KNEE_RIGHT]
  right_foot: [ANKLE_RIGHT]
