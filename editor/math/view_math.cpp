#include "editor/math/view_math.hpp"

#include <algorithm>
#include <utility>

namespace gac::editor {

Quat quatFromAngleAxis(const AngleAxis& rotation) {
  const Vec3 axis = normalised(rotation.axis);
  if (length(axis) == 0.0) return {};
  return quatFromAxisAngle(axis, radians(rotation.angle_deg));
}

AngleAxis angleAxisFromQuat(Quat q) {
  double norm = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  if (norm == 0.0) return {};
  q = {q.x / norm, q.y / norm, q.z / norm, q.w / norm};
  if (q.w < 0.0) q = {-q.x, -q.y, -q.z, -q.w};  // the short way round
  double s = std::sqrt(std::max(0.0, 1.0 - q.w * q.w));
  if (s < 1e-9) return {0.0, {0.0, 1.0, 0.0}};
  return {degrees(2.0 * std::acos(std::min(1.0, q.w))), {q.x / s, q.y / s, q.z / s}};
}

std::array<float, 16> Mat4::toFloats() const {
  std::array<float, 16> out{};
  for (int i = 0; i < 16; ++i) out[i] = static_cast<float>(m[i]);
  return out;
}

Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int row = 0; row < 4; ++row)
    for (int column = 0; column < 4; ++column) {
      double sum = 0.0;
      for (int k = 0; k < 4; ++k) sum += a.at(row, k) * b.at(k, column);
      r.at(row, column) = sum;
    }
  return r;
}

std::array<double, 4> transformHomogeneous(const Mat4& matrix, Vec3 p) {
  std::array<double, 4> out{};
  for (int row = 0; row < 4; ++row)
    out[row] = matrix.at(row, 0) * p.x + matrix.at(row, 1) * p.y + matrix.at(row, 2) * p.z + matrix.at(row, 3);
  return out;
}

Vec3 transformPoint(const Mat4& matrix, Vec3 p) {
  auto h = transformHomogeneous(matrix, p);
  double w = h[3] != 0.0 ? h[3] : 1.0;
  return {h[0] / w, h[1] / w, h[2] / w};
}

Mat4 translation(Vec3 offset) {
  Mat4 r;
  r.at(0, 3) = offset.x;
  r.at(1, 3) = offset.y;
  r.at(2, 3) = offset.z;
  return r;
}

Mat4 scaling(Vec3 factors) {
  Mat4 r;
  r.at(0, 0) = factors.x;
  r.at(1, 1) = factors.y;
  r.at(2, 2) = factors.z;
  return r;
}

Mat4 rotation(const Quat& q) {
  Mat4 r;
  Vec3 columns[3] = {rotate(q, {1, 0, 0}), rotate(q, {0, 1, 0}), rotate(q, {0, 0, 1})};
  for (int c = 0; c < 3; ++c) {
    r.at(0, c) = columns[c].x;
    r.at(1, c) = columns[c].y;
    r.at(2, c) = columns[c].z;
  }
  return r;
}

Mat4 lookAt(Vec3 eye, Vec3 target, Vec3 up) {
  Vec3 f = normalised(target - eye);
  Vec3 s = normalised(cross(f, up));
  Vec3 u = cross(s, f);
  Mat4 r;
  r.at(0, 0) = s.x, r.at(0, 1) = s.y, r.at(0, 2) = s.z, r.at(0, 3) = -dot(s, eye);
  r.at(1, 0) = u.x, r.at(1, 1) = u.y, r.at(1, 2) = u.z, r.at(1, 3) = -dot(u, eye);
  r.at(2, 0) = -f.x, r.at(2, 1) = -f.y, r.at(2, 2) = -f.z, r.at(2, 3) = dot(f, eye);
  return r;
}

Mat4 perspective(double fov_y, double aspect, double near_plane, double far_plane) {
  Mat4 r;
  double f = 1.0 / std::tan(fov_y / 2.0);
  r.m.fill(0.0);
  r.at(0, 0) = f / aspect;
  r.at(1, 1) = f;
  r.at(2, 2) = (far_plane + near_plane) / (near_plane - far_plane);
  r.at(2, 3) = 2.0 * far_plane * near_plane / (near_plane - far_plane);
  r.at(3, 2) = -1.0;
  return r;
}

Mat4 inverse(const Mat4& matrix) {
  // Gauss-Jordan elimination with partial pivoting on [matrix | identity].
  double a[4][8];
  for (int row = 0; row < 4; ++row)
    for (int column = 0; column < 4; ++column) {
      a[row][column] = matrix.at(row, column);
      a[row][column + 4] = row == column ? 1.0 : 0.0;
    }
  for (int column = 0; column < 4; ++column) {
    int pivot = column;
    for (int row = column + 1; row < 4; ++row)
      if (std::abs(a[row][column]) > std::abs(a[pivot][column])) pivot = row;
    if (std::abs(a[pivot][column]) < 1e-300) return {};
    for (int k = 0; k < 8; ++k) std::swap(a[column][k], a[pivot][k]);
    double scale = a[column][column];
    for (int k = 0; k < 8; ++k) a[column][k] /= scale;
    for (int row = 0; row < 4; ++row) {
      if (row == column) continue;
      double factor = a[row][column];
      for (int k = 0; k < 8; ++k) a[row][k] -= factor * a[column][k];
    }
  }
  Mat4 r;
  for (int row = 0; row < 4; ++row)
    for (int column = 0; column < 4; ++column) r.at(row, column) = a[row][column + 4];
  return r;
}

}  // namespace gac::editor
