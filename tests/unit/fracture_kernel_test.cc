// The concrete joint in the time loop, one joint at a time: the real joint pass
// (concrete_joint_pass through the group's chosen instance) on a two-triangle model
// under imposed separations, against eqs. 2-5 of the paper, the mixed-mode rule and
// the cyclic rule of doc/theory/concrete_joint.md, and the work/energy ledger of the
// pass (dissipation = G x area). See doc/verification_fracture.md.
// ctest-labels: fracture joints
#include <rc_fdem/joints/concrete_joint_pass.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <sstream>

#include "scene_fixture.h"

using namespace rc_fdem;

namespace
{
  constexpr double f_t = 3.0e6, cohesion = 4.0e6, G_I = 100.0, G_II = 400.0;

  std::string
  two_triangle_scene(const std::string &extra = "")
  {
    std::ostringstream s;
    s << "set Name = joint\nset Materials = c\nset Bodies = b\n"
         "subsection Model\n set Thickness = 0.1\nend\n"
         "subsection Material c\n set Fracture = true\n set Tensile strength = "
      << f_t << "\n set Cohesion = " << cohesion << "\n set Friction coefficient = 0\n"
      << " set Fracture energy mode I = " << G_I << "\n set Fracture energy mode II = " << G_II
      << "\n" << extra << "end\n"
      << "subsection Body b\n set Material = c\n set Upper right corner = 0.01, 0.01\n"
         " set Element size = 0.01\nend\n";
    return s.str();
  }

  /** Imposes separations on the one joint by moving triangle B rigidly. */
  struct OneJoint
  {
    app::Model                  model;
    joints::ConcreteJointGroup *group;
    double                      tx, ty, nx, ny, h, area;
    std::vector<unsigned int>   side_b; // the three nodes of triangle B
    std::vector<double>         x0, y0;
    double                      work = 0.0;

    explicit OneJoint(const std::string &extra = "")
      : model(test_support::model_from_text(two_triangle_scene(extra), "one_joint"))
    {
      group = &model.fracture_groups.at(0);
      const auto &J = group->joints;
      EXPECT_EQ(J.n_joints, 1u);
      const auto &s = model.state;
      const double mx = s.x[J.node_a1[0]] - s.x[J.node_a0[0]], my = s.y[J.node_a1[0]] - s.y[J.node_a0[0]];
      const double L = std::hypot(mx, my);
      tx = mx / L, ty = my / L, nx = ty, ny = -tx;
      h = J.element_size[0], area = J.area[0];
      const unsigned int tb = J.slot_b0[0] % model.mesh.n_triangles;
      for (unsigned int a = 0; a < 3; ++a)
        side_b.push_back(model.mesh.node(tb, a));
      x0 = s.x, y0 = s.y;
    }

    /** One pass at separation (opening, sliding); returns the two points' mean tractions. */
    joints::JointTraction
    impose(const double opening, const double sliding, const bool energy = false,
           double *recoverable = nullptr, const double dt = 1e-7)
    {
      for (const unsigned int i : side_b)
        {
          model.state.x[i] = x0[i] + opening * nx + sliding * tx;
          model.state.y[i] = y0[i] + opening * ny + sliding * ty;
        }
      const auto pass = energy ? group->pass_with_energy : group->pass;
      const auto r    = pass(0, group->joints.n_joints, *group, model.state, model.slots, dt);
      work += r.work;
      if (recoverable)
        *recoverable = r.recoverable;
      if (group->joints.n_joints == 0)
        return {0.0, 0.0};
      const auto &p = group->points;
      return {0.5 * (p[0].normal_traction + p[1].normal_traction),
              0.5 * (p[0].shear_traction + p[1].shear_traction)};
    }

    /** Turns triangle B rigidly by `angle` about (px, py) from its reference place; one pass. */
    void
    turn_b(const double px, const double py, const double angle)
    {
      const double c = std::cos(angle), s = std::sin(angle);
      for (const unsigned int i : side_b)
        {
          const double dx = x0[i] - px, dy = y0[i] - py;
          model.state.x[i] = px + c * dx - s * dy;
          model.state.y[i] = py + s * dx + c * dy;
        }
      group->pass(0, group->joints.n_joints, *group, model.state, model.slots, 1e-7);
    }

    /** Total force on side A from its two slots. */
    std::pair<double, double>
    force_on_a() const
    {
      const auto &J = group->joints;
      return {model.slots.fx[J.slot_a0[0]] + model.slots.fx[J.slot_a1[0]],
              model.slots.fy[J.slot_a0[0]] + model.slots.fy[J.slot_a1[0]]};
    }

    double
    dissipation()
    {
      double psi = 0.0;
      if (group->joints.n_joints > 0)
        {
          // re-evaluate at the last separation (elastic at fixed state: no growth)
          const double w = work;
          const auto  &p = group->points[0];
          impose(p.opening, p.sliding, true, &psi);
          work = w;
        }
      return work - psi;
    }
  };

  // Eqs. 2-5 written out again here, independently of the law's code.
  double
  paper_tension(const double delta, const double delta_t, const double delta_c)
  {
    if (delta <= delta_t)
      {
        const double x = delta / delta_t;
        return f_t * (2.0 * x - x * x);
      }
    if (delta >= delta_c)
      return 0.0;
    const double D = (delta - delta_t) / (delta_c - delta_t);
    const double z = (1.0 + std::pow(3.0 * D, 3)) * std::exp(-6.93 * D) - D * (1.0 + 27.0) * std::exp(-6.93);
    return f_t * z;
  }
} // namespace

