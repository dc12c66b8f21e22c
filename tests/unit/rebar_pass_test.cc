// The reinforcement wired into the model: scene input and its errors, embedding of
// bar lines and copies, the pass's nodal forces (exact gradient, momentum), the bar
// joint penalty, and that a scene without bars builds no pass.
// ctest-labels: rebar unit
#include <rc_fdem/app/model.h>
#include <rc_fdem/base/input_error.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "scene_fixture.h"

using namespace rc_fdem;

namespace
{
  const std::string steel_section = "subsection Steel s\n set Elastic modulus = 200e9\n"
                                    " set Yield stress = 500e6\n set Ultimate stress = 600e6\n"
                                    " set Hardening onset strain = 0.01\n set Ultimate strain = 0.1\nend\n";

  std::string
  block_scene(const std::string &bars, const std::string &bar_sections, const bool fracture = false)
  {
    std::ostringstream s;
    s << "set Name = bars\nset Materials = c\nset Bodies = block\nset Steels = s\nset Bars = " << bars
      << "\nsubsection Model\n set Thickness = 0.2\nend\n"
      << "subsection Material c\n set Fracture = " << (fracture ? "true" : "false")
      << "\nend\n"
      << "subsection Body block\n set Material = c\n set Upper right corner = 0.4, 0.1\n"
         " set Element size = 0.02\nend\n"
      << steel_section << bar_sections;
    return s.str();
  }

  std::string
  bar_section(const std::string &name, const std::string &extra)
  {
    return "subsection Bar " + name + "\n set Steel = s\n set Bar diameter = 0.016\n" + extra + "end\n";
  }

  std::string
  error_of(const std::string &text)
  {
    try
      {
        test_support::model_from_text(text, "bad_bars");
      }
    catch (const InputError &e)
      {
        return e.what();
      }
    return "";
  }

  double
  embedded_length(const rebar::RebarPass &p, const unsigned int line)
  {
    double sum = 0.0;
    for (unsigned int e = 0; e < p.elements.n; ++e)
      if (p.elements.bar[e] == line)
        sum += p.elements.length[e];
    return sum;
  }
} // namespace

TEST(RebarInput, SceneWithoutBarsBuildsNoPass)
{
  auto m = test_support::model_from_text(
    "set Name = plain\nset Materials = c\nset Bodies = block\nsubsection Body block\n"
     " set Material = c\n set Upper right corner = 1, 1\nend\n",
    "no_bars");
  EXPECT_TRUE(m.force_passes.empty());
  EXPECT_EQ(m.rebar, nullptr);
  EXPECT_TRUE(m.loads.fx.empty());
}

TEST(RebarInput, LinesCopiesAndAreas)
{
  const std::string sections =
    bar_section("bottom", " set Start point = 0, 0.03\n set End point = 0.4, 0.03\n set Bars in line = 2\n") +
    bar_section("stirrups", " set Start point = 0.05, 0.01\n set End point = 0.05, 0.09\n"
                            " set Bars in line = 2\n set Bar area = 38.71e-6\n set Copies = 4\n"
                            " set Copy offset = 0.1, 0\n");
  auto m = test_support::model_from_text(block_scene("bottom, stirrups", sections), "lines");
  ASSERT_NE(m.rebar, nullptr);
  ASSERT_EQ(m.force_passes.size(), 1u);
  const auto &p = *m.rebar;
  EXPECT_NEAR(embedded_length(p, 0), 0.4, 1e-12);
  EXPECT_NEAR(embedded_length(p, 1), 4 * 0.08, 1e-12);
  for (unsigned int e = 0; e < p.elements.n; ++e)
    EXPECT_DOUBLE_EQ(p.elements.area[e], p.elements.bar[e] == 0 ? 2 * M_PI * 0.008 * 0.008 : 2 * 38.71e-6);
  // one joint per crossed edge: the horizontal bar at y = 0.03 crosses 20 vertical
  // edges less the two ends, and one diagonal per cell
  unsigned int joints_bottom = 0;
  for (unsigned int j = 0; j < p.bar_joints.n; ++j)
    joints_bottom += p.bar_joints.bar[j] == 0;
  EXPECT_EQ(joints_bottom, 19u + 20u);
  EXPECT_EQ(m.loads.fx.size(), m.mesh.n_nodes());
}

