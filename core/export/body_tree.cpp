#include "core/export/body_tree.hpp"

namespace gac::exports {

std::vector<BodyTreeNode> buildBodyTree(const Structure& structure, const sim::Model& model) {
  std::vector<BodyTreeNode> tree(model.bodies.size());
  for (std::size_t b = 0; b < tree.size(); ++b) tree[b].body = static_cast<int>(b);
  for (const sim::ModelGroup& group : model.groups)
    for (const sim::ModelLink& link : group.links) {
      BodyTreeNode& node = tree[static_cast<std::size_t>(link.body)];
      node.parent_body = link.parent_link < 0 ? group.root_body : group.links[static_cast<std::size_t>(link.parent_link)].body;
      tree[static_cast<std::size_t>(node.parent_body)].children.push_back(link.body);
      if (link.hinge >= 0) {
        node.joint = ParentJoint::Hinge;
        node.hinge = link.hinge;
        node.joint_name = model.hinges[static_cast<std::size_t>(link.hinge)].name;
        continue;
      }
      node.joint = ParentJoint::Fixed;
      const std::string& a = model.bodies[static_cast<std::size_t>(link.body)].name;
      const std::string& p = model.bodies[static_cast<std::size_t>(node.parent_body)].name;
      for (const FixedJoint& joint : structure.fixed_joints)
        if ((joint.body0 == a && joint.body1 == p) || (joint.body0 == p && joint.body1 == a)) {
          node.joint_name = joint.name;
          break;
        }
    }
  return tree;
}

}  // namespace gac::exports
