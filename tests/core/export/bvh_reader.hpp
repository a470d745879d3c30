#pragma once
// A small BVH reader and forward kinematics for the export tests: parses HIERARCHY and
// MOTION, then gives every joint's world origin and rotation in every frame, with the
// usual BVH meaning: global = parent global * T(OFFSET) * rotations in CHANNELS order.

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/model/vec3.hpp"
#include "core/sim/model.hpp"
#include "core/util/vec_math.hpp"

namespace gac::exports::test {

struct BvhJoint {
  std::string name;
  int parent = -1;
  Vec3 offset;
  std::vector<std::string> channels;
  bool has_end_site = false;
  Vec3 end_site;
  int first_channel = 0;  // column of its first channel in a MOTION line
};

struct BvhData {
  std::vector<BvhJoint> joints;  // file order: parents before children
  int frame_count = 0;
  double frame_time = 0.0;
  std::vector<std::vector<double>> frames;
  int findJoint(const std::string& name) const {
    for (std::size_t j = 0; j < joints.size(); ++j)
      if (joints[j].name == name) return static_cast<int>(j);
    return -1;
  }
};

inline BvhData parseBvh(const std::string& text) {
  std::istringstream in(text);
  BvhData data;
  std::string word;
  auto expect = [&](const std::string& wanted) {
    in >> word;
    if (word != wanted) throw std::runtime_error("BVH: expected " + wanted + ", got " + word);
  };
  auto readVec = [&]() {
    Vec3 v;
    in >> v.x >> v.y >> v.z;
    return v;
  };
  expect("HIERARCHY");
  std::vector<int> stack;  // open joints
  int channels = 0;
  while (in >> word) {
    if (word == "ROOT" || word == "JOINT") {
      BvhJoint joint;
      in >> joint.name;
      joint.parent = stack.empty() ? -1 : stack.back();
      expect("{");
      expect("OFFSET");
      joint.offset = readVec();
      expect("CHANNELS");
      int count = 0;
      in >> count;
      joint.first_channel = channels;
      for (int c = 0; c < count; ++c) {
        in >> word;
        joint.channels.push_back(word);
      }
      channels += count;
      data.joints.push_back(joint);
      stack.push_back(static_cast<int>(data.joints.size()) - 1);
    } else if (word == "End") {
      expect("Site");
      expect("{");
      expect("OFFSET");
      data.joints[static_cast<std::size_t>(stack.back())].has_end_site = true;
      data.joints[static_cast<std::size_t>(stack.back())].end_site = readVec();
      expect("}");
    } else if (word == "}") {
      if (stack.empty()) throw std::runtime_error("BVH: unbalanced }");
      stack.pop_back();
    } else if (word == "MOTION") {
      break;
    } else {
      throw std::runtime_error("BVH: unexpected " + word);
    }
  }
  if (!stack.empty()) throw std::runtime_error("BVH: a joint is not closed");
  expect("Frames:");
  in >> data.frame_count;
  expect("Frame");
  expect("Time:");
  in >> data.frame_time;
  for (int f = 0; f < data.frame_count; ++f) {
    std::vector<double> values(static_cast<std::size_t>(channels));
    for (double& v : values)
      if (!(in >> v)) throw std::runtime_error("BVH: frame " + std::to_string(f) + " is short");
    data.frames.push_back(values);
  }
  if (in >> word) throw std::runtime_error("BVH: more values than frames: " + word);
  return data;
}

struct JointPose {
  Vec3 origin;
  Quat rotation;
};

/// Every joint's world pose in frame `f`.
inline std::vector<JointPose> forwardKinematics(const BvhData& data, int f) {
  std::vector<JointPose> poses(data.joints.size());
  const std::vector<double>& values = data.frames[static_cast<std::size_t>(f)];
  for (std::size_t j = 0; j < data.joints.size(); ++j) {
    const BvhJoint& joint = data.joints[j];
    Vec3 translation = joint.offset;
    Quat local;
    for (std::size_t c = 0; c < joint.channels.size(); ++c) {
      const double v = values[static_cast<std::size_t>(joint.first_channel) + c];
      const std::string& channel = joint.channels[c];
      if (channel == "Xposition") translation.x += v;
      else if (channel == "Yposition") translation.y += v;
      else if (channel == "Zposition") translation.z += v;
      else {
        const Vec3 axis = channel == "Xrotation" ? Vec3{1, 0, 0} : channel == "Yrotation" ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
        local = local * quatFromAxisAngle(axis, radians(v));
      }
    }
    if (joint.parent < 0) {
      poses[j] = {translation, local};
    } else {
      const JointPose& parent = poses[static_cast<std::size_t>(joint.parent)];
      poses[j] = {parent.origin + rotate(parent.rotation, translation), parent.rotation * local};
    }
  }
  return poses;
}

}  // namespace gac::exports::test
