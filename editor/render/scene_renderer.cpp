#include "editor/render/scene_renderer.hpp"

#include <algorithm>
#include <vector>

namespace gac::editor {

namespace {

constexpr int kMaxShadowCasters = 48;  // uniform array size in the ground shader
constexpr double kGroundHalfSize = 200.0;

const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat4 u_view_projection;
uniform mat3 u_normal_matrix;
out vec3 v_normal;
out vec3 v_world;
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = u_normal_matrix * a_normal;
  gl_Position = u_view_projection * world;
}
)";

const char* kMeshFragment = R"(#version 330 core
in vec3 v_normal;
in vec3 v_world;
uniform vec4 u_colour;
uniform vec3 u_eye;
uniform int u_lit;
out vec4 o_colour;
void main() {
  if (u_lit == 0) { o_colour = u_colour; return; }
  vec3 n = normalize(v_normal);
  vec3 light = normalize(vec3(0.45, 0.85, 0.35));
  vec3 view = normalize(u_eye - v_world);
  float key = max(dot(n, light), 0.0);
  float fill = max(dot(n, normalize(vec3(-0.6, 0.3, -0.5))), 0.0) * 0.25;
  float sky = 0.5 + 0.5 * n.y;
  // Darker near the ground: a cheap stand-in for ambient occlusion.
  float occlusion = mix(0.72, 1.0, clamp(v_world.y / 0.6, 0.0, 1.0));
  float specular = pow(max(dot(n, normalize(light + view)), 0.0), 48.0) * 0.25;
  vec3 lit = u_colour.rgb * (0.18 + 0.22 * sky * occlusion + 0.7 * key + fill) + vec3(specular);
  float rim = pow(1.0 - max(dot(n, view), 0.0), 3.0) * 0.12;
  o_colour = vec4(lit + vec3(rim), u_colour.a);
}
)";

const char* kGroundVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_view_projection;
uniform float u_half_size;
out vec3 v_world;
void main() {
  v_world = vec3(a_position.x * u_half_size, 0.0, a_position.z * u_half_size);
  gl_Position = u_view_projection * vec4(v_world, 1.0);
}
)";

const char* kGroundFragment = R"(#version 330 core
in vec3 v_world;
uniform vec3 u_eye;
uniform int u_show_grid;
uniform int u_shadow_count;
uniform vec4 u_shadows[48];  // x, z, radius, height above the ground
uniform vec4 u_shadow_bounds;  // min x, min z, max x, max z of every shadow's disc
out vec4 o_colour;
float gridLine(vec2 coord, float spacing) {
  vec2 g = abs(fract(coord / spacing - 0.5) - 0.5) / fwidth(coord / spacing);
  return 1.0 - min(min(g.x, g.y), 1.0);
}
void main() {
  vec3 base = vec3(0.235, 0.245, 0.26);
  vec3 colour = base;
  if (u_show_grid == 1) {
    colour = mix(colour, vec3(0.31, 0.32, 0.34), gridLine(v_world.xz, 1.0));
    colour = mix(colour, vec3(0.40, 0.41, 0.44), gridLine(v_world.xz, 5.0));
    float axis_width = fwidth(v_world.x) * 1.5;
    if (abs(v_world.z) < fwidth(v_world.z) * 1.5) colour = vec3(0.62, 0.26, 0.26);  // the x axis
    if (abs(v_world.x) < axis_width) colour = vec3(0.26, 0.36, 0.66);               // the z axis
  }
  float shadow = 0.0;
  // Most of the ground is far from every body: skip the per-caster loop there (llvmpipe
  // shades each pixel on the CPU, and this loop was most of a humanoid frame).
  bool near_casters = all(greaterThanEqual(v_world.xz, u_shadow_bounds.xy)) &&
                      all(lessThanEqual(v_world.xz, u_shadow_bounds.zw));
  int casters = near_casters ? u_shadow_count : 0;
  for (int i = 0; i < casters; ++i) {
    vec4 s = u_shadows[i];
    float spread = s.z * (1.1 + 0.6 * s.w);  // as shadowSpread() on the CPU
    float d = length(v_world.xz - s.xy) / spread;
    float strength = 0.55 / (1.0 + 0.8 * s.w);
    shadow = max(shadow, strength * (1.0 - smoothstep(0.35, 1.0, d)));
  }
  colour *= 1.0 - shadow;
  float distance_to_eye = length(v_world - u_eye);
  float fog = clamp((distance_to_eye - 40.0) / 160.0, 0.0, 1.0);
  o_colour = vec4(mix(colour, vec3(0.16, 0.17, 0.19), fog), 1.0);
}
)";

