#include "trackers/sdat/energy.h"

namespace footfall {

Eigen::Vector2d Tracklet::At(double t_s) const {
  const double u = (t_s - t_begin_s) / (t_end_s - t_begin_s);
  return begin_W + u * (end_W - begin_W);
}

double Tracklet::speed_mps() const { return (end_W - begin_W).norm() / (t_end_s - t_begin_s); }

double SdatEnergy::PointEnergy(double distance_m) const {
  if (distance_m <= config_.r_in_m) return 0.0;
  if (distance_m > config_.r_out_m) return config_.max_point_energy;
  const double u = (distance_m - config_.r_in_m) / (config_.r_out_m - config_.r_in_m);
  return config_.max_point_energy * u * u;
}

double SdatEnergy::DataTerm(const std::vector<SpaceTimePoint>& points,
                            const Eigen::Vector2d& begin_W, const Eigen::Vector2d& end_W,
                            double t_begin_s, double t_end_s) const {
  const Eigen::Vector2d velocity = (end_W - begin_W) / (t_end_s - t_begin_s);
  double sum = 0.0;
  for (const SpaceTimePoint& x : points) {
    const Eigen::Vector2d p = begin_W + (x.t_s - t_begin_s) * velocity;
    sum += PointEnergy((x.p_W - p).norm()) - config_.max_point_energy;
  }
  return sum;
}

double SdatEnergy::SmoothnessTerm(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                  const Eigen::Vector2d& c) const {
  return config_.lambda_rigid_per_m * ((b - a) - (c - b)).norm();
}

bool SdatEnergy::SpeedAllowed(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                              double duration_s) const {
  return (to - from).norm() <= config_.max_speed_mps * duration_s;
}

}  // namespace footfall