TEST(FractureKernel, OpeningFollowsEquations2To5AndDissipatesGf)
{
  OneJoint     j;
  const auto  &law     = j.group->law;
  const double delta_t = joints::tensile_elastic_limit(law, j.h);
  const double delta_c = joints::tensile_critical_opening(law, j.h);
  // delta_c from G_f: the whole curve encloses G_f (doc/theory/concrete_joint.md 2.1)
  EXPECT_NEAR(delta_c - delta_t, (G_I - 2.0 / 3.0 * f_t * delta_t) / (law.hordijk_area * f_t), 1e-15);
  const unsigned int n = 20000;
  double             worst = 0.0;
  for (unsigned int k = 1; k <= n; ++k)
    {
      const double delta = 1.1 * delta_c * k / n;
      const auto   t     = j.impose(delta, 0.0);
      if (j.group->joints.n_joints == 0)
        break;
      worst = std::max(worst, std::abs(t.normal - paper_tension(delta, delta_t, delta_c)) / f_t);
      EXPECT_NEAR(t.shear, 0.0, 1e-3);
      // the slots carry sigma x area along n (side A is pulled towards B)
      const auto [fx, fy] = j.force_on_a();
      ASSERT_NEAR(fx, t.normal * j.area * j.nx, 1e-9 * f_t * j.area);
      ASSERT_NEAR(fy, t.normal * j.area * j.ny, 1e-9 * f_t * j.area);
    }
  std::printf("opening: largest |sigma - eqs. 2-5| = %.2e f_t over %u steps\n", worst, n);
  EXPECT_LT(worst, 1e-9);
  // Compression after damage: the penalty again
  const double dissipated = j.dissipation();
  std::printf("opening: dissipated %.6e J, G_f x area = %.6e J (error %+.4f %%)\n", dissipated,
              G_I * j.area, 100.0 * (dissipated / (G_I * j.area) - 1.0));
  EXPECT_NEAR(dissipated / (G_I * j.area), 1.0, 0.005);
  // broken: both points at D = 1
  EXPECT_TRUE(joints::is_broken(j.group->points[0].law) && joints::is_broken(j.group->points[1].law));
}

TEST(FractureKernel, SlidingFollowsTheSameLawAndDissipatesGII)
{
  OneJoint     j;
  const auto  &law     = j.group->law;
  const double slip_t  = joints::shear_elastic_limit(law, j.h);
  const double slip_c  = joints::shear_critical_slip(law, j.h);
  // the line reaches the cohesion at slip_t
  EXPECT_NEAR(law.tangential_penalty / j.h * slip_t / cohesion, 1.0, 1e-14);
  const unsigned int n = 20000;
  double             worst = 0.0;
  for (unsigned int k = 1; k <= n; ++k)
    {
      const double s = -1.1 * slip_c * k / n; // negative direction: tau must be odd
      const auto   t = j.impose(0.0, s);
      double       expected;
      const double a = std::abs(s);
      if (a <= slip_t) // linear pre-peak branch, slope p_t / h (doc/theory/concrete_joint.md 4)
        expected = law.tangential_penalty / j.h * a;
      else if (a >= slip_c)
        expected = 0.0;
      else
        {
          const double D = (a - slip_t) / (slip_c - slip_t);
          expected = cohesion * ((1.0 + std::pow(3.0 * D, 3)) * std::exp(-6.93 * D) - 28.0 * D * std::exp(-6.93));
        }
      worst = std::max(worst, std::abs(t.shear + expected) / cohesion);
      EXPECT_NEAR(t.normal, 0.0, 1e-3); // round-off of the positions x the penalty
    }
  std::printf("sliding: largest |tau - (line, eqs. 3-5)| = %.2e c\n", worst);
  EXPECT_LT(worst, 1e-9);
  const double dissipated = j.dissipation();
  std::printf("sliding: dissipated %.6e J, G_II x area = %.6e J (error %+.4f %%)\n", dissipated,
              G_II * j.area, 100.0 * (dissipated / (G_II * j.area) - 1.0));
  EXPECT_NEAR(dissipated / (G_II * j.area), 1.0, 0.005);
}

TEST(FractureKernel, ProportionalMixedPathBreaksOnTheDocumentedEllipse)
{
  OneJoint     j;
  const auto  &p  = j.group->law;
  const double dt_ = joints::tensile_elastic_limit(p, j.h), Ln = joints::tensile_softening_length(p, j.h);
  const double ds_ = joints::shear_elastic_limit(p, j.h), Ls = joints::shear_softening_length(p, j.h);
  // opening = a lambda, sliding = b lambda; breaking lambda: larger root (doc section 5)
  const double a = 1.0, b = 0.7;
  const double A = a * a / (Ln * Ln) + b * b / (Ls * Ls);
  const double B = -2.0 * (a * dt_ / (Ln * Ln) + b * ds_ / (Ls * Ls));
  const double C = dt_ * dt_ / (Ln * Ln) + ds_ * ds_ / (Ls * Ls) - 1.0;
  const double lambda_break = (-B + std::sqrt(B * B - 4.0 * A * C)) / (2.0 * A);
  const unsigned int n = 40000;
  double             lambda_seen = -1.0;
  for (unsigned int k = 1; k <= n && lambda_seen < 0.0; ++k)
    {
      const double lambda = 1.2 * lambda_break * k / n;
      j.impose(a * lambda, b * lambda);
      if (joints::is_broken(j.group->points[0].law) && joints::is_broken(j.group->points[1].law))
        lambda_seen = lambda;
    }
  std::printf("mixed: joint broke at lambda = %.6e, ellipse %.6e (%+.4f %%)\n", lambda_seen,
              lambda_break, 100.0 * (lambda_seen / lambda_break - 1.0));
  // Both Gauss points see the same separation (rigid translation), one step = 1.2/n.
  EXPECT_NEAR(lambda_seen / lambda_break, 1.0, 1.5 * 1.2 / n);
  EXPECT_EQ(joints::joint_damage_mode(j.group->points[0].law, j.group->points[1].law),
            joints::JointDamageMode::mixed);
  // Everything done on a broken joint is dissipated, and it is more than G_f alone.
  EXPECT_GT(j.dissipation(), G_I * j.area);
}