TEST(RebarInput, ErrorsNameFileEntryAndProblem)
{
  const std::string outside = error_of(block_scene(
    "top", bar_section("top", " set Start point = 0, 0.05\n set End point = 0.5, 0.05\n")));
  EXPECT_NE(outside.find("bad_bars.prm"), std::string::npos) << outside;
  EXPECT_NE(outside.find("entry 'Bar top/Start point, End point'"), std::string::npos) << outside;
  EXPECT_NE(outside.find("'top'"), std::string::npos) << outside;

  const std::string copy_outside = error_of(block_scene(
    "st", bar_section("st", " set Start point = 0.1, 0.01\n set End point = 0.1, 0.09\n"
                            " set Copies = 4\n set Copy offset = 0.11, 0\n")));
  EXPECT_NE(copy_outside.find("'st (copy 4)'"), std::string::npos) << copy_outside;

  EXPECT_NE(error_of(block_scene("b", "subsection Bar b\n set Steel = iron\n set Bar diameter = 0.01\n"
                                      " set End point = 0.1, 0.05\nend\n"))
              .find("entry 'Bar b/Steel': 'iron' is not one of the steels listed in 'Steels'"),
            std::string::npos);
  EXPECT_NE(error_of(block_scene("b", "subsection Bar b\n set Steel = s\n set End point = 0.1, 0.05\nend\n"))
              .find("entry 'Bar b/Bar diameter': must be positive"),
            std::string::npos);
  EXPECT_NE(error_of(block_scene("b", bar_section("b", " set Start point = 0.1, 0.05\n set End point = 0.1, 0.05\n")))
              .find("entry 'Bar b/End point': the bar has zero length"),
            std::string::npos);
  EXPECT_NE(error_of(block_scene("b", bar_section("b", " set End point = 0.1, 0.05\n set Strain probe = here\n")))
              .find("entry 'Bar b/Strain probe'"),
            std::string::npos);
  std::string bad_steel = block_scene("b", bar_section("b", " set End point = 0.1, 0.05\n"));
  bad_steel.replace(bad_steel.find("set Ultimate strain = 0.1"), 25, "set Ultimate strain = 0.005");
  EXPECT_NE(error_of(bad_steel).find("entry 'Steel s/Ultimate strain'"), std::string::npos) << error_of(bad_steel);
  // bond zones need the member's crack spacing, not the mesh's h / 2
  EXPECT_NE(error_of(block_scene("b", bar_section("b", " set End point = 0.1, 0.05\n"
                                                       " set Pull-out zone = crack spacing\n")))
              .find("entry 'Bar b/Pull-out zone': 'crack spacing' needs a positive 'Crack spacing'"),
            std::string::npos);
  EXPECT_NE(error_of(block_scene("b", bar_section("b", " set End point = 0.1, 0.05\n"
                                                       " set Pull-out zone = tapered crack spacing\n")))
              .find("entry 'Bar b/Pull-out zone': 'tapered crack spacing' needs a positive 'Crack spacing'"),
            std::string::npos);
  EXPECT_NE(error_of(block_scene("b", bar_section("b", " set End point = 0.1, 0.05\n set Pull-out zone = zones\n")))
              .find("Pull-out zone"),
            std::string::npos);
  std::string no_steels = block_scene("b", bar_section("b", " set End point = 0.1, 0.05\n"));
  no_steels.replace(no_steels.find("set Steels = s"), 14, "set Steels =");
  EXPECT_NE(error_of(no_steels).find("entry 'Steels': lists no steel"), std::string::npos);
}

namespace
{
  // Energy of all bar elements at the current positions (elastic, nothing yields).
  double
  element_energy(rebar::RebarPass p, const NodalState &s)
  {
    NodalLoads loads;
    loads.resize(s.x.size());
    p.bar_joints.n = 0; // elements only
    p.add_forces(s, loads, 0.0, 0.0, true);
    return p.stored_energy();
  }
} // namespace

