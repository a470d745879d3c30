#include "core/export/gltf_export.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/export/tiny_gltf_setup.hpp"
#include "tests/core/export/export_test_helpers.hpp"
#include "tests/core/sim/sim_test_models.hpp"

namespace gac::exports {
namespace {

tinygltf::Model parseGltf(const std::string& bytes, bool binary) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &error, &warning,
                                                        reinterpret_cast<const unsigned char*>(bytes.data()),
                                                        static_cast<unsigned>(bytes.size()))
                         : loader.LoadASCIIFromString(&model, &error, &warning, bytes.data(),
                                                      static_cast<unsigned>(bytes.size()), "");
  EXPECT_TRUE(ok) << error;
  EXPECT_EQ(warning, "");
  return model;
}

/// Element `i` of a float accessor as doubles.
std::vector<double> floats(const tinygltf::Model& gltf, int accessor_index, std::size_t i) {
  const tinygltf::Accessor& accessor = gltf.accessors[static_cast<std::size_t>(accessor_index)];
  const tinygltf::BufferView& view = gltf.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
  const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type));
  const unsigned char* data = gltf.buffers[static_cast<std::size_t>(view.buffer)].data.data() + view.byteOffset +
                              accessor.byteOffset + i * static_cast<std::size_t>(components) * sizeof(float);
  std::vector<double> out(static_cast<std::size_t>(components));
  for (int c = 0; c < components; ++c) {
    float v;
    std::memcpy(&v, data + c * sizeof(float), sizeof v);
    out[static_cast<std::size_t>(c)] = v;
  }
  return out;
}

int findNode(const tinygltf::Model& gltf, const std::string& name) {
  for (std::size_t n = 0; n < gltf.nodes.size(); ++n)
    if (gltf.nodes[n].name == name) return static_cast<int>(n);
  return -1;
}

double srgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

TEST(GltfExport, OneNodePerBodyWithMeshMaterialAndJointExtras) {
  const auto animation = test::recordProject(sim::test::walker(), 3, {30.0, 1.0});
  const Project& project = animation.project;
  const std::string text = formatGltf(project.structure, animation.model(), animation.trajectory(), {});
  const tinygltf::Model gltf = parseGltf(text, false);
  EXPECT_EQ(gltf.asset.version, "2.0");
  ASSERT_EQ(gltf.scenes.size(), 1u);
  // The bodies in structure order, then the ground.
  ASSERT_EQ(gltf.nodes.size(), project.structure.bodies.size() + 1);
  EXPECT_EQ(gltf.nodes.back().name, "ground");
  EXPECT_EQ(gltf.scenes[0].nodes.size(), gltf.nodes.size());
  for (std::size_t b = 0; b < project.structure.bodies.size(); ++b) {
    const Body& body = project.structure.bodies[b];
    const tinygltf::Node& node = gltf.nodes[b];
    EXPECT_EQ(node.name, body.name);
    const tinygltf::Primitive& primitive = gltf.meshes[static_cast<std::size_t>(node.mesh)].primitives.at(0);
    EXPECT_EQ(primitive.mode, TINYGLTF_MODE_TRIANGLES);
    ASSERT_TRUE(primitive.attributes.count("NORMAL"));
    const tinygltf::Accessor& positions = gltf.accessors[static_cast<std::size_t>(primitive.attributes.at("POSITION"))];
    EXPECT_EQ(positions.count, 24u);  // a box
    EXPECT_NEAR(positions.maxValues[1], body.half_extents.y, 1e-6);
    const auto& colour = gltf.materials[static_cast<std::size_t>(primitive.material)].pbrMetallicRoughness.baseColorFactor;
    EXPECT_NEAR(colour[0], srgbToLinear(body.colour.r), 1e-9);
    EXPECT_NEAR(colour[2], srgbToLinear(body.colour.b), 1e-9);
  }
  const tinygltf::Value& shin = gltf.nodes[static_cast<std::size_t>(findNode(gltf, "left_shin"))].extras.Get("gac");
  EXPECT_EQ(shin.Get("body").Get<std::string>(), "left_shin");
  EXPECT_EQ(shin.Get("parent_body").Get<std::string>(), "left_thigh");
  const tinygltf::Value& knee = shin.Get("parent_joint");
  EXPECT_EQ(knee.Get("name").Get<std::string>(), "left_knee");
  EXPECT_EQ(knee.Get("type").Get<std::string>(), "hinge");
  EXPECT_DOUBLE_EQ(knee.Get("limits_deg").Get(0).GetNumberAsDouble(), -5.0);
  EXPECT_DOUBLE_EQ(knee.Get("limits_deg").Get(1).GetNumberAsDouble(), 120.0);
  EXPECT_DOUBLE_EQ(knee.Get("anchor").Get(1).GetNumberAsDouble(), 1.02);
  EXPECT_DOUBLE_EQ(knee.Get("axis").Get(0).GetNumberAsDouble(), 1.0);
  EXPECT_TRUE(knee.Get("controlled").Get<bool>());
  const tinygltf::Value& foot = gltf.nodes[static_cast<std::size_t>(findNode(gltf, "left_foot"))].extras.Get("gac");
  EXPECT_EQ(foot.Get("parent_joint").Get("type").Get<std::string>(), "fixed");
  const int root = animation.model().groups[0].root_body;
  EXPECT_TRUE(gltf.nodes[static_cast<std::size_t>(root)].extras.Get("gac").Get("root").Get<bool>());
  EXPECT_FALSE(gltf.nodes[static_cast<std::size_t>(root)].extras.Get("gac").Has("parent_joint"));
}