const char* kSkyVertex = R"(#version 330 core
out float v_height;
void main() {
  vec2 corner = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  v_height = corner.y * 0.5 + 0.5;
  gl_Position = vec4(corner, 0.999, 1.0);
}
)";

const char* kSkyFragment = R"(#version 330 core
in float v_height;
out vec4 o_colour;
void main() {
  o_colour = vec4(mix(vec3(0.13, 0.14, 0.16), vec3(0.27, 0.30, 0.35), clamp(v_height, 0.0, 1.0)), 1.0);
}
)";

/// Radius of a caster's shadow disc on the ground; the ground shader uses the same formula.
float shadowSpread(float radius, float height_above_ground) { return radius * (1.1f + 0.6f * height_above_ground); }

/// Rotation times inverse scale: transforms normals of a scaled, rotated shape.
std::array<float, 9> normalMatrix(const Quat& orientation, Vec3 scale) {
  Mat4 r = rotation(orientation);
  std::array<float, 9> out{};
  double inverse_scale[3] = {1.0 / scale.x, 1.0 / scale.y, 1.0 / scale.z};
  for (int column = 0; column < 3; ++column)
    for (int row = 0; row < 3; ++row)
      out[column * 3 + row] = static_cast<float>(r.at(row, column) * inverse_scale[column]);
  return out;
}

}  // namespace

bool SceneRenderer::initialise(std::string& error) {
  if (!mesh_program_.build(kMeshVertex, kMeshFragment, error)) return false;
  if (!ground_program_.build(kGroundVertex, kGroundFragment, error)) return false;
  if (!sky_program_.build(kSkyVertex, kSkyFragment, error)) return false;
  buildUnitCube(cube_);
  buildUnitSphere(sphere_, 32, 20);
  const float quad[] = {-1, 0, -1, 0, 1, 0, 1, 0, -1, 0, 1, 0, 1, 0, 1, 0, 1, 0, -1, 0, 1, 0, 1, 0};
  const unsigned quad_indices[] = {0, 2, 1, 0, 3, 2};
  ground_quad_.upload(quad, 4, quad_indices, 6);
  glGenVertexArrays(1, &empty_vao_);
  return true;
}

void SceneRenderer::drawInstance(const MeshInstance& instance, const Mat4& view_projection, bool as_outline,
                                 double outline_width) {
  Vec3 scale = instance.half_size;
  if (as_outline) scale = scale + Vec3{outline_width, outline_width, outline_width};
  Mat4 model = translation(instance.position) * rotation(instance.orientation) * scaling(scale);
  mesh_program_.setMat4("u_model", model.toFloats());
  mesh_program_.setMat4("u_view_projection", view_projection.toFloats());
  mesh_program_.setMat3("u_normal_matrix", normalMatrix(instance.orientation, scale));
  mesh_program_.setInt("u_lit", instance.lit && !as_outline ? 1 : 0);
  const RgbaColour& c = instance.colour;
  if (!as_outline) mesh_program_.setVec4("u_colour", c.r, c.g, c.b, c.a);
  (instance.mesh == MeshKind::Sphere ? sphere_ : cube_).draw();
}