TEST(RebarPass, NodalForcesAreTheExactGradientAndConserveMomentum)
{
  const std::string sections =
    bar_section("slant", " set Start point = 0.013, 0.011\n set End point = 0.387, 0.089\n");
  auto m = test_support::model_from_text(block_scene("slant", sections), "gradient");
  ASSERT_NE(m.rebar, nullptr);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> small(-1e-6, 1e-6);
  // a rotation by 0.3 rad plus a random deformation: large rotation, small strain
  const double c = std::cos(0.3), sn = std::sin(0.3);
  for (unsigned int i = 0; i < m.state.x.size(); ++i)
    {
      const double X = m.mesh.reference_x[i], Y = m.mesh.reference_y[i];
      m.state.x[i] = c * X - sn * Y + small(random);
      m.state.y[i] = sn * X + c * Y + small(random);
    }
  rebar::RebarPass elements_only = *m.rebar;
  elements_only.bar_joints.n = 0;
  NodalLoads loads;
  loads.resize(m.mesh.n_nodes());
  elements_only.add_forces(m.state, loads, 0.0, 0.0, true);
  double sum_x = 0.0, sum_y = 0.0, largest = 0.0, torque = 0.0;
  for (unsigned int i = 0; i < loads.fx.size(); ++i)
    {
      sum_x += loads.fx[i], sum_y += loads.fy[i];
      torque += m.state.x[i] * loads.fy[i] - m.state.y[i] * loads.fx[i];
      largest = std::max({largest, std::abs(loads.fx[i]), std::abs(loads.fy[i])});
    }
  ASSERT_GT(largest, 1.0);
  EXPECT_LT(std::abs(sum_x), 1e-9 * largest);
  EXPECT_LT(std::abs(sum_y), 1e-9 * largest);
  EXPECT_LT(std::abs(torque), 1e-9 * largest);
  // central differences of the energy against the forces at a few loaded nodes
  unsigned int checked = 0;
  for (unsigned int i = 0; i < loads.fx.size() && checked < 12; ++i)
    {
      if (std::abs(loads.fx[i]) < 1e-3 * largest)
        continue;
      ++checked;
      const double step = 1e-9;
      NodalState plus = m.state, minus = m.state;
      plus.x[i] += step, minus.x[i] -= step;
      const double derivative = (element_energy(*m.rebar, plus) - element_energy(*m.rebar, minus)) / (2 * step);
      EXPECT_NEAR(-derivative, loads.fx[i], 1e-5 * largest) << "node " << i;
    }
  EXPECT_EQ(checked, 12u);
}

TEST(RebarPass, BondedJointIsAStiffPenaltyWithTheStressRatioOfTheElements)
{
  const std::string sections = bar_section("b", " set Start point = 0, 0.05\n set End point = 0.4, 0.05\n");
  auto m = test_support::model_from_text(block_scene("b", sections, true), "penalty");
  const auto &J = m.rebar->bar_joints;
  ASSERT_GT(J.n, 0u);
  // k = A_s (E_s / E_c) p_n / h, p_n = 10 E_c by default
  const double A_s = M_PI * 0.008 * 0.008;
  for (unsigned int j = 0; j < J.n; ++j)
    {
      EXPECT_GT(J.axial_penalty[j], 0.0);
      const double h = 10.0 * A_s * 200e9 / J.axial_penalty[j];
      EXPECT_GT(h, 0.005);
      EXPECT_LT(h, 0.05);
      EXPECT_GT(J.opening_limit[j], 0.0);
      EXPECT_NEAR(J.opening_limit[j], 2.0 * h * 3e6 / 300e9, 1e-15);
    }
  // Separate the two sides of one joint by a rigid shift of the whole right part:
  // the joint's force is k w along the bar and its energy k w^2 / 2.
  rebar::RebarPass p = *m.rebar;
  const unsigned int j = 0;
  NodalState s = m.state;
  const double w = 1e-7; // below the opening limit
  for (unsigned int k = 0; k < 3; ++k)
    s.x[J.node_b[k][j]] += w;
  NodalLoads loads;
  loads.resize(m.mesh.n_nodes());
  p.add_forces(s, loads, 0.0, 0.0, true);
  EXPECT_EQ(p.bar_joints.status[j], rebar::BarJointStatus::bonded);
  EXPECT_NEAR(p.joint_axial_force(j), J.axial_penalty[j] * w, 1e-9 * J.axial_penalty[j] * w);
}

