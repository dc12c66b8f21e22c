// Aggregate interlock across broken concrete joints (doc/theory/concrete_joint.md,
// "Aggregate interlock"): the crack-shear limit against the MCFT formula written here
// in its own units (MPa, mm), the stick-slide return mapping, the pass on a broken
// joint moved by hand (forces, work, letting go), a scene that asks for it or not, and a
// cracked bar whose far part slides across the open crack in the whole time loop.
// ctest-labels: fracture joints verification
#include <rc_fdem/joints/aggregate_interlock_pass.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <sstream>

#include "scene_fixture.h"

using namespace rc_fdem;
using namespace rc_fdem::joints;

namespace
{
  // Vecchio & Collins (1986), zero stress across the crack: MPa from f_c [MPa], w and a [mm]
  double
  mcft_mpa(const double fc_mpa, const double w_mm, const double a_mm)
  {
    return 0.18 * std::sqrt(fc_mpa) / (0.31 + 24.0 * w_mm / (a_mm + 16.0));
  }
} // namespace

TEST(AggregateInterlock, StrengthIsTheMcftCrackShearTaperedToZeroAtTheAggregateSize)
{
  const auto p = make_aggregate_interlock_parameters(47e6, 0.010);
  EXPECT_NEAR(interlock_strength(p, 0.0), 1e6 * mcft_mpa(47, 0, 10), 1e-9 * 1e6);
  EXPECT_NEAR(interlock_strength(p, 0.0), 3.980703e6, 10.0); // 0.18 sqrt(47) / 0.31 MPa
  for (const double w_mm : {0.05, 0.12, 0.5, 1.0, 3.0, 9.0})
    EXPECT_NEAR(interlock_strength(p, 1e-3 * w_mm), 1e6 * mcft_mpa(47, w_mm, 10) * (1.0 - w_mm / 10.0),
                1e-9 * 1e6)
      << "w = " << w_mm << " mm";
  EXPECT_EQ(interlock_strength(p, -1e-4), interlock_strength(p, 0.0)); // closed: as w = 0
  EXPECT_EQ(interlock_strength(p, 0.010), 0.0);
  EXPECT_EQ(interlock_strength(p, 0.5), 0.0);
  double last = interlock_strength(p, 0.0);
  for (double w = 1e-6; w < 0.0101; w += 1e-6) // decreasing, no jump at the taper's end
    {
      const double tau = interlock_strength(p, w);
      EXPECT_LE(tau, last);
      EXPECT_LT(last - tau, 0.005 * p.strength_at_closure);
      last = tau;
    }
  EXPECT_THROW(make_aggregate_interlock_parameters(0.0, 0.01), std::invalid_argument);
  EXPECT_THROW(make_aggregate_interlock_parameters(47e6, 0.0), std::invalid_argument);
}

TEST(AggregateInterlock, SticksOnTheSpringSlidesAtTheLimitAndUnloadsElastically)
{
  const auto     p = make_aggregate_interlock_parameters(30e6, 0.02);
  const double   w = 3e-4, k = 1e12, cap = interlock_strength(p, w); // cap / k = 1.5 um
  InterlockPoint q;
  q.plastic_sliding = 1e-6; // unstressed at s = 1 um
  EXPECT_NEAR(interlock_shear(p, k, w, 1.5e-6, q), k * 0.5e-6, 1e-9 * cap); // stick
  EXPECT_EQ(q.plastic_sliding, 1e-6);
  EXPECT_EQ(interlock_shear(p, k, w, 10e-6, q), cap); // slide
  EXPECT_NEAR(q.plastic_sliding, 10e-6 - cap / k, 1e-18);
  EXPECT_NEAR(interlock_shear(p, k, w, 9e-6, q), cap - k * 1e-6, 1e-9 * cap); // unload on k
  EXPECT_EQ(interlock_shear(p, k, w, 0.0, q), -cap);                          // reversed slide
  EXPECT_NEAR(q.plastic_sliding, cap / k, 1e-18);
  // a wider crack lowers the limit: the stress follows it down at the same sliding
  EXPECT_EQ(interlock_shear(p, k, 2 * w, -10e-6, q), -interlock_strength(p, 2 * w));
}

