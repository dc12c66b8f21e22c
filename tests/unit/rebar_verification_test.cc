// Verification of the reinforcement in whole models (doc/verification_rebar.md): a
// concrete prism with one bar pulled in tension (transformed-section stiffness,
// the bar carrying the load across the crack, yield at f_y A_s), the same bar pulled
// to rupture, and a bar whose concrete fragments (finite, energy balanced).
// ctest-labels: rebar verification
#include <rc_fdem/app/model.h>
#include <rc_fdem/rebar/bond_slip_law.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <sstream>

#include "scene_fixture.h"

using namespace rc_fdem;

namespace
{
  constexpr double E_c = 30e9, f_t = 3.0e6, G_f = 20.0, L = 0.4, height = 0.1, thickness = 0.2;
  constexpr double D = 0.016, E_s = 200e9, f_y = 500e6, f_u = 600e6, eps_sh = 0.01, eps_u = 0.1;
  constexpr double penalty_factor = 1000.0, strong_factor = 3.0;
  const double     A_s = M_PI * D * D / 4.0, A_c = height * thickness;

  std::string
  prism_scene(const double velocity)
  {
    std::ostringstream s;
    s << "set Name = prism\nset Materials = c\nset Bodies = prism\nset Constraints = fixed, pull\n"
         "set Steels = s\nset Bars = axis\n"
         "subsection Model\n set Thickness = " << thickness << "\nend\n"
      << "subsection Material c\n set Young's modulus = " << E_c << "\n set Viscous damping = 2e5\n"
      << " set Joint normal penalty = " << penalty_factor * E_c << "\n set Fracture = true\n"
      << " set Tensile strength = " << strong_factor * f_t << "\n set Cohesion = " << strong_factor * 12e6 << "\n"
      << " set Fracture energy mode I = " << G_f << "\n set Fracture energy mode II = 300\nend\n"
      << "subsection Body prism\n set Material = c\n set Upper right corner = " << L << ", " << height
      << "\n set Element size = 0.02\nend\n"
      << "subsection Constraint fixed\n set Box lower corner = -1e-9, -1\n"
         " set Box upper corner = 1e-9, 1\n set Directions = x\nend\n"
      << "subsection Constraint pull\n set Box lower corner = " << L - 1e-9 << ", -1\n"
      << " set Box upper corner = " << L + 1e-9 << ", 1\n set Directions = x\n"
      << " set Velocity = " << velocity << ", 0\nend\n"
      << "subsection Steel s\n set Elastic modulus = " << E_s << "\n set Yield stress = " << f_y
      << "\n set Ultimate stress = " << f_u << "\n set Hardening onset strain = " << eps_sh
      << "\n set Ultimate strain = " << eps_u << "\nend\n"
      << "subsection Bar axis\n set Steel = s\n set Bar diameter = " << D
      << "\n set Start point = 0, 0.05\n set End point = " << L << ", 0.05\n"
      << " set Strain probe = 0.2, 0.05\nend\n";
    return s.str();
  }

