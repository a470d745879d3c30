#include "core/export/gltf_export.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <tuple>

#include "core/export/body_tree.hpp"
#include "core/export/shape_meshes.hpp"
#include "core/export/tiny_gltf_setup.hpp"
#include "core/io/atomic_write.hpp"
#include "core/util/vec_math.hpp"

namespace gac::exports {

namespace {

using tinygltf::Value;

/// glTF's colour factors are linear; GAC's colours are what the screen shows (sRGB).
double linearFromSrgb(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

Value number(double v) { return Value(v); }
Value vec3(const Vec3& v, double scale = 1.0) {
  return Value(Value::Array{number(v.x * scale), number(v.y * scale), number(v.z * scale)});
}

/// Appends data to the one buffer and describes it with views and accessors.
class BufferWriter {
 public:
  explicit BufferWriter(tinygltf::Model& model) : model_(model) { model_.buffers.emplace_back(); }

  /// A view of `bytes` (4-byte aligned); `target` is 0 for animation data.
  int addView(const void* bytes, std::size_t size, int target) {
    std::vector<unsigned char>& data = model_.buffers[0].data;
    while (data.size() % 4 != 0) data.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = size;
    view.target = target;
    const auto* begin = static_cast<const unsigned char*>(bytes);
    data.insert(data.end(), begin, begin + size);
    model_.bufferViews.push_back(view);
    return static_cast<int>(model_.bufferViews.size()) - 1;
  }

  /// A float accessor of `count` elements of `components` each (3 = VEC3, ...), with min/max.
  int addFloats(const std::vector<float>& values, int components, int target, bool bounds) {
    tinygltf::Accessor accessor;
    accessor.bufferView = addView(values.data(), values.size() * sizeof(float), target);
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    accessor.count = values.size() / static_cast<std::size_t>(components);
    accessor.type = components == 1 ? TINYGLTF_TYPE_SCALAR : components == 3 ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_VEC4;
    if (bounds) {
      accessor.minValues.assign(static_cast<std::size_t>(components), std::numeric_limits<double>::infinity());
      accessor.maxValues.assign(static_cast<std::size_t>(components), -std::numeric_limits<double>::infinity());
      for (std::size_t i = 0; i < values.size(); ++i) {
        const std::size_t c = i % static_cast<std::size_t>(components);
        accessor.minValues[c] = std::min(accessor.minValues[c], static_cast<double>(values[i]));
        accessor.maxValues[c] = std::max(accessor.maxValues[c], static_cast<double>(values[i]));
      }
    }
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  int addIndices(const std::vector<std::uint16_t>& indices) {
    tinygltf::Accessor accessor;
    accessor.bufferView = addView(indices.data(), indices.size() * sizeof(std::uint16_t),
                                  TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    accessor.count = indices.size();
    accessor.type = TINYGLTF_TYPE_SCALAR;
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

 private:
  tinygltf::Model& model_;
};

int addMaterial(tinygltf::Model& gltf, const std::string& name, const Colour& colour, double roughness) {
  tinygltf::Material material;
  material.name = name;
  material.pbrMetallicRoughness.baseColorFactor = {linearFromSrgb(colour.r), linearFromSrgb(colour.g),
                                                   linearFromSrgb(colour.b), 1.0};
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = roughness;
  gltf.materials.push_back(material);
  return static_cast<int>(gltf.materials.size()) - 1;
}

int addMesh(tinygltf::Model& gltf, BufferWriter& buffer, const std::string& name, const TriangleMesh& mesh,
            double scale, int material) {
  std::vector<float> positions = mesh.positions;
  for (float& p : positions) p = static_cast<float>(p * scale);
  tinygltf::Primitive primitive;
  primitive.attributes["POSITION"] = buffer.addFloats(positions, 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
  primitive.attributes["NORMAL"] = buffer.addFloats(mesh.normals, 3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  primitive.indices = buffer.addIndices(mesh.indices);
  primitive.material = material;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh gltf_mesh;
  gltf_mesh.name = name;
  gltf_mesh.primitives.push_back(primitive);
  gltf.meshes.push_back(gltf_mesh);
  return static_cast<int>(gltf.meshes.size()) - 1;
}

/// The node's extras: what the body is and the joint to its parent (docs/export.md).
Value bodyExtras(const Structure& structure, const sim::Model& model, const BodyTreeNode& node, double scale) {
  const sim::ModelBody& body = model.bodies[static_cast<std::size_t>(node.body)];
  Value::Object gac;
  gac["body"] = Value(body.name);
  gac["shape"] = Value(std::string(body.shape == BodyShape::Sphere ? "sphere" : "box"));
  if (body.shape == BodyShape::Sphere) gac["radius"] = number(body.radius * scale);
  else gac["half_extents"] = vec3(body.half_extents, scale);
  gac["mass_kg"] = number(body.mass);
  gac["static"] = Value(body.is_static);
  gac["root"] = Value(node.parent_body < 0 && !body.is_static);
  if (node.parent_body >= 0) {
    gac["parent_body"] = Value(model.bodies[static_cast<std::size_t>(node.parent_body)].name);
    Value::Object joint;
    joint["name"] = Value(node.joint_name);
    if (node.joint == ParentJoint::Hinge) {
      const sim::ModelHinge& hinge = model.hinges[static_cast<std::size_t>(node.hinge)];
      const HingeJoint& source = structure.hinges[static_cast<std::size_t>(node.hinge)];
      joint["type"] = Value(std::string("hinge"));
      joint["body0"] = Value(source.body0);
      joint["body1"] = Value(source.body1);
      joint["anchor"] = vec3(hinge.anchor, scale);
      joint["axis"] = vec3(hinge.axis);
      joint["limited"] = Value(hinge.limited);
      if (hinge.limited)
        joint["limits_deg"] = Value(Value::Array{number(source.limit_low_deg), number(source.limit_high_deg)});
      joint["max_force"] = number(hinge.max_force);
      joint["controlled"] = Value(hinge.controlled >= 0);
    } else {
      joint["type"] = Value(std::string("fixed"));
    }
    gac["parent_joint"] = Value(std::move(joint));
  }
  Value::Object extras;
  extras["gac"] = Value(std::move(gac));
  return Value(std::move(extras));
}

/// Frames whose times, as floats, rise strictly (glTF's animation input must).
std::vector<std::size_t> increasingFrames(const sim::Trajectory& trajectory) {
  std::vector<std::size_t> kept;
  float last = -1.0f;
  for (std::size_t f = 0; f < trajectory.frames.size(); ++f) {
    const auto t = static_cast<float>(trajectory.frames[f].time);
    if (!kept.empty() && !(t > last)) continue;
    kept.push_back(f);
    last = t;
  }
  return kept;
}

Quat normalisedQuat(Quat q) {
  const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (!(n > 0.0)) return {};
  return {q.x / n, q.y / n, q.z / n, q.w / n};
}

void addAnimation(tinygltf::Model& gltf, BufferWriter& buffer, const sim::Model& model,
                  const sim::Trajectory& trajectory, const GltfOptions& options) {
  const std::vector<std::size_t> frames = increasingFrames(trajectory);
  if (frames.size() < 2) return;  // nothing moves in a single frame
  std::vector<float> times;
  times.reserve(frames.size());
  for (std::size_t f : frames) times.push_back(static_cast<float>(trajectory.frames[f].time));
  const int input = buffer.addFloats(times, 1, 0, true);
  tinygltf::Animation animation;
  animation.name = options.name;
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    if (model.bodies[b].is_static) continue;
    std::vector<float> translations;
    std::vector<float> rotations;
    Quat previous;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const sim::SimFrame& frame = trajectory.frames[frames[k]];
      const Vec3& p = frame.positions[b];
      for (double v : {p.x, p.y, p.z}) translations.push_back(static_cast<float>(v * options.unit_scale));
      Quat q = normalisedQuat(frame.orientations[b]);
      // q and -q are the same rotation; keep neighbours in one hemisphere so that
      // interpolation takes the short way.
      if (k > 0 && q.x * previous.x + q.y * previous.y + q.z * previous.z + q.w * previous.w < 0.0)
        q = {-q.x, -q.y, -q.z, -q.w};
      previous = q;
      for (double v : {q.x, q.y, q.z, q.w}) rotations.push_back(static_cast<float>(v));
    }
    for (const auto& [path, values, components] :
         {std::tuple<const char*, const std::vector<float>*, int>{"translation", &translations, 3},
          std::tuple<const char*, const std::vector<float>*, int>{"rotation", &rotations, 4}}) {
      tinygltf::AnimationSampler sampler;
      sampler.input = input;
      sampler.output = buffer.addFloats(*values, components, 0, false);
      sampler.interpolation = "LINEAR";
      animation.samplers.push_back(sampler);
      tinygltf::AnimationChannel channel;
      channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
      channel.target_node = static_cast<int>(b);  // body nodes come first, in body order
      channel.target_path = path;
      animation.channels.push_back(channel);
    }
  }
  if (!animation.channels.empty()) gltf.animations.push_back(animation);
}

/// The ground plane under everything the animation reaches, with a margin.
void addGround(tinygltf::Model& gltf, BufferWriter& buffer, const sim::Model& model,
               const sim::Trajectory& trajectory, double scale, tinygltf::Scene& scene) {
  double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x;
  double min_z = min_x, max_z = -min_x;
  auto include = [&](const Vec3& p) {
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_z = std::min(min_z, p.z), max_z = std::max(max_z, p.z);
  };
  for (const sim::ModelBody& body : model.bodies) include(body.position);
  for (const sim::SimFrame& frame : trajectory.frames)
    for (const Vec3& p : frame.positions)
      if (std::isfinite(p.x) && std::isfinite(p.z)) include(p);
  const double margin = std::max(10.0, 0.5 * std::max(max_x - min_x, max_z - min_z));
  const TriangleMesh mesh = groundMesh(min_x - margin, max_x + margin, min_z - margin, max_z + margin);
  const int material = addMaterial(gltf, "ground", Colour{0.235f, 0.245f, 0.26f}, 0.9);
  tinygltf::Node node;
  node.name = "ground";
  node.mesh = addMesh(gltf, buffer, "ground", mesh, scale, material);
  Value::Object gac;
  gac["ground"] = Value(true);
  Value::Object extras;
  extras["gac"] = Value(std::move(gac));
  node.extras = Value(std::move(extras));
  gltf.nodes.push_back(node);
  scene.nodes.push_back(static_cast<int>(gltf.nodes.size()) - 1);
}

}  // namespace

std::string formatGltf(const Structure& structure, const sim::Model& model, const sim::Trajectory& trajectory,
                       const GltfOptions& options) {
  tinygltf::Model gltf;
  gltf.asset.version = "2.0";
  gltf.asset.generator = "GAC (Genetic Animation Creator) gac export";
  {
    Value::Object gac;
    gac["unit_scale"] = number(options.unit_scale);
    gac["fps"] = number(trajectory.rate);
    gac["frames"] = Value(static_cast<int>(trajectory.frames.size()));
    Value::Object extras;
    extras["gac"] = Value(std::move(gac));
    gltf.asset.extras = Value(std::move(extras));
  }
  BufferWriter buffer(gltf);
  tinygltf::Scene scene;
  scene.name = options.name;
  const std::vector<BodyTreeNode> tree = buildBodyTree(structure, model);
  const sim::SimFrame* first = trajectory.frames.empty() ? nullptr : &trajectory.frames.front();
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const sim::ModelBody& body = model.bodies[b];
    const int material = addMaterial(gltf, body.name, structure.bodies[b].colour, 0.6);
    const TriangleMesh mesh = body.shape == BodyShape::Sphere ? uvSphereMesh(body.radius) : boxMesh(body.half_extents);
    tinygltf::Node node;
    node.name = body.name;
    node.mesh = addMesh(gltf, buffer, body.name, mesh, options.unit_scale, material);
    const Vec3 p = first ? first->positions[b] : body.position;
    const Quat q = normalisedQuat(first ? first->orientations[b] : body.orientation);
    node.translation = {p.x * options.unit_scale, p.y * options.unit_scale, p.z * options.unit_scale};
    node.rotation = {q.x, q.y, q.z, q.w};
    node.extras = bodyExtras(structure, model, tree[b], options.unit_scale);
    gltf.nodes.push_back(node);
    scene.nodes.push_back(static_cast<int>(b));
  }
  if (options.ground && model.scene.has_ground) addGround(gltf, buffer, model, trajectory, options.unit_scale, scene);
  addAnimation(gltf, buffer, model, trajectory, options);
  gltf.scenes.push_back(scene);
  gltf.defaultScene = 0;

  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  writer.WriteGltfSceneToStream(&gltf, out, true, options.binary);
  return out.str();
}

Diagnostics writeGltf(const std::filesystem::path& path, const Structure& structure, const sim::Model& model,
                      const sim::Trajectory& trajectory, const GltfOptions& options) {
  return io::writeFileAtomically(path, formatGltf(structure, model, trajectory, options));
}

}  // namespace gac::exports