TEST(FractureKernel, CyclicOpeningReloadsAt073OfTheUnloadingSlope)
{
  OneJoint     j;
  const auto  &law     = j.group->law;
  const double delta_t = joints::tensile_elastic_limit(law, j.h);
  const double L       = joints::tensile_softening_length(law, j.h);
  const double delta_u = delta_t + 0.3 * L; // D = 0.3
  const unsigned int n = 2000;
  for (unsigned int k = 1; k <= n; ++k)
    j.impose(delta_u * k / n, 0.0);
  const double sigma_u = j.impose(delta_u, 0.0).normal;
  // small steps, so that the trapezoid of the ledger follows the kinks of the path
  auto walk = [&](const double from, const double to) {
    for (unsigned int k = 1; k <= n; ++k)
      j.impose(from + (to - from) * k / n, 0.0);
  };
  // unloading: two points on the line
  walk(delta_u, 0.9 * delta_u);
  const double s1 = j.impose(0.9 * delta_u, 0.0).normal;
  walk(0.9 * delta_u, 0.6 * delta_u);
  const double s2 = j.impose(0.6 * delta_u, 0.0).normal;
  const double k_t = (s1 - s2) / (0.3 * delta_u);
  // close the crack: the compressive penalty p_n / h is back
  walk(0.6 * delta_u, -1e-7);
  const double closed = j.impose(-1e-7, 0.0).normal;
  EXPECT_NEAR(closed / (-1e-7), law.normal_penalty / j.h, 1e-6 * law.normal_penalty / j.h);
  // reloading
  walk(-1e-7, 0.3 * delta_u);
  const double r1 = j.impose(0.3 * delta_u, 0.0).normal;
  walk(0.3 * delta_u, 0.8 * delta_u);
  const double r2 = j.impose(0.8 * delta_u, 0.0).normal;
  const double k_j = (r2 - r1) / (0.5 * delta_u);
  std::printf("cyclic: k_t = %.6e Pa/m, k_j = %.6e Pa/m, k_j / k_t = %.8f\n", k_t, k_j, k_j / k_t);
  EXPECT_NEAR(k_j / k_t, 0.73, 1e-9);
  EXPECT_NEAR(k_j, sigma_u / delta_u, 1e-9 * k_j);
  walk(0.8 * delta_u, delta_u);
  // The loop dissipated its triangle, (1 - 0.73) sigma_u delta_u / 2 per unit area, on top
  // of the monotonic dissipation up to delta_u; the ledger sees it.
  const double before_loop = [&] {
    OneJoint m;
    for (unsigned int k = 1; k <= n; ++k)
      m.impose(delta_u * k / n, 0.0);
    return m.dissipation();
  }();
  const double loop = (j.dissipation() - before_loop) / j.area;
  std::printf("cyclic: loop dissipation %.6e J/m^2, triangle %.6e J/m^2\n", loop,
              0.5 * 0.27 * sigma_u * delta_u);
  EXPECT_NEAR(loop, 0.5 * 0.27 * sigma_u * delta_u, 0.01 * 0.5 * 0.27 * sigma_u * delta_u);
}

TEST(FractureKernel, CyclicSwitchedOffUnloadsAlongTheSecant)
{
  OneJoint     j(" set Cyclic tension = false\n");
  const auto  &law     = j.group->law;
  const double delta_u = joints::tensile_elastic_limit(law, j.h) + 0.3 * joints::tensile_softening_length(law, j.h);
  for (unsigned int k = 1; k <= 2000; ++k)
    j.impose(delta_u * k / 2000, 0.0);
  const double sigma_u = j.impose(delta_u, 0.0).normal;
  EXPECT_NEAR(j.impose(0.5 * delta_u, 0.0).normal, 0.5 * sigma_u, 1e-9 * sigma_u);
}

TEST(FractureKernel, ShearSwitchedOffKeepsThePenaltyInSliding)
{
  OneJoint     j(" set Shear softening = false\n");
  const double kt = j.group->law.tangential_penalty / j.h;
  const double s  = 10.0 * joints::shear_critical_slip(j.group->law, j.h); // far past any shear limit
  const auto   t  = j.impose(0.0, s);
  EXPECT_NEAR(t.shear, kt * s, 1e-9 * kt * s);
  EXPECT_EQ(j.group->points[0].law.damage, 0.0);
}

TEST(FractureKernel, BrokenJointLeavesTheGroupAndItsSlotsAreZeroed)
{
  OneJoint     j;
  const double delta_c = joints::tensile_critical_opening(j.group->law, j.h);
  j.impose(0.5 * delta_c, 0.0); // forces in the slots
  const auto slots = j.group->joints;
  EXPECT_NE(j.model.slots.fx[slots.slot_a0[0]], 0.0);
  j.impose(1.01 * delta_c, 0.0);
  j.impose(0.5 * delta_c, 0.0); // a broken point gives zero, and the pass says so
  EXPECT_EQ(joints::remove_broken_joints(*j.group, j.model.slots, j.model.state, 1.5, 7), 1u);
  EXPECT_EQ(j.group->joints.n_joints, 0u);
  ASSERT_EQ(j.group->broken.size(), 1u);
  EXPECT_EQ(j.group->broken[0].time, 1.5);
  EXPECT_EQ(j.group->broken[0].step, 7u);
  EXPECT_EQ(j.group->broken[0].mode, joints::JointDamageMode::tension);
  for (const unsigned int s : {slots.slot_a0[0], slots.slot_a1[0], slots.slot_b0[0], slots.slot_b1[0]})
    {
      EXPECT_EQ(j.model.slots.fx[s], 0.0);
      EXPECT_EQ(j.model.slots.fy[s], 0.0);
    }
}

