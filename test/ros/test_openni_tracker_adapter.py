#!/usr/bin/python3
"""The openni_tracker adapter on synthetic TF: the tracker's 15 joint frames of users 1 and 4
under openni_depth_frame with tf_prefix xtion3/ (openni_tracker's names: head_1, left_hand_1,
...), frames of another prefix and of user 5 (published once, then never again), and the
sensor's optical frame tied to openni_depth_frame by the REP 103 rotation. Checks the user ids,
the joints in the optical frame, confidences 1 and the stamp; then that a user whose frames
stop is left out after max_age."""
import sys
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import TransformStamped
from tf2_msgs.msg import TFMessage

from skeleton_fusion.msg import SkeletonArray

JOINTS = ["head", "neck", "torso", "left_shoulder", "left_elbow", "left_hand", "right_shoulder",
          "right_elbow", "right_hand", "left_hip", "left_knee", "left_foot", "right_hip",
          "right_knee", "right_foot"]
PARENT = "openni_depth_frame"
OUTPUT = "xtion3_depth_optical_frame"


def body_position(user, joint):
    """The joint's place in openni_depth_frame (x forward, y left, z up), m."""
    return (2.0 + user / 10.0, joint / 10.0, 0.5 + user / 100.0)


def to_optical(p):
    """REP 103: optical x = -body y, optical y = -body z, optical z = body x."""
    return (-p[1], -p[2], p[0])


class OpenniTrackerAdapterTest(unittest.TestCase):
    def setUp(self):
        self.received = []
        rospy.Subscriber("xtion3/skeletons", SkeletonArray, self.received.append)
        self.tf_pub = rospy.Publisher("/tf", TFMessage, queue_size=100)
        deadline = time.time() + 20.0
        while time.time() < deadline and self.tf_pub.get_num_connections() == 0:
            time.sleep(0.1)

    def frames(self, stamp, users, prefix="xtion3/"):
        message = TFMessage()
        for user in users:
            for joint, name in enumerate(JOINTS):
                transform = TransformStamped()
                transform.header.stamp = stamp
                transform.header.frame_id = PARENT
                transform.child_frame_id = "%s%s_%d" % (prefix, name, user)
                t = transform.transform.translation
                t.x, t.y, t.z = body_position(user, joint)
                transform.transform.rotation.w = 1.0
                message.transforms.append(transform)
        return message

    def publish_for(self, seconds, users):
        """Publishes the users' frames at 30 Hz (plus another sensor's); returns the stamps."""
        stamps = []
        deadline = time.time() + seconds
        while time.time() < deadline and not rospy.is_shutdown():
            stamp = rospy.Time.now()
            self.tf_pub.publish(self.frames(stamp, users))
            self.tf_pub.publish(self.frames(stamp, [2], prefix="xtion9/"))
            stamps.append(stamp)
            time.sleep(1.0 / 30)
        return stamps

    def test_users_frames_become_skeletons_in_the_optical_frame(self):
        self.tf_pub.publish(self.frames(rospy.Time.now(), [5]))  # user 5: once, then gone
        stamps = self.publish_for(3.0, [1, 4])
        with_users = [m for m in self.received if m.skeletons]
        self.assertTrue(with_users, "no skeletons in 3 s (%d empty arrays)" % len(self.received))
        last = with_users[-1]
        self.assertEqual(last.header.frame_id, OUTPUT)
        # The newest joint frame's stamp (to the microsecond: the core keeps seconds as doubles).
        self.assertLess(min(abs((last.header.stamp - s).to_sec()) for s in stamps), 1e-6)
        self.assertEqual([s.user_id for s in last.skeletons], [1, 4])
        for skeleton in last.skeletons:
            for joint in range(len(JOINTS)):
                expected = to_optical(body_position(skeleton.user_id, joint))
                p = skeleton.positions[joint]
                for axis, value, want in zip("xyz", (p.x, p.y, p.z), expected):
                    self.assertAlmostEqual(value, want, places=5,
                                           msg="user %d %s %s" % (skeleton.user_id, JOINTS[joint], axis))
                self.assertEqual(skeleton.confidences[joint], 1.0)
        # A capture goes out once: no two messages with users share a stamp.
        stamps_out = [m.header.stamp for m in with_users]
        self.assertEqual(len(stamps_out), len(set(stamps_out)))

        # User 4's frames stop: after max_age (0.2 s) only user 1 is left.
        self.received[:] = []
        self.publish_for(1.5, [1])
        late = [m for m in self.received if m.skeletons][-5:]
        self.assertTrue(late)
        for message in late:
            self.assertEqual([s.user_id for s in message.skeletons], [1])


if __name__ == "__main__":
    rospy.init_node("test_openni_tracker_adapter")
    rostest.rosrun("skeleton_fusion", "test_openni_tracker_adapter", OpenniTrackerAdapterTest,
                   sys.argv)
