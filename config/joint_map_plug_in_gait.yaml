# skeleton_fusion: marker-to-joint map for Vicon's Plug-in Gait full-body marker set (the names
# of its TRC exports), for config/import_format_trc.yaml. The markers are found by name in the
# file, so source_joints is not listed. Markers sit on the skin over bony landmarks, not at
# joint centres: expect a few centimetres of offset.
# confidence: min: a joint made of several markers is given only when all are seen (a single
#   head marker is 10 cm off the head's centre). Default min.
# joints: each of the 15 joints -> the markers averaged; [] = not given (confidence 0).
confidence: min
joints:
  head: [LFHD, RFHD, LBHD, RBHD]   # the four head markers around it: their mean is its centre
  neck: [C7, CLAV]                 # the 7th vertebra behind and the clavicles' notch in front
  torso: [STRN, T10]               # sternum and 10th vertebra: mid-trunk, front and back
  left_shoulder: [LSHO]            # acromion, 3-5 cm above the joint centre
  left_elbow: [LELB]               # lateral epicondyle, beside the joint's axis
  left_hand: [LWRA, LWRB]          # NiTE's hand is the wrist: the wrist bar's two ends
  right_shoulder: [RSHO]
  right_elbow: [RELB]
  right_hand: [RWRA, RWRB]
  # Plug-in Gait computes the hip joint centres by regression from the pelvis markers and the
  # leg length (Davis 1991), which an average cannot do: not given.
  left_hip: []
  right_hip: []
  left_knee: [LKNE]                # lateral femoral epicondyle
  left_foot: [LANK]                # NiTE's foot is the ankle: the lateral malleolus
  right_knee: [RKNE]
  right_foot: [RANK]