  /**
   * Moves the concrete joints on the line x = L/2 into a second group with the
   * tensile strength f_t (the rest has strong_factor f_t), so that the crack forms
   * there; the bar joint on that line opens at the weak strength too.
   */
  void
  add_weak_section(app::Model &m)
  {
    const double x_weak = 0.5 * L;
    auto &strong = m.fracture_groups.at(0);
    joints::ConcreteJointGroup weak = strong;
    weak.material_name = "weak section";
    joints::ConcreteJointProperties in;
    in.tensile_strength        = f_t;
    in.cohesion                = strong.law.cohesion;
    in.friction_coefficient    = strong.law.friction_coefficient;
    in.fracture_energy_mode_I  = strong.law.fracture_energy_mode_I;
    in.fracture_energy_mode_II = strong.law.fracture_energy_mode_II;
    in.normal_penalty          = strong.law.normal_penalty;
    in.tangential_penalty      = strong.law.tangential_penalty;
    in.max_element_size        = strong.law.max_element_size;
    weak.law                   = joints::make_concrete_joint_parameters(in);
    weak.select_passes();
    // The rest does not fracture at all: the bar's force enters the triangles next to
    // the crack as a point load, which would split the coarse mesh around the bar.
    // This test is about the bar at one crack.
    in.tensile_strength = 20.0 * f_t, in.cohesion = 20.0 * strong.law.cohesion;
    in.fracture_energy_mode_I = 1e4, in.fracture_energy_mode_II = 1e5;
    strong.law = joints::make_concrete_joint_parameters(in);
    strong.select_passes();
    auto on_line = [&](const unsigned int a, const unsigned int b) {
      return std::abs(m.mesh.reference_x[a] - x_weak) < 1e-9 && std::abs(m.mesh.reference_x[b] - x_weak) < 1e-9;
    };
    auto keep = [&](joints::ConcreteJointGroup &g, const bool want_line) {
      const joints::JointSet all = g.joints;
      const auto             ids = g.mesh_joint;
      joints::JointSet      &J   = g.joints;
      J = joints::JointSet{};
      g.mesh_joint.clear();
      for (unsigned int j = 0; j < all.n_joints; ++j)
        {
          if (on_line(all.node_a0[j], all.node_a1[j]) != want_line)
            continue;
          J.push_back(all, j);
          g.mesh_joint.push_back(ids[j]);
        }
      g.points.assign(2 * J.n_joints, joints::ConcreteJointPoint{});
    };
    keep(strong, false);
    keep(weak, true);
    m.fracture_groups.push_back(std::move(weak));
    auto &B = m.rebar->bar_joints;
    for (unsigned int j = 0; j < B.n; ++j)
      if (B.edge_node0[j] != B.edge_node1[j] && on_line(B.edge_node0[j], B.edge_node1[j]))
        B.opening_limit[j] /= strong_factor;
  }

  struct PrismRun
  {
    std::vector<double> u, reaction, crack_force, crack_strain, crack_plastic, time;
    std::vector<int>    crack_status;
    std::vector<unsigned int> weak_broken; // concrete joints of the crack section broken
    unsigned int weak_joints = 0;
    double worst_residual = 0.0, scale = 0.0, final_plastic_work = 0.0;
    unsigned int crack_joint = 0, broken_bar_joints = 0, open_bar_joints = 0;
    bool finite = true;
  };