TEST(RebarPass, OpenJointFollowsTheSlipLawAndTheDowel)
{
  // A horizontal bar line of 2 bars; the block rigidly split at one crossed vertical
  // edge: the right part moves by (w, t). The joint there must open and carry
  // N = A sigma(eps(s)), s = (w / 2 / D) K_fc / alpha, and V = 2 V_s(t) across.
  const std::string sections =
    bar_section("b", " set Start point = 0, 0.05\n set End point = 0.4, 0.05\n set Bars in line = 2\n");
  auto m = test_support::model_from_text(block_scene("b", sections, true), "open_joint");
  rebar::RebarPass p = *m.rebar;
  const auto &J = p.bar_joints;
  // the joint on the vertical edge x = 0.2
  int j = -1;
  for (unsigned int k = 0; k < J.n; ++k)
    if (J.edge_node0[k] != J.edge_node1[k] && std::abs(m.mesh.reference_x[J.edge_node0[k]] - 0.2) < 1e-12 &&
        std::abs(m.mesh.reference_x[J.edge_node1[k]] - 0.2) < 1e-12)
      j = k;
  ASSERT_GE(j, 0);
  const double w = 2e-5, t = 1e-5;
  NodalState s = m.state;
  // every triangle right of x = 0.2 moves rigidly
  for (unsigned int e = 0; e < m.mesh.n_triangles; ++e)
    {
      double cx = 0.0;
      for (unsigned int a = 0; a < 3; ++a)
        cx += m.mesh.reference_x[m.mesh.node(e, a)] / 3.0;
      if (cx > 0.2)
        for (unsigned int a = 0; a < 3; ++a)
          s.x[m.mesh.node(e, a)] += w, s.y[m.mesh.node(e, a)] += t;
    }
  NodalLoads loads;
  loads.resize(m.mesh.n_nodes());
  p.add_forces(s, loads, 0.0, 0.0, true);
  ASSERT_EQ(J.status[j], rebar::BarJointStatus::open);
  const auto &bond  = p.bond_laws[J.bond_law[j]];
  const auto &steel = p.steel_laws[J.steel_law[j]];
  rebar::BondSlipState fresh_bond;
  rebar::SteelState    fresh_steel;
  const double strain = bond.strain_at_crack(fresh_bond, bond.normalized_slip(0.5 * w) / J.adjacent_factor[j]);
  const double cap    = bond.dowel_plastic_shear();
  const double dowel  = std::clamp(bond.dowel_shear_force(t), -cap, cap);
  const double sigma  = steel.update(fresh_steel, strain, rebar::axial_yield_factor_from_moment_ratio(std::abs(dowel) / cap));
  const double A      = 2 * M_PI * 0.008 * 0.008;
  EXPECT_GT(strain, 1e-4);
  EXPECT_NEAR(p.joint_axial_force(j), A * sigma, 1e-9 * A * sigma);
  EXPECT_NEAR(J.dowel_force[j], 2 * dowel, 1e-9 * std::abs(dowel));
  EXPECT_NEAR(J.slip[j], 0.5 * w, 1e-15);
  // the alpha of l_cr = h / 2 with h = (A_a + A_b) / L = 0.02 m
  EXPECT_NEAR(J.adjacent_factor[j], rebar::adjacent_crack_factor(0.01, 0.016), 1e-12);
}