// A joint broken by sliding while compressed stays in the loop, carrying only the
// compression (no shear), until it opens; only then does it leave for contact. Handing
// contact two overlapping faces would create their penalty energy from nothing.
TEST(FractureKernel, JointBrokenUnderCompressionLeavesOnlyOnceOpen)
{
  OneJoint     j;
  const double closed = -1e-6; // m, the faces pressed together
  const double kn     = j.group->law.normal_penalty / j.h;
  const double slip   = 20.0 * joints::shear_critical_slip(j.group->law, j.h);
  const int    n      = 400;
  for (int k = 1; k <= n; ++k)
    j.impose(closed, slip * k / n);
  ASSERT_TRUE(joints::is_broken(j.group->points[0].law));
  ASSERT_TRUE(joints::is_broken(j.group->points[1].law));
  const auto t = j.impose(closed, slip);
  EXPECT_NEAR(t.normal, kn * closed, 1e-9 * std::abs(kn * closed)); // opening measured from positions
  EXPECT_EQ(t.shear, 0.0);
  EXPECT_EQ(joints::remove_broken_joints(*j.group, j.model.slots, j.model.state, 1.0, 1), 0u);
  EXPECT_EQ(j.group->joints.n_joints, 1u);
  j.impose(1e-9, slip); // opened: no traction left, the joint goes
  EXPECT_EQ(joints::remove_broken_joints(*j.group, j.model.slots, j.model.state, 2.0, 2), 1u);
  ASSERT_EQ(j.group->broken.size(), 1u);
  EXPECT_EQ(j.group->broken[0].mode, joints::JointDamageMode::shear);
}

TEST(FractureKernel, StrainRateRaisesTheStrengthWithinTheCap)
{
  OneJoint j(" set Strain rate effect = true\n set Maximum strength factor = 2\n"
             " set Maximum strength factor rate = 1e5\n");
  // Opening at a constant rate: rate = (d delta / dt) / h; the factor moves by at most
  // 1e5/s x 1e-7 s = 0.01 per pass towards the DIF of that rate.
  const double dt = 1e-7, rate = 5.0; // 1/s; the 20 steps stay below delta_t (no freezing)
  const double target = joints::tensile_dynamic_increase_factor(j.group->dif, rate);
  double       delta = 0.0, previous = 1.0;
  for (int k = 0; k < 20; ++k)
    {
      delta += rate * j.h * dt;
      j.impose(delta, 0.0);
      const double factor = j.group->points[0].law.strength_factor;
      EXPECT_LE(factor - previous, 0.01 + 1e-12);
      previous = factor;
    }
  EXPECT_NEAR(previous, std::min(1.2, target), 1e-12);
  EXPECT_GT(target, 1.2);
}

// The limiter caps the factor's change per unit time, not per step: opening at the same
// constant rate for the same 2 us, the factor rises to the same value with dt = 1e-7 s
// (20 passes) as with dt = 2.5e-8 s (80 passes). A cap per step (the earlier entry) gave
// 1.02 against 1.08, a strength that rose with the mesh's refinement.
TEST(FractureKernel, StrengthFactorRisesAtTheSameRateForAnyTimeStep)
{
  const auto factor_after = [](const double dt) {
    OneJoint     j(" set Strain rate effect = true\n set Maximum strength factor = 2\n"
                   " set Maximum strength factor rate = 1e4\n");
    const double rate = 5.0, duration = 2e-6; // 1/s, s; stays below delta_t (no freezing)
    const int    passes = int(std::lround(duration / dt));
    for (int k = 1; k <= passes; ++k)
      j.impose(rate * j.h * dt * k, 0.0, false, nullptr, dt);
    return j.group->points[0].law.strength_factor;
  };
  const double coarse = factor_after(1e-7), fine = factor_after(2.5e-8);
  EXPECT_NEAR(coarse, 1.0 + 1e4 * 2e-6, 1e-12);
  EXPECT_NEAR(fine, coarse, 1e-12);
}

