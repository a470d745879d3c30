#include "editor/viewport/render_list_builder.hpp"

#include <algorithm>

#include "editor/edit/pose_targets.hpp"

namespace gac::editor {

namespace {

/// The targets of `pose` as ghosts and tolerance boxes; `editing`: the pose being edited (its
/// selected target stands out), else goals drawn over a playing animation.
void addPoseGhosts(const EditorState& state, const PoseRef& pose, bool editing, RenderList& list) {
  // findPoseTarget hands out pointers into a project; a copy keeps the state const.
  Project project = state.project;
  for (const std::string& body : poseTargetBodies(project, pose)) {
    auto target = findPoseTarget(project, pose, body);
    if (!target) continue;
    Vec3 at = targetWorldPosition(project, *target);
    bool active = editing && body == state.active_pose_body;
    if (body.empty()) {
      MeshInstance marker;
      marker.mesh = MeshKind::Sphere;
      marker.position = at;
      marker.half_size = {0.12, 0.12, 0.12};
      marker.colour = {0.47f, 0.92f, 0.55f, 1.0f};
      marker.lit = false;
      list.instances.push_back(marker);
    } else if (auto index = project.structure.findBody(body)) {
      const Body& original = project.structure.bodies[*index];
      MeshInstance ghost = bodyInstance(original, at, quatFromAngleAxis(original.orientation));
      ghost.colour.a = active ? 0.55f : editing ? 0.38f : 0.25f;
      list.instances.push_back(ghost);
    }
    Vec3 tolerance = *target->tolerance;
    if (tolerance.x > 0 || tolerance.y > 0 || tolerance.z > 0) {
      MeshInstance box;
      box.mesh = MeshKind::Box;
      box.position = at;
      box.half_size = {std::max(tolerance.x, 0.002), std::max(tolerance.y, 0.002), std::max(tolerance.z, 0.002)};
      box.colour = active ? RgbaColour{1.0f, 0.85f, 0.35f, 0.18f} : RgbaColour{0.47f, 0.92f, 0.55f, 0.14f};
      box.lit = false;
      list.instances.push_back(box);
    }
  }
}

}  // namespace

RenderList buildRenderList(const EditorState& state, const std::vector<BodyPlacement>* placements) {
  RenderList list;
  list.show_grid = state.show_grid;
  list.show_ground = state.project.scene.has_ground;
  const auto& bodies = state.project.structure.bodies;
  bool use_placements = placements && placements->size() == bodies.size();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Body& body = bodies[i];
    Vec3 position = use_placements ? (*placements)[i].position : body.position;
    Quat orientation = use_placements ? (*placements)[i].orientation : quatFromAngleAxis(body.orientation);
    MeshInstance instance = bodyInstance(body, position, orientation);
    instance.outlined = state.selection.hasBody(i);
    if (state.active_pose.active()) {
      // While a pose is edited, the start pose is dimmed so the targets stand out.
      instance.colour.r *= 0.75f, instance.colour.g *= 0.75f, instance.colour.b *= 0.75f;
    }
    list.instances.push_back(instance);
    list.shadows.push_back({position, bodyShadowRadius(body)});
  }
  if (state.active_pose.active() && state.show_goals) addPoseGhosts(state, state.active_pose, true, list);
  // Over a playing animation (or the structure debug's ragdoll): where it must end.
  if (use_placements && !state.active_pose.active() && state.show_goals)
    addPoseGhosts(state, PoseRef{PoseRef::Kind::Final, 0}, false, list);
  return list;
}

}  // namespace gac::editor
