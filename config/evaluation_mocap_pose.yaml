# Ground truth for evaluation_node from per-joint geometry_msgs/PoseStamped topics, as
# vrpn_client_ros (/vrpn_client_node/<body>/pose) or mocap_optitrack (/<body>/pose) publish
# them; source: point for PointStamped. The messages of one MoCap frame share a stamp and make
# one truth sample; their frame must be related to the world frame in tf2.
# Load into the node's private namespace: <rosparam command="load" file="..."/>
truth:
  source: pose
  joints:          # joint: topic, or a list of topics whose mean is the joint
    head: /vrpn_client_node/head/pose
    neck: /vrpn_client_node/neck/pose
    torso: /vrpn_client_node/torso/pose
    left_shoulder: /vrpn_client_node/left_shoulder/pose
    left_elbow: /vrpn_client_node/left_elbow/pose
    left_hand: /vrpn_client_node/left_hand/pose
    right_shoulder: /vrpn_client_node/right_shoulder/pose
    right_elbow: /vrpn_client_node/right_elbow/pose
    right_hand: /vrpn_client_node/right_hand/pose
    left_hip: /vrpn_client_node/left_hip/pose
    left_knee: /vrpn_client_node/left_knee/pose
    left_foot: /vrpn_client_node/left_foot/pose
    right_hip: /vrpn_client_node/right_hip/pose
    right_knee: /vrpn_client_node/right_knee/pose
    right_foot: /vrpn_client_node/right_foot/pose