// The pass takes a vectorised short cut for intact points below both elastic limits
// (concrete_joint_pass.h, loop 1); it must give the same bits as the law called at
// every point. Many joints, friction on, random node motions that grow from elastic
// to broken; after each pass, every point's traction and state against
// evaluate_concrete_joint() with the separations the pass computed and the state
// the point had before the pass. With the rate effect the short cut also finds the
// strength factor (the tabulated DIF, vectorised); the law then gets
// rate_limited_dynamic_factor() of the point's opening rate, as the full path does.
namespace
{
  void
  expect_fast_pass_is_the_per_point_law(const bool rate_effect, const bool shear_softening = true)
  {
    std::ostringstream s;
    s << "set Name = many\nset Materials = c\nset Bodies = b\n"
         "subsection Model\n set Thickness = 0.1\nend\n"
         "subsection Material c\n set Fracture = true\n set Tensile strength = "
      << f_t << "\n set Cohesion = " << cohesion << "\n set Friction coefficient = 0.8\n"
      << " set Fracture energy mode I = " << G_I << "\n set Fracture energy mode II = " << G_II << "\n"
      << (rate_effect ? " set Strain rate effect = true\n set Maximum strength factor = 2\n"
                        " set Maximum strength factor rate = 1e5\n" :
                        "")
      << (shear_softening ? "" : " set Shear softening = false\n")
      << "end\nsubsection Body b\n set Material = c\n set Upper right corner = 0.04, 0.02\n"
         " set Element size = 0.0025\nend\n";
    app::Model m     = test_support::model_from_text(s.str(), "many_joints");
    auto      &group = m.fracture_groups.at(0);
    ASSERT_GT(group.joints.n_joints, 150u); // more than one chunk of 128
    ASSERT_EQ(group.strain_rate_effect, rate_effect);
    ASSERT_EQ(group.shear_softening, shear_softening);
    const double limit = joints::tensile_elastic_limit(group.law, group.law.max_element_size);
    const std::vector<double> x0 = m.state.x, y0 = m.state.y;
    const double              dt = 1e-7;

    std::mt19937                           random(2024);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    unsigned int n_fast = 0, n_full = 0, n_compared = 0, n_slow = 0, n_between = 0;
    unsigned int n_softened = 0; // damaged before and after, the damage unchanged (loop 1c)
    std::vector<double> offset_x(x0.size(), 0.0), offset_y(y0.size(), 0.0);
    for (unsigned int step = 0; step < 300; ++step)
      {
        // elastic, then broken; with the rate effect a slow drift on most steps, so that
        // the rates span closing, below rate_s, inside the limiter's bounds and past them
        const double amplitude = 0.2 * limit * std::pow(1.04, step);
        const bool   jump      = !rate_effect || step % 4 == 0;
        for (std::size_t i = 0; i < x0.size(); ++i)
          {
            if (jump)
              offset_x[i] = amplitude * unit(random), offset_y[i] = amplitude * unit(random);
            else
              {
                const double drift = amplitude * std::pow(10.0, -6.0 + 3.0 * unit(random)); // 1e-9 to 1e-3
                offset_x[i] += drift * unit(random), offset_y[i] += drift * unit(random);
              }
            m.state.x[i] = x0[i] + offset_x[i], m.state.y[i] = y0[i] + offset_y[i];
          }
        // the joints of this pass (the pass compacts broken joints only afterwards, in the group)
        const std::vector<joints::ConcreteJointPoint> before = group.points.to_vector();
        const std::vector<double>                     h(group.joints.element_size.begin(),
                                                        group.joints.element_size.begin() + group.joints.n_joints);
        group.pass(0, group.joints.n_joints, group, m.state, m.slots, dt);
        ASSERT_EQ(group.points.size(), before.size()); // no compaction inside the pass
        for (std::size_t q = 0; q < before.size(); ++q)
          {
            const auto &after = group.points[q];
            joints::ConcreteJointState law_state = before[q].law;
            const bool fast = law_state.damage == 0.0;
            { // faces turned apart past the limit: broken by the pass before the law runs
              const auto        &J = group.joints;
              const unsigned int i = q / 2;
              const double ax = m.state.x[J.node_a1[i]] - m.state.x[J.node_a0[i]];
              const double ay = m.state.y[J.node_a1[i]] - m.state.y[J.node_a0[i]];
              const double bx = m.state.x[J.node_b1[i]] - m.state.x[J.node_b0[i]];
              const double by = m.state.y[J.node_b1[i]] - m.state.y[J.node_b0[i]];
              if (ax * bx + ay * by < joints::detail::cos_turn_limit *
                                        std::sqrt((ax * ax + ay * ay) * (bx * bx + by * by)))
                law_state.damage = 1.0;
            }
            double factor = 1.0;
            if (rate_effect && law_state.damage == 0.0)
              {
                const double rate = (after.opening - before[q].opening) * (1.0 / dt) / h[q / 2];
                factor = joints::rate_limited_dynamic_factor(group.dif, rate, law_state.strength_factor,
                                                             group.max_factor_rate * dt);
                const double up = law_state.strength_factor + group.max_factor_rate * dt;
                const double down = law_state.strength_factor - group.max_factor_rate * dt;
                n_slow += rate <= joints::dif_static_strain_rate;
                n_between += rate > joints::dif_static_strain_rate && factor < up && factor > down;
              }
            const double damage_before = law_state.damage;
            auto t = joints::evaluate_concrete_joint(group.law, h[q / 2], after.opening,
                                                     shear_softening ? after.sliding : 0.0, factor, law_state);
            if (!shear_softening) // the pass's own rule (concrete_joint_pass.h, loop 2)
              t.shear = joints::is_broken(law_state) ? 0.0 : group.law.tangential_penalty / h[q / 2] * after.sliding;
            n_softened += damage_before > 0.0 && damage_before < 1.0 && law_state.damage == damage_before;
            ASSERT_EQ(std::memcmp(&t.normal, &after.normal_traction, sizeof(double)), 0) << q;
            ASSERT_EQ(std::memcmp(&t.shear, &after.shear_traction, sizeof(double)), 0) << q;
            ASSERT_EQ(std::memcmp(&law_state, &after.law, sizeof(law_state)), 0) << q;
            (fast && law_state.damage == 0.0 ? n_fast : n_full) += 1;
            ++n_compared;
          }
        // drop the broken joints as the solver does, so the next pass sees live joints only
        joints::remove_broken_joints(group, m.slots, m.state, 0.0, step);
      }
    std::printf("fast pass vs law%s%s: %u point evaluations compared bit for bit (%u stayed intact, "
                "%u damaged or past a limit, of which %u damaged without growth), %zu joints broken",
                rate_effect ? " (rate effect)" : "", shear_softening ? "" : " (no shear softening)", n_compared,
                n_fast, n_full, n_softened, group.broken.size());
    if (rate_effect)
      std::printf("; intact points at or below rate_s %u, with a factor inside the limiter's bounds %u",
                  n_slow, n_between);
    std::printf("\n");
    EXPECT_GT(n_fast, 10000u);
    EXPECT_GT(n_full, 10000u);
    EXPECT_GT(n_softened, 10000u); // the vectorised softened branch (loop 1c) is exercised
    EXPECT_GT(group.broken.size(), 50u);
    if (rate_effect)
      {
        EXPECT_GT(n_slow, 1000u);
        EXPECT_GT(n_between, 50u);
      }
  }
} // namespace

