#!/usr/bin/python3
"""The Azure Kinect adapter on synthetic driver messages: two bodies' 32-joint markers in
depth_camera_link, a body index map, a depth camera_info in another frame tied to it by a
static transform. Checks the skeletons (user ids, joints after the joint map and the frame
change, confidences), the user mask's labels and the camera_info, all with the body frame's
stamp; then a frame with nobody. Parameters (private): ~values ("id" or "index": what the map
published holds), ~confidence (the adapter's), ~namespace (of the adapter's topics)."""
import sys
import time
import unittest

import rospy
import rostest
from sensor_msgs.msg import CameraInfo, Image
from visualization_msgs.msg import Marker, MarkerArray

from skeleton_fusion.msg import SkeletonArray

JOINTS = 32
# k4abt_joint_id_t
SPINE_NAVEL, SPINE_CHEST, SHOULDER_LEFT, WRIST_LEFT, SHOULDER_RIGHT, ANKLE_RIGHT, HEAD = (
    1, 2, 5, 7, 12, 24, 26)
# msg/Skeleton.msg
NECK, TORSO, LEFT_HAND, RIGHT_FOOT, SKELETON_HEAD = 1, 2, 5, 14, 0
BODIES = [7, 1]  # body ids, in the frame's order
WIDTH, HEIGHT = 8, 6
MARKER_FRAME = "depth_camera_link"
CAMERA_FRAME = "kinect_depth_optical_frame"


def joint_position(body_id, joint):
    """Where the synthetic body's joint is, in depth_camera_link (m)."""
    return (joint / 100.0, -0.5 + body_id / 10.0, 2.0 + joint / 1000.0)


def to_camera(p):
    """The static transform of the test: a half turn about z, then 0.1 m along x."""
    return (-p[0] + 0.1, -p[1], p[2])


def mean(a, b):
    return tuple((x + y) / 2.0 for x, y in zip(a, b))


