# One person's skeleton: NiTE's 15 joints, in the frame of the enclosing SkeletonArray's header.
# Joint order (index into positions and confidences), as NiTE and openni2_tracker name them:
uint8 HEAD=0
uint8 NECK=1
uint8 TORSO=2
uint8 LEFT_SHOULDER=3
uint8 LEFT_ELBOW=4
uint8 LEFT_HAND=5
uint8 RIGHT_SHOULDER=6
uint8 RIGHT_ELBOW=7
uint8 RIGHT_HAND=8
uint8 LEFT_HIP=9
uint8 LEFT_KNEE=10
uint8 LEFT_FOOT=11
uint8 RIGHT_HIP=12
uint8 RIGHT_KNEE=13
uint8 RIGHT_FOOT=14
uint8 JOINT_COUNT=15

# Label of this person's pixels in the sensor's user mask; for fused output, the track id.
uint16 user_id
# Joint positions in metres.
geometry_msgs/Point[15] positions
# Per joint: 0 = not tracked .. 1 = fully confident.
float32[15] confidences
