#pragma once
// The joint tree of a compiled model as the exports see it: for every body, its parent in
// its multibody (ModelGroup / ModelLink) and the joint between them.

#include <string>
#include <vector>

#include "core/model/structure.hpp"
#include "core/sim/model.hpp"

namespace gac::exports {

enum class ParentJoint { None, Hinge, Fixed };

struct BodyTreeNode {
  int body = -1;
  int parent_body = -1;             // -1: a group's root, or a static body
  ParentJoint joint = ParentJoint::None;
  int hinge = -1;                   // Model::hinges index when joint == Hinge
  std::string joint_name;           // the hinge's or the fixed joint's name (may be empty for fixed joints)
  std::vector<int> children;        // bodies whose parent this is, in link order
};

/// One node per body (Model::bodies order).
std::vector<BodyTreeNode> buildBodyTree(const Structure& structure, const sim::Model& model);

}  // namespace gac::exports
