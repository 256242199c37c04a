#include "sim/ground_truth.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <opencv2/core/utility.hpp>

#include "common/input_error.h"
#include "sim/person.h"

namespace tgrsim::sim {
namespace {

// A box grown point by point.
struct BoxAccumulator {
  double left{std::numeric_limits<double>::infinity()};
  double top{std::numeric_limits<double>::infinity()};
  double right{-std::numeric_limits<double>::infinity()};
  double bottom{-std::numeric_limits<double>::infinity()};

  void AddPoint(double x, double y) {
    left = std::min(left, x);
    right = std::max(right, x);
    top = std::min(top, y);
    bottom = std::max(bottom, y);
  }
  void AddPixel(int i, int j) {
    left = std::min(left, static_cast<double>(i));
    right = std::max(right, static_cast<double>(i + 1));
    top = std::min(top, static_cast<double>(j));
    bottom = std::max(bottom, static_cast<double>(j + 1));
  }
  void Add(const BoxAccumulator& other) {
    left = std::min(left, other.left);
    right = std::max(right, other.right);
    top = std::min(top, other.top);
    bottom = std::max(bottom, other.bottom);
  }
  void AddBox(const PixelBox& box) {
    if (box.Empty()) return;
    AddPoint(box.left_px, box.top_px);
    AddPoint(box.right_px, box.bottom_px);
  }
  bool Empty() const { return !(right >= left && bottom >= top); }
  PixelBox Clipped(double width, double height) const {
    if (Empty()) return {};
    PixelBox box{std::clamp(left, 0.0, width), std::clamp(top, 0.0, height), std::clamp(right, 0.0, width),
                 std::clamp(bottom, 0.0, height)};
    if (box.Empty()) return {};
    return box;
  }
};

// Points on a unit circle in the xy plane.
std::vector<Eigen::Vector2d> Circle(int n) {
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * std::numbers::pi * k / n;
    points.emplace_back(std::cos(a), std::sin(a));
  }
  return points;
}

// Samples on a sphere of radii (rx, ry, rz) centred at z0: latitude rings and the poles; with
// `half` = +1 or -1 only that hemisphere (capsule ends).
void SampleEllipsoid(const Eigen::Vector3d& radii, double z0, int half, int n, std::vector<Eigen::Vector3d>& out) {
  const std::vector<Eigen::Vector2d> ring = Circle(n);
  const int n_lat = std::max(4, n / 2);
  for (int i = 0; i <= n_lat; ++i) {
    const double lat = -0.5 * std::numbers::pi + std::numbers::pi * i / n_lat;  // -90..90 degrees
    const double z = std::sin(lat);
    if (half > 0 && z < 0.0) continue;
    if (half < 0 && z > 0.0) continue;
    const double c = std::cos(lat);
    if (i == 0 || i == n_lat) {
      out.emplace_back(0.0, 0.0, z0 + radii.z() * z);
      continue;
    }
    for (const Eigen::Vector2d& xy : ring) {
      out.emplace_back(radii.x() * c * xy.x(), radii.y() * c * xy.y(), z0 + radii.z() * z);
    }
  }
}

// Surface samples of a geom in its own frame (MuJoCo's conventions: capsules and cylinders along z,
// size = radius and half length; boxes by half sizes).
std::vector<Eigen::Vector3d> GeomSamples(int type, const mjtNum* size, int n) {
  std::vector<Eigen::Vector3d> out;
  const std::vector<Eigen::Vector2d> ring = Circle(n);
  switch (type) {
    case mjGEOM_SPHERE: SampleEllipsoid(Eigen::Vector3d::Constant(size[0]), 0.0, 0, n, out); break;
    case mjGEOM_ELLIPSOID: SampleEllipsoid(Eigen::Vector3d(size[0], size[1], size[2]), 0.0, 0, n, out); break;
    case mjGEOM_CAPSULE: {
      const double r = size[0];
      const double h = size[1];
      const int n_rings = 6;
      for (int i = 0; i < n_rings; ++i) {
        const double z = -h + 2.0 * h * i / (n_rings - 1);
        for (const Eigen::Vector2d& xy : ring) out.emplace_back(r * xy.x(), r * xy.y(), z);
      }
      SampleEllipsoid(Eigen::Vector3d::Constant(r), h, +1, n, out);
      SampleEllipsoid(Eigen::Vector3d::Constant(r), -h, -1, n, out);
      break;
    }
    case mjGEOM_CYLINDER: {
      const double r = size[0];
      const double h = size[1];
      const int n_rings = 4;
      for (int i = 0; i < n_rings; ++i) {
        const double z = -h + 2.0 * h * i / (n_rings - 1);
        for (const Eigen::Vector2d& xy : ring) out.emplace_back(r * xy.x(), r * xy.y(), z);
      }
      out.emplace_back(0.0, 0.0, h);
      out.emplace_back(0.0, 0.0, -h);
      break;
    }
    case mjGEOM_BOX: {
      // a grid on every face (edges included): a box's image under a fisheye is curved
      const int m = 6;
      for (int axis = 0; axis < 3; ++axis) {
        for (const double sign : {-1.0, 1.0}) {
          const int a = (axis + 1) % 3;
          const int b = (axis + 2) % 3;
          for (int i = 0; i <= m; ++i) {
            for (int j = 0; j <= m; ++j) {
              Eigen::Vector3d p;
              p[axis] = sign * size[axis];
              p[a] = size[a] * (-1.0 + 2.0 * i / m);
              p[b] = size[b] * (-1.0 + 2.0 * j / m);
              out.push_back(p);
            }
          }
        }
      }
      break;
    }
    default: throw InputError("ground truth: person geom of unsupported type " + std::to_string(type));
  }
  return out;
}

// Connects every sample to its nearest neighbours: the segments along which the surface crosses the
// border of the field of view are searched.
std::vector<std::pair<int, int>> NeighbourEdges(const std::vector<Eigen::Vector3d>& samples) {
  constexpr size_t kNeighbours = 4;
  std::vector<std::pair<int, int>> edges;
  const int n = static_cast<int>(samples.size());
  std::vector<std::pair<double, int>> distances;
  for (int i = 0; i < n; ++i) {
    distances.clear();
    for (int j = 0; j < n; ++j) {
      if (j != i) distances.emplace_back((samples[static_cast<size_t>(i)] - samples[static_cast<size_t>(j)]).squaredNorm(), j);
    }
    const size_t k = std::min(kNeighbours, distances.size());
    std::partial_sort(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(k), distances.end());
    for (size_t m = 0; m < k; ++m) {
      const int j = distances[m].second;
      edges.emplace_back(std::min(i, j), std::max(i, j));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

Eigen::Vector3d Vec3(const mjtNum* v) { return {v[0], v[1], v[2]}; }

// The truncated part of a silhouette is sampled on at most about this many grid points per person
// (a coarser lattice, each point weighted by the cells it stands for, when the part is larger).
constexpr double kMaxTruncationRays = 16384.0;

Eigen::Matrix3d Mat3(const mjtNum* m) {
  Eigen::Matrix3d r;
  r << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
  return r;
}

}  // namespace

void GroundTruthConfig::ValidateOrThrow() const {
  if (visibility_stride_px < 1 || visibility_stride_px > 16) {
    throw FieldError(visibility_stride_px,
                     "ground_truth.visibility_stride_px must lie in 1..16, got " + std::to_string(visibility_stride_px));
  }
  if (samples_per_circle < 8 || samples_per_circle > 256) {
    throw FieldError(samples_per_circle,
                     "ground_truth.samples_per_circle must lie in 8..256, got " + std::to_string(samples_per_circle));
  }
}

bool PixelBox::Contains(const PixelBox& inner, double tolerance_px) const {
  if (inner.Empty()) return true;
  if (Empty()) return false;
  return inner.left_px >= left_px - tolerance_px && inner.top_px >= top_px - tolerance_px &&
         inner.right_px <= right_px + tolerance_px && inner.bottom_px <= bottom_px + tolerance_px;
}

bool PixelBox::Contains(const Eigen::Vector2d& point_px) const {
  return !Empty() && point_px.x() >= left_px && point_px.x() <= right_px && point_px.y() >= top_px && point_px.y() <= bottom_px;
}

GroundTruthExtractor::GroundTruthExtractor(const mjModel& model, const camera_model::CameraModel& camera,
                                           const GroundTruthConfig& config)
    : model_(model), camera_(camera), extended_camera_(camera_model::WidestFieldOfView(camera.intrinsics())), config_(config) {
  config_.ValidateOrThrow();
  person_of_geom_.assign(static_cast<size_t>(model.ngeom), -1);
  hs_of_geom_.assign(static_cast<size_t>(model.ngeom), 0);
  struct PersonPart {
    int geom;
    int person_id;
    BodyPart part;
  };
  std::vector<PersonPart> parts;
  for (int g = 0; g < model.ngeom; ++g) {
    const char* name = mj_id2name(&model, mjOBJ_GEOM, g);
    if (name == nullptr) continue;
    const auto parsed = ParsePersonGeomName(name);
    if (parsed) parts.push_back({g, parsed->first, parsed->second});
  }
  // each geom's surface samples and their neighbour edges on their own (the same in any order)
  std::vector<BodyGeom> geoms(parts.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(parts.size())), [&](const cv::Range& range) {
    for (int k = range.start; k < range.end; ++k) {
      const PersonPart& p = parts[static_cast<size_t>(k)];
      BodyGeom& geom = geoms[static_cast<size_t>(k)];
      geom.geom = p.geom;
      geom.head_shoulder = IsHeadShoulderPart(p.part);
      geom.samples_G = GeomSamples(model.geom_type[p.geom], model.geom_size + 3 * p.geom, config_.samples_per_circle);
      geom.edges = NeighbourEdges(geom.samples_G);
    }
  });
  for (size_t k = 0; k < parts.size(); ++k) {
    const int id = parts[k].person_id;
    auto it = std::find_if(people_.begin(), people_.end(), [id](const PersonGeoms& p) { return p.id == id; });
    if (it == people_.end()) {
      PersonGeoms person;
      person.id = id;
      person.root_body = mj_name2id(&model, mjOBJ_BODY, ("person" + std::to_string(id)).c_str());
      people_.push_back(person);
      it = people_.end() - 1;
    }
    if (parts[k].part == BodyPart::kHead) it->head_geom = parts[k].geom;
    it->geoms.push_back(std::move(geoms[k]));
  }
  std::sort(people_.begin(), people_.end(), [](const PersonGeoms& a, const PersonGeoms& b) { return a.id < b.id; });
  for (size_t k = 0; k < people_.size(); ++k) {
    for (const BodyGeom& geom : people_[k].geoms) {
      person_of_geom_[static_cast<size_t>(geom.geom)] = static_cast<int>(k);
      hs_of_geom_[static_cast<size_t>(geom.geom)] = geom.head_shoulder ? 1 : 0;
    }
  }

  // the visibility grid: pixel centres at stride * i + stride / 2
  const int s = config_.visibility_stride_px;
  const camera_model::CameraIntrinsics& in = camera_.intrinsics();
  grid_cols_ = (in.width_px - s / 2 + s - 1) / s;
  grid_rows_ = (in.height_px - s / 2 + s - 1) / s;
  grid_rays_C_.assign(static_cast<size_t>(grid_cols_) * static_cast<size_t>(grid_rows_), Eigen::Vector3f::Zero());
  cv::parallel_for_(cv::Range(0, grid_rows_), [&](const cv::Range& rows) {
    for (int r = rows.start; r < rows.end; ++r) {
      for (int c = 0; c < grid_cols_; ++c) {
        const auto ray = camera_.Unproject(Eigen::Vector2d(c * s + s / 2, r * s + s / 2));
        if (ray)
          grid_rays_C_[static_cast<size_t>(r) * static_cast<size_t>(grid_cols_) + static_cast<size_t>(c)] = ray->cast<float>();
      }
    }
  });
}

GroundTruthExtractor::RayHit GroundTruthExtractor::CastRay(const mjData& data, const PersonGeoms& person,
                                                           const Eigen::Vector3d& p_WC, const Eigen::Vector3d& ray_W) const {
  RayHit hit{std::numeric_limits<double>::infinity(), false};
  for (const BodyGeom& geom : person.geoms) {
    // bounding sphere first: most rays miss most geoms
    const Eigen::Vector3d to_geom = Vec3(data.geom_xpos + 3 * geom.geom) - p_WC;
    const double along = to_geom.dot(ray_W);
    const double radius = model_.geom_rbound[geom.geom];
    if (along < -radius || to_geom.squaredNorm() - along * along > radius * radius) continue;
    const mjtNum distance = mju_rayGeom(data.geom_xpos + 3 * geom.geom, data.geom_xmat + 9 * geom.geom,
                                        model_.geom_size + 3 * geom.geom, p_WC.data(), ray_W.data(), model_.geom_type[geom.geom]);
    if (distance >= 0.0 && distance < hit.distance_m) {
      hit.distance_m = distance;
      hit.head_shoulder = geom.head_shoulder;
    }
  }
  return hit;
}

std::vector<char> GroundTruthExtractor::PersonGeomMask() const {
  std::vector<char> mask(person_of_geom_.size(), 0);
  for (size_t g = 0; g < person_of_geom_.size(); ++g) mask[g] = person_of_geom_[g] >= 0 ? 1 : 0;
  return mask;
}

std::vector<int> GroundTruthExtractor::PersonIds() const {
  std::vector<int> ids;
  for (const PersonGeoms& person : people_) ids.push_back(person.id);
  return ids;
}

// What Extract gathers per person over one frame.
struct GroundTruthExtractor::Frame {
  explicit Frame(size_t n)
      : truths(n),
        wb_amodal(n),
        hs_amodal(n),
        wb_tight(n),
        hs_tight(n),
        extended(n),
        cut_off(n, 0),
        far_m(n, 0.0),
        wb_grid_visible(n, 0),
        hs_grid_visible(n, 0) {}
  std::vector<PersonTruth> truths;
  std::vector<BoxAccumulator> wb_amodal, hs_amodal, wb_tight, hs_tight;
  std::vector<BoxAccumulator> extended;               // the body's samples in the extended image plane
  std::vector<char> cut_off;                          // some sample lies outside the image or the field of view
  std::vector<double> far_m;                          // the farthest any of the body's geoms reaches from the camera
  std::vector<int> wb_grid_visible, hs_grid_visible;  // visible pixels of the visibility grid
};

std::vector<PersonTruth> GroundTruthExtractor::Extract(const mjData& data, const Eigen::Isometry3d& X_WC, const cv::Mat& geom_id,
                                                       const cv::Mat& range_m) const {
  const camera_model::CameraIntrinsics& in = camera_.intrinsics();
  if (geom_id.type() != CV_32SC1 || geom_id.rows != in.height_px || geom_id.cols != in.width_px || range_m.type() != CV_32FC1 ||
      range_m.size() != geom_id.size()) {
    throw InputError("ground truth: geom-id and range images must be " + std::to_string(in.width_px) + " x " +
                     std::to_string(in.height_px) + " (CV_32SC1, CV_32FC1)");
  }
  const double width = in.width_px;
  const double height = in.height_px;
  const Eigen::Matrix3d R_WC = X_WC.linear();
  const Eigen::Vector3d p_WC = X_WC.translation();
  Frame f(people_.size());
  ProjectSamples(data, X_WC.inverse(), f);
  CountPixels(geom_id, f);
  // each person's boxes, occluded and truncated pixels on its own (in parallel)
  cv::parallel_for_(cv::Range(0, static_cast<int>(people_.size())), [&](const cv::Range& people) {
    for (auto k = static_cast<size_t>(people.start); k < static_cast<size_t>(people.end); ++k) {
      FinishPerson(data, k, geom_id, range_m, p_WC, R_WC, width, height, f);
    }
  });
  return f.truths;
}

void GroundTruthExtractor::FinishPerson(const mjData& data, size_t k, const cv::Mat& geom_id, const cv::Mat& range_m,
                                        const Eigen::Vector3d& p_WC, const Eigen::Matrix3d& R_WC, double width, double height,
                                        Frame& f) const {
  PersonTruth& truth = f.truths[k];
  truth.wb_tight = f.wb_tight[k].Clipped(width, height);
  truth.hs_tight = f.hs_tight[k].Clipped(width, height);
  if (config_.amodal_includes_tight) {
    f.wb_amodal[k].AddBox(truth.wb_tight);
    f.hs_amodal[k].AddBox(truth.hs_tight);
  }
  truth.wb_amodal = f.wb_amodal[k].Clipped(width, height);
  truth.hs_amodal = f.hs_amodal[k].Clipped(width, height);
  truth.in_view = !truth.wb_amodal.Empty();
  if (!truth.in_view) return;
  const auto [wb_occluded, hs_occluded] = CountOccluded(data, k, geom_id, range_m, p_WC, R_WC, f);
  const auto [wb_truncated, hs_truncated] = CountTruncated(data, k, p_WC, R_WC, f);
  const double wb_total = f.wb_grid_visible[k] + wb_occluded + wb_truncated;
  const double hs_total = f.hs_grid_visible[k] + hs_occluded + hs_truncated;
  truth.visibility = wb_total > 0.0 ? f.wb_grid_visible[k] / wb_total : 0.0;
  truth.hs_visibility = hs_total > 0.0 ? f.hs_grid_visible[k] / hs_total : 0.0;
  truth.in_field = wb_total > 0.0 ? (f.wb_grid_visible[k] + wb_occluded) / wb_total : 0.0;
}

void GroundTruthExtractor::ProjectSamples(const mjData& data, const Eigen::Isometry3d& X_CW, Frame& f) const {
  const camera_model::CameraIntrinsics& in = camera_.intrinsics();
  // amodal boxes: every surface sample through the camera model; each person on its own (in parallel)
  const double width = in.width_px;
  const double height = in.height_px;
  cv::parallel_for_(cv::Range(0, static_cast<int>(people_.size())), [&](const cv::Range& people) {
    std::vector<char> valid;
    for (auto k = static_cast<size_t>(people.start); k < static_cast<size_t>(people.end); ++k) {
      ProjectPerson(data, X_CW, k, width, height, valid, f);
    }
  });
}

void GroundTruthExtractor::ProjectPerson(const mjData& data, const Eigen::Isometry3d& X_CW, size_t k, double width, double height,
                                         std::vector<char>& valid, Frame& f) const {
  const PersonGeoms& person = people_[k];
  PersonTruth& truth = f.truths[k];
  truth.id = person.id;
  if (person.root_body >= 0) {
    truth.p_W = Vec3(data.xpos + 3 * person.root_body);
    truth.p_C = X_CW * truth.p_W;
  }
  if (person.head_geom >= 0) truth.head_W = Vec3(data.geom_xpos + 3 * person.head_geom);
  for (const BodyGeom& geom : person.geoms) {
    const Eigen::Vector3d p_WG = Vec3(data.geom_xpos + 3 * geom.geom);
    const Eigen::Matrix3d R_CG = X_CW.linear() * Mat3(data.geom_xmat + 9 * geom.geom);
    const Eigen::Vector3d p_CG = X_CW * p_WG;
    f.far_m[k] = std::max(f.far_m[k], p_CG.norm() + model_.geom_rbound[geom.geom]);
    // returns whether the projection lies inside the image
    auto add = [&](const camera_model::Projection& projection) {
      // pixel centre i is at u = i: edge coordinates are u + 0.5
      const double x = projection.uv_px.x() + 0.5;
      const double y = projection.uv_px.y() + 0.5;
      if (x < 0.0 || y < 0.0 || x > width || y > height) return false;
      f.wb_amodal[k].AddPoint(x, y);
      if (geom.head_shoulder) f.hs_amodal[k].AddPoint(x, y);
      return true;
    };
    valid.assign(geom.samples_G.size(), 0);
    size_t valid_count = 0;
    for (size_t i = 0; i < geom.samples_G.size(); ++i) {
      const Eigen::Vector3d p_CQ = p_CG + R_CG * geom.samples_G[i];
      const camera_model::Projection projection = camera_.Project(p_CQ);
      const camera_model::Projection wide = projection.valid ? projection : extended_camera_.Project(p_CQ);
      if (wide.valid) f.extended[k].AddPoint(wide.uv_px.x() + 0.5, wide.uv_px.y() + 0.5);
      if (!projection.valid) {
        f.cut_off[k] = 1;
        continue;
      }
      valid[i] = 1;
      ++valid_count;
      if (!add(projection)) f.cut_off[k] = 1;
    }
    if (valid_count == 0 || valid_count == geom.samples_G.size()) continue;
    // the geom crosses the border of the field of view: add the border points between
    // neighbouring samples on either side (bisection), so the box reaches the image circle
    for (const auto& [i, j] : geom.edges) {
      if (valid[static_cast<size_t>(i)] == valid[static_cast<size_t>(j)]) continue;
      Eigen::Vector3d inside = p_CG + R_CG * geom.samples_G[static_cast<size_t>(valid[static_cast<size_t>(i)] ? i : j)];
      Eigen::Vector3d outside = p_CG + R_CG * geom.samples_G[static_cast<size_t>(valid[static_cast<size_t>(i)] ? j : i)];
      camera_model::Projection border = camera_.Project(inside);
      for (int step = 0; step < 12; ++step) {
        const Eigen::Vector3d middle = 0.5 * (inside + outside);
        const camera_model::Projection projection = camera_.Project(middle);
        if (projection.valid) {
          inside = middle;
          border = projection;
        } else {
          outside = middle;
        }
      }
      add(border);
    }
  }
}

void GroundTruthExtractor::CountPixels(const cv::Mat& geom_id, Frame& f) const {
  const int s = config_.visibility_stride_px;
  const size_t n = people_.size();
  // tight boxes and visible pixels from the instance image, in bands of rows (in parallel), each
  // with its own counts, then added up: minima, maxima and integer counts, the same in any order
  struct Counts {
    BoxAccumulator wb_tight, hs_tight;
    int wb_pixels{0}, hs_pixels{0}, wb_grid{0}, hs_grid{0};
  };
  std::vector<std::vector<Counts>> bands(kPixelBands, std::vector<Counts>(n));
  const int rows_per_band = (geom_id.rows + kPixelBands - 1) / kPixelBands;
  cv::parallel_for_(cv::Range(0, kPixelBands), [&](const cv::Range& chunk) {
    for (int b = chunk.start; b < chunk.end; ++b) {
      std::vector<Counts>& band = bands[static_cast<size_t>(b)];
      for (int j = b * rows_per_band; j < std::min(geom_id.rows, (b + 1) * rows_per_band); ++j) {
        const int* row = geom_id.ptr<int>(j);
        const bool grid_row = (j % s) == s / 2;
        for (int i = 0; i < geom_id.cols; ++i) {
          const int g = row[i];
          if (g < 0) continue;
          const int k = person_of_geom_[static_cast<size_t>(g)];
          if (k < 0) continue;
          const bool hs = hs_of_geom_[static_cast<size_t>(g)] != 0;
          Counts& c = band[static_cast<size_t>(k)];
          c.wb_tight.AddPixel(i, j);
          ++c.wb_pixels;
          if (hs) {
            c.hs_tight.AddPixel(i, j);
            ++c.hs_pixels;
          }
          if (grid_row && (i % s) == s / 2) {
            ++c.wb_grid;
            if (hs) ++c.hs_grid;
          }
        }
      }
    }
  });
  for (const std::vector<Counts>& band : bands) {
    for (size_t k = 0; k < n; ++k) {
      const Counts& c = band[k];
      f.wb_tight[k].Add(c.wb_tight);
      f.hs_tight[k].Add(c.hs_tight);
      f.truths[k].wb_pixels += c.wb_pixels;
      f.truths[k].hs_pixels += c.hs_pixels;
      f.wb_grid_visible[k] += c.wb_grid;
      f.hs_grid_visible[k] += c.hs_grid;
    }
  }
}

std::pair<int, int> GroundTruthExtractor::CountOccluded(const mjData& data, size_t k, const cv::Mat& geom_id,
                                                        const cv::Mat& range_m, const Eigen::Vector3d& p_WC,
                                                        const Eigen::Matrix3d& R_WC, const Frame& f) const {
  const int s = config_.visibility_stride_px;
  const PersonGeoms& person = people_[k];
  int wb_occluded = 0;
  int hs_occluded = 0;
  const int c0 = std::max(0, static_cast<int>(std::floor((f.truths[k].wb_amodal.left_px - s / 2) / s)));
  const int c1 = std::min(grid_cols_ - 1, static_cast<int>(std::ceil((f.truths[k].wb_amodal.right_px - s / 2) / s)));
  const int r0 = std::max(0, static_cast<int>(std::floor((f.truths[k].wb_amodal.top_px - s / 2) / s)));
  const int r1 = std::min(grid_rows_ - 1, static_cast<int>(std::ceil((f.truths[k].wb_amodal.bottom_px - s / 2) / s)));
  for (int r = r0; r <= r1; ++r) {
    const int j = r * s + s / 2;
    const int* ids = geom_id.ptr<int>(j);
    const float* range = range_m.ptr<float>(j);
    for (int c = c0; c <= c1; ++c) {
      const int i = c * s + s / 2;
      const int g = ids[i];
      if (g < 0) continue;  // nothing seen (outside the fov or open sky): nothing can hide the body there
      if (person_of_geom_[static_cast<size_t>(g)] == static_cast<int>(k)) continue;  // visible
      if (!(range[i] > 0.0f) || range[i] >= f.far_m[k]) continue;                    // what is seen lies beyond the body
      const Eigen::Vector3f& ray_C =
          grid_rays_C_[static_cast<size_t>(r) * static_cast<size_t>(grid_cols_) + static_cast<size_t>(c)];
      if (ray_C.isZero()) continue;
      const RayHit hit = CastRay(data, person, p_WC, R_WC * ray_C.cast<double>().normalized());
      if (std::isfinite(hit.distance_m) && hit.distance_m > range[i]) {
        ++wb_occluded;
        if (hit.head_shoulder) ++hs_occluded;
      }
    }
  }
  return {wb_occluded, hs_occluded};
}

std::pair<double, double> GroundTruthExtractor::CountTruncated(const mjData& data, size_t k, const Eigen::Vector3d& p_WC,
                                                               const Eigen::Matrix3d& R_WC, const Frame& f) const {
  const int s = config_.visibility_stride_px;
  const PersonGeoms& person = people_[k];
  double wb_truncated = 0.0;
  double hs_truncated = 0.0;
  if (f.cut_off[k] && !f.extended[k].Empty()) {
    const BoxAccumulator& box = f.extended[k];
    const int e_c0 = static_cast<int>(std::floor((box.left - s / 2) / s));
    const int e_c1 = static_cast<int>(std::ceil((box.right - s / 2) / s));
    const int e_r0 = static_cast<int>(std::floor((box.top - s / 2) / s));
    const int e_r1 = static_cast<int>(std::ceil((box.bottom - s / 2) / s));
    const double points = (e_c1 - e_c0 + 1.0) * (e_r1 - e_r0 + 1.0);
    const int step = std::max(1, static_cast<int>(std::ceil(std::sqrt(points / kMaxTruncationRays))));
    const double weight = static_cast<double>(step) * step;
    for (int r = e_r0; r <= e_r1; r += step) {
      for (int c = e_c0; c <= e_c1; c += step) {
        if (c >= 0 && c < grid_cols_ && r >= 0 && r < grid_rows_ &&
            !grid_rays_C_[static_cast<size_t>(r) * static_cast<size_t>(grid_cols_) + static_cast<size_t>(c)].isZero()) {
          continue;  // inside the image and the field of view: visible or occluded, counted above
        }
        const auto ray_C = extended_camera_.Unproject(Eigen::Vector2d(c * s + s / 2, r * s + s / 2));
        if (!ray_C) continue;
        const RayHit hit = CastRay(data, person, p_WC, R_WC * *ray_C);
        if (!std::isfinite(hit.distance_m)) continue;
        wb_truncated += weight;
        if (hit.head_shoulder) hs_truncated += weight;
      }
    }
  }
  return {wb_truncated, hs_truncated};
}

}  // namespace tgrsim::sim