class AzureKinectAdapterTest(unittest.TestCase):
    def setUp(self):
        self.values = rospy.get_param("~values", "id")
        self.confidence = rospy.get_param("~confidence", 1.0)
        ns = rospy.get_param("~namespace", "kinect1")
        self.skeletons, self.masks, self.infos = {}, {}, {}
        rospy.Subscriber(ns + "/skeletons", SkeletonArray, self.keep(self.skeletons))
        rospy.Subscriber(ns + "/user_mask", Image, self.keep(self.masks))
        rospy.Subscriber(ns + "/camera_info", CameraInfo, self.keep(self.infos))
        self.markers_pub = rospy.Publisher(ns + "/driver/body_tracking_data", MarkerArray, queue_size=10)
        self.map_pub = rospy.Publisher(ns + "/driver/body_index_map/image_raw", Image, queue_size=10)
        self.info_pub = rospy.Publisher(ns + "/driver/depth/camera_info", CameraInfo, queue_size=10)
        deadline = time.time() + 20.0
        while time.time() < deadline and min(p.get_num_connections() for p in
                                             (self.markers_pub, self.map_pub, self.info_pub)) == 0:
            time.sleep(0.1)

    @staticmethod
    def keep(store):
        return lambda message: store.setdefault(message.header.stamp.to_nsec(), message)

    def markers(self, stamp, bodies):
        array = MarkerArray()
        for body_id in bodies:
            for joint in range(JOINTS):
                marker = Marker()
                marker.header.stamp = stamp
                marker.header.frame_id = MARKER_FRAME
                marker.id = body_id * 100 + joint
                marker.type = Marker.SPHERE
                marker.pose.position.x, marker.pose.position.y, marker.pose.position.z = \
                    joint_position(body_id, joint)
                marker.pose.orientation.w = 1.0
                marker.color.a = 1.0
                array.markers.append(marker)
        return array

    def body_index_map(self, stamp, bodies):
        """Body 7 (index 0) on columns 0-1, body 1 (index 1) on columns 4-5, background
        elsewhere; rows of WIDTH + 2 bytes (padding 99)."""
        image = Image()
        image.header.stamp = stamp
        image.header.frame_id = MARKER_FRAME
        image.width, image.height, image.encoding, image.step = WIDTH, HEIGHT, "mono8", WIDTH + 2
        data = []
        for _ in range(HEIGHT):
            row = [255] * WIDTH + [99, 99]
            for index, body_id in enumerate(bodies):
                value = body_id % 255 if self.values == "id" else index
                for column in (4 * index, 4 * index + 1):
                    row[column] = value
            data += row
        image.data = bytes(data)
        return image

    def camera_info(self, stamp):
        info = CameraInfo()
        info.header.stamp = stamp
        info.header.frame_id = CAMERA_FRAME
        info.width, info.height = WIDTH, HEIGHT
        info.K = [5.0, 0, 3.5, 0, 5.0, 2.5, 0, 0, 1]
        info.P = [5.0, 0, 3.5, 0, 0, 5.0, 2.5, 0, 0, 0, 1, 0]
        return info

    def publish_until_answered(self, bodies):
        """Publishes captures (camera_info, markers, index map) at 10 Hz until one of them has
        its three outputs; returns its stamp."""
        deadline = time.time() + 30.0
        while time.time() < deadline and not rospy.is_shutdown():
            stamp = rospy.Time.now()
            self.info_pub.publish(self.camera_info(stamp))
            time.sleep(0.02)
            self.markers_pub.publish(self.markers(stamp, bodies))
            self.map_pub.publish(self.body_index_map(stamp, bodies))
            time.sleep(0.1)
            for key in sorted(self.skeletons, reverse=True):
                if key in self.masks and key in self.infos:
                    return key
        self.fail("no capture came out whole within 30 s (skeletons %d, masks %d, camera_info %d)"
                  % (len(self.skeletons), len(self.masks), len(self.infos)))

    def assert_point(self, point, expected, what):
        for axis, value, want in zip("xyz", (point.x, point.y, point.z), expected):
            self.assertAlmostEqual(value, want, places=5, msg="%s %s" % (what, axis))

    def test_bodies_become_skeletons_masks_and_camera_info(self):
        key = self.publish_until_answered(BODIES)
        skeletons, mask, info = self.skeletons[key], self.masks[key], self.infos[key]
        self.assertEqual(skeletons.header.frame_id, CAMERA_FRAME)
        self.assertEqual(mask.header.frame_id, CAMERA_FRAME)
        self.assertEqual(info.header.frame_id, CAMERA_FRAME)
        # user_id = body id mod 255 + 1, in the frame's body order
        self.assertEqual([s.user_id for s in skeletons.skeletons], [8, 2])
        for skeleton, body_id in zip(skeletons.skeletons, BODIES):
            p = lambda joint: joint_position(body_id, joint)
            self.assert_point(skeleton.positions[SKELETON_HEAD], to_camera(p(HEAD)), "head")
            self.assert_point(skeleton.positions[LEFT_HAND], to_camera(p(WRIST_LEFT)), "left hand")
            self.assert_point(skeleton.positions[RIGHT_FOOT], to_camera(p(ANKLE_RIGHT)), "right foot")
            self.assert_point(skeleton.positions[NECK],
                              to_camera(mean(p(SHOULDER_LEFT), p(SHOULDER_RIGHT))), "neck")
            self.assert_point(skeleton.positions[TORSO],
                              to_camera(mean(p(SPINE_NAVEL), p(SPINE_CHEST))), "torso")
            for confidence in skeleton.confidences:
                self.assertAlmostEqual(confidence, self.confidence, places=5)
        # Labels: body 7 -> 8 on columns 0-1, body 1 -> 2 on columns 4-5, background 0.
        self.assertEqual((mask.encoding, mask.width, mask.height, mask.step), ("mono8", WIDTH, HEIGHT, WIDTH))
        expected_row = [8, 8, 0, 0, 2, 2, 0, 0]
        self.assertEqual(list(bytearray(mask.data)), expected_row * HEIGHT)
        self.assertEqual(list(info.K), [5.0, 0, 3.5, 0, 5.0, 2.5, 0, 0, 1])
        self.assertEqual((info.width, info.height), (WIDTH, HEIGHT))

    def test_nobody_is_an_empty_capture(self):
        key = self.publish_until_answered([])
        self.assertEqual(len(self.skeletons[key].skeletons), 0)
        self.assertEqual(list(bytearray(self.masks[key].data)), [0] * (WIDTH * HEIGHT))


if __name__ == "__main__":
    rospy.init_node("test_azure_kinect_adapter")
    rostest.rosrun("skeleton_fusion", "test_azure_kinect_adapter", AzureKinectAdapterTest, sys.argv)