  PrismRun
  pull_prism(const double velocity, const double end_time)
  {
    auto m = test_support::model_from_text(prism_scene(velocity), "prism");
    add_weak_section(m);
    // every pass the application runs: the bars and the contact of the fragments
    std::vector<ForcePass *> passes;
    auto parts = test_support::full_solver_parts(m, passes);
    const double   dt     = 0.9 * m.critical.dt_critical;
    ExplicitSolver solver(parts, dt, 1);
    PrismRun r;
    r.crack_joint = m.rebar->probes.at(0).joint;
    r.weak_joints = m.fracture_groups[1].joints.n_joints;
    const auto &B = m.rebar->bar_joints;
    energy::EnergyLedger ledger;
    while (solver.time() < end_time)
      {
        ledger = solver.step_with_energy();
        double rx0, ry0, rx1, ry1;
        m.constraints[0].reaction(m.state, rx0, ry0);
        m.constraints[1].reaction(m.state, rx1, ry1);
        r.time.push_back(ledger.time);
        r.u.push_back(velocity * ledger.time);
        r.reaction.push_back(0.5 * (rx1 - rx0));
        r.crack_force.push_back(m.rebar->joint_axial_force(r.crack_joint));
        r.crack_strain.push_back(B.steel[r.crack_joint].strain);
        r.crack_plastic.push_back(B.steel[r.crack_joint].plastic_strain);
        r.crack_status.push_back(static_cast<int>(B.status[r.crack_joint]));
        r.weak_broken.push_back(m.fracture_groups[1].broken.size());
        r.worst_residual = std::max(r.worst_residual, std::abs(ledger.residual()));
        r.finite = r.finite && std::isfinite(ledger.residual());
        if (std::getenv("RC_FDEM_TRACE"))
          {
            unsigned int open = 0;
            for (unsigned int j = 0; j < B.n; ++j)
              open += B.status[j] != rebar::BarJointStatus::bonded;
            std::printf("%.5e %.5e %.5e %.5e %.4e %d %.4e %.4e gap %.4e open %u broken %zu %zu\n",
                        ledger.time, r.u.back(), r.reaction.back(), r.crack_force.back(),
                        r.crack_strain.back(), r.crack_status.back(), ledger.relative_residual(),
                        ledger.other_dissipated, B.gap_x[r.crack_joint], open,
                        m.fracture_groups[0].broken.size(), m.fracture_groups[1].broken.size());
            if (std::getenv("RC_FDEM_TRACE")[0] == '2')
              for (const double xs : {0.0, 0.1, 0.18, 0.2, 0.22, 0.3, 0.4})
                {
                  std::printf("   x=%.2f:", xs);
                  for (unsigned int i = 0; i < m.state.x.size(); ++i)
                    if (std::abs(m.mesh.reference_x[i] - xs) < 1e-9)
                      std::printf(" (%.2f %.3e)", m.mesh.reference_y[i], m.state.x[i] - xs);
                  std::printf("\n");
                }
          }
        for (int k = 0; k < 19; ++k)
          solver.step();
      }
    r.scale = ledger.scale;
    if (std::getenv("RC_FDEM_TRACE"))
      for (unsigned int j = 0; j < B.n; ++j)
        if (B.status[j] != rebar::BarJointStatus::bonded)
          std::printf("joint %u el %u %u gap %.3e %.3e force %.4e strain %.4e plastic %.4e dowel %.4e slip %.3e\n", j,
                      B.element_a[j], B.element_b[j], B.gap_x[j], B.gap_y[j], m.rebar->joint_axial_force(j),
                      B.steel[j].strain, B.steel[j].plastic_strain, B.dowel_force[j], B.slip[j]);
    std::vector<double> values;
    m.rebar->history_values(values);
    r.final_plastic_work = values[2];
    for (unsigned int j = 0; j < B.n; ++j)
      r.broken_bar_joints += B.status[j] == rebar::BarJointStatus::broken,
        r.open_bar_joints += B.status[j] != rebar::BarJointStatus::bonded;
    return r;
  }
} // namespace

TEST(RebarPrism, TransformedSectionCrackingAndYield)
{
  const auto r = pull_prism(0.01, 22e-3);
  ASSERT_TRUE(r.finite);
  const double n_ratio   = E_s / E_c;
  const double stiffness = E_c * (A_c + (n_ratio - 1.0) * A_s) / L; // transformed section
  const double cracking  = f_t * (A_c + (n_ratio - 1.0) * A_s);

  // least-squares slope of reaction against end displacement, 10-60 % of cracking
  double su = 0, sr = 0, suu = 0, sur = 0;
  unsigned int count = 0;
  for (unsigned int i = 0; i < r.u.size(); ++i)
    {
      if (r.crack_status[i] != 0)
        break;
      if (r.reaction[i] < 0.1 * cracking || r.reaction[i] > 0.6 * cracking)
        continue;
      su += r.u[i], sr += r.reaction[i], suu += r.u[i] * r.u[i], sur += r.u[i] * r.reaction[i];
      ++count;
    }
  ASSERT_GT(count, 10u);
  const double slope = (count * sur - su * sr) / (count * suu - su * su);
  std::printf("prism: stiffness %.6e N/m, transformed section %.6e N/m, error %.4f %%\n", slope,
              stiffness, 100.0 * (slope / stiffness - 1.0));
  EXPECT_NEAR(slope / stiffness, 1.0, 0.02);

  // cracking: the peak before the bar joint on the weak section opens
  double peak_before_crack = 0.0;
  unsigned int opened = 0;
  for (; opened < r.u.size() && r.crack_status[opened] == 0; ++opened)
    peak_before_crack = std::max(peak_before_crack, r.reaction[opened]);
  ASSERT_LT(opened, r.u.size()) << "the crack never opened";
  std::printf("prism: cracking load %.6e N, f_t A_tr %.6e N\n", peak_before_crack, cracking);
  EXPECT_NEAR(peak_before_crack / cracking, 1.0, 0.05);

  // after cracking the bar carries the load: once the concrete joints of the crack
  // section are all broken, reaction = force of the bar joint at the crack
  const double yield_load = f_y * A_s;
  unsigned int carried = 0, first_yield = r.u.size();
  double plateau_max = 0.0;
  for (unsigned int i = opened; i < r.u.size(); ++i)
    {
      if (r.weak_broken[i] == r.weak_joints && first_yield == r.u.size())
        {
          EXPECT_NEAR(r.reaction[i] / r.crack_force[i], 1.0, 0.01) << "t = " << r.time[i];
          ++carried;
        }
      if (r.crack_plastic[i] > 0.0 && first_yield == r.u.size())
        first_yield = i;
      // the slip law jumps from eps_y to eps_sh at the crack (the plateau adds no
      // slip); just past it the stress is f_y up to the hardening of 0.001 strain
      if (r.crack_plastic[i] > 0.0 && r.crack_strain[i] < eps_sh + 1e-3)
        plateau_max = std::max(plateau_max, r.reaction[i]);
    }
  EXPECT_GT(carried, 3u);
  ASSERT_LT(first_yield, r.u.size()) << "the bar never yielded";
  std::printf("prism: load at first yield %.6e N, on the plateau up to %.6e N, f_y A_s %.6e N "
              "(errors %.4f %%, %.4f %%)\n",
              r.reaction[first_yield], plateau_max, yield_load,
              100.0 * (r.reaction[first_yield] / yield_load - 1.0), 100.0 * (plateau_max / yield_load - 1.0));
  EXPECT_NEAR(r.reaction[first_yield] / yield_load, 1.0, 0.01);
  EXPECT_NEAR(plateau_max / yield_load, 1.0, 0.01);
  std::printf("prism: largest |energy residual| %.3e of %.3e J\n", r.worst_residual / r.scale, r.scale);
  EXPECT_LT(r.worst_residual, 0.01 * r.scale);
}

