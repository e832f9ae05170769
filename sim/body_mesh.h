#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "sim/body_shape.h"
#include "sim/gait.h"

namespace footfall {

/// What a triangle of a body mesh belongs to, for labels and colours.
enum class BodyPart : std::uint8_t {
  kLeftLeg,    ///< lower colour (trousers)
  kRightLeg,   ///< lower colour
  kLeftFoot,   ///< shoe colour
  kRightFoot,  ///< shoe colour
  kTorso,      ///< upper colour (shirt), including the neck
  kLeftArm,    ///< upper colour
  kRightArm,   ///< upper colour
  kLeftHand,   ///< skin colour
  kRightHand,  ///< skin colour
  kHead,       ///< skin colour (face, lower and front part of the head)
  kHair,       ///< hair colour (top and back of the head)
};
inline constexpr int kNumBodyParts = 11;

/// Joint positions of a posed body, world frame, metres. Indexed by Side.
struct BodyJoints {
  Eigen::Vector3d pelvis_W{0.0, 0.0, 0.0};  ///< Midpoint of the hip joints.
  std::array<Eigen::Vector3d, 2> hip_W;
  std::array<Eigen::Vector3d, 2> knee_W;
  /// The ankle as drawn: the gait's ankle, raised when the heel lifts (below).
  std::array<Eigen::Vector3d, 2> ankle_W;
  std::array<Eigen::Vector3d, 2> toe_W;  ///< Tip of the foot on the sole.
  std::array<Eigen::Vector3d, 2> shoulder_W;
  std::array<Eigen::Vector3d, 2> elbow_W;
  std::array<Eigen::Vector3d, 2> wrist_W;
  Eigen::Vector3d head_W{0.0, 0.0, 0.0};  ///< Centre of the head.
  /// Heel rise of each foot (pitch about the toe tip), radians, >= 0.
  std::array<double, 2> heel_rise_rad{0.0, 0.0};
};

/// The articulated triangle mesh of one person, posed from a GaitPose.
///
/// Topology is fixed per person: the index buffer, the per-triangle parts and the
/// vertex count never change; each pose only rewrites vertex positions. So a ray
/// caster can keep one geometry per person and update its vertex buffer (or fill
/// two buffers at two times for motion blur), and a rasterizer can keep its
/// index and colour arrays.
///
/// Geometry (about 400 vertices and 760 triangles, every part a closed surface
/// with outward, counter-clockwise triangles):
/// - legs: tubes of 12-gons from ankle to knee to hip joint, the knee placed by
///   two-link inverse kinematics (thigh and shank lengths from the BodyShape,
///   the knee bending forward in the plane of the hip-ankle line and the heading);
///   the shank keeps the body's leg radius from the ankle to 40% of its length,
///   then widens to the calf and knee. A 12-gon's vertices sit slightly outside
///   the circle so that its mean radius over all directions equals the radius, so
///   a horizontal laser plane 16 cm above the floor cuts a standing person's legs
///   in two near-circles of radius leg_radius_m (their area within 0.5%, every
///   direction within 3%) around the ankles;
/// - feet: boxes from heel to toe (foot length, width from the BodyShape; the
///   ankle above a point a quarter of the foot length in front of the heel);
/// - torso: a stack of ellipses from below the hips through waist, chest and
///   shoulders to the neck, facing the heading;
/// - arms: 8-gon tubes, shoulder flexion and elbow flexion from the GaitPose,
///   slightly abducted so that the hands clear the hips; the hands as separate
///   parts;
/// - head: an ellipsoid, the top and back half hair.
///
/// Posture rules that the gait does not fix (chosen, documented in docs/bodies.md):
/// - The pelvis (hip joints) sits at ankle height + 0.995 (thigh + shank), i.e.
///   with soft knees (11 degrees), lowered smoothly whenever a leg in front of it
///   could not otherwise reach its ankle: the vertical bob of walking, lowest in
///   double support.
/// - Heel roll: a foot well behind its hip lifts its heel, pitching about the toe
///   tip by the least angle that shortens the leg's reach to a target that falls
///   linearly with the distance behind, so that the knee is flexed by about 40
///   degrees where a 1.3 m/s gait lifts the foot (Perry & Burnfield's knee angle
///   at toe-off); at most 70 degrees. The gait's ankle (the planted position that
///   ground truth reports) stays put; the drawn ankle rises with the heel.
/// - Soft inverse kinematics: beyond the standing reach the leg straightens
///   asymptotically and both segments stretch (0.2% at full length) rather than
///   snapping straight, where exact two-link IK would move the knee infinitely fast.
/// The pose is a continuous function of the GaitPose, so a continuous gait gives
/// continuously moving vertices.
///
///   BodyMesh mesh(body);
///   std::vector<Eigen::Vector3f> v(mesh.num_vertices());
///   mesh.Pose(gait.PoseAt(t_s), v);      // then rtcUpdateGeometryBuffer, ...
///
/// Immutable after construction; Pose may run concurrently.
class BodyMesh {
 public:
  /// Every vertex of a posed mesh lies within this horizontal distance of the
  /// pose's body centre p_W (half a stride plus a foot, or a swinging hand;
  /// BodyMeshTest checks it for bodies up to 2.1 m tall at up to 2.2 m/s): what
  /// a ray caster may assume a person occupies.
  static constexpr double kMaxReachM = 1.0;

