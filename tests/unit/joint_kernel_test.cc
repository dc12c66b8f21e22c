// The joint pass with the elastic bond: forces against closed forms, objectivity.
// ctest-labels: elastic joints unit
#include <rc_fdem/joints/joint_kernel.h>

#include <gtest/gtest.h>

#include <cmath>

#include "scene_fixture.h"

using namespace rc_fdem;

namespace
{
  // One unit square split into two triangles: one joint along the diagonal.
  app::Model
  two_triangles()
  {
    return test_support::model_from_text(
      "set Name = joint\nset Materials = m\nset Bodies = b\n"
      "subsection Model\n set Thickness = 0.5\nend\n"
      "subsection Material m\n set Young's modulus = 1e9\n set Joint normal penalty = 4e10\n"
      " set Joint tangential penalty = 1e10\nend\n"
      "subsection Body b\n set Material = m\n set Upper right corner = 1, 1\n set Element size = 1\nend\n",
      "joint");
  }

  struct Forces
  {
    double a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y;
  };

  Forces
  joint_forces(app::Model &m)
  {
    joints::compute_joint_forces(0, m.joints.n_joints, m.joints, m.bond_law, m.state, m.slots);
    const auto &J = m.joints;
    const auto &s = m.slots;
    return {s.fx[J.slot_a0[0]], s.fy[J.slot_a0[0]], s.fx[J.slot_a1[0]], s.fy[J.slot_a1[0]],
            s.fx[J.slot_b0[0]], s.fy[J.slot_b0[0]], s.fx[J.slot_b1[0]], s.fy[J.slot_b1[0]]};
  }

  // Unit normal out of side A and tangent a0 -> a1 in the reference configuration.
  void
  frame(const app::Model &m, double &tx, double &ty, double &nx, double &ny)
  {
    const auto &J = m.joints;
    tx = m.mesh.reference_x[J.node_a1[0]] - m.mesh.reference_x[J.node_a0[0]];
    ty = m.mesh.reference_y[J.node_a1[0]] - m.mesh.reference_y[J.node_a0[0]];
    const double l = std::hypot(tx, ty);
    tx /= l, ty /= l, nx = ty, ny = -tx;
  }
} // namespace

TEST(JointKernel, UniformOpeningGivesStiffnessTimesOpeningTimesArea)
{
  auto m = two_triangles();
  ASSERT_EQ(m.joints.n_joints, 1u);
  double tx, ty, nx, ny;
  frame(m, tx, ty, nx, ny);
  const double delta = 1e-5;
  const unsigned int tb = m.mesh.joints[0].triangle_b;
  for (unsigned int a = 0; a < 3; ++a)
    {
      m.state.x[m.mesh.node(tb, a)] += delta * nx;
      m.state.y[m.mesh.node(tb, a)] += delta * ny;
    }
  const Forces f     = joint_forces(m);
  const double k     = m.bond_law.normal_stiffness[0];
  const double total = k * delta * m.joints.area[0];
  // The mid-line moved by delta/2 along n, which does not change its direction.
  EXPECT_NEAR(f.a0x + f.a1x, total * nx, 1e-9 * total);
  EXPECT_NEAR(f.a0y + f.a1y, total * ny, 1e-9 * total);
  EXPECT_NEAR(f.a0x, f.a1x, 1e-9 * total); // uniform: shared equally
  EXPECT_NEAR(f.b0x + f.b1x, -total * nx, 1e-9 * total);
  // Stiffness p_n / h with h = (A_a + A_b) / L = 1 / sqrt(2).
  EXPECT_NEAR(k, 4e10 * std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(m.joints.area[0], std::sqrt(2.0) * 0.5, 1e-14);
}

TEST(JointKernel, LinearlyVaryingSlidingIsIntegratedExactly)
{
  auto m = two_triangles();
  double tx, ty, nx, ny;
  frame(m, tx, ty, nx, ny);
  // Slide only the B node over a0 by delta along t: sliding varies linearly from
  // delta to 0 along the edge; consistent forces are k A delta (1/3, 1/6).
  const double delta = 2e-6;
  m.state.x[m.joints.node_b0[0]] += delta * tx;
  m.state.y[m.joints.node_b0[0]] += delta * ty;
  const Forces f = joint_forces(m);
  const double kA = m.bond_law.tangential_stiffness[0] * m.joints.area[0];
  // The mid-line rotates by O(delta / L): a relative error of order 1e-6 is expected.
  EXPECT_NEAR(f.a0x * tx + f.a0y * ty, kA * delta / 3.0, 1e-5 * kA * delta);
  EXPECT_NEAR(f.a1x * tx + f.a1y * ty, kA * delta / 6.0, 1e-5 * kA * delta);
  EXPECT_NEAR(f.b0x * tx + f.b0y * ty, -kA * delta / 3.0, 1e-5 * kA * delta);
}

TEST(JointKernel, RigidRotationOfBothSidesGivesNoForce)
{
  auto m = two_triangles();
  for (const double angle : {0.5, M_PI / 2, 3.0})
    {
      for (unsigned int i = 0; i < m.state.n_nodes(); ++i)
        {
          const double X = m.mesh.reference_x[i], Y = m.mesh.reference_y[i];
          m.state.x[i] = std::cos(angle) * X - std::sin(angle) * Y + 3.0;
          m.state.y[i] = std::sin(angle) * X + std::cos(angle) * Y - 1.0;
        }
      const Forces f = joint_forces(m);
      for (const double v : {f.a0x, f.a0y, f.a1x, f.a1y, f.b0x, f.b0y, f.b1x, f.b1y})
        EXPECT_LT(std::abs(v), 1e-3); // N; stiffness x area ~ 3e10 N/m
    }
}

TEST(JointKernel, StoredEnergyIsHalfForceTimesOpening)
{
  auto m = two_triangles();
  double tx, ty, nx, ny;
  frame(m, tx, ty, nx, ny);
  const unsigned int tb = m.mesh.joints[0].triangle_b;
  const double       delta = 3e-6;
  for (unsigned int a = 0; a < 3; ++a)
    m.state.x[m.mesh.node(tb, a)] += delta * nx, m.state.y[m.mesh.node(tb, a)] += delta * ny;
  const double energy = joints::joint_stored_energy(0, 1, m.joints, m.bond_law, m.state);
  EXPECT_NEAR(energy, 0.5 * m.bond_law.normal_stiffness[0] * delta * delta * m.joints.area[0],
              1e-9 * energy); // positions ~1 m, opening 3e-6 m: round-off ~1e-11
}
