#include "sim/ground_truth.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "base/check.h"
#include "base/polygon.h"

namespace footfall {

const char* ClassName(AgentClass c) { return c == AgentClass::kPerson ? "person" : "vehicle"; }

GroundTruthWriter::GroundTruthWriter(std::ostream* out, std::vector<Eigen::Vector2d> roi,
                                     std::vector<std::string> count_columns)
    : out_(out), roi_(std::move(roi)), num_counts_(count_columns.size()) {
  *out_ << "frame,t_s,id,class,x_m,y_m,vx_mps,vy_mps,heading_deg,"
           "left_foot_x_m,left_foot_y_m,right_foot_x_m,right_foot_y_m,in_roi";
  for (const std::string& name : count_columns) *out_ << ',' << name;
  *out_ << '\n';
}

namespace {
// Heading in (-180, 180]: atan2's range with -180 mapped to 180.
double HeadingDeg(double heading_rad) {
  double deg = std::remainder(heading_rad * 180.0 / std::numbers::pi, 360.0);
  if (deg <= -180.0) deg += 360.0;
  // Print -0.000 as 0.000: fold values that round to zero.
  return std::abs(deg) < 5e-4 ? 0.0 : deg;
}
// Avoids "-0.0000" for tiny negative values, which would differ from "0.0000"
// across otherwise identical runs only by rounding noise.
double Clean(double v) { return std::abs(v) < 5e-5 ? 0.0 : v; }
}  // namespace

void GroundTruthWriter::WriteFrame(int frame, double t_s, const std::vector<AgentState>& agents,
                                   const Counts& counts) {
  FOOTFALL_CHECK(counts.size() == num_counts_);
  char line[384];
  for (const AgentState& a : agents) {
    const bool in_roi = roi_.empty() || InsidePolygon(roi_, a.p_W);
    int n = std::snprintf(line, sizeof line, "%d,%.6f,%d,%s,%.4f,%.4f,%.4f,%.4f,%.3f,", frame, t_s,
                          a.id, ClassName(a.cls), Clean(a.p_W.x()), Clean(a.p_W.y()),
                          Clean(a.v_W.x()), Clean(a.v_W.y()), HeadingDeg(a.heading_rad));
    if (a.cls == AgentClass::kPerson) {
      n += std::snprintf(line + n, sizeof line - n, "%.4f,%.4f,%.4f,%.4f,", Clean(a.left_foot_W.x()),
                         Clean(a.left_foot_W.y()), Clean(a.right_foot_W.x()),
                         Clean(a.right_foot_W.y()));
    } else {
      n += std::snprintf(line + n, sizeof line - n, ",,,,");
    }
    std::snprintf(line + n, sizeof line - n, "%d", in_roi ? 1 : 0);
    *out_ << line;
    for (const std::map<int, int>* c : counts) {
      const auto it = c->find(a.id);
      *out_ << ',' << (it == c->end() ? 0 : it->second);
    }
    *out_ << '\n';
    ++rows_;
  }
}

}  // namespace footfall
