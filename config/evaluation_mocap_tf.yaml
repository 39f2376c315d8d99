# Ground truth for evaluation_node from a MoCap bridge that broadcasts TF frames (one per joint,
# or several markers per joint, averaged). The frames are looked up in the world frame, so the
# MoCap frame must be related to it in tf2 (a static transform from your calibration).
# Load into the node's private namespace: <rosparam command="load" file="..."/>
truth:
  source: tf
  joints:          # joint: TF frame, or a list of frames whose mean is the joint
    head: mocap/head
    neck: mocap/neck
    torso: mocap/torso
    left_shoulder: mocap/left_shoulder
    left_elbow: mocap/left_elbow
    left_hand: mocap/left_hand
    right_shoulder: mocap/right_shoulder
    right_elbow: mocap/right_elbow
    right_hand: mocap/right_hand
    left_hip: mocap/left_hip
    left_knee: mocap/left_knee
    left_foot: mocap/left_foot
    right_hip: mocap/right_hip
    right_knee: mocap/right_knee
    right_foot: [mocap/right_ankle, mocap/right_toe]   # e.g. two markers averaged