TEST(GltfExport, AnimationSamplesEveryFrameOfEveryBody) {
  const auto animation = test::recordProject(test::loadSample("7dof"), 8, {24.0, 2.0});
  const sim::Trajectory& trajectory = animation.trajectory();
  const tinygltf::Model gltf =
      parseGltf(formatGltf(animation.project.structure, animation.model(), trajectory, {}), false);
  ASSERT_EQ(gltf.animations.size(), 1u);
  const tinygltf::Animation& clip = gltf.animations[0];
  EXPECT_EQ(clip.channels.size(), 2 * animation.model().bodies.size());
  const std::size_t frames = trajectory.frames.size();
  ASSERT_EQ(frames, 49u);  // 2 s at 24 fps and t = 0
  for (const tinygltf::AnimationChannel& channel : clip.channels) {
    const tinygltf::AnimationSampler& sampler = clip.samplers[static_cast<std::size_t>(channel.sampler)];
    EXPECT_EQ(sampler.interpolation, "LINEAR");
    ASSERT_EQ(gltf.accessors[static_cast<std::size_t>(sampler.input)].count, frames);
    ASSERT_EQ(gltf.accessors[static_cast<std::size_t>(sampler.output)].count, frames);
    const auto b = static_cast<std::size_t>(channel.target_node);
    for (std::size_t f : {std::size_t{0}, frames / 2, frames - 1}) {
      EXPECT_NEAR(floats(gltf, sampler.input, f)[0], trajectory.frames[f].time, 1e-6);
      const std::vector<double> value = floats(gltf, sampler.output, f);
      if (channel.target_path == "translation") {
        EXPECT_NEAR(value[0], trajectory.frames[f].positions[b].x, 1e-5);
        EXPECT_NEAR(value[1], trajectory.frames[f].positions[b].y, 1e-5);
        EXPECT_NEAR(value[2], trajectory.frames[f].positions[b].z, 1e-5);
      } else {
        ASSERT_EQ(channel.target_path, "rotation");
        const Quat& q = trajectory.frames[f].orientations[b];
        const double dot = value[0] * q.x + value[1] * q.y + value[2] * q.z + value[3] * q.w;
        EXPECT_NEAR(std::abs(dot), 1.0, 1e-5);  // the same rotation (either sign)
      }
    }
  }
  // The ground is a plane at y = 0 under the whole animation.
  const int ground = findNode(gltf, "ground");
  ASSERT_GE(ground, 0);
  const tinygltf::Accessor& plane =
      gltf.accessors[static_cast<std::size_t>(gltf.meshes[static_cast<std::size_t>(gltf.nodes[static_cast<std::size_t>(ground)].mesh)]
                                                  .primitives[0]
                                                  .attributes.at("POSITION"))];
  EXPECT_EQ(plane.minValues[1], 0.0);
  EXPECT_EQ(plane.maxValues[1], 0.0);
  for (const sim::SimFrame& frame : trajectory.frames)
    for (const Vec3& p : frame.positions) {
      EXPECT_GT(p.x, plane.minValues[0]);
      EXPECT_LT(p.z, plane.maxValues[2]);
    }
}

TEST(GltfExport, BinaryNoGroundAndUnitScale) {
  const auto animation = test::recordProject(test::loadSample("7dof-ball-kick"), 1, {30.0, 0.5});
  GltfOptions options;
  options.binary = true;
  options.ground = false;
  options.unit_scale = 0.1;
  const std::string bytes = formatGltf(animation.project.structure, animation.model(), animation.trajectory(), options);
  ASSERT_GT(bytes.size(), 20u);
  EXPECT_EQ(bytes.substr(0, 4), "glTF");
  std::uint32_t version = 0, length = 0;
  std::memcpy(&version, bytes.data() + 4, 4);
  std::memcpy(&length, bytes.data() + 8, 4);
  EXPECT_EQ(version, 2u);
  EXPECT_EQ(length, bytes.size());
  const tinygltf::Model gltf = parseGltf(bytes, true);
  EXPECT_EQ(findNode(gltf, "ground"), -1);
  EXPECT_EQ(gltf.nodes.size(), animation.model().bodies.size());
  // The ball: a UV sphere, its radius and its position scaled by 0.1.
  const int ball = findNode(gltf, "ball");
  ASSERT_GE(ball, 0);
  const sim::ModelBody& body = animation.model().bodies[static_cast<std::size_t>(ball)];
  ASSERT_EQ(body.shape, BodyShape::Sphere);
  const tinygltf::Node& node = gltf.nodes[static_cast<std::size_t>(ball)];
  const tinygltf::Accessor& positions =
      gltf.accessors[static_cast<std::size_t>(gltf.meshes[static_cast<std::size_t>(node.mesh)].primitives[0].attributes.at("POSITION"))];
  EXPECT_NEAR(positions.maxValues[1], 0.1 * body.radius, 1e-6);
  EXPECT_NEAR(node.translation[1], 0.1 * animation.trajectory().frames[0].positions[static_cast<std::size_t>(ball)].y, 1e-6);
  EXPECT_DOUBLE_EQ(gltf.asset.extras.Get("gac").Get("unit_scale").GetNumberAsDouble(), 0.1);
}

}  // namespace
}  // namespace gac::exports