TEST(FractureKernel, FastPassIsBitIdenticalToThePerPointLaw)
{
  expect_fast_pass_is_the_per_point_law(false);
}

TEST(FractureKernel, FastPassWithTheRateEffectIsBitIdenticalToThePerPointLaw)
{
  expect_fast_pass_is_the_per_point_law(true);
}

TEST(FractureKernel, FastPassWithoutShearSofteningIsBitIdenticalToThePerPointLaw)
{
  expect_fast_pass_is_the_per_point_law(false, false);
  expect_fast_pass_is_the_per_point_law(true, false);
}

// Broken at both Gauss points and open there, but crossed near one end (the faces
// rotated against each other): the triangles overlap, so the joint must stay.
TEST(FractureKernel, BrokenJointStaysWhileItsFacesCrossNearAnEnd)
{
  joints::ConcreteJointPoint first, second;
  first.law.damage = second.law.damage = 1.0;
  first.opening = second.opening = 1e-6;
  EXPECT_TRUE(joints::is_removable(first, second));
  first.opening  = 1e-7, second.opening = 3e-6; // linear: negative at the first end
  EXPECT_FALSE(joints::is_removable(first, second));
  EXPECT_FALSE(joints::is_removable(second, first));
  first.opening = 2e-6, second.opening = 3e-6; // open all along
  EXPECT_TRUE(joints::is_removable(first, second));
  first.law.damage = 0.99;
  EXPECT_FALSE(joints::is_removable(first, second));
}

namespace
{
  /**
   * The joint's forces in the slots against the central difference of its
   * recoverable energy at every coordinate of its four nodes (eps in metres).
   */
  void
  expect_forces_are_the_energy_gradient(OneJoint &j, const double eps)
  {
    const auto &J      = j.group->joints;
    auto       &s      = j.model.state;
    const auto  energy = [&] {
      return j.group->pass_with_energy(0, J.n_joints, *j.group, s, j.model.slots, 1e-7).recoverable;
    };
    energy();
    const unsigned int nodes[4] = {J.node_a0[0], J.node_a1[0], J.node_b0[0], J.node_b1[0]};
    const unsigned int slots[4] = {J.slot_a0[0], J.slot_a1[0], J.slot_b0[0], J.slot_b1[0]};
    double fx[4], fy[4], largest = 0.0;
    for (unsigned int k = 0; k < 4; ++k)
      {
        fx[k] = j.model.slots.fx[slots[k]], fy[k] = j.model.slots.fy[slots[k]];
        largest = std::max({largest, std::abs(fx[k]), std::abs(fy[k])});
      }
    ASSERT_GT(largest, 0.0);
    for (unsigned int k = 0; k < 4; ++k)
      for (double *coordinate : {&s.x[nodes[k]], &s.y[nodes[k]]})
        {
          const double keep = *coordinate;
          *coordinate       = keep + eps;
          const double up   = energy();
          *coordinate       = keep - eps;
          const double down = energy();
          *coordinate       = keep;
          const double force = coordinate == &s.x[nodes[k]] ? fx[k] : fy[k];
          EXPECT_NEAR(force, -(up - down) / (2.0 * eps), 1e-4 * largest) << "node " << k;
        }
  }

  /**
   * A general pose of a broken joint: B moved by (n_0 n + 0.2 L t) at its first end and
   * (n_1 n + 0.2 L t) at its second (pressed in or opened, and slid), A's second end moved
   * by n_a n (face A turned).
   */
  void
  pose_slid_and_turned(OneJoint &j, const double n_0, const double n_1, const double n_a)
  {
    const auto  &J = j.group->joints;
    auto        &s = j.model.state;
    const double L = std::hypot(j.x0[J.node_a1[0]] - j.x0[J.node_a0[0]], j.y0[J.node_a1[0]] - j.y0[J.node_a0[0]]);
    s.x[J.node_b0[0]] += n_0 * j.nx + 0.2 * L * j.tx, s.y[J.node_b0[0]] += n_0 * j.ny + 0.2 * L * j.ty;
    s.x[J.node_b1[0]] += n_1 * j.nx + 0.2 * L * j.tx, s.y[J.node_b1[0]] += n_1 * j.ny + 0.2 * L * j.ty;
    s.x[J.node_a1[0]] += n_a * j.nx, s.y[J.node_a1[0]] += n_a * j.ny;
  }

  /** Breaks the joint in sliding under a slight compression. */
  void
  break_in_compressed_sliding(OneJoint &j)
  {
    const double slip = 5.0 * joints::shear_critical_slip(j.group->law, j.h);
    for (int k = 1; k <= 400; ++k)
      j.impose(-1e-6, slip * k / 400);
    ASSERT_TRUE(joints::is_broken(j.group->points[0].law) && joints::is_broken(j.group->points[1].law));
  }
} // namespace