TEST(RebarPrism, BarPulledToRuptureStopsCarryingForce)
{
  const auto r = pull_prism(0.2, 12e-3);
  ASSERT_TRUE(r.finite);
  // the bar joint at the crack reaches f_u A_s, then breaks
  double peak = 0.0;
  unsigned int broke = r.u.size();
  for (unsigned int i = 0; i < r.u.size(); ++i)
    {
      peak = std::max(peak, r.crack_force[i]);
      if (r.crack_status[i] == static_cast<int>(rebar::BarJointStatus::broken) && broke == r.u.size())
        broke = i;
    }
  ASSERT_LT(broke, r.u.size()) << "the bar never ruptured";
  std::printf("rupture: peak bar force %.6e N, f_u A_s %.6e N (error %.4f %%), broken at u = %.4e m\n",
              peak, f_u * A_s, 100.0 * (peak / (f_u * A_s) - 1.0), r.u[broke]);
  EXPECT_NEAR(peak / (f_u * A_s), 1.0, 0.01);
  EXPECT_EQ(r.broken_bar_joints, 1u);
  // afterwards nothing joins the two halves: the mean reaction of the last 2 ms is ~0
  double mean = 0.0;
  unsigned int count = 0;
  for (unsigned int i = broke; i < r.u.size(); ++i)
    if (r.time[i] > r.time.back() - 2e-3)
      mean += r.reaction[i], ++count;
  ASSERT_GT(count, 10u);
  mean /= count;
  std::printf("rupture: mean reaction after rupture %.4e N; largest |energy residual| %.3e of %.3e J\n",
              mean, r.worst_residual / r.scale, r.scale);
  EXPECT_LT(std::abs(mean), 0.01 * f_y * A_s);
  EXPECT_LT(r.worst_residual, 0.01 * r.scale);
}

