#include "skeleton_fusion/core/silhouette_renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace skeleton_fusion::core {

namespace {

constexpr int kMaxPolygonPoints = 64;

struct Polygon2d {
  std::array<Eigen::Vector2d, kMaxPolygonPoints> points;
  int size = 0;
};

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// floor and ceil to int without the libm calls (baseline x86-64 has no rounding instruction);
// pixel coordinates are clamped first, so a point close to the camera plane cannot overflow.
constexpr double kCoordinateLimit = 1e6;
int floorToInt(double value) {
  value = std::min(std::max(value, -kCoordinateLimit), kCoordinateLimit);
  const int truncated = static_cast<int>(value);
  return truncated - (value < truncated ? 1 : 0);
}
int ceilToInt(double value) { return -floorToInt(-value); }

bool lexicographicLess(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
}
// The same as a type, so that std::merge and std::sort inline it (a function pointer they call).
struct LexicographicLess {
  bool operator()(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    return lexicographicLess(a, b);
  }
};

// Andrew's monotone chain over points already in lexicographic order.
void convexHullOfSorted(const Eigen::Vector2d* points, int count, Polygon2d* hull) {
  int k = 0;
  for (int i = 0; i < count; ++i) {
    while (k >= 2 && cross(hull->points[k - 2], hull->points[k - 1], points[i]) <= 0) --k;
    hull->points[k++] = points[i];
  }
  for (int i = count - 2, lower = k + 1; i >= 0; --i) {
    while (k >= lower && cross(hull->points[k - 2], hull->points[k - 1], points[i]) <= 0) --k;
    hull->points[k++] = points[i];
  }
  hull->size = std::max(k - 1, 0);
}

// The vertices of a convex polygon (given in cyclic order) sorted by x in linear time: its two
// chains from the leftmost to the rightmost vertex are each monotone in x, so they merge.
void sortConvexRing(const Eigen::Vector2d* ring, int count, Eigen::Vector2d* out) {
  int leftmost = 0, rightmost = 0;
  for (int i = 1; i < count; ++i) {
    if (lexicographicLess(ring[i], ring[leftmost])) leftmost = i;
    if (lexicographicLess(ring[rightmost], ring[i])) rightmost = i;
  }
  std::array<Eigen::Vector2d, kMaxPolygonPoints> forward, backward;
  int forward_count = 0, backward_count = 0;
  // Index steps wrap by a comparison: an integer division per step cost more than the rest.
  for (int i = leftmost;; i = i + 1 == count ? 0 : i + 1) {
    forward[forward_count++] = ring[i];
    if (i == rightmost) break;
  }
  for (int i = leftmost == 0 ? count - 1 : leftmost - 1; i != rightmost;
       i = i == 0 ? count - 1 : i - 1) {
    backward[backward_count++] = ring[i];
  }
  std::merge(forward.begin(), forward.begin() + forward_count, backward.begin(),
             backward.begin() + backward_count, out, LexicographicLess());
}

// Lexicographic order for a nearly sorted array (ties of x within a chain): insertion sort.
void finishSort(Eigen::Vector2d* points, int count) {
  for (int i = 1; i < count; ++i) {
    const Eigen::Vector2d value = points[i];
    int j = i;
    for (; j > 0 && lexicographicLess(value, points[j - 1]); --j) points[j] = points[j - 1];
    points[j] = value;
  }
}

}  // namespace

bool boxCameraCorners(const BodyShape& shape, const Skeleton& skeleton, const PinholeCamera& camera,
                      std::array<Eigen::Vector3d, 8>* corners) {
  std::array<Eigen::Vector3d, 4> joints;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i) {
    joints[i] = camera.toCamera(skeleton.positions[shape.joints[i]]);
    centroid += 0.25 * joints[i];
  }
  Eigen::Vector3d normal = (joints[2] - joints[0]).cross(joints[3] - joints[1]);
  if (normal.norm() < 1e-12) return false;
  normal.normalize();
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector3d outward = joints[i] - centroid;
    outward -= outward.dot(normal) * normal;
    const double length = outward.norm();
    const Eigen::Vector3d grown =
        length > 1e-9 ? joints[i] + shape.lateral_margin / length * outward : joints[i];
    (*corners)[2 * i] = grown + shape.radius * normal;
    (*corners)[2 * i + 1] = grown - shape.radius * normal;
  }
  return true;
}