// Intact and elastic, the joint is a potential in the separations measured in the frame
// of the faces' mid-line, which turns with the four nodes; its forces must be that
// potential's gradient with the faces slid, pressed and turned, the frame's couple
// -/+ C n / (2 |m|) included (doc/theory/concrete_joint.md 11). Fails without the couple.
TEST(FractureKernel, IntactJointForcesAreTheGradientOfItsEnergy)
{
  // unequal penalties (with p_n = p_t the couple of a closed joint vanishes identically)
  // and a soft p_t, so that the elastic slip is a fair part of the edge (the couple is
  // of the order of slip / edge length of the forces)
  OneJoint    j(" set Joint normal penalty = 3e11\n set Joint tangential penalty = 1e9\n");
  const auto &law = j.group->law;
  const auto &J   = j.group->joints;
  auto       &s   = j.model.state;
  // within the elastic limits: no damage, the compression and the shear penalty
  const double opening = 0.1 * law.tensile_limit_per_size * j.h;
  const double slip    = 0.2 * law.cohesion * j.h / law.tangential_penalty;
  s.x[J.node_b0[0]] += -2.0 * opening * j.nx + slip * j.tx, s.y[J.node_b0[0]] += -2.0 * opening * j.ny + slip * j.ty;
  s.x[J.node_b1[0]] += 1.0 * opening * j.nx + 3.0 * slip * j.tx;
  s.y[J.node_b1[0]] += 1.0 * opening * j.ny + 3.0 * slip * j.ty;
  s.x[J.node_a1[0]] += 0.5 * opening * j.nx, s.y[J.node_a1[0]] += 0.5 * opening * j.ny;
  expect_forces_are_the_energy_gradient(j, 1e-3 * opening);
  EXPECT_EQ(j.group->points[0].law.damage, 0.0);
  EXPECT_EQ(j.group->points[1].law.damage, 0.0);
}

// Broken and closed, the joint is the potential (area / 2) (p_n / h) o^2 / 2 per point,
// o measured in face A's frame (it cannot flip: see the next test); its forces must be
// that potential's gradient, also with the faces slid and turned (the couple of face
// A's turning frame included), or a sliding, pressed crack does work the ledger does
// not see (doc/verification_stability.md 3). Fails without the face-A couple.
TEST(FractureKernel, BrokenClosedJointForcesAreTheGradientOfItsEnergy)
{
  OneJoint j;
  break_in_compressed_sliding(j);
  // a general pose: B pressed in by different amounts at its ends and slid; A turned
  pose_slid_and_turned(j, -3e-6, -1e-6, 2e-6);
  expect_forces_are_the_energy_gradient(j, 1e-9); // against openings of micrometres
  EXPECT_TRUE(j.group->points[0].in_face_a_frame && j.group->points[1].in_face_a_frame);
}

// The mechanism of the 600 kg blow-up (doc/verification_stability.md 3): a joint broken
// under compression stays in the loop while one end is closed; its fragment then turned
// about the joint until the faces were antiparallel. In the mid-line frame the mid-line
// vanishes there and its normal flips: the compression penalty acted on an opening of
// -40 mm, 7.6e7 J in one step. A joint broken at both points measures its separations
// in face A's frame, which cannot flip.
TEST(FractureKernel, BrokenJointTurnedAboutItsEndMeasuresInFaceAFrame)
{
  OneJoint j;
  break_in_compressed_sliding(j);
  const auto        &J     = j.group->joints;
  const unsigned int pivot = J.node_b0[0];
  const double       px = j.x0[pivot], py = j.y0[pivot];
  const double       L  = std::hypot(j.x0[J.node_a1[0]] - j.x0[J.node_a0[0]],
                                     j.y0[J.node_a1[0]] - j.y0[J.node_a0[0]]);
  // turn triangle B rigidly about its first joint end
  const auto turn_b = [&](const double angle) { j.turn_b(px, py, angle); };
  turn_b(1e-3);
  const double sign = j.group->points[1].opening < 0.0 ? 1.0 : -1.0; // the sense that closes
  // 5 degrees: the far Gauss point (1 - w1 of the way along) is pressed in by that much
  turn_b(sign * 5.0 * M_PI / 180.0);
  const double far = (1.0 - joints::gauss_weight_first_end[1]) * L;
  EXPECT_NEAR(j.group->points[1].opening, -far * std::sin(5.0 * M_PI / 180.0), 1e-3 * far);
  const double kn = j.group->law.normal_penalty / j.h;
  EXPECT_NEAR(j.group->points[1].normal_traction, kn * j.group->points[1].opening,
              1e-9 * std::abs(kn * j.group->points[1].opening));
  // 179 degrees the other way (swung out): B lies along A's line beyond the pivot; in
  // the mid-line frame this read an overlap of the order of L
  turn_b(-sign * 179.0 * M_PI / 180.0);
  for (unsigned int p = 0; p < 2; ++p)
    {
      EXPECT_LT(std::abs(j.group->points[p].opening), 0.02 * L);
      EXPECT_TRUE(std::isfinite(j.group->points[p].normal_traction));
    }
  const auto f = j.force_on_a();
  EXPECT_LT(std::hypot(f.first, f.second), kn * 0.02 * L * j.area);
}

