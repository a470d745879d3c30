#include "core/export/bvh_export.hpp"

#include <cmath>
#include <cstdio>

#include "core/export/animation_recording.hpp"
#include "core/export/body_tree.hpp"
#include "core/export/euler_angles.hpp"
#include "core/io/atomic_write.hpp"
#include "core/util/vec_math.hpp"

namespace gac::exports {

namespace {


/// One BVH joint: the body it moves and where its origin sits on that body.
struct BvhJoint {
  int body = -1;
  int parent = -1;           // index into the joint list; -1 for the root
  ParentJoint kind = ParentJoint::None;
  Vec3 origin_in_body;       // the joint's origin in the body's frame
  std::vector<int> children;
};

std::string fixed6(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6f", v);
  const std::string out = text;
  return out == "-0.000000" ? std::string("0.000000") : out;
}

std::string triple(const Vec3& v) { return fixed6(v.x) + " " + fixed6(v.y) + " " + fixed6(v.z); }

/// BVH names are single words: anything but letters, digits, '_', '-' and '.' becomes '_'.
std::string bvhName(const std::string& name) {
  std::string out;
  for (char c : name) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                       c == '-' || c == '.';
    out += plain ? c : '_';
  }
  return out.empty() ? std::string("body") : out;
}

/// The group with the most bodies: the character.
int characterGroup(const sim::Model& model) {
  int best = -1;
  for (std::size_t g = 0; g < model.groups.size(); ++g)
    if (best < 0 || model.groups[g].bodies.size() > model.groups[static_cast<std::size_t>(best)].bodies.size())
      best = static_cast<int>(g);
  return best;
}

/// Where a body's joint turns, in the body's frame (from the model's initial pose, where
/// the pivot is known in world coordinates).
Vec3 originInBody(const sim::Model& model, const BodyTreeNode& node) {
  if (node.joint != ParentJoint::Hinge) return {};
  const sim::ModelBody& body = model.bodies[static_cast<std::size_t>(node.body)];
  return rotate(conjugate(body.orientation), model.hinges[static_cast<std::size_t>(node.hinge)].anchor - body.position);
}

Vec3 worldOrigin(const sim::SimFrame& frame, const BvhJoint& joint) {
  const auto b = static_cast<std::size_t>(joint.body);
  return frame.positions[b] + rotate(frame.orientations[b], joint.origin_in_body);
}

class BvhWriter {
 public:
  BvhWriter(const Structure& structure, const sim::Model& model, const sim::Trajectory& trajectory,
            const BvhOptions& options)
      : model_(model), trajectory_(trajectory), scale_(options.unit_scale) {
    const std::vector<BodyTreeNode> tree = buildBodyTree(structure, model);
    const int group = characterGroup(model);
    if (group >= 0) addJoint(tree, model.groups[static_cast<std::size_t>(group)].root_body, -1);
    for (std::size_t g = 0; g < model.groups.size(); ++g)
      if (static_cast<int>(g) != group)
        for (int b : model.groups[g].bodies) file_.left_out.push_back(model.bodies[static_cast<std::size_t>(b)].name);
    frames_ = evenlySpacedFrames(trajectory);  // BVH frames are evenly spaced
  }

  BvhFile write() {
    if (joints_.empty() || frames_.empty()) return std::move(file_);
    const sim::SimFrame& start = trajectory_.frames[frames_.front()];
    std::string& text = file_.text;
    text = "HIERARCHY\n";
    writeJoint(0, start, 0);
    char frame_time[32];
    std::snprintf(frame_time, sizeof frame_time, "%.10g", 1.0 / trajectory_.rate);  // 0.01666666667: readers get the rate back
    text += "MOTION\nFrames: " + std::to_string(frames_.size()) + "\nFrame Time: " + frame_time + "\n";
    std::vector<EulerZxy> previous(joints_.size());
    for (std::size_t f : frames_) {
      const sim::SimFrame& frame = trajectory_.frames[f];
      std::string line;
      writeMotion(0, frame, start, previous, line);
      text += line.substr(1) + "\n";  // drop the leading space
    }
    file_.frames = static_cast<int>(frames_.size());
    return std::move(file_);
  }

 private:
  void addJoint(const std::vector<BodyTreeNode>& tree, int body, int parent) {
    BvhJoint joint;
    joint.body = body;
    joint.parent = parent;
    joint.kind = parent < 0 ? ParentJoint::None : tree[static_cast<std::size_t>(body)].joint;
    joint.origin_in_body = originInBody(model_, tree[static_cast<std::size_t>(body)]);
    const int index = static_cast<int>(joints_.size());
    joints_.push_back(joint);
    if (parent >= 0) joints_[static_cast<std::size_t>(parent)].children.push_back(index);
    for (int child : tree[static_cast<std::size_t>(body)].children) addJoint(tree, child, index);
  }

