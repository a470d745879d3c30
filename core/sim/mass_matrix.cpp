#include "core/sim/mass_matrix.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gac::sim {

namespace {

using Vector = Eigen::Vector3d;
using Matrix = Eigen::Matrix3d;

Vector toVector(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

/// The rotation Bullet's pass uses for a quaternion (its own float matrix of it).
Matrix toMatrix(const btQuaternion& rotation) {
  const btMatrix3x3 m(rotation);
  Matrix out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m[r][c];
  return out;
}

/// A spatial force (or momentum) in a body's frame: moment about its origin, and force.
struct Force {
  Vector moment;
  Vector force;
};

/// A degree of freedom's motion (unit rate) dotted with a force in its link's frame.
double work(const btMultibodyLink& link, int dof, const Force& f) {
  return toVector(link.getAxisTop(dof)).dot(f.moment) + toVector(link.getAxisBottom(dof)).dot(f.force);
}

}  // namespace

// Bullet's link frames have their origin at the link's centre of mass, and its spatial motions
// are (angular, linear velocity of the origin).
struct MassMatrix::Body {
  Matrix rotation;    // from the parent's frame to this body's
  Vector offset;      // this body's origin from its parent's, in the parent's frame
  double mass = 0;    // the composite (this body and all it carries): mass,
  Vector moment;      // first moment about this body's origin (mass x centre of mass),
  Matrix rotational;  // and rotational inertia about this body's origin; all in this body's frame
  int last_dof = -1;  // the last degree of freedom on the way from the base to this body

  /// The composite's momentum when this body's frame moves at (angular, linear).
  Force momentum(const Vector& angular, const Vector& linear) const {
    return {rotational * angular + moment.cross(linear), mass * linear - moment.cross(angular)};
  }