// The step in which a joint goes over to face A's frame: its last separations were
// measured in the mid-line frame, which differs from face A's when the faces are turned
// against each other and slid. The pass's work (trapezoid of tractions over separation
// increments) must stay the work its forces do on the nodes (trapezoid of forces over
// displacements), in that step too: the last separations are moved into the new frame.
TEST(FractureKernel, WorkStaysTheForcesWorkWhenTheJointGoesOverToFaceAFrame)
{
  OneJoint     j;
  const auto  &J = j.group->joints;
  auto        &s = j.model.state;
  const double L = std::hypot(j.x0[J.node_a1[0]] - j.x0[J.node_a0[0]], j.y0[J.node_a1[0]] - j.y0[J.node_a0[0]]);
  const unsigned int nodes[4] = {J.node_a0[0], J.node_a1[0], J.node_b0[0], J.node_b1[0]};
  const unsigned int slots[4] = {J.slot_a0[0], J.slot_a1[0], J.slot_b0[0], J.slot_b1[0]};
  // B turned by phi about the joint's middle, pressed in by 1 um and slid along t by
  // up to 0.2 L: the joint breaks early on and is then a sliding, pressed crack
  const double phi = 1e-4, cx = 0.5 * (j.x0[J.node_b0[0]] + j.x0[J.node_b1[0]]);
  const double cy = 0.5 * (j.y0[J.node_b0[0]] + j.y0[J.node_b1[0]]);
  const auto   pose = [&](const double slide) {
    for (const unsigned int i : j.side_b)
      {
        const double dx = j.x0[i] - cx, dy = j.y0[i] - cy;
        s.x[i] = cx + dx - phi * dy - 1e-6 * j.nx + slide * j.tx;
        s.y[i] = cy + dy + phi * dx - 1e-6 * j.ny + slide * j.ty;
      }
  };
  std::vector<double> last_x(4), last_y(4), last_fx(4, 0.0), last_fy(4, 0.0);
  double pass_work = 0.0, nodal_work = 0.0, largest_step_work = 0.0, largest_mismatch = 0.0;
  bool   switched_in_the_path = false;
  const int n = 4000;
  for (int k = 0; k <= n; ++k)
    {
      pose(0.2 * L * k / n);
      const bool before = j.group->points[0].in_face_a_frame;
      const double w = j.group->pass(0, J.n_joints, *j.group, s, j.model.slots, 1e-7).work;
      double step_nodal = 0.0;
      for (unsigned int a = 0; a < 4; ++a)
        {
          const double fx = j.model.slots.fx[slots[a]], fy = j.model.slots.fy[slots[a]];
          if (k > 0) // the work done on the joint: minus its forces' work on the nodes
            step_nodal -= 0.5 * ((fx + last_fx[a]) * (s.x[nodes[a]] - last_x[a]) +
                                 (fy + last_fy[a]) * (s.y[nodes[a]] - last_y[a]));
          last_fx[a] = fx, last_fy[a] = fy, last_x[a] = s.x[nodes[a]], last_y[a] = s.y[nodes[a]];
        }
      if (k == 0)
        continue; // the first pass starts from the undeformed joint
      switched_in_the_path |= !before && j.group->points[0].in_face_a_frame;
      pass_work += w, nodal_work += step_nodal;
      largest_step_work = std::max(largest_step_work, std::abs(w));
      largest_mismatch  = std::max(largest_mismatch, std::abs(w - step_nodal));
    }
  ASSERT_TRUE(switched_in_the_path);
  EXPECT_GT(pass_work, 0.0);
  EXPECT_NEAR(pass_work, nodal_work, 1e-4 * pass_work);
  EXPECT_LT(largest_mismatch, 1e-3 * largest_step_work);
}

// Broken, closed at one point and open at the other: the joint's forces are still the
// gradient of its energy.
TEST(FractureKernel, PartlyClosedBrokenJointForcesAreTheGradientOfItsEnergy)
{
  OneJoint j;
  break_in_compressed_sliding(j);
  pose_slid_and_turned(j, -3e-6, 5e-6, 1e-6); // the first end pressed in, the second open
  expect_forces_are_the_energy_gradient(j, 1e-10);
  EXPECT_LT(j.group->points[0].opening * j.group->points[1].opening, 0.0); // part-closed
}

// The mechanism of the second 600 kg blow-up (doc/verification_stability.md 3): a joint
// broken at one point, intact at the other, is a hinge about the intact Gauss point; its
// fragment turned about it through its neighbour until the faces were antiparallel and
// the mid-line frame flipped. Faces turned apart by more than 0.05 rad break the joint
// (then measured in face A's frame, which cannot flip).
TEST(FractureKernel, HingedJointBreaksOnceItsFacesTurnApart)
{
  OneJoint           j;
  const auto        &J  = j.group->joints;
  const double       t0 = 1.0 - joints::gauss_weight_first_end[0]; // point 0, from the first end
  const double       ax = j.x0[J.node_a0[0]], ay = j.y0[J.node_a0[0]];
  const double       L  = std::hypot(j.x0[J.node_a1[0]] - ax, j.y0[J.node_a1[0]] - ay);
  const double       px = ax + t0 * L * j.tx, py = ay + t0 * L * j.ty; // the hinge
  const auto turn_b = [&](const double angle) { j.turn_b(px, py, angle); };
  // the sense in which the second end opens and the first sinks into A
  turn_b(1e-4);
  const double sense = j.group->points[1].opening > 0.0 ? 1.0 : -1.0;
  for (int k = 1; k <= 100; ++k) // to 0.045 rad: the open point breaks, the hinge holds
    turn_b(sense * 0.045 * k / 100);
  EXPECT_TRUE(joints::is_broken(j.group->points[1].law));
  EXPECT_FALSE(joints::is_broken(j.group->points[0].law));
  EXPECT_FALSE(j.group->points[0].in_face_a_frame);
  turn_b(sense * 0.055); // past the limit
  ASSERT_EQ(J.n_joints, 1u);
  EXPECT_TRUE(joints::is_broken(j.group->points[0].law));
  turn_b(sense * 0.06); // the step after: face A's frame
  EXPECT_TRUE(j.group->points[0].in_face_a_frame && j.group->points[1].in_face_a_frame);
  // sunk at the first end (the linear opening is negative there): it stays
  EXPECT_FALSE(joints::is_removable(j.group->points[0], j.group->points[1]));
}
