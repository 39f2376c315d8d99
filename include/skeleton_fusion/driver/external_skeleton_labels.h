// Which user of the driver's own mask (the depth segmentation's labels) an external detector's
// skeleton is. The detector numbers its users itself (openni_tracker's NiTE ids, the Azure
// adapter's body ids), unrelated to the segmentation's labels; the fusion needs user_id = the
// label of the person's pixels, and a wrong label is worse than none (the skeleton is then
// scored against another person's silhouette). ROS-free.
#pragma once

#include <cstdint>
#include <vector>

#include "skeleton_fusion/core/pinhole_camera.h"
#include "skeleton_fusion/core/skeleton_model.h"

namespace skeleton_fusion::driver {

// For each skeleton (in the sensor's optical frame), the label (1..) under most of its valid
// joints projected by `intrinsics` into `labels` (intrinsics.width x intrinsics.height,
// row-major; joints behind the camera or outside the image do not vote), if at least
// `min_votes` joints voted for it; each label goes to one skeleton only (the one with most votes
// for it; on a tie the first). 0 for a skeleton without one.
std::vector<uint16_t> maskLabelsOfSkeletons(const std::vector<core::Skeleton>& skeletons,
                                            const std::vector<uint16_t>& labels,
                                            const core::CameraIntrinsics& intrinsics,
                                            int min_votes = 3);

}  // namespace skeleton_fusion::driver