void SceneRenderer::render(const RenderList& list, const OrbitCamera& camera, const PixelRect& viewport,
                           int framebuffer_height, double pixel_scale) {
  int x = static_cast<int>(viewport.x * pixel_scale);
  int width = std::max(1, static_cast<int>(viewport.width * pixel_scale));
  int height = std::max(1, static_cast<int>(viewport.height * pixel_scale));
  int y = framebuffer_height - static_cast<int>(viewport.y * pixel_scale) - height;
  glViewport(x, y, width, height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(x, y, width, height);
  glClear(GL_DEPTH_BUFFER_BIT);
  glDisable(GL_BLEND);

  // Sky: a full-screen triangle behind everything.
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  sky_program_.use();
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  Mat4 view_projection = camera.projection(viewport.width / viewport.height) * camera.view();
  Vec3 eye = camera.eye();

  if (list.show_ground) {
    ground_program_.use();
    ground_program_.setMat4("u_view_projection", view_projection.toFloats());
    ground_program_.setFloat("u_half_size", static_cast<float>(kGroundHalfSize));
    ground_program_.setVec3("u_eye", static_cast<float>(eye.x), static_cast<float>(eye.y), static_cast<float>(eye.z));
    ground_program_.setInt("u_show_grid", list.show_grid ? 1 : 0);
    std::vector<float> shadows;
    int count = std::min<int>(kMaxShadowCasters, static_cast<int>(list.shadows.size()));
    float bounds[4] = {0.0f, 0.0f, -1.0f, -1.0f};  // empty unless a caster widens it
    for (int i = 0; i < count; ++i) {
      const ShadowCaster& s = list.shadows[static_cast<std::size_t>(i)];
      float x = static_cast<float>(s.position.x), z = static_cast<float>(s.position.z);
      float height_above = static_cast<float>(std::max(0.0, s.position.y - s.radius));
      float radius = static_cast<float>(s.radius);
      shadows.insert(shadows.end(), {x, z, radius, height_above});
      float reach = shadowSpread(radius, height_above);
      bounds[0] = i == 0 ? x - reach : std::min(bounds[0], x - reach);
      bounds[1] = i == 0 ? z - reach : std::min(bounds[1], z - reach);
      bounds[2] = i == 0 ? x + reach : std::max(bounds[2], x + reach);
      bounds[3] = i == 0 ? z + reach : std::max(bounds[3], z + reach);
    }
    ground_program_.setInt("u_shadow_count", count);
    ground_program_.setVec4("u_shadow_bounds", bounds[0], bounds[1], bounds[2], bounds[3]);
    if (count > 0) glUniform4fv(ground_program_.uniform("u_shadows"), count, shadows.data());
    // Pull the ground back a little so shapes resting on it win the depth test.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    ground_quad_.draw();
    glDisable(GL_POLYGON_OFFSET_FILL);
  }

  mesh_program_.use();
  mesh_program_.setVec3("u_eye", static_cast<float>(eye.x), static_cast<float>(eye.y), static_cast<float>(eye.z));
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  for (const MeshInstance& instance : list.instances)
    if (instance.colour.a >= 1.0f) drawInstance(instance, view_projection, false, 0.0);

  // Outlines: the back faces of a slightly larger hull show only around the silhouette.
  double outline_width = camera.distance * 0.006;
  glCullFace(GL_FRONT);
  const RgbaColour& o = list.outline_colour;
  mesh_program_.setVec4("u_colour", o.r, o.g, o.b, o.a);
  for (const MeshInstance& instance : list.instances)
    if (instance.outlined) drawInstance(instance, view_projection, true, outline_width);
  glCullFace(GL_BACK);

  // Translucent shapes last, without writing depth, so everything behind shows through.
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  for (const MeshInstance& instance : list.instances)
    if (instance.colour.a < 1.0f) drawInstance(instance, view_projection, false, 0.0);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace gac::editor
