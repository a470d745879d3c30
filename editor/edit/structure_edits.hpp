#pragma once
// Edits of the character that keep the document consistent: adding shapes and joints,
// renaming (joints and goals follow), deleting (what referred to it goes too),
// duplicating and mirroring left/right. Pure functions on the Project.

#include <optional>
#include <string>
#include <vector>

#include "core/model/project.hpp"

namespace gac::editor {

/// `base` followed by the smallest number >= 1 that no body or joint uses ("Box3").
std::string uniqueName(const Structure& structure, const std::string& base);
/// Adds a box or sphere resting on the ground, on the +x side of body `next_to` if given
/// (else of the rightmost body), moved further along +x until it is clear of every body
/// (kNewBodyGap apart); its index.
std::size_t addBody(Project& project, BodyShape shape, std::optional<std::size_t> next_to);
/// The space left between a new body and the bodies beside it (length units).
inline constexpr double kNewBodyGap = 0.2;
/// The world height of the body's lowest point in its start pose.
double bottomOf(const Body& body);
/// True when the body's lowest point is on the ground plane y = 0 (within kStartOverlapTolerance).
bool restsOnGround(const Body& body);
/// After a resize from `before` (same body, old size): a body that rested on the ground is
/// moved up or down so that its lowest point stays on it. Bodies in the air keep their centre.
void keepBottomOnGround(Body& body, const Body& before);
/// Where two bodies meet in their start pose: the centre of the region they share (the
/// face two boxes share when they touch, the middle of their overlap when they go into
/// each other), else midway between their nearest points.
Vec3 meetingPoint(const Body& a, const Body& b);
/// The hinge axes a user picks from: the character's left-right (X, forward is +Z), up (Y)
/// and forward (Z) axes.
enum class HingeAxis { Pitch, Yaw, Roll };
/// The world axis of that name: pitch (1, 0, 0), yaw (0, 1, 0), roll (0, 0, 1).
Vec3 hingeAxisVector(HingeAxis axis);
/// Joins two bodies with a hinge at their meetingPoint, turning about `axis` (pitch by
/// default), limits -90..90 degrees; the hinge is also made a controlled joint. Its index,
/// or nothing (with `error`) when the bodies are the same or already joined.
std::optional<std::size_t> addHinge(Project& project, std::size_t body0, std::size_t body1, std::string& error,
                                    HingeAxis axis = HingeAxis::Pitch);
/// Welds two bodies; its index, or nothing (with `error`).
std::optional<std::size_t> addFixedJoint(Project& project, std::size_t body0, std::size_t body1, std::string& error);
/// Renames a body; joints, goals and energy weights follow. False if the name is taken or empty.
bool renameBody(Project& project, std::size_t body, const std::string& name);
/// Renames a hinge; the controlled-joint list follows. False if the name is taken or empty.
bool renameHinge(Project& project, std::size_t hinge, const std::string& name);
/// Removes bodies and everything that refers to them (joints, goals, weights).
void deleteBodies(Project& project, const std::vector<std::size_t>& bodies);
void deleteHinge(Project& project, std::size_t hinge);
void deleteFixedJoint(Project& project, std::size_t joint);
/// Copies bodies (and the joints among them) beside the originals; the copies' indices.
std::vector<std::size_t> duplicateBodies(Project& project, const std::vector<std::size_t>& bodies);
/// The name on the other side: Left<->Right, left<->right, L<->R as a prefix or suffix
/// ("LArm", "Arm_L", "L_Leg", "LegL"); the same name when it has no side.
std::string mirroredName(const std::string& name);
/// Mirrors bodies through the plane x = 0 onto their other-side counterparts (created,
/// or updated if they exist), with the joints among them; bodies without a side stay
/// as they are. The counterparts' indices.
std::vector<std::size_t> mirrorBodies(Project& project, const std::vector<std::size_t>& bodies);
/// The character's centre of mass (mass-weighted, com offsets included).
Vec3 centreOfMass(const Structure& structure);

}  // namespace gac::editor