namespace
{
  // One broken joint: side A's edge from (0, 0) to (L, 0) (triangle A above), side B's
  // nodes 2, 3 start on 0, 1 and move by (s, -w): opening w, sliding s.
  struct BrokenJointRig
  {
    static constexpr double L = 0.1, thickness = 0.25, h = 0.05, p_t = 1e11;
    std::vector<ConcreteJointGroup> groups{1};
    NodalState                      state;
    NodalLoads                      loads;
    std::unique_ptr<AggregateInterlockPass> pass;
    AggregateInterlockParameters    law = make_aggregate_interlock_parameters(40e6, 0.01);

    explicit BrokenJointRig(const bool enabled = true)
    {
      state.resize(4), loads.resize(4);
      state.x = {0.0, L, 0.0, L}, state.y = {0.0, 0.0, 0.0, 0.0};
      groups[0].law.tangential_penalty = p_t;
      groups[0].aggregate_interlock    = enabled;
      groups[0].interlock              = law;
      pass = std::make_unique<AggregateInterlockPass>(4);
      pass->attach_fracture_groups(groups);
    }
    void
    break_joint()
    {
      groups[0].broken.push_back({0, 0, 1, 2, 3, 0.0, 0, 0.5 * L, 0.0, JointDamageMode::tension,
                                  L * thickness, h});
    }
    // moves side B to (s, -w) from side A and evaluates; returns the force on side A along x
    double
    move_to(const double s, const double w)
    {
      state.x[2] = s, state.x[3] = L + s, state.y[2] = state.y[3] = -w;
      loads.resize(4);
      pass->follow_fracture(state);
      pass->add_forces(state, loads, 0.0, 1e-7, true);
      return loads.fx[0] + loads.fx[1];
    }
    double
    sum_abs_y() const
    {
      return std::abs(loads.fy[0]) + std::abs(loads.fy[1]) + std::abs(loads.fy[2]) + std::abs(loads.fy[3]);
    }
  };
} // namespace

TEST(AggregateInterlockPass, CarriesTheSpringForceThenTheLimitAcrossABrokenJoint)
{
  BrokenJointRig rig;
  const double   w = 2e-4, area = rig.L * rig.thickness, k = rig.p_t / rig.h;
  const double   cap = interlock_strength(rig.law, w);
  EXPECT_EQ(rig.move_to(3e-6, w), 0.0); // nothing broken yet
  EXPECT_EQ(rig.pass->n_active(), 0u);
  rig.break_joint();
  EXPECT_EQ(rig.move_to(3e-6, w), 0.0); // taken up unstressed at the sliding it broke with
  EXPECT_EQ(rig.pass->n_active(), 1u);

  // stick: 0.1 um more sliding of B along +x pulls A forward by k ds A
  const double stick = rig.move_to(3.1e-6, w);
  EXPECT_NEAR(stick, k * 1e-7 * area, 1e-9 * k * 1e-7 * area);
  EXPECT_NEAR(rig.loads.fx[2] + rig.loads.fx[3], -stick, 1e-12 * std::abs(stick)); // action, reaction
  EXPECT_LT(rig.sum_abs_y(), 1e-9 * std::abs(stick)); // along the crack only

  // slide in small steps to 20 um: the force is the limit, the work is dissipated
  for (double s = 3.1e-6; s <= 20e-6 + 1e-12; s += 1e-7)
    rig.move_to(s, w);
  EXPECT_NEAR(rig.loads.fx[0] + rig.loads.fx[1], cap * area, 1e-9 * cap * area);
  EXPECT_NEAR(rig.pass->largest_shear(), cap, 1e-6 * cap);
  EXPECT_NEAR(rig.pass->stored_energy(), area * cap * cap / (2 * k), 1e-9 * area * cap * cap / k);
  // exact: cap (total sliding - cap / k) area; the trapezoid errs by the step that crosses the limit
  const double exact = cap * area * (17e-6 - cap / k);
  EXPECT_NEAR(rig.pass->dissipated_energy(), exact, 2e-3 * exact);

  // the crack opens past the aggregate size at both points: let go, its spring energy lost
  const double before = rig.pass->stored_energy() + rig.pass->dissipated_energy();
  rig.move_to(20e-6, 0.0101);
  EXPECT_EQ(rig.pass->n_active(), 0u);
  EXPECT_EQ(rig.loads.fx[0] + rig.loads.fx[1], 0.0);
  EXPECT_EQ(rig.pass->stored_energy(), 0.0);
  EXPECT_NEAR(rig.pass->dissipated_energy(), before, 1e-12 * before);
  EXPECT_EQ(rig.move_to(0.0, 0.0), 0.0); // for good: closing again does not bring it back
}

