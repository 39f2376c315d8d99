// The labelling cues of full_mirror (beyond the paper): evidence of a sensor skeleton's true
// left/right labelling that the masks cannot give (a mirrored skeleton covers the same pixels).
//  * Back views: NiTE assumes a user who faces it, so a skeleton it mirrors faces its sensor; a
//    sensor skeleton that faces more than back_view_angle away from its sensor is a back view
//    NiTE kept in the true labelling.
//  * Bent knees: knees bend forward, so a skeleton whose knees are both clearly bent forward is
//    labelled as it is, one whose knees are both bent backward is mirrored.
//  * A bent trunk: people bend forward far more than they lean back, so a skeleton whose neck
//    is more than trunk_lean ahead of its hips is labelled as it is, one whose neck is as far
//    behind them is mirrored. When the knees and the trunk disagree, neither is taken.
//    Views seen side-on are not judged by the knees or the trunk (the depth of shoulders and
//    hips decides the facing there, and NiTE's noise can turn it round).
// Such skeletons are this frame's references: a hypothesis labelled against one pays
// labelling_cost, and a labelling (the Kalman filter's) they keep contradicting is mirrored
// once their votes, decayed frame by frame, exceed relabel_votes.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::core {

struct LabellingCueParams {
  double back_view_angle = 120.0;  // degrees, 90..180; 180 turns the back-view cue off
  double knee_flexion = 0.04;      // m along the facing; 0 turns the knee cue off
  double trunk_lean = 0.25;        // m, the neck ahead of the hips along the facing; 0: off
  double side_on_angle = 60.0;     // degrees: a view within this of square to the torso is side-on
  double labelling_cost = 50.0;    // per hypothesis and reference it is labelled against
  double relabel_votes = 3.0;      // votes against a labelling that mirror it (4 frames of one view)
  double relabel_decay = 0.8;      // fraction of the votes kept from one frame to the next
  // 1: once there is a labelling to follow, the knees and the trunk are judged on the mean of
  // the sensors' skeletons put in that labelling (a sensor's constant joint bias averages out)
  // rather than on each sensor's skeleton; 0: on each.
  double knees_of_consensus = 1.0;
};

struct LabellingCueCounts {
  long back_views = 0;       // sensor skeletons facing away from their sensor
  long bent_knee_views = 0;  // sensor skeletons labelled by their knees
  long bent_trunk_views = 0; // sensor skeletons labelled by their trunk
  long relabellings = 0;     // labellings mirrored on the references' evidence
};

class LabellingCues {
 public:
  explicit LabellingCues(const LabellingCueParams& params = LabellingCueParams());
  void setParams(const LabellingCueParams& params) { params_ = params; }
  const LabellingCueParams& params() const { return params_; }

  // This frame's references from the sensors' skeletons (null for a sensor without one) and
  // the sensors' positions in the same frame; `labelling` (null before there is one) is the
  // labelling the fusion follows, for the knees of the consensus.
  void findReferences(const std::vector<const Skeleton*>& skeletons,
                      const std::vector<Eigen::Vector3d>& sensor_positions,
                      const Skeleton* labelling = nullptr);
  const std::vector<Skeleton>& references() const { return references_; }

  // Adds this frame's votes on `labelling`; true when they say it is mirrored (the votes are
  // then cleared and the relabelling counted).
  bool contradicts(const Skeleton& labelling);
  // labelling_cost times the number of references `hypothesis` is labelled against.
  double cost(const Skeleton& hypothesis) const;

  void reset() { votes_ = 0.0; }
  const LabellingCueCounts& counts() const { return counts_; }

 private:
  LabellingCueParams params_;
  // The knee and trunk cues on one skeleton: appends it (or its mirrored copy) when its knees
  // or its trunk say so, and they do not disagree.
  void judgePosture(const Skeleton& skeleton);

  std::vector<Skeleton> references_;
  double votes_ = 0.0;
  LabellingCueCounts counts_;
};

}  // namespace skeleton_fusion::core
