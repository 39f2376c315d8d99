#!/usr/bin/python3
"""The Xtion driver's ~external_skeletons fed by the openni_tracker adapter (Dummy device, no
NiTE): synthetic tracker TF frames of user 1 under openni_depth_frame become the adapter's
skeletons in openni_depth_frame, which the driver re-publishes with its captures in
xtion_ext_depth_optical_frame, moved by tf2 (REP 103 rotation), stamped with the capture, and
with the user id of the depth mask's user under the joints: 0, as the Dummy's flat depth holds
nobody (a skeleton of no mask label is fused without a mask)."""
import sys
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import TransformStamped
from sensor_msgs.msg import Image
from tf2_msgs.msg import TFMessage

from skeleton_fusion.msg import SkeletonArray

JOINTS = ["head", "neck", "torso", "left_shoulder", "left_elbow", "left_hand", "right_shoulder",
          "right_elbow", "right_hand", "left_hip", "left_knee", "left_foot", "right_hip",
          "right_knee", "right_foot"]


def body_position(joint):
    return (2.0, joint / 20.0 - 0.35, 0.2)  # x forward, y left, z up (openni_depth_frame)


class XtionExternalSkeletonsTest(unittest.TestCase):
    def test_adapter_output_is_taken_with_each_capture(self):
        captures, masks = [], {}
        rospy.Subscriber("xtion_ext/skeletons", SkeletonArray, captures.append)
        rospy.Subscriber("xtion_ext/user_mask", Image,
                         lambda m: masks.setdefault(m.header.stamp.to_nsec(), m))
        tf_pub = rospy.Publisher("/tf", TFMessage, queue_size=100)
        deadline = time.time() + 30.0
        with_users = []
        while time.time() < deadline and len(with_users) < 10 and not rospy.is_shutdown():
            message = TFMessage()
            for joint, name in enumerate(JOINTS):
                transform = TransformStamped()
                transform.header.stamp = rospy.Time.now()
                transform.header.frame_id = "openni_depth_frame"
                transform.child_frame_id = "%s_1" % name
                t = transform.transform.translation
                t.x, t.y, t.z = body_position(joint)
                transform.transform.rotation.w = 1.0
                message.transforms.append(transform)
            tf_pub.publish(message)
            time.sleep(1.0 / 30)
            with_users = [c for c in captures if c.skeletons]
        self.assertGreaterEqual(len(with_users), 10, "%d captures, %d with skeletons"
                                % (len(captures), len(with_users)))
        for capture in with_users:
            self.assertEqual(capture.header.frame_id, "xtion_ext_depth_optical_frame")
            self.assertEqual(len(capture.skeletons), 1)
            skeleton = capture.skeletons[0]
            self.assertEqual(skeleton.user_id, 0)  # nobody in the Dummy's depth mask
            for joint in range(len(JOINTS)):
                b = body_position(joint)
                expected = (-b[1], -b[2], b[0])  # optical x = -y, y = -z, z = x
                p = skeleton.positions[joint]
                for axis, value, want in zip("xyz", (p.x, p.y, p.z), expected):
                    self.assertAlmostEqual(value, want, places=4, msg="%s %s" % (JOINTS[joint], axis))
        # Each capture's skeletons carry the capture's stamp: its mask has the same one.
        stamped = [c for c in with_users if c.header.stamp.to_nsec() in masks]
        self.assertGreaterEqual(len(stamped), len(with_users) - 2)


if __name__ == "__main__":
    rospy.init_node("test_xtion_external_skeletons")
    rostest.rosrun("skeleton_fusion", "test_xtion_external_skeletons", XtionExternalSkeletonsTest,
                   sys.argv)
