#include "trackers/cui/scan_registration.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>

#include <Eigen/Eigenvalues>
#include <nanoflann.hpp>

namespace footfall {

namespace {

// Points whose spread across their fitted line exceeds this share of the
// spread along it lie on no line (the ratio of the covariance's eigenvalues).
constexpr double kMaxLineFlatness = 0.05;
// Matched normals may differ by at most 45 degrees (|cos| >= cos 45).
constexpr double kMinNormalAgreement = 0.7071;
// A stage has converged when an update moves less than this (0.1 mm, 2
// mdeg): far below the backgrounds' noise, and above the flutter of
// matches that swap between neighbouring points of noisy scans.
constexpr double kConvergedStepM = 1e-4;
constexpr double kConvergedStepRad = 3e-5;
constexpr double kDegToRad = std::numbers::pi / 180.0;

// The reference points that have a normal, as nanoflann's dataset.
struct Cloud {
  std::vector<Eigen::Vector2d> p;
  std::vector<Eigen::Vector2d> n;
  std::size_t kdtree_get_point_count() const { return p.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return p[i][dim]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>,
                                                 Cloud, 2, std::uint32_t>;

Eigen::Vector2d Perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

// Two poses within the convergence steps of each other.
bool Settled(const Eigen::Isometry2d& a, const Eigen::Isometry2d& b) {
  const Eigen::Isometry2d d = a.inverse() * b;
  return d.translation().norm() < kConvergedStepM &&
         std::abs(YawRad(d)) < kConvergedStepRad;
}

}  // namespace

void SurfacePoints::AddScan(std::span<const Eigen::Vector2d> points, double radius_m) {
  const auto count = static_cast<std::ptrdiff_t>(points.size());
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    std::vector<Eigen::Vector2d> near;
    for (std::ptrdiff_t j = std::max<std::ptrdiff_t>(0, i - kNormalNeighbours);
         j <= std::min(count - 1, i + kNormalNeighbours); ++j) {
      if ((points[j] - points[i]).norm() <= radius_m) near.push_back(points[j]);
    }
    Eigen::Vector2d normal = Eigen::Vector2d::Zero();
    if (near.size() >= 3) {
      for (const Eigen::Vector2d& q : near) mean += q;
      mean /= static_cast<double>(near.size());
      Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
      for (const Eigen::Vector2d& q : near) covariance += (q - mean) * (q - mean).transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(covariance);
      // Eigenvalues ascending: the normal is the direction of least spread.
      if (eigen.eigenvalues()(0) <= kMaxLineFlatness * eigen.eigenvalues()(1)) {
        normal = eigen.eigenvectors().col(0).normalized();
      }
    }
    p.push_back(points[i]);
    n.push_back(normal);
  }
}

namespace {

// Point-to-line ICP of one scan against one reference, from any start.
class Icp {
 public:
  Icp(const SurfacePoints& reference_W, std::span<const Eigen::Vector2d> scan_S,
      const ScanRegistrationOptions& options)
      : options_(options) {
    for (std::size_t i = 0; i < reference_W.p.size(); ++i) {
      if (reference_W.n[i].isZero()) continue;
      cloud_.p.push_back(reference_W.p[i]);
      cloud_.n.push_back(reference_W.n[i]);
    }
    if (!cloud_.p.empty()) tree_.buildIndex();
    scan_.AddScan(scan_S, options.normal_radius_m);
    on_lines_ = std::count_if(scan_.n.begin(), scan_.n.end(),
                              [](const Eigen::Vector2d& n) { return !n.isZero(); });
  }
  Icp(const Icp&) = delete;  // the tree refers to the cloud
  Icp& operator=(const Icp&) = delete;

  ScanRegistration From(const Eigen::Isometry2d& initial_X_WS) const;

 private:
  struct Match {
    Eigen::Vector2d p_W, q_W, n_W;
  };
  // Every scan point under the pose X_WS matched within distance_m.
  void MatchAll(const Eigen::Isometry2d& X_WS, double distance_m,
                std::vector<Match>* matches) const;