namespace
{
  // The bar along y = 0.05 of the 0.4 x 0.1 block crosses an edge every 0.01 m (the
  // vertical edges and the cells' diagonals). `Crack spacing = 0.09`: a crossing pulls
  // out with those within 0.045 m of it when the scene asks for bond zones.
  rebar::RebarPass
  zoned_bar(const std::string &zone, app::Model &m)
  {
    const std::string sections =
      bar_section("b", " set Start point = 0, 0.05\n set End point = 0.4, 0.05\n set Crack spacing = 0.09\n"
                       " set Pull-out zone = " + zone + "\n");
    m = test_support::model_from_text(block_scene("b", sections, true), "zones");
    return *m.rebar;
  }

  // The crossing of the bar with the vertical edge x = X.
  unsigned int
  crossing_at(const rebar::RebarPass &p, const app::Model &m, const double X)
  {
    const auto &J = p.bar_joints;
    for (unsigned int k = 0; k < J.n; ++k)
      if (J.edge_node0[k] != J.edge_node1[k] && std::abs(m.mesh.reference_x[J.edge_node0[k]] - X) < 1e-12 &&
          std::abs(m.mesh.reference_x[J.edge_node1[k]] - X) < 1e-12)
        return k;
    ADD_FAILURE() << "no crossing at x = " << X;
    return 0;
  }

  // The block cut at the vertical lines `cuts` (ascending), each part moved rigidly
  // along x so that the cut at cuts[i] opens by openings[i].
  NodalState
  opened_at(const app::Model &m, const std::vector<double> &cuts, const std::vector<double> &openings)
  {
    NodalState s = m.state;
    for (unsigned int e = 0; e < m.mesh.n_triangles; ++e)
      {
        double cx = 0.0;
        for (unsigned int a = 0; a < 3; ++a)
          cx += m.mesh.reference_x[m.mesh.node(e, a)] / 3.0;
        double shift = 0.0;
        for (unsigned int i = 0; i < cuts.size(); ++i)
          shift += cx > cuts[i] ? openings[i] : 0.0;
        for (unsigned int a = 0; a < 3; ++a)
          s.x[m.mesh.node(e, a)] = m.mesh.reference_x[m.mesh.node(e, a)] + shift;
      }
    return s;
  }

  // N = A sigma(eps(s)) of a fresh crossing for the pull-out S from each face.
  double
  slip_law_force(const rebar::RebarPass &p, const unsigned int j, const double pullout)
  {
    const auto &J = p.bar_joints;
    rebar::BondSlipState fresh_bond;
    rebar::SteelState    fresh_steel;
    const auto &bond = p.bond_laws[J.bond_law[j]];
    const double strain = bond.strain_at_crack(fresh_bond, bond.normalized_slip(pullout) / J.adjacent_factor[j]);
    return J.area[j] * p.steel_laws[J.steel_law[j]].update(fresh_steel, strain, 1.0);
  }
} // namespace