int Silhouette::area() const {
  int total = 0;
  for (const PixelSpan& span : spans_) total += span.end - span.begin;
  return total;
}

int Silhouette::overlap(const RowPrefixCounts& mask_counts) const {
  if (mask_counts.width() != width_ || mask_counts.height() != height_) {
    throw std::invalid_argument("Silhouette::overlap: silhouette of " + std::to_string(width_) +
                                "x" + std::to_string(height_) + " against a mask of " +
                                std::to_string(mask_counts.width()) + "x" +
                                std::to_string(mask_counts.height()));
  }
  int total = 0;
  for (int y = 0; y < height_; ++y) {
    for (const PixelSpan* span = rowBegin(y); span != rowEnd(y); ++span) {
      total += mask_counts.countInRow(y, span->begin, span->end);
    }
  }
  return total;
}

BinaryMask Silhouette::toMask() const {
  BinaryMask mask(width_, height_);
  for (int y = 0; y < height_; ++y) {
    for (const PixelSpan* span = rowBegin(y); span != rowEnd(y); ++span) {
      for (int x = span->begin; x < span->end; ++x) mask.set(x, y);
    }
  }
  return mask;
}

SilhouetteRenderer::SilhouetteRenderer(std::vector<BodyShape> shapes, int circle_segments)
    : shapes_(std::move(shapes)) {
  if (circle_segments < 8 || 2 * circle_segments > kMaxPolygonPoints) {
    throw std::invalid_argument("SilhouetteRenderer: circle_segments " +
                                std::to_string(circle_segments) + " is outside 8.." +
                                std::to_string(kMaxPolygonPoints / 2));
  }
  for (int segments : {8, 12, 16, circle_segments}) {
    if (segments > circle_segments || (!circles_.empty() && circles_.back().segments >= segments)) {
      continue;
    }
    CirclePolygon circle;
    circle.segments = segments;
    const double step = 2.0 * M_PI / segments;
    // A regular n-gon of circumradius R has area n/2 R^2 sin(2 pi / n): scale R to match pi r^2.
    circle.radius_scale = std::sqrt(2.0 * M_PI / (segments * std::sin(step)));
    // Its sides fall short of the circle by at most the sagitta r (1 - cos(pi / n)).
    circle.sagitta_per_radius = 1.0 - std::cos(M_PI / segments);
    for (int i = 0; i < segments; ++i) {
      circle.cos.push_back(std::cos(i * step));
      circle.sin.push_back(std::sin(i * step));
    }
    circles_.push_back(std::move(circle));
  }
}

const SilhouetteRenderer::CirclePolygon& SilhouetteRenderer::circleFor(double radius_px) const {
  for (const CirclePolygon& circle : circles_) {
    if (circle.sagitta_per_radius * radius_px <= kMaxOutlineError) return circle;
  }
  return circles_.back();
}