  ScanRegistrationOptions options_;
  Cloud cloud_;
  Tree tree_{2, cloud_, nanoflann::KDTreeSingleIndexAdaptorParams(10)};
  SurfacePoints scan_;
  std::ptrdiff_t on_lines_{0};
};

void Icp::MatchAll(const Eigen::Isometry2d& X_WS, double distance_m,
                   std::vector<Match>* matches) const {
  matches->clear();
  if (cloud_.p.empty()) return;
  for (std::size_t i = 0; i < scan_.p.size(); ++i) {
    if (scan_.n[i].isZero()) continue;
    const Eigen::Vector2d p_W = X_WS * scan_.p[i];
    std::uint32_t nearest = 0;
    double distance2 = 0.0;
    tree_.knnSearch(p_W.data(), 1, &nearest, &distance2);
    if (distance2 > distance_m * distance_m) continue;
    const Eigen::Vector2d& n_W = cloud_.n[nearest];
    if (std::abs(n_W.dot(X_WS.linear() * scan_.n[i])) < kMinNormalAgreement) continue;
    matches->push_back({p_W, cloud_.p[nearest], n_W});
  }
}

ScanRegistration Icp::From(const Eigen::Isometry2d& initial_X_WS) const {
  ScanRegistration result;
  result.X_WS = initial_X_WS;
  double distance_m = options_.max_distance_m;
  std::vector<Match> matches;
  // The normal matrix of the matches (rotation about their centroid, scaled
  // by their spread so that its unit is metres as the translation's).
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  double spread_m = 1.0;
  const auto normal_equations = [&](Eigen::Matrix3d* a, Eigen::Vector3d* b) {
    centroid.setZero();
    for (const Match& m : matches) centroid += m.p_W;
    centroid /= static_cast<double>(matches.size());
    double spread2 = 0.0;
    for (const Match& m : matches) spread2 += (m.p_W - centroid).squaredNorm();
    spread_m = std::max(1e-3, std::sqrt(spread2 / static_cast<double>(matches.size())));
    a->setZero();
    b->setZero();
    for (const Match& m : matches) {
      const Eigen::Vector3d row(m.n_W.x(), m.n_W.y(),
                                m.n_W.dot(Perp(m.p_W - centroid)) / spread_m);
      *a += row * row.transpose();
      *b += row * m.n_W.dot(m.p_W - m.q_W);
    }
  };

  Eigen::Isometry2d last = result.X_WS;  // the poses of the two iterations before
  for (; result.iterations < options_.max_iterations; ++result.iterations) {
    MatchAll(result.X_WS, distance_m, &matches);
    if (matches.size() < 3) break;
    Eigen::Matrix3d a;
    Eigen::Vector3d b;
    normal_equations(&a, &b);
    const Eigen::Vector3d step = a.ldlt().solve(-b);
    if (!step.allFinite()) break;
    const double rotation_rad = step.z() / spread_m;
    // p' = R (p - c) + c + t for every point p of the scan in the world.
    const Eigen::Isometry2d before_last = last;
    last = result.X_WS;
    result.X_WS = Eigen::Translation2d(centroid + step.head<2>()) *
                  Eigen::Rotation2Dd(rotation_rad) * Eigen::Translation2d(-centroid) *
                  result.X_WS;
    // Settled, or swinging between two poses as a few matches swap between
    // neighbouring points of noisy scans.
    if (Settled(last, result.X_WS) || Settled(before_last, result.X_WS)) {
      if (distance_m <= options_.final_distance_m) {
        result.converged = true;
        break;
      }
      distance_m = std::max(options_.final_distance_m, 0.5 * distance_m);
    }
  }

  MatchAll(result.X_WS, options_.final_distance_m, &matches);
  result.matched_fraction =
      on_lines_ == 0 ? 0.0 : static_cast<double>(matches.size()) / static_cast<double>(on_lines_);
  if (matches.size() >= 3) {
    Eigen::Matrix3d a;
    Eigen::Vector3d b;
    normal_equations(&a, &b);
    double squares = 0.0;
    for (const Match& m : matches) squares += std::pow(m.n_W.dot(m.p_W - m.q_W), 2);
    result.rms_m = std::sqrt(squares / static_cast<double>(matches.size()));
    result.weakest_constraint =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(a / static_cast<double>(matches.size()))
            .eigenvalues()(0);
  }
  return result;
}

// Offsets k * step for |k| <= bound / step.
std::vector<double> Grid(double bound, double step) {
  const int n = static_cast<int>(std::floor(bound / step + 1e-9));
  std::vector<double> grid;
  for (int k = -n; k <= n; ++k) grid.push_back(k * step);
  return grid;
}

}  // namespace

double YawRad(const Eigen::Isometry2d& X) {
  return std::atan2(X.linear()(1, 0), X.linear()(0, 0));
}

ScanRegistration RegisterScan(const SurfacePoints& reference_W,
                              std::span<const Eigen::Vector2d> scan_S,
                              const Eigen::Isometry2d& initial_X_WS,
                              const ScanRegistrationOptions& options) {
  return Icp(reference_W, scan_S, options).From(initial_X_WS);
}

ScanRegistration SearchScanPose(const SurfacePoints& reference_W,
                                std::span<const Eigen::Vector2d> scan_S,
                                const Eigen::Isometry2d& initial_X_WS, const PoseSearch& search,
                                const ScanRegistrationOptions& options) {
  const Icp icp(reference_W, scan_S, options);
  const double reach_m = search.max_offset_m + options.max_distance_m;
  const double reach_rad = (search.max_yaw_deg + PoseSearch::kYawStepDeg) * kDegToRad;
  std::optional<ScanRegistration> best;
  for (double yaw_deg : Grid(search.max_yaw_deg, PoseSearch::kYawStepDeg)) {
    for (double dx_m : Grid(search.max_offset_m, PoseSearch::kOffsetStepM)) {
      for (double dy_m : Grid(search.max_offset_m, PoseSearch::kOffsetStepM)) {
        // The start turned about the scanner's own position, then moved.
        const Eigen::Isometry2d start = Eigen::Translation2d(dx_m, dy_m) * initial_X_WS *
                                        Eigen::Rotation2Dd(yaw_deg * kDegToRad);
        ScanRegistration r = icp.From(start);
        const Eigen::Isometry2d d = initial_X_WS.inverse() * r.X_WS;
        if (!r.converged || d.translation().norm() > reach_m ||
            std::abs(YawRad(d)) > reach_rad) {
          continue;
        }
        if (!best || r.matched_fraction > best->matched_fraction ||
            (r.matched_fraction == best->matched_fraction && r.rms_m < best->rms_m)) {
          best = r;
        }
      }
    }
  }
  return best ? *best : icp.From(initial_X_WS);
}

}  // namespace footfall