TEST(RebarPass, TheOpenCrossingsOfABondZonePullOutAsOneCrack)
{
  app::Model m;
  rebar::RebarPass zoned = zoned_bar("crack spacing", m);
  const unsigned int a = crossing_at(zoned, m, 0.2), b = crossing_at(zoned, m, 0.24),
                     c = crossing_at(zoned, m, 0.32);
  // the window: the crossings within 0.045 m, 0.16 to 0.24; the paper's: the crossing alone
  EXPECT_EQ(zoned.window_size(a), 9u);
  EXPECT_EQ(zoned.window_size(c), 9u);
  app::Model m_paper;
  const rebar::RebarPass paper = zoned_bar("crossing", m_paper);
  EXPECT_EQ(paper.window_size(a), 1u);

  // a and b, 0.04 m apart, open by w each; c, 0.08 m from b, by w alone
  const double w = 2e-5;
  const NodalState s = opened_at(m, {0.2, 0.24, 0.32}, {w, w, w});
  NodalLoads loads;
  loads.resize(m.mesh.n_nodes());
  zoned.add_forces(s, loads, 0.0, 0.0, true);
  const auto &J = zoned.bar_joints;
  for (const unsigned int j : {a, b, c})
    ASSERT_EQ(J.status[j], rebar::BarJointStatus::open) << j;
  // a and b are one crack of opening 2 w: each carries the law's force at the pull-out w
  const double together = slip_law_force(zoned, a, w), alone = slip_law_force(zoned, c, 0.5 * w);
  EXPECT_GT(together, 1.5 * alone); // the law is stiffer than linear in the slip here
  EXPECT_NEAR(zoned.joint_axial_force(a), together, 1e-9 * together);
  EXPECT_NEAR(zoned.joint_axial_force(b), together, 1e-9 * together);
  EXPECT_NEAR(J.slip[a], w, 1e-15);
  EXPECT_NEAR(zoned.joint_axial_force(c), alone, 1e-9 * alone);
  // the bar's strain at the crack is that of the summed opening
  EXPECT_NEAR(zoned.joint_strain(a), zoned.joint_strain(b), 1e-15);
  EXPECT_GT(zoned.joint_strain(a), 1.5 * zoned.joint_strain(c));
  // momentum: the bar joints' forces sum to zero
  double sum = 0.0, largest = 0.0;
  for (const double f : loads.fx)
    sum += f, largest = std::max(largest, std::abs(f));
  EXPECT_LT(std::abs(sum), 1e-9 * largest);

  // The paper's model: each crossing is its own crack, a carries the law at w / 2.
  rebar::RebarPass per_crossing = paper;
  loads.resize(m.mesh.n_nodes());
  per_crossing.add_forces(s, loads, 0.0, 0.0, true);
  EXPECT_NEAR(per_crossing.joint_axial_force(a), slip_law_force(per_crossing, a, 0.5 * w), 1e-9 * alone);
}

TEST(RebarPass, ATaperedZoneWeighsItsNeighboursByTheirDistance)
{
  // 'tapered crack spacing', l_cr = 0.09 m: crossing k counts in j's zone with the weight
  // 1 - d / l_cr (d their distance along the bar), so the window reaches to 0.09 m.
  app::Model m;
  rebar::RebarPass p = zoned_bar("tapered crack spacing", m);
  const unsigned int a = crossing_at(p, m, 0.2), b = crossing_at(p, m, 0.24), c = crossing_at(p, m, 0.32);
  // 0.11 to 0.29 (the crossings 0.09 m away weigh nothing, or round-off)
  EXPECT_GE(p.window_size(a), 17u);
  EXPECT_LE(p.window_size(a), 19u);
  EXPECT_NEAR(p.window_weight(a, crossing_at(p, m, 0.28)), 1.0 / 9.0, 1e-12);
  const double k_ab = 1.0 - 0.04 / 0.09, k_bc = 1.0 - 0.08 / 0.09;
  EXPECT_NEAR(p.window_weight(a, b), k_ab, 1e-12);
  EXPECT_NEAR(p.window_weight(b, a), k_ab, 1e-12);
  EXPECT_NEAR(p.window_weight(b, c), k_bc, 1e-12);
  EXPECT_EQ(p.window_weight(a, c), 0.0); // 0.12 m apart
  // the time step's bound: the weights of a's window, 1 + 2 (8/9 + 7/9 + ... + 1/9) = 9
  double weight_in_windows = 0.0;
  for (unsigned int k = 0; k < p.bar_joints.n; ++k)
    weight_in_windows += p.window_weight(a, k);
  EXPECT_NEAR(weight_in_windows, 9.0, 1e-12);

  // a, b and c open by w each: W_j = sum_k K_jk w_k, m_j = sum_k K_jk, and each crossing
  // carries N_k = sum_j K_jk F_j(W_j) / m_j
  const double w = 2e-5;
  const NodalState s = opened_at(m, {0.2, 0.24, 0.32}, {w, w, w});
  NodalLoads loads;
  loads.resize(m.mesh.n_nodes());
  p.add_forces(s, loads, 0.0, 0.0, true);
  const double m_a = 1.0 + k_ab, m_b = 1.0 + k_ab + k_bc, m_c = 1.0 + k_bc;
  const double F_a = slip_law_force(p, a, 0.5 * w * m_a), F_b = slip_law_force(p, b, 0.5 * w * m_b),
               F_c = slip_law_force(p, c, 0.5 * w * m_c);
  const double N_a = F_a / m_a + k_ab * F_b / m_b, N_b = k_ab * F_a / m_a + F_b / m_b + k_bc * F_c / m_c,
               N_c = k_bc * F_b / m_b + F_c / m_c;
  EXPECT_NEAR(p.joint_axial_force(a), N_a, 1e-9 * N_a);
  EXPECT_NEAR(p.joint_axial_force(b), N_b, 1e-9 * N_b);
  EXPECT_NEAR(p.joint_axial_force(c), N_c, 1e-9 * N_c);
  EXPECT_NEAR(p.bar_joints.slip[b], 0.5 * w * m_b, 1e-15);
  // the hard zone of the same l_cr takes c out of b's zone and b wholly into a's
  app::Model m_hard;
  rebar::RebarPass hard = zoned_bar("crack spacing", m_hard);
  hard.add_forces(s, loads, 0.0, 0.0, true);
  EXPECT_GT(std::abs(hard.joint_axial_force(b) - p.joint_axial_force(b)), 1e-3 * N_b);
}

