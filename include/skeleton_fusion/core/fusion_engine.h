// The fusion of one person, frame by frame (the paper's whole method, plus its baselines):
// sensor skeletons (in the world frame) and user masks in, fused skeleton out. A pipeline of
// stages, each with one job, chosen once by the method's specification (fusion_method.h):
//   the frame clock (stale, looped and gapped stamps) -> input cleaning (input_cleaner.h)
//   -> the labelling cues (labelling_cues.h) -> the per-joint Kalman filter
//   -> hypotheses (hypotheses.h) -> scoring (hypothesis_scorer.h) -> the Viterbi smoother,
//   which keeps each frame's hypotheses (viterbi_smoother.h) -> the output.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "skeleton_fusion/core/dynamic_model.h"
#include "skeleton_fusion/core/fusion_method.h"
#include "skeleton_fusion/core/hypotheses.h"
#include "skeleton_fusion/core/hypothesis_scorer.h"
#include "skeleton_fusion/core/input_cleaner.h"
#include "skeleton_fusion/core/joint_kalman_filter.h"
#include "skeleton_fusion/core/labelling_cues.h"
#include "skeleton_fusion/core/observation_model.h"
#include "skeleton_fusion/core/sensor_input.h"
#include "skeleton_fusion/core/skeleton_kalman_filter.h"
#include "skeleton_fusion/core/skeleton_model.h"
#include "skeleton_fusion/core/tracking_params.h"
#include "skeleton_fusion/core/viterbi_smoother.h"

namespace skeleton_fusion::core {

// Which filter output is the Kalman hypothesis of the trellis.
enum class KalmanHypothesisSource { kUpdated, kPredicted };

struct FusionParams {
  FusionMethod method = FusionMethod::kFull;
  int window = 10;  // M: frames of the Viterbi window
  int lag = 5;      // frames behind the newest of the smoothed estimate, 0 <= lag < window
  ObservationParams observation;       // mu, sigma of eq. 6
  JointSigmas joint_speed_sigmas = defaultJointSpeedSigmas();  // eq. 7, m/s per axis
  double sigma_scale = 1.0;            // multiplies every sigma_j
  double dynamic_noise_floor = DynamicModel::kDefaultNoiseFloor;  // m, see dynamic_model.h
  double sensor_jitter_at_2m = 0.02;  // m, per-axis joint noise of a sensor at 2 m (grows with z^2)
  KalmanParams kalman;                 // section 3.6, gate included
  KalmanHypothesisSource kalman_source = KalmanHypothesisSource::kUpdated;
  int render_width = 160;  // masks wider than this are shrunk by an integer factor first
  double max_gap = 1.0;        // s; a longer gap between frames re-initialises the state
  double max_jump_back = 1.0;  // s; a stamp this much older than the last resets (bag loop)
  // s; the longest the fusion goes on with no sensor skeleton at all (the filter predicts over
  // a dropped frame or two). Beyond it there is no estimate, and the filters start afresh from
  // the sensors that see the person next, rather than from a prediction that has drifted.
  double max_coast = 0.3;
  // full_mirror only: each sensor's joint enters the Kalman filter with its own noise
  // (measurementNoise in skeleton_kalman_filter.h), R's std times (z / 2 m)^measurement_depth_exponent (z its depth in that sensor; Kinect-class depth
  // error grows with z^2), times inferred_noise_scale when NiTE inferred the joint (confidence
  // below kTrackedConfidence) rather than tracked it. 0 and 1 give the paper's one R.
  double measurement_depth_exponent = 2.0;
  double inferred_noise_scale = 10.0;
  // full_mirror only: back views and bent knees steer the labelling (labelling_cues.h).
  LabellingCueParams labelling;
  // Several people (person_fusion.h): association, when tracks start and end. Not the engine's.
  TrackingParams tracking;

  // Empty when usable, else what is wrong, naming the value.
  std::string validationError() const;
};

struct FusionOutput {
  bool valid = false;  // false when the frame was dropped or nothing saw the person
  Skeleton skeleton;   // zero-lag estimate (end of the best path), per-joint confidence
  HypothesisKind winner_kind = HypothesisKind::kSensor;
  int winner_sensor = -1;
  bool smoothed_valid = false;
  Skeleton smoothed;  // fixed-lag estimate of the frame stamped smoothed_stamp
  double smoothed_stamp = 0.0;
  std::vector<std::string> warnings;  // what was wrong with this frame's input, and what was done
};

struct FusionStats {
  long frames = 0;                 // frames processed
  long dropped_stale = 0;          // stamp not after the last one
  long resets = 0;                 // stamp jumped back by more than max_jump_back
  long reinitialisations = 0;      // gap longer than max_gap
  long coasting_stops = 0;         // no sensor skeleton for longer than max_coast
  InputCounts input;               // what input cleaning refused or repaired
  LabellingCueCounts labelling;    // full_mirror's labelling cues
  GateCounts gate;                 // Kalman measurement gate
  std::array<long, kHypothesisKindCount> wins{};  // winning hypothesis kind per frame
};

// Adds every count of `from` to `to` (the engines of several tracks).
void addStats(const FusionStats& from, FusionStats* to);

class FusionEngine {
 public:
  // Throws std::invalid_argument when params are not usable.
  explicit FusionEngine(const FusionParams& params = FusionParams());

  // Fuses the frame captured at `stamp` (seconds). The number of sensors may change.
  FusionOutput process(double stamp, const std::vector<SensorInput>& inputs);
  void reset();

  const FusionParams& params() const { return params_; }
  // Live-tunable: observation, sigma scale, gate, lag (method and window need a new engine).
  void setParams(const FusionParams& params);
  const FusionStats& stats() const { return stats_; }

 private:
  // The frame clock: false when the frame is dropped; resets or re-initialises the state when
  // the stamps say so. dt is the step since the last frame (0 after a restart).
  bool admitStamp(double stamp, double* dt, FusionOutput* output);
  void reinitialise();
  // Joints a sensor did not give are filled from the previous estimate, else from the mean
  // of the others.
  Skeleton fallbackSkeleton() const;
  // prediction: the filter's for this step when it has started (computed with labelling cues).
  void stepFilter(double dt, size_t sensor_count, bool started, const Skeleton& prediction);
  void fuseWithTrellis(double stamp, const std::vector<SensorInput>& inputs, FusionOutput* output);

  FusionParams params_;
  MethodSpec spec_;
  InputCleaner cleaner_;
  LabellingCues cues_;
  SkeletonKalmanFilter filter_;  // of spec_.filter_order; unused when that is -1
  HypothesisScorer scorer_;
  ViterbiSmoother<Hypothesis> smoother_;

  bool has_last_stamp_ = false;
  double last_stamp_ = 0.0;
  bool has_last_skeleton_stamp_ = false;  // of the last frame in which a sensor gave a skeleton
  double last_skeleton_stamp_ = 0.0;
  bool has_last_output_ = false;
  Skeleton last_output_;
  FusionStats stats_;

  // Per-frame scratch, kept to avoid reallocation.
  std::vector<CleanSensor> sensors_;
  std::vector<JointNoise> sensor_noise_;  // expected noise of each sensor's joints
  std::vector<const Skeleton*> skeleton_pointers_;
  std::vector<Eigen::Vector3d> sensor_positions_;
  std::vector<SensorSkeleton> sensor_skeletons_;
  std::vector<Skeleton> measurements_;
  std::vector<JointNoise> measurement_noise_;  // per measurement and joint, m (Kalman R)
  std::vector<double> observation_costs_;
  std::vector<Hypothesis> candidates_;
};

}  // namespace skeleton_fusion::core