  /// A body's turn since the start pose (the rest pose has every joint at zero).
  Quat turn(const sim::SimFrame& frame, const sim::SimFrame& start, const BvhJoint& joint) const {
    const auto b = static_cast<std::size_t>(joint.body);
    return frame.orientations[b] * conjugate(start.orientations[b]);
  }

  void writeJoint(int index, const sim::SimFrame& start, int depth) {
    const BvhJoint& joint = joints_[static_cast<std::size_t>(index)];
    const std::string indent(static_cast<std::size_t>(depth) * 2, ' ');
    std::string& text = file_.text;
    const std::string name = bvhName(model_.bodies[static_cast<std::size_t>(joint.body)].name);
    const Vec3 origin = worldOrigin(start, joint);
    Vec3 offset;  // the root's position is all in its channels
    if (joint.parent >= 0) offset = origin - worldOrigin(start, joints_[static_cast<std::size_t>(joint.parent)]);
    text += indent + (joint.parent < 0 ? "ROOT " : "JOINT ") + name + "\n" + indent + "{\n";
    text += indent + "  OFFSET " + triple(scale_ * offset) + "\n";
    if (joint.parent < 0)
      text += indent + "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
    else if (joint.kind == ParentJoint::Hinge)
      text += indent + "  CHANNELS 3 Zrotation Xrotation Yrotation\n";
    else
      text += indent + "  CHANNELS 0\n";
    for (int child : joint.children) writeJoint(child, start, depth + 1);
    if (joint.children.empty()) {
      const sim::ModelBody& body = model_.bodies[static_cast<std::size_t>(joint.body)];
      Vec3 end = start.positions[static_cast<std::size_t>(joint.body)] - origin;
      if (length(end) < 1e-6)  // the body's origin is the joint's: point along the body instead
        end = Vec3{0.0, body.shape == BodyShape::Sphere ? body.radius : body.half_extents.y, 0.0};
      text += indent + "  End Site\n" + indent + "  {\n" + indent + "    OFFSET " + triple(scale_ * end) + "\n" + indent +
              "  }\n";
    }
    text += indent + "}\n";
  }

  void writeMotion(int index, const sim::SimFrame& frame, const sim::SimFrame& start, std::vector<EulerZxy>& previous,
                   std::string& line) const {
    const BvhJoint& joint = joints_[static_cast<std::size_t>(index)];
    auto rotation = [&](const Quat& local) {
      EulerZxy& angles = previous[static_cast<std::size_t>(index)];
      angles = eulerZxyFromQuat(local, angles);
      line += " " + fixed6(angles.z) + " " + fixed6(angles.x) + " " + fixed6(angles.y);
    };
    if (joint.parent < 0) {
      line += " " + triple(scale_ * worldOrigin(frame, joint));
      rotation(turn(frame, start, joint));
    } else if (joint.kind == ParentJoint::Hinge) {
      const BvhJoint& parent = joints_[static_cast<std::size_t>(joint.parent)];
      rotation(conjugate(turn(frame, start, parent)) * turn(frame, start, joint));
    }
    for (int child : joint.children) writeMotion(child, frame, start, previous, line);
  }

  const sim::Model& model_;
  const sim::Trajectory& trajectory_;
  double scale_;
  std::vector<BvhJoint> joints_;  // depth first from the root
  std::vector<std::size_t> frames_;
  BvhFile file_;
};

}  // namespace

BvhFile formatBvh(const Structure& structure, const sim::Model& model, const sim::Trajectory& trajectory,
                  const BvhOptions& options) {
  return BvhWriter(structure, model, trajectory, options).write();
}

Diagnostics writeBvh(const std::filesystem::path& path, const Structure& structure, const sim::Model& model,
                     const sim::Trajectory& trajectory, const BvhOptions& options) {
  const BvhFile file = formatBvh(structure, model, trajectory, options);
  Diagnostics diagnostics;
  if (file.text.empty()) {
    diagnostics.error({path.string(), 0, ""}, "nothing to write: the structure has no moving body or no frame");
    return diagnostics;
  }
  if (!file.left_out.empty()) {
    std::string names;
    for (const std::string& name : file.left_out) names += (names.empty() ? "" : ", ") + name;
    diagnostics.warning({path.string(), 0, ""}, "BVH holds one skeleton (the character); left out: " + names);
  }
  diagnostics.append(io::writeFileAtomically(path, file.text));
  return diagnostics;
}

}  // namespace gac::exports