TEST(RebarPass, ACycleOfOpeningsInOverlappingBondZonesDoesNoWork)
{
  // Three crossings 0.04 m apart: a with b, b with a and c, c with b (a and c are 0.08 m
  // apart): the windows overlap and differ. Their openings go round a closed cycle in
  // the pre-yield range, where the slip law is reversible but far from linear. A
  // coupling that is the gradient of a potential returns all the work it took; one that
  // is not (each crossing the law at its own window's opening) gains or loses energy
  // in every cycle.
  for (const std::string zone : {"crack spacing", "tapered crack spacing"})
  {
  SCOPED_TRACE(zone);
  app::Model m;
  rebar::RebarPass p = zoned_bar(zone, m);
  const std::vector<double> cuts = {0.2, 0.24, 0.28};
  const double mean = 6e-5, amplitude = 5e-5; // pull-out up to 1.7e-4 m in a's window
  const auto openings = [&](const double angle) {
    // a and b go round a circle, c stays open at the mean: (the loop a non-symmetric
    // coupling gains 6 % of its largest work on, per cycle)
    return std::vector<double>{mean + amplitude * std::cos(angle), mean + amplitude * std::sin(angle), mean};
  };
  NodalLoads loads;
  loads.resize(m.mesh.n_nodes());
  const auto total_work = [&]() {
    double sum = 0.0;
    for (unsigned int j = 0; j < p.bar_joints.n; ++j)
      sum += p.bar_joints.work[j];
    return sum;
  };
  // open the three cracks along a straight path to the cycle's start
  const unsigned int n_steps = 4000;
  for (unsigned int i = 1; i <= 100; ++i)
    {
      std::vector<double> w = openings(0.0);
      for (double &v : w)
        v *= i / 100.0;
      std::fill(loads.fx.begin(), loads.fx.end(), 0.0);
      p.add_forces(opened_at(m, cuts, w), loads, 0.0, 0.0, true);
    }
  for (const double X : cuts)
    ASSERT_EQ(p.bar_joints.status[crossing_at(p, m, X)], rebar::BarJointStatus::open);
  const double at_start = total_work();
  double largest = 0.0, largest_strain = 0.0;
  for (unsigned int i = 1; i <= n_steps; ++i)
    {
      p.add_forces(opened_at(m, cuts, openings(2.0 * M_PI * i / n_steps)), loads, 0.0, 0.0, true);
      largest = std::max(largest, std::abs(total_work() - at_start));
      for (const double X : cuts)
        largest_strain = std::max(largest_strain, p.joint_strain(crossing_at(p, m, X)));
    }
  ASSERT_GT(largest_strain, 5e-4); // 3500 eps against 2 in the law: far from linear
  ASSERT_LT(largest_strain, p.steel_laws[0].yield_strain());
  ASSERT_GT(largest, 1e-3); // J
  EXPECT_LT(std::abs(total_work() - at_start), 1e-5 * largest);
  }
}