TEST(RebarFragmentation, BarsInFragmentingConcreteStayFiniteAndBalanced)
{
  // the determinism scene: stretched by its initial velocity, the concrete breaks into
  // pieces around two bar lines and eight stirrups
  const auto scene_file = std::filesystem::path(__FILE__).parent_path().parent_path() /
                          "scenes" / "rebar_determinism" / "scene.prm";
  auto m = app::build_model(app::read_scene(scene_file.string()));
  // every pass the application runs: the bars and the contact of the fragments
  std::vector<ForcePass *> passes;
  auto parts = test_support::full_solver_parts(m, passes);
  ExplicitSolver solver(parts, 0.5 * m.critical.dt_critical, 1);
  energy::EnergyLedger ledger;
  double worst = 0.0;
  while (solver.time() < 4e-4)
    {
      ledger = solver.step_with_energy();
      ASSERT_TRUE(std::isfinite(ledger.residual())) << "t = " << ledger.time;
      worst = std::max(worst, ledger.relative_residual());
      for (int k = 0; k < 99; ++k)
        solver.step();
    }
  for (unsigned int i = 0; i < m.state.x.size(); ++i)
    ASSERT_TRUE(std::isfinite(m.state.x[i]) && std::isfinite(m.state.y[i]));
  const auto &B = m.rebar->bar_joints;
  unsigned int open = 0, broken = 0, yielded = 0;
  for (unsigned int j = 0; j < B.n; ++j)
    {
      open += B.status[j] != rebar::BarJointStatus::bonded;
      broken += B.status[j] == rebar::BarJointStatus::broken;
      yielded += B.steel[j].plastic_strain > 0.0;
      ASSERT_TRUE(std::isfinite(B.resist_x[j]) && std::isfinite(B.resist_y[j]));
    }
  std::vector<double> values;
  m.rebar->history_values(values);
  std::printf("fragmentation: %zu concrete joints broken, bar joints %u open, %u yielded, %u broken "
              "of %u; bars dissipated %.4g J of %.4g J; largest relative residual %.3e\n",
              m.fracture_groups[0].broken.size(), open, yielded, broken, B.n, values[1], ledger.scale, worst);
  EXPECT_GT(m.fracture_groups[0].broken.size(), 500u);
  EXPECT_GT(open, 300u);
  EXPECT_GT(yielded, 50u);
  EXPECT_GE(broken, 1u);
  EXPECT_GT(values[1], 0.2 * ledger.scale); // the bars take a good part of the energy
  // 5e-3: measured 2.2e-3 with contact and interlock, 2.6e-3 with contact alone (8.5e-4
  // before broken joints had to be apart along the whole edge to leave; session 2's note)
  EXPECT_LT(worst, 5e-3);
}

// 'Crack spacing' makes the adjacent-crack reduction (eqs. 12-13) a property of the member:
// every bar joint takes alpha(l_cr) on any mesh. Left at 0, alpha follows the paper's
// l_cr = h / 2 and falls with the element size (alpha -> 0.1175 as l_cr -> 0), which made
// the bars at a crack stiffer and more brittle as the mesh was refined.
// (Both meshes put the bar at mid-height of a row of cells, not on an edge.)
TEST(RebarPrism, CrackSpacingMakesTheAdjacentCrackFactorMeshIndependent)
{
  const auto factors = [](const double element_size, const std::string &spacing) {
    std::string text = prism_scene(0.0);
    const std::string size_entry = " set Element size = 0.02\n";
    text.replace(text.find(size_entry), size_entry.size(),
                 " set Element size = " + std::to_string(element_size) + "\n");
    if (!spacing.empty())
      text.replace(text.find(" set Strain probe"), 0, " set Crack spacing = " + spacing + "\n");
    const app::Model m = test_support::model_from_text(text, "crack_spacing");
    return m.rebar->bar_joints.adjacent_factor;
  };
  const double l_cr = 0.15, expected = rebar::adjacent_crack_factor(l_cr, D);
  for (const double h : {0.04, 0.015})
    {
      const auto alpha = factors(h, "0.15");
      ASSERT_GT(alpha.size(), 5u);
      for (const double a : alpha)
        EXPECT_DOUBLE_EQ(a, expected) << "h = " << h;
    }
  // the paper's choice: alpha of h / 2, h the joint's element size (A_a + A_b) / L_edge
  const auto coarse = factors(0.04, ""), fine = factors(0.015, "");
  const double mean_coarse = std::accumulate(coarse.begin(), coarse.end(), 0.0) / coarse.size();
  const double mean_fine   = std::accumulate(fine.begin(), fine.end(), 0.0) / fine.size();
  EXPECT_LT(mean_fine, mean_coarse - 0.02);
  EXPECT_LT(mean_coarse, 0.5 * expected);
}
