#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "skeleton_fusion/sim/scene.h"

using namespace skeleton_fusion::sim;

namespace {
// The message parseScene throws for `text`; empty when it accepts it.
std::string errorOf(const std::string& text) {
  try {
    parseScene(text, "scene.yaml");
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

bool mentions(const std::string& message, const std::string& part) {
  return message.find(part) != std::string::npos;
}
}  // namespace

TEST(Scene, AFileGivesEachPersonsMotionPlaceAndTimes) {
  const Scene scene = parseScene(
      "name: test\n"
      "people:\n"
      "  - motion: builtin:squats\n"
      "  - {motion: builtin:walk_line, duration: 8, offset: 0.5, x: 1.5, y: -0.25, heading: 90,"
      " start: 2, stop: 6.5}\n"
      "  - motion: clips/walk.bvh\n",
      "scene.yaml", "/data");
  EXPECT_EQ(scene.name, "test");
  ASSERT_EQ(scene.people.size(), 3u);
  EXPECT_EQ(scene.people[0].motion, "builtin:squats");
  EXPECT_EQ(scene.people[0].start, 0.0);
  EXPECT_TRUE(std::isinf(scene.people[0].stop));
  const ScenePerson& walker = scene.people[1];
  EXPECT_EQ(walker.motion_duration, 8.0);
  EXPECT_EQ(walker.offset, 0.5);
  EXPECT_EQ(walker.x, 1.5);
  EXPECT_EQ(walker.y, -0.25);
  EXPECT_EQ(walker.heading, 90.0);
  EXPECT_EQ(walker.start, 2.0);
  EXPECT_EQ(walker.stop, 6.5);
  EXPECT_EQ(scene.people[2].motion, "/data/clips/walk.bvh");  // relative to the scene's folder
}

TEST(Scene, BadFilesAreRefusedNamingTheFilePersonKeyAndValue) {
  EXPECT_TRUE(mentions(errorOf("people:\n  - motion: builtin:squats\n    speed: 2\n"),
                       "scene.yaml: people[0]: unknown key 'speed'"));
  EXPECT_TRUE(mentions(errorOf("people:\n  - motion: builtin:squats\n  - motion: builtin:dance\n"),
                       "people[1].motion: unknown built-in motion 'dance'"));
  EXPECT_TRUE(mentions(errorOf("people:\n  - {motion: builtin:squats, start: 3, stop: 2}\n"),
                       "people[0].stop: 2 s is not after start = 3 s"));
  EXPECT_TRUE(mentions(errorOf("people:\n  - {motion: builtin:squats, x: near}\n"),
                       "people[0].x: 'near' is not a number"));
  EXPECT_TRUE(mentions(errorOf("people:\n  - {motion: builtin:squats, start: .inf}\n"),
                       "people[0].start: is not a finite number"));
  EXPECT_TRUE(mentions(errorOf("people:\n  - {motion: builtin:squats, start: -1}\n"),
                       "people[0].start: -1 is outside 0..3600"));
  EXPECT_TRUE(mentions(errorOf("people:\n  - {x: 1}\n"), "people[0]: missing key 'motion'"));
  EXPECT_TRUE(mentions(errorOf("people: []\n"), "people: must be a list of 1 to 6 people"));
  EXPECT_TRUE(mentions(errorOf("persons:\n  - motion: builtin:squats\n"), "unknown key 'persons'"));
  std::string seven = "people:\n";
  for (int p = 0; p < 7; ++p) seven += "  - motion: builtin:squats\n";
  EXPECT_TRUE(mentions(errorOf(seven), "people: 7 people; at most 6"));
  EXPECT_TRUE(mentions(errorOf("people: ["), "scene.yaml: not valid YAML"));
}

TEST(Scene, ThePackagesScenesLoad) {
  for (const std::string& name : {"two_people_crossing", "experimenter_walks_in", "three_people"}) {
    const Scene scene = loadScene(SKELETON_FUSION_SOURCE_DIR "/config/scene_" + name + ".yaml");
    EXPECT_EQ(scene.name, name);
    EXPECT_GE(scene.people.size(), 2u) << name;
  }
  const Scene walk_in = loadScene(SKELETON_FUSION_SOURCE_DIR "/config/scene_experimenter_walks_in.yaml");
  EXPECT_EQ(walk_in.people[1].motion, "builtin:visit");
  EXPECT_EQ(walk_in.people[1].start, 4.0);
}

TEST(Scene, MotionsGivenOneByOneStandSideBySide) {
  const Scene one = sceneOfMotions({"builtin:squats"}, 12.0);
  ASSERT_EQ(one.people.size(), 1u);
  EXPECT_EQ(one.people[0].y, 0.0);
  EXPECT_EQ(one.people[0].motion_duration, 12.0);
  const Scene three = sceneOfMotions({"builtin:squats", "builtin:arms", "builtin:demo"}, 0.0);
  ASSERT_EQ(three.people.size(), 3u);
  EXPECT_EQ(three.people[0].y, -1.0);
  EXPECT_EQ(three.people[1].y, 0.0);
  EXPECT_EQ(three.people[2].y, 1.0);
  EXPECT_EQ(three.name, "squats+arms+demo");
  EXPECT_THROW(sceneOfMotions(std::vector<std::string>(7, "builtin:squats"), 0.0), std::invalid_argument);
}

TEST(Scene, APlacedMotionIsThereBetweenItsStartAndStopOnly) {
  Motion motion;
  motion.name = "ramp";
  motion.frame_period = 0.5;
  for (int f = 0; f <= 8; ++f) {  // 4 s, the head rising 1 cm per frame
    skeleton_fusion::core::Skeleton skeleton;
    for (auto& position : skeleton.positions) position = Eigen::Vector3d(0, 0, 0.01 * f);
    skeleton.confidences.fill(1.0);
    motion.frames.push_back(skeleton);
  }
  ScenePerson person;
  person.offset = 1.0;
  person.start = 2.0;
  const PlacedMotion placed(person, motion);
  EXPECT_DOUBLE_EQ(placed.stop(), 5.0);  // the 3 s left of the motion after the offset
  EXPECT_FALSE(placed.presentAt(1.9));
  EXPECT_TRUE(placed.presentAt(2.0));
  EXPECT_TRUE(placed.presentAt(5.0));
  EXPECT_FALSE(placed.presentAt(5.1));
  // Scene time 3 s is 1 s after the start: 2 s into the motion, frame 4.
  EXPECT_NEAR(placed.skeletonAt(3.0).positions[0].z(), 0.04, 1e-12);
  person.offset = 4.0;
  EXPECT_THROW(PlacedMotion(person, motion), std::invalid_argument);
}
