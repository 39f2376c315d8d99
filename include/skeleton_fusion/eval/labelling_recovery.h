// How long a row (a fusion method) stays left/right swapped once a sensor labels the person
// correctly: at start-up and after a loss the first sensor to track may see a mirrored back
// view, and the fusion should switch as soon as a correctly labelled sensor joins.
//
// With the labelling of scored_frame.h, frame by frame of the row in stamp order:
// - a correct sensor is seen at stamp t when some sensor frame within `window` of t (|dt| <=
//   window) is correct;
// - an episode opens at a frame of the row that is swapped while a correct sensor is seen
//   (none being open);
// - it closes at the row's first later frame that has an estimate and is not swapped; its
//   duration is the stamp difference. Frames without an estimate neither open nor close one;
// - one still open at the row's last frame lasts up to it and is counted as unresolved.
#pragma once

#include <vector>

#include "skeleton_fusion/eval/scored_frame.h"

namespace skeleton_fusion::eval {

struct LabellingRecovery {
  long swapped_frames = 0;                // the row's swapped frames
  long swapped_with_correct_sensor = 0;   // of those, while a correct sensor is seen
  std::vector<double> durations;          // s, one per episode, in time order
  long unresolved = 0;                    // episodes open at the end (in durations too)

  double median() const;  // s, of durations (mean of the middle two); NaN without episodes
  double max() const;     // s; NaN without episodes
};

// Frames in any order. Throws std::invalid_argument for a window that is negative or not finite.
LabellingRecovery labellingRecovery(std::vector<ScoredFrame> row,
                                    const std::vector<std::vector<ScoredFrame>>& sensors,
                                    double window);

// Several people's recoveries together: counts summed, durations person after person.
LabellingRecovery pooledRecovery(const std::vector<LabellingRecovery>& people);

}  // namespace skeleton_fusion::eval