  explicit BodyMesh(const BodyShape& shape);

  int num_vertices() const { return static_cast<int>(num_vertices_); }
  int num_triangles() const { return static_cast<int>(triangles_.size()); }
  /// Vertex indices per triangle, counter-clockwise seen from outside.
  const std::vector<std::array<std::uint32_t, 3>>& triangles() const { return triangles_; }
  /// The part of each triangle, parallel to triangles().
  const std::vector<BodyPart>& triangle_parts() const { return triangle_parts_; }
  /// The colour of a part, from the BodyShape.
  Rgb colour(BodyPart part) const;
  const BodyShape& shape() const { return shape_; }

  BodyJoints JointsAt(const GaitPose& pose) const;
  /// Writes the posed vertex positions, world frame.
  /// @pre vertices_W.size() == num_vertices().
  void Pose(const GaitPose& pose, std::span<Eigen::Vector3f> vertices_W) const;
  std::vector<Eigen::Vector3f> Pose(const GaitPose& pose) const;

 private:
  // Every ring of vertices is placed in one of these frames at pose time: centre
  // = origin + f * segment, vertex = centre + a cos(theta) u + b sin(theta) w.
  enum Frame : int {
    kShankL,
    kShankR,
    kKneeL,
    kKneeR,
    kThighL,
    kThighR,
    kUpperArmL,
    kUpperArmR,
    kElbowL,
    kElbowR,
    kForearmL,
    kForearmR,
    kTorsoFrame,
    kHeadFrame,
    kNumFrames
  };
  // Single precision is what vertex buffers hold (0.1 mm at 1 km from the origin).
  struct FrameState {
    Eigen::Vector3f origin;
    Eigen::Vector3f segment;
    Eigen::Vector3f u;
    Eigen::Vector3f w;
  };
  // Directions found while solving the joints that posing reuses.
  struct Directions {
    Eigen::Vector3d forward;  // body heading
    Eigen::Vector3d left;
    std::array<Eigen::Vector3d, 2> foot_forward;
    std::array<double, 2> cos_heel_rise;
    std::array<double, 2> sin_heel_rise;
  };
  struct Ring {
    Frame frame;
    float f;
    float a_m;  // vertex radius along u (the polygon's mean-radius scale included)
    float b_m;  // along w
    std::uint32_t first_vertex;
    std::uint32_t count;  // 1: a pole at the centre
  };
  struct RingSpec {
    double f;
    double a_m;  // semi-axis along u (0 with count 1: a pole)
    double b_m;  // semi-axis along w
    int count;
  };

  void AddStack(Frame frame, const std::vector<RingSpec>& rings,
                const std::vector<BodyPart>& band_parts);
  void AddFoot(Side side);
  BodyJoints Solve(const GaitPose& pose, Directions* directions) const;
  void ComputeFrames(const BodyJoints& j, const Directions& d,
                     std::array<FrameState, kNumFrames>* frames) const;

  BodyShape shape_;
  // Derived dimensions (see the .cc for their sources).
  double reach_m_;       // hip-to-ankle distance of a standing leg
  double hip_offset_m_;  // hip joint from the body's centre line
  double arm_radius_m_;
  double shoulder_offset_m_;
  double shoulder_drop_m_;  // shoulder joint below shoulder_height_m
  double cos_arm_abduction_;
  double sin_arm_abduction_;

  std::vector<Ring> rings_;
  std::uint32_t num_vertices_{0};
  // Foot box corners in the foot frame (forward, left, up from the toe tip).
  std::array<std::uint32_t, 2> foot_first_vertex_{};
  std::array<Eigen::Vector3d, 8> foot_corners_;
  std::vector<std::array<std::uint32_t, 3>> triangles_;
  std::vector<BodyPart> triangle_parts_;
};

}  // namespace footfall