TEST(AggregateInterlockPass, IgnoresTheBrokenJointsOfAMaterialWithoutInterlock)
{
  BrokenJointRig rig(false);
  rig.break_joint();
  EXPECT_EQ(rig.move_to(3e-6, 1e-4), 0.0);
  rig.move_to(10e-6, 1e-4);
  EXPECT_EQ(rig.pass->n_active(), 0u);
  EXPECT_EQ(rig.loads.fx[0] + rig.loads.fx[1], 0.0);
}

namespace
{
  std::string
  split_block_scene(const bool interlock)
  {
    return std::string(R"(set Name = interlock
set Materials = concrete
set Bodies = block
set Constraints = base
subsection Time
  set End time = 1e-5
end
subsection Material concrete
  set Density = 2400
  set Young's modulus = 30e9
  set Poisson's ratio = 0.2
  set Fracture = true
  set Compressive strength = 40e6
)") + (interlock ? "  set Aggregate interlock = true\n  set Aggregate size = 0.01\n" : "") +
           R"(end
subsection Body block
  set Material = concrete
  set Lower left corner = 0, 0
  set Upper right corner = 0.2, 0.1
  set Element size = 0.05
end
subsection Constraint base
  set Box lower corner = -0.001, -0.001
  set Box upper corner = 0.001, 0.101
end
)";
  }

  unsigned int
  n_interlock_passes(const app::Model &m)
  {
    unsigned int n = 0;
    for (const auto &p : m.force_passes)
      n += dynamic_cast<const AggregateInterlockPass *>(p.get()) != nullptr;
    return n;
  }
} // namespace

TEST(AggregateInterlockPass, BuiltOnlyForASceneThatAsksForIt)
{
  EXPECT_EQ(n_interlock_passes(test_support::model_from_text(split_block_scene(false), "no_il")), 0u);
  EXPECT_EQ(n_interlock_passes(test_support::model_from_text(split_block_scene(true), "il")), 1u);
}

namespace
{
  // A bar one element deep (a single row of squares, h = b): pulled in x until a vertical
  // joint breaks and its faces are `opening` apart, then the far part is moved across the
  // crack. Returns the mean transverse reaction on the moving part over the last fifth of the
  // slide, and the expected force from the crack's opening then.
  struct SlideResult
  {
    double reaction = 0.0, expected = 0.0, residual = 0.0, dissipated = 0.0, work = 0.0;
    unsigned int broken = 0;
  };