void SilhouetteRenderer::render(const Skeleton& skeleton, const PinholeCamera& camera,
                                Silhouette* out) const {
  const int width = camera.intrinsics().width;
  const int height = camera.intrinsics().height;
  const int shape_count = static_cast<int>(shapes_.size());
  out->width_ = width;
  out->height_ = height;
  out->raw_spans_.resize(static_cast<size_t>(height) * shape_count);
  out->raw_counts_.assign(height, 0);
  out->row_min_x_.resize(height);
  out->row_max_x_.resize(height);

  const double focal = std::max(camera.intrinsics().fx, camera.intrinsics().fy);
  std::array<Eigen::Vector3d, kMaxPolygonPoints> camera_points;
  std::array<Eigen::Vector2d, kMaxPolygonPoints> image_points;
  Polygon2d polygon;
  // Rows that any shape covers: the union below need not look at the others.
  int covered_first = height;
  int covered_last = -1;

  for (const BodyShape& shape : shapes_) {
    // 1. The shape's outline points, in the optical frame (or directly in the image).
    int point_count = 0;
    int ring_segments = 0;
    bool in_front = true;
    bool joints_valid = true;
    const int joint_count = shape.kind == ShapeKind::kSphere ? 1
                            : shape.kind == ShapeKind::kCylinder ? 2
                                                                 : 4;
    for (int i = 0; i < joint_count; ++i) joints_valid &= skeleton.isValid(shape.joints[i]);
    if (!joints_valid) continue;

    if (shape.kind == ShapeKind::kSphere) {
      const Eigen::Vector3d centre = camera.toCamera(skeleton.positions[shape.joints[0]]);
      if (centre.z() - shape.radius <= kNearClip) continue;
      // The tangent cone of a sphere of radius r at depth z has half-angle asin(r / |c|); its
      // image is close to a circle of radius f * r / sqrt(z^2 - r^2) around the projected centre.
      const double angular_radius =
          shape.radius / std::sqrt(centre.squaredNorm() - shape.radius * shape.radius);
      const Eigen::Vector2d centre_pixel = camera.projectCameraPoint(centre);
      const CirclePolygon& circle = circleFor(focal * angular_radius);
      const double rx = camera.intrinsics().fx * angular_radius * circle.radius_scale;
      const double ry = camera.intrinsics().fy * angular_radius * circle.radius_scale;
      for (int i = 0; i < circle.segments; ++i) {
        polygon.points[i] = centre_pixel + Eigen::Vector2d(rx * circle.cos[i], ry * circle.sin[i]);
      }
      polygon.size = circle.segments;
    } else {
      if (shape.kind == ShapeKind::kCylinder) {
        const Eigen::Vector3d a = camera.toCamera(skeleton.positions[shape.joints[0]]);
        const Eigen::Vector3d b = camera.toCamera(skeleton.positions[shape.joints[1]]);
        Eigen::Vector3d axis = b - a;
        if (axis.norm() < 1e-9) axis = Eigen::Vector3d::UnitZ();
        const Eigen::Vector3d u = axis.unitOrthogonal();
        const Eigen::Vector3d v = axis.normalized().cross(u);
        const double nearest = std::min(a.z(), b.z()) - shape.radius;
        if (nearest <= kNearClip) continue;
        // As few ring points as keep the outline within kMaxOutlineError pixels.
        const CirclePolygon& circle = circleFor(focal * shape.radius / nearest);
        ring_segments = circle.segments;
        const double radius = shape.radius * circle.radius_scale;
        // Ring of end a in [0, n), ring of end b in [n, 2n), each in cyclic order.
        const int n = ring_segments;
        for (int i = 0; i < n; ++i) {
          const Eigen::Vector3d offset = radius * (circle.cos[i] * u + circle.sin[i] * v);
          camera_points[i] = a + offset;
          camera_points[n + i] = b + offset;
        }
        point_count = 2 * n;
      } else {  // kBox
        std::array<Eigen::Vector3d, 8> corners;
        if (!boxCameraCorners(shape, skeleton, camera, &corners)) continue;
        for (const Eigen::Vector3d& corner : corners) camera_points[point_count++] = corner;
      }
      for (int i = 0; i < point_count; ++i) in_front &= camera_points[i].z() > kNearClip;
      if (!in_front) continue;
      for (int i = 0; i < point_count; ++i) {
        image_points[i] = camera.projectCameraPoint(camera_points[i]);
      }
      if (shape.kind == ShapeKind::kCylinder) {
        // Each end ring projects to a convex polygon: sort both in linear time and merge,
        // instead of sorting all 2n points (the hull was most of the rendering time).
        const int n = ring_segments;
        std::array<Eigen::Vector2d, kMaxPolygonPoints> ring_a, ring_b;
        sortConvexRing(image_points.data(), n, ring_a.data());
        sortConvexRing(image_points.data() + n, n, ring_b.data());
        std::merge(ring_a.begin(), ring_a.begin() + n, ring_b.begin(), ring_b.begin() + n,
                   image_points.begin(), LexicographicLess());
        finishSort(image_points.data(), point_count);
      } else {
        std::sort(image_points.begin(), image_points.begin() + point_count, LexicographicLess());
      }
      convexHullOfSorted(image_points.data(), point_count, &polygon);
    }
    if (polygon.size < 3) continue;

    // 2. Scan-convert the convex polygon: pixel (x, y) is covered when its centre is inside.
    double min_y = std::numeric_limits<double>::infinity();
    double max_y = -min_y;
    for (int i = 0; i < polygon.size; ++i) {
      min_y = std::min(min_y, polygon.points[i].y());
      max_y = std::max(max_y, polygon.points[i].y());
    }
    const int first_row = std::max(0, ceilToInt(min_y));
    const int last_row = std::min(height - 1, floorToInt(max_y));
    if (first_row > last_row) continue;
    covered_first = std::min(covered_first, first_row);
    covered_last = std::max(covered_last, last_row);
    for (int y = first_row; y <= last_row; ++y) {
      out->row_min_x_[y] = std::numeric_limits<double>::infinity();
      out->row_max_x_[y] = -std::numeric_limits<double>::infinity();
    }
    for (int i = 0; i < polygon.size; ++i) {
      const Eigen::Vector2d& p = polygon.points[i];
      const Eigen::Vector2d& q = polygon.points[i + 1 == polygon.size ? 0 : i + 1];
      const double edge_min_y = std::min(p.y(), q.y());
      const double edge_max_y = std::max(p.y(), q.y());
      const int edge_first = std::max(first_row, ceilToInt(edge_min_y));
      const int edge_last = std::min(last_row, floorToInt(edge_max_y));
      if (q.y() == p.y()) {
        if (edge_first == edge_last) {
          for (double x : {p.x(), q.x()}) {
            out->row_min_x_[edge_first] = std::min(out->row_min_x_[edge_first], x);
            out->row_max_x_[edge_first] = std::max(out->row_max_x_[edge_first], x);
          }
        }
        continue;
      }
      const double slope = (q.x() - p.x()) / (q.y() - p.y());
      for (int y = edge_first; y <= edge_last; ++y) {
        const double x = p.x() + (y - p.y()) * slope;
        out->row_min_x_[y] = std::min(out->row_min_x_[y], x);
        out->row_max_x_[y] = std::max(out->row_max_x_[y], x);
      }
    }
    for (int y = first_row; y <= last_row; ++y) {
      const int begin = std::max(0, ceilToInt(out->row_min_x_[y]));
      const int end = std::min(width, floorToInt(out->row_max_x_[y]) + 1);
      if (begin >= end) continue;
      out->raw_spans_[static_cast<size_t>(y) * shape_count + out->raw_counts_[y]++] =
          PixelSpan{begin, end};
    }
  }

  // 3. Union of the shapes, row by row.
  out->spans_.clear();
  out->row_offsets_.resize(height + 1);
  std::fill(out->row_offsets_.begin(), out->row_offsets_.begin() + std::min(covered_first, height), 0);
  for (int y = covered_first; y <= covered_last; ++y) {
    out->row_offsets_[y] = static_cast<int>(out->spans_.size());
    PixelSpan* row = &out->raw_spans_[static_cast<size_t>(y) * shape_count];
    const int count = out->raw_counts_[y];
    if (count == 0) continue;
    // A few spans per row: insertion sort by first column (the union does not depend on the
    // order of spans that start together).
    for (int i = 1; i < count; ++i) {
      const PixelSpan value = row[i];
      int j = i;
      for (; j > 0 && value.begin < row[j - 1].begin; --j) row[j] = row[j - 1];
      row[j] = value;
    }
    PixelSpan current = row[0];
    for (int i = 1; i < count; ++i) {
      if (row[i].begin <= current.end) {
        current.end = std::max(current.end, row[i].end);
      } else {
        out->spans_.push_back(current);
        current = row[i];
      }
    }
    out->spans_.push_back(current);
  }
  for (int y = std::max(covered_last + 1, 0); y <= height; ++y) {
    out->row_offsets_[y] = static_cast<int>(out->spans_.size());
  }
}

BinaryMask SilhouetteRenderer::renderMask(const Skeleton& skeleton,
                                          const PinholeCamera& camera) const {
  Silhouette silhouette;
  render(skeleton, camera, &silhouette);
  return silhouette.toMask();
}

}  // namespace skeleton_fusion::core
