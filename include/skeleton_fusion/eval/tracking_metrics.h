// Multi-object tracking figures of one stream (a fusion method's tracks, or one sensor's NiTE
// users) against the ground-truth people, frame by frame, and the per-frame matching the
// accuracy rows use too.
//
// Matching of a frame (CLEAR MOT, Bernardin & Stiefelhagen, "Evaluating multiple object
// tracking performance: the CLEAR MOT metrics", EURASIP J. Image and Video Processing 2008,
// section 2.1.1): the cost of a (person, skeleton) pair is the MPJPE over the joints valid in
// both (core::meanJointDistance); a pair costing more than the gate (or sharing no joint) is
// never matched. First, each person matched in the stream's previous frame keeps that track
// when the track is in this frame within the gate; then the people and skeletons left are
// matched by the gated assignment of least total cost (core::solveAssignment).
//
// Counted over the frames given (sums over frames t):
//   GT     = sum g_t, the people present;    TP (matches) = sum c_t, the matched pairs
//   FN     = sum m_t, present people without a match ("missed people", person-frames)
//   FP     = the skeletons matched to nobody (false-positive frames)
//   IDSW   = a person matched to a track other than the one it was last matched to (at any
//            earlier frame, so a switch across a gap counts too), Bernardin & Stiefelhagen's
//            mismatches mme_t
//   MOTA   = 1 - (FN + FP + IDSW) / GT  (Bernardin & Stiefelhagen 2008, eq. 3); may be negative
//   MOTP   = sum of the matched pairs' costs / TP, m (their eq. 2, with MPJPE as the distance)
//   Frag   = per person, the runs of missed present frames that lie between two matched frames
//            (a tracked trajectory interrupted and resumed; Li, Huang & Nevatia, CVPR 2009, as
//            py-motmetrics counts it); frames the person is absent change nothing
//   false tracks = track ids that appear in some frame and are matched in none
// Identity figures (Ristani, Solera, Zou, Cucchiara & Tomasi, "Performance measures and a data
// set for multi-target, multi-camera tracking", ECCV 2016 workshops, section 4): a person and a
// track co-occur in a frame when both are present and their cost is within the gate (whatever
// the frame's matching). IDTP is the largest total number of co-occurring frames over one-to-one
// assignments of tracks to people (core::solveAssignment on max - count), so that each person
// is identified by at most one track over the whole sequence. Then
//   IDFN = GT - IDTP, IDFP = (skeletons in the frames) - IDTP,
//   IDF1 = 2 IDTP / (2 IDTP + IDFP + IDFN), IDP = IDTP / (IDTP + IDFP), IDR = IDTP / (IDTP + IDFN).
// A ratio without data (GT or skeletons 0) is NaN.
#pragma once

#include <limits>
#include <map>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace skeleton_fusion::eval {

// The default gate (m, MPJPE over common joints) of a (person, skeleton) pair.
constexpr double kDefaultMatchGate = 0.5;

struct TrackingFigures {
  long frames = 0;           // frames given
  long truth_count = 0;      // GT: people present, summed over frames
  long estimate_count = 0;   // skeletons, summed over frames
  long matches = 0;          // TP
  long misses = 0;           // FN (person-frames)
  long false_positives = 0;  // FP (skeleton-frames)
  long id_switches = 0;
  long fragmentations = 0;
  long tracks = 0;           // distinct track ids seen
  long false_tracks = 0;     // of those, never matched
  long id_true_positives = 0;
  double mota = std::numeric_limits<double>::quiet_NaN();
  double motp = std::numeric_limits<double>::quiet_NaN();  // m
  double idf1 = std::numeric_limits<double>::quiet_NaN();
  double idp = std::numeric_limits<double>::quiet_NaN();
  double idr = std::numeric_limits<double>::quiet_NaN();
};

// One person's share of the figures.
struct PersonTracking {
  int person = 0;
  long present = 0;     // frames present
  long matched = 0;
  long missed = 0;
  long id_switches = 0;
  long fragmentations = 0;
  int identity = -1;    // the track IDF1 assigns to the person; -1: none
  long identity_frames = 0;  // the frames they co-occur (the person's share of IDTP)
};

class TrackingAccumulator {
 public:
  // gate: m, finite and positive (throws std::invalid_argument naming it otherwise).
  explicit TrackingAccumulator(double gate = kDefaultMatchGate);

  // One frame: the people present (ids, distinct), the stream's skeletons' track ids, and
  // cost(person, skeleton) as above (NaN: no joint in common). Returns, per person, the
  // column of its skeleton or -1. Throws std::invalid_argument when the sizes disagree.
  std::vector<int> addFrame(const std::vector<int>& people, const std::vector<int>& tracks,
                            const Eigen::MatrixXd& cost);

  TrackingFigures figures() const;
  // In person id order.
  std::vector<PersonTracking> people() const;
  double gate() const { return gate_; }

 private:
  struct PersonState {
    PersonTracking figures;
    int last_track = 0;        // the track it was last matched to (valid when ever_matched)
    bool ever_matched = false;
    long last_matched_frame = -1;
    bool interrupted = false;  // missed while present since its last match
  };
  // IDTP's assignment: per person, its track and their co-occurring frames.
  std::map<int, std::pair<int, long>> identities() const;

  double gate_;
  TrackingFigures totals_;
  double matched_cost_sum_ = 0.0;
  std::map<int, PersonState> people_;
  std::map<int, bool> track_matched_;                  // every track seen: ever matched
  std::map<std::pair<int, int>, long> co_occurrences_;  // (person, track) -> frames
};

}  // namespace skeleton_fusion::eval
