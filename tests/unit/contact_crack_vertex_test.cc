// Which triangles join the contact search when a joint breaks (session 13's blow-up of
// SS2a's third impact): a fragment's corner slipped 1.2 mm into a triangle that touched a
// crack only at one vertex. That triangle joined the search only when one of its own
// joints softened, and the pair, found that deep, got 963 J of penalty energy at once.
// Every triangle around the broken joint's two vertices must join as the joint breaks,
// so that such a corner meets a contact force from its first touch.
// ctest-labels: contact unit
#include <gtest/gtest.h>

#include <rc_fdem/contact/contact_pass.h>
#include <rc_fdem/joints/concrete_joint_group.h>

#include <cmath>
#include <vector>

using namespace rc_fdem;

namespace
{
  // A fan of four triangles around vertex V = (0, 0) with the outer vertices P0 (1, 0),
  // P1 (0, 1), P2 (-1, 0), P3 (0, -1) (lengths in 0.1 m), joined along V-P1, V-P2, V-P3,
  // V-P0, seen as an interior (no free edges: nothing of it is searched until a joint
  // breaks), and a loose fragment F of the same body below-left of T2 (V, P2, P3), which
  // touches the broken joint only at V.
  struct CrackVertexRig
  {
    static constexpr unsigned int n = 5, fragment = 4;
    static constexpr double       scale = 0.1, thickness = 0.25, penalty = 30e9;
    contact::ContactSetup           setup;
    std::vector<joints::ConcreteJointGroup> groups{1};
    NodalState                      state;
    NodalLoads                      loads;
    std::unique_ptr<contact::ContactPass> pass;

    CrackVertexRig()
    {
      // mesh vertices: 0 V, 1 P0, 2 P1, 3 P2, 4 P3; the fragment's 5, 6, 7
      const double vx[8] = {0, 1, 0, -1, 0, -0.2, -0.9, -0.9}, vy[8] = {0, 0, 1, 0, -1, -0.9, -0.2, -0.9};
      const unsigned int corners[n][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}, {5, 6, 7}};
      setup.n_triangles = n;
      setup.triangle_body.assign(n, 0);
      setup.node_vertex.resize(3 * n);
      state.resize(3 * n), loads.resize(3 * n);
      for (unsigned int e = 0; e < n; ++e)
        for (unsigned int k = 0; k < 3; ++k)
          {
            const unsigned int v = corners[e][k];
            setup.node_vertex[k * n + e] = v;
            state.x[k * n + e] = scale * vx[v], state.y[k * n + e] = scale * vy[v];
            state.mass[k * n + e] = 1.0;
          }
      setup.longest_edge.assign(n, std::sqrt(2.0) * scale);
      // joint j: edge 2 of triangle j (corner 2 to corner 0: P(j+1) to V) against edge 0 of
      // triangle j + 1 (V to P(j+1)); the fan closes with T3 | T0
      for (unsigned int j = 0; j < 4; ++j)
        setup.joints.push_back({j, 2, (j + 1) % 4, 0});
      for (unsigned int k = 0; k < 3; ++k)
        setup.free_edges.push_back({fragment, k});
      setup.body_names     = {"beam"};
      setup.body_fixed     = {false};
      setup.body_fractures = {true};
      setup.normal_penalty = {penalty};
      setup.thickness      = thickness;
      setup.buffer         = 0.01 * scale;
      pass = std::make_unique<contact::ContactPass>(setup);
      pass->attach_fracture_groups(groups);
    }

    // breaks the joint between T0 and T1 (along V-P1)
    void
    break_joint()
    {
      groups[0].broken.push_back({0, 2 * n + 0, 0 * n + 0, 0 * n + 1, 1 * n + 1, 0.0, 0, 0.0, 0.5 * scale,
                                  joints::JointDamageMode::tension, scale * thickness, scale});
    }

    // moves the fragment by (d, d) and evaluates the step; returns the contact energy
    double
    step(const double d)
    {
      const double fx[3] = {-0.2, -0.9, -0.9}, fy[3] = {-0.9, -0.2, -0.9};
      for (unsigned int k = 0; k < 3; ++k)
        state.x[k * n + fragment] = scale * fx[k] + d, state.y[k * n + fragment] = scale * fy[k] + d;
      loads.resize(3 * n);
      pass->follow_fracture(state);
      pass->add_forces(state, loads, 0.0, 1e-7, true);
      return pass->stored_energy();
    }
  };
} // namespace

TEST(ContactCrackVertex, TrianglesAroundTheBrokenJointsVerticesJoinTheSearch)
{
  CrackVertexRig rig;
  rig.step(0.0);
  EXPECT_EQ(rig.pass->n_candidates(), 1u); // the fragment only: the fan is an interior
  rig.break_joint();
  rig.step(0.0);
  // V's star is the whole fan, P1's is T0 and T1: all four fan triangles join
  EXPECT_EQ(rig.pass->n_candidates(), 5u);
}

TEST(ContactCrackVertex, TriangleTouchingTheCrackAtAVertexPushesBackFromTheFirstTouch)
{
  // T2 (V, P2, P3) touches the broken joint V-P1 only at V. The fragment's edge
  // x + y = -0.11 m + 2 d comes flat at T2's edge P2-P3 (x + y = -0.1 m) and reaches it at
  // d = 5 mm; step by step, 0.1 mm at a time, from 1 mm before it to 3 mm past it.
  // From the first touch on, the energy is that of a flat contact, k delta^2 / 2 with
  // k = 3 p_n t L (1 / H1 + 1 / H2) (doc/theory/contact_forces.md): L the fragment's edge,
  // H1, H2 the heights of T2 and of the fragment over it.
  CrackVertexRig rig;
  rig.break_joint();
  const double L = 0.07 * std::sqrt(2.0), H1 = 0.1 / std::sqrt(2.0), H2 = 0.07 / std::sqrt(2.0);
  const double k = 3.0 * CrackVertexRig::penalty * CrackVertexRig::thickness * L * (1.0 / H1 + 1.0 / H2);
  for (int i = 0; i <= 40; ++i)
    {
      const double d = 0.004 + 0.0001 * i, energy = rig.step(d);
      const double delta = std::sqrt(2.0) * (d - 0.005); // overlap across the edge, m
      if (delta < -1e-9)
        {
          EXPECT_EQ(energy, 0.0) << "contact before the fragment reached T2, d = " << d;
        }
      else if (delta > 1e-9)
        {
          EXPECT_NEAR(energy, 0.5 * k * delta * delta, 0.1 * 0.5 * k * delta * delta)
            << "d = " << d << (energy == 0.0 ? ": T2 was not searched" : "");
        }
    }
}