  /// A force in this body's frame, in its parent's.
  Force toParent(const Force& f) const {
    const Vector force = rotation.transpose() * f.force;
    return {rotation.transpose() * f.moment + offset.cross(force), force};
  }
};

MassMatrix::MassMatrix() = default;
MassMatrix::~MassMatrix() = default;
MassMatrix::MassMatrix(MassMatrix&&) noexcept = default;
MassMatrix& MassMatrix::operator=(MassMatrix&&) noexcept = default;

void MassMatrix::factor(const btMultiBody& body) {
  size_ = 6 + body.getNumDofs();
  first_ = body.isBaseStaticOrKinematic() ? 6 : 0;
  parent_.assign(size_, -1);
  for (int k = first_ + 1; k < 6; ++k) parent_[k] = k - 1;  // the base's six hang from each other
  lower_.assign(static_cast<std::size_t>(size_) * size_, 0.0);
  buildComposites(body);
  fillJointRows(body);
  if (first_ == 0) fillBaseBlock(body);
  factorise();
}

void MassMatrix::buildComposites(const btMultiBody& body) {
  const int links = body.getNumLinks();
  bodies_.resize(links + 1);
  auto own = [](Body& b, btScalar mass, const btVector3& inertia) {
    b.mass = mass;
    b.moment.setZero();
    b.rotational = toVector(inertia).asDiagonal();
  };
  own(bodies_[0], body.getBaseMass(), body.getBaseInertia());
  bodies_[0].last_dof = first_ == 0 ? 5 : -1;
  for (int i = 0; i < links; ++i) {
    const btMultibodyLink& link = body.getLink(i);
    Body& b = bodies_[i + 1];
    own(b, link.m_mass, link.m_inertiaLocal);
    b.rotation = toMatrix(link.m_cachedRotParentToThis);
    b.offset = b.rotation.transpose() * toVector(link.m_cachedRVector);  // Bullet keeps it in the link's frame
    const int first_dof = 6 + link.m_dofOffset;
    for (int d = 0; d < link.m_dofCount; ++d)
      parent_[first_dof + d] = d == 0 ? bodies_[link.m_parent + 1].last_dof : first_dof + d - 1;
    b.last_dof = link.m_dofCount > 0 ? first_dof + link.m_dofCount - 1 : bodies_[link.m_parent + 1].last_dof;
  }
  // Leaves first (a link comes after its parent): each composite is whole when it is carried
  // over to its parent, rotated and shifted (parallel axes from the child's origin).
  for (int i = links - 1; i >= 0; --i) {
    const Body& child = bodies_[i + 1];
    Body& parent = bodies_[body.getLink(i).m_parent + 1];
    const Matrix back = child.rotation.transpose();
    const Vector moment = back * child.moment;
    const Vector& p = child.offset;
    parent.mass += child.mass;
    parent.moment += moment + child.mass * p;
    parent.rotational += back * child.rotational * child.rotation +
                         (child.mass * p.squaredNorm() + 2 * p.dot(moment)) * Matrix::Identity() -
                         child.mass * p * p.transpose() - p * moment.transpose() - moment * p.transpose();
  }
}

void MassMatrix::fillJointRows(const btMultiBody& body) {
  const Matrix to_world = toMatrix(body.getWorldToBaseRot()).transpose();
  for (int i = 0; i < body.getNumLinks(); ++i) {
    const btMultibodyLink& link = body.getLink(i);
    for (int d = 0; d < link.m_dofCount; ++d) {
      const int row = 6 + link.m_dofOffset + d;
      // The momentum of what the degree of freedom moves, carried down the tree: its work on
      // each degree of freedom on the way is that row's entry (this link's own up to d).
      Force f = bodies_[i + 1].momentum(toVector(link.getAxisTop(d)), toVector(link.getAxisBottom(d)));
      for (int j = i; j >= 0; j = body.getLink(j).m_parent) {
        const btMultibodyLink& on = body.getLink(j);
        for (int e = 0; e < (j == i ? d + 1 : on.m_dofCount); ++e) at(row, 6 + on.m_dofOffset + e) = work(on, e, f);
        f = bodies_[j + 1].toParent(f);
      }
      if (first_ > 0) continue;
      const Vector moment = to_world * f.moment;
      const Vector force = to_world * f.force;
      for (int a = 0; a < 3; ++a) {
        at(row, a) = moment[a];
        at(row, 3 + a) = force[a];
      }
    }
  }
}

void MassMatrix::fillBaseBlock(const btMultiBody& body) {
  const Matrix to_world = toMatrix(body.getWorldToBaseRot()).transpose();
  const Body& base = bodies_[0];
  const Matrix rotational = to_world * base.rotational * to_world.transpose();
  const Vector h = to_world * base.moment;
  // momentum = [[J, h x], [-h x, m]] (angular, linear): the lower triangle.
  const Matrix minus_h_cross{{0, h.z(), -h.y()}, {-h.z(), 0, h.x()}, {h.y(), -h.x(), 0}};
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b <= a; ++b) at(a, b) = rotational(a, b);
    for (int b = 0; b < 3; ++b) at(3 + a, b) = minus_h_cross(a, b);
    at(3 + a, 3 + a) = base.mass;
  }
}

// Featherstone's LTDL factorisation on the tree (Rigid Body Dynamics Algorithms, 6.5): from
// the last degree of freedom up, each row eliminated into the rows it hangs from.
void MassMatrix::factorise() {
  for (int k = size_ - 1; k >= first_; --k) {
    for (int i = parent_[k]; i >= 0; i = parent_[i]) {
      const double a = at(k, i) / at(k, k);
      for (int j = i; j >= 0; j = parent_[j]) at(i, j) -= a * at(k, j);
      at(k, i) = a;
    }
  }
}

void MassMatrix::inverseColumn(int k, btScalar* out) {
  work_.assign(size_, 0.0);
  if (k >= first_) {
    // L^T D L x = e_k. Solving L^T touches only k and the degrees of freedom it hangs from.
    work_[k] = 1;
    for (int i = k; i >= 0; i = parent_[i])
      for (int j = parent_[i]; j >= 0; j = parent_[j]) work_[j] -= at(i, j) * work_[i];
    for (int i = k; i >= 0; i = parent_[i]) work_[i] /= at(i, i);
    for (int i = first_; i < size_; ++i)
      for (int j = parent_[i]; j >= 0; j = parent_[j]) work_[i] -= at(i, j) * work_[j];
  }
  for (int i = 0; i < size_; ++i) out[i] = btScalar(work_[i]);
}

}  // namespace gac::sim