  SlideResult
  slide_across_a_crack(const bool interlock, const double opening)
  {
    const double b = 0.02, t = 0.05, v = 0.05;
    std::ostringstream s;
    s << "set Materials = c\nset Bodies = bar\nset Constraints = fixed, pull\n"
         "subsection Model\n set Thickness = " << t << "\nend\n"
         "subsection Material c\n set Viscous damping = 2e4\n set Fracture = true\n"
         " set Tensile strength = 3e6\n set Cohesion = 12e6\n set Fracture energy mode I = 30\n"
         " set Fracture energy mode II = 300\n set Compressive strength = 40e6\n"
      << (interlock ? " set Aggregate interlock = true\n set Aggregate size = 0.01\n" : "")
      << "end\n"
         "subsection Body bar\n set Material = c\n set Upper right corner = 0.1, " << b
      << "\n set Element size = " << b << "\nend\n"
         "subsection Constraint fixed\n set Box lower corner = -1e-9, -1\n"
         " set Box upper corner = 1e-9, 1\nend\n"
         "subsection Constraint pull\n set Box lower corner = 0.099999999, -1\n"
         " set Box upper corner = 0.100000001, 1\n set Velocity = " << v << ", 0\nend\n";
    auto m = test_support::model_from_text(s.str(), interlock ? "slide_il" : "slide");
    const double dt = 0.5 * m.critical.dt_critical;
    std::vector<ForcePass *> passes;
    ExplicitSolver           solver(test_support::full_solver_parts(m, passes), dt, 1);
    const auto &group = m.fracture_groups[0];
    auto crack_opening = [&](const unsigned int p) {
      const BrokenJoint &j = group.broken.at(0);
      const auto g = joint_geometry(m.state.x.data(), m.state.y.data(), j.node_a0, j.node_a1, j.node_b0, j.node_b1);
      const double w = gauss_weight_first_end[p];
      const double dx = w * g.d0x + (1 - w) * g.d1x, dy = w * g.d0y + (1 - w) * g.d1y;
      return std::abs(dx * g.ty - dy * g.tx);
    };
    // pull until a joint has broken and opened by `opening`
    SlideResult r;
    for (unsigned long step = 0; step < 100000; ++step)
      {
        solver.step();
        if (!group.broken.empty() && 0.5 * (crack_opening(0) + crack_opening(1)) >= opening)
          break;
      }
    EXPECT_FALSE(group.broken.empty()) << "the bar never cracked";
    if (group.broken.empty())
      return r;
    // then hold the near part and move the far part across the crack, both rigidly (a
    // free bar would bend instead of sliding): every node joins one of the two constraints
    const double x_crack = 0.5 * (m.state.x[group.broken[0].node_a0] + m.state.x[group.broken[0].node_b0]);
    const unsigned int n = m.mesh.n_triangles;
    auto &near = m.constraints[0], &far = m.constraints[1];
    near.nodes.clear(), far.nodes.clear();
    far.velocity_x = 0.0, far.velocity_y = v;
    for (unsigned int e = 0; e < n; ++e)
      {
        const bool beyond = m.state.x[e] + m.state.x[n + e] + m.state.x[2 * n + e] > 3.0 * x_crack;
        for (unsigned int k = 0; k < 3; ++k)
          {
            const unsigned int i = k * n + e;
            (beyond ? far : near).nodes.push_back(i);
            m.state.vx[i] = 0.0, m.state.vy[i] = beyond ? v : 0.0;
            m.state.inverse_mass_x[i] = m.state.inverse_mass_y[i] = 0.0;
          }
      }
    const unsigned long slide_steps = static_cast<unsigned long>(40e-6 / v / dt); // 40 um
    double sum = 0.0;
    unsigned long samples = 0;
    energy::EnergyLedger ledger;
    for (unsigned long step = 0; step < slide_steps; ++step)
      {
        ledger = solver.step_with_energy();
        r.residual = std::max(r.residual, ledger.relative_residual());
        if (step > 4 * slide_steps / 5)
          {
            double rx, ry;
            far.reaction(m.state, rx, ry);
            sum += ry, ++samples;
          }
      }
    r.reaction = sum / samples;
    r.broken   = group.broken.size();
    const AggregateInterlockParameters law = make_aggregate_interlock_parameters(40e6, 0.01);
    const double half_area = 0.5 * b * t;
    r.expected = half_area * (interlock_strength(law, crack_opening(0)) + interlock_strength(law, crack_opening(1)));
    r.dissipated = ledger.other_dissipated;
    r.work = r.expected * 40e-6; // the limit force over the slide, nearly all of it sliding
    return r;
  }
} // namespace

// In the whole model: once the crack slides, the moving part carries the interlock limit
// tau_max(w) b t of the open crack (and nothing without interlock), the slip work is
// dissipated, and the ledger balances.
TEST(AggregateInterlockPass, AnOpenCrackInABarCarriesTheLimitShearWhenItSlides)
{
  const SlideResult with = slide_across_a_crack(true, 3e-4);
  const SlideResult without = slide_across_a_crack(false, 3e-4);
  EXPECT_EQ(with.broken, 1u);
  // the constraint holds the far part back: +y against its motion; rigid parts, so to round-off
  EXPECT_NEAR(with.reaction, with.expected, 1e-6 * with.expected);
  EXPECT_NEAR(with.expected, 1882.0, 20.0); // 1.88 MPa x 0.02 m x 0.05 m at w = 0.3 mm
  EXPECT_LT(std::abs(without.reaction), 0.01 * with.expected);
  EXPECT_NEAR(with.dissipated - without.dissipated, with.work, 0.01 * with.work);
  EXPECT_LT(with.residual, 1e-3);
  std::printf("sliding crack: reaction %.1f N, tau_max(w) b t %.1f N (%+.2f %%), without interlock "
              "%.2f N; slip work %.4f J (limit x slide %.4f J); residual %.2e\n",
              with.reaction, with.expected, 100.0 * (with.reaction / with.expected - 1.0),
              without.reaction, with.dissipated - without.dissipated, with.work, with.residual);
}
