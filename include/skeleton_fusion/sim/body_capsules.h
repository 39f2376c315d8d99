// The simulated person's body as capsules (segments swept by a sphere) between the 15 joints,
// with anthropometric radii. Deliberately not the fusion's own model (cylinders and a box,
// core/skeleton_model.h): the fusion must cope with a body that its cylinders only approximate.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::sim {

struct Capsule {
  Eigen::Vector3d a;
  Eigen::Vector3d b;
  double radius;  // m
};

// Radii (m) of an adult of average build; scale them for thinner or stronger subjects.
struct BodyCapsuleRadii {
  double head = 0.10;
  double neck = 0.055;
  double upper_trunk = 0.13;    // neck to torso
  double lower_trunk = 0.12;    // torso to the hips' centre
  double shoulder_girdle = 0.065;
  double trunk_side = 0.09;     // each shoulder to its hip: gives the trunk its width
  double pelvis = 0.10;         // hip to hip
  double upper_arm = 0.048;
  double forearm = 0.04;
  double hand = 0.045;          // a ball just beyond the wrist
  double thigh = 0.075;
  double shank = 0.055;
  double foot = 0.045;          // ankle forward to the toes

  BodyCapsuleRadii scaled(double factor) const;
};

// The capsules of the body in the pose of `skeleton` (all joints must be valid).
std::vector<Capsule> bodyCapsules(const core::Skeleton& skeleton,
                                  const BodyCapsuleRadii& radii = BodyCapsuleRadii());

}  // namespace skeleton_fusion::sim
