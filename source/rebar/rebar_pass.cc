#include <rc_fdem/rebar/rebar_pass.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace rc_fdem::rebar
{
  namespace
  {
    /**
     * The bar's direction across a joint: the mean of the unit directions (ux, uy) of
     * its elements a and b, normalised; a's own where the bar folds back on itself.
     */
    std::pair<double, double>
    mean_direction(const double *ux, const double *uy, const unsigned int a, const unsigned int b)
    {
      const double sx = ux[a] + ux[b], sy = uy[a] + uy[b];
      const double norm = std::sqrt(sx * sx + sy * sy); // |sum of two unit vectors| <= 2
      if (norm > 0.0)
        return {sx / norm, sy / norm};
      return {ux[a], uy[a]};
    }
  } // namespace

  void
  RebarPass::initialise_state()
  {
    auto &E = elements;
    E.steel.assign(E.n, SteelState{});
    E.stress.assign(E.n, 0.0);
    direction_x.assign(E.n, 1.0);
    direction_y.assign(E.n, 0.0);
    auto &J = bar_joints;
    J.status.assign(J.n, BarJointStatus::bonded);
    J.steel.assign(J.n, SteelState{});
    J.bond.assign(J.n, BondSlipState{});
    for (auto *v : {&J.gap_x, &J.gap_y, &J.resist_x, &J.resist_y, &J.work, &J.work_at_opening,
                    &J.slip, &J.dowel_force})
      v->assign(J.n, 0.0);
    for (auto *v : {&gap_x_now, &gap_y_now, &opening_now, &window_share, &force_x_now, &force_y_now,
                    &along_x_now, &along_y_now,
                    &energy_now})
      v->assign(J.n, 0.0);
    pulls_out.assign(J.n, 0);
    build_windows();
  }

  void
  RebarPass::build_windows()
  {
    auto &J = bar_joints;
    J.window_begin.assign(1, 0);
    J.window_member.clear();
    J.window_weight.clear();
    const bool zoned = J.position.size() == J.n && J.zone_reach.size() == J.n && J.bar_copy.size() == J.n;
    const bool any_taper = zoned && J.zone_tapered.size() == J.n &&
                           std::any_of(J.zone_tapered.begin(), J.zone_tapered.end(), [](auto t) { return t != 0; });
    const double largest_reach =
      zoned && J.n > 0 ? *std::max_element(J.zone_reach.begin(), J.zone_reach.end()) : 0.0;
    // a tapered window reaches twice as far, its weight falling linearly to zero there
    const double scan = any_taper ? 2.0 : 1.0;
    const auto weight = [&](const unsigned int j, const unsigned int k) {
      if (J.bar_copy[k] != J.bar_copy[j] || !(J.zone_reach[j] > 0.0) || !(J.zone_reach[k] > 0.0))
        return 0.0;
      const double distance = std::abs(J.position[k] - J.position[j]);
      const double reach    = J.zone_reach[j] + J.zone_reach[k];
      if (any_taper && (J.zone_tapered[j] || J.zone_tapered[k]))
        return distance < 2.0 * reach ? 1.0 - distance / (2.0 * reach) : 0.0;
      return distance <= reach ? 1.0 : 0.0;
    };
    // within a bar the crossings are in order of position: scan outwards from j as far as
    // its own reach plus the largest, members in index order (the order of the sums)
    for (unsigned int j = 0; j < J.n; ++j)
      {
        if (zoned)
          {
            unsigned int first = j;
            while (first > 0 && J.bar_copy[first - 1] == J.bar_copy[j] &&
                   J.position[j] - J.position[first - 1] <= scan * (J.zone_reach[j] + largest_reach))
              --first;
            unsigned int last = j + 1;
            while (last < J.n && J.bar_copy[last] == J.bar_copy[j] &&
                   J.position[last] - J.position[j] <= scan * (J.zone_reach[j] + largest_reach))
              ++last;
            for (unsigned int k = first; k < last; ++k)
              if (const double w = k == j ? 1.0 : weight(j, k); w > 0.0)
                J.window_member.push_back(k), J.window_weight.push_back(w);
          }
        else
          J.window_member.push_back(j), J.window_weight.push_back(1.0);
        J.window_begin.push_back(J.window_member.size());
      }
  }

  double
  RebarPass::window_weight(const unsigned int j, const unsigned int k) const
  {
    const auto &J = bar_joints;
    for (unsigned int i = J.window_begin[j]; i < J.window_begin[j + 1]; ++i)
      if (J.window_member[i] == k)
        return J.window_weight[i];
    return 0.0;
  }

  void
  RebarPass::add_forces(const NodalState &state, NodalLoads &loads, const double, const double,
                        const bool with_energy)
  {
    const double *x  = state.x.data(), *y = state.y.data();
    double       *fx = loads.fx.data(), *fy = loads.fy.data();
    // The bars' nodes lie along the beam, and the other thread moved half of them in the
    // last step: fetching a few elements ahead lets those misses overlap.
    constexpr unsigned int prefetch_distance = 8;
    const auto fetch_node = [&](const unsigned int v) {
      __builtin_prefetch(x + v), __builtin_prefetch(y + v);
      __builtin_prefetch(fx + v, 1), __builtin_prefetch(fy + v, 1);
    };

    // Bar elements: stretch of the parent triangle along the bar, N = A sigma(l/L - 1),
    // nodal forces -N c_a u = -dW/dx_a with W the bar's energy at frozen plastic state.
    auto &E = elements;
    double element_stored = 0.0, element_dissipated = 0.0, element_plastic = 0.0;
    unsigned int yielded = 0, ruptured = 0;
    for (unsigned int e = 0; e < E.n; ++e)
      {
        if (const unsigned int k = e + prefetch_distance; k < E.n)
          for (const unsigned int v : {E.node[0][k], E.node[1][k], E.node[2][k]})
            fetch_node(v);
        const unsigned int n0 = E.node[0][e], n1 = E.node[1][e], n2 = E.node[2][e];
        const double c0 = E.weight_change[0][e], c1 = E.weight_change[1][e], c2 = E.weight_change[2][e];
        const double lx = c0 * x[n0] + c1 * x[n1] + c2 * x[n2];
        const double ly = c0 * y[n0] + c1 * y[n1] + c2 * y[n2];
        const double l  = std::sqrt(lx * lx + ly * ly); // (lengths of metres: no overflow to guard)
        const SteelLaw &law = steel_laws[E.steel_law[e]];
        const double sigma  = law.update(E.steel[e], l / E.length[e] - 1.0);
        E.stress[e]         = sigma;
        if (l > 0.0) // a collapsed triangle keeps the last direction
          direction_x[e] = lx / l, direction_y[e] = ly / l;
        const double N  = E.area[e] * sigma;
        const double Nx = N * direction_x[e], Ny = N * direction_y[e];
        fx[n0] -= c0 * Nx, fy[n0] -= c0 * Ny;
        fx[n1] -= c1 * Nx, fy[n1] -= c1 * Ny;
        fx[n2] -= c2 * Nx, fy[n2] -= c2 * Ny;
        if (with_energy)
          {
            const double volume = E.area[e] * E.length[e];
            element_stored += volume * law.elastic_energy_density(E.steel[e]);
            element_dissipated += volume * SteelLaw::dissipated_work(E.steel[e]);
            element_plastic += volume * E.steel[e].plastic_work;
            yielded += E.steel[e].plastic_strain != 0.0;
            ruptured += E.steel[e].ruptured;
          }
      }

    // Bar joints: force R on side A, -R on side B, R from the gap g = x_B - x_A. Three
    // sweeps: the gaps and which cracks are open; the slip law of each open crossing at
    // its bond window's summed opening; the forces, in joint order.
    auto &J = bar_joints;
    for (unsigned int j = 0; j < J.n; ++j)
      {
        if (const unsigned int k = j + prefetch_distance; k < J.n)
          for (unsigned int c = 0; c < 3; ++c)
            fetch_node(J.node_a[c][k]), fetch_node(J.node_b[c][k]);
        double ax = 0.0, ay = 0.0, bx = 0.0, by = 0.0;
        for (unsigned int k = 0; k < 3; ++k)
          {
            ax += J.weight_a[k][j] * x[J.node_a[k][j]], ay += J.weight_a[k][j] * y[J.node_a[k][j]];
            bx += J.weight_b[k][j] * x[J.node_b[k][j]], by += J.weight_b[k][j] * y[J.node_b[k][j]];
          }
        const double gx = bx - ax, gy = by - ay;
        gap_x_now[j] = gx, gap_y_now[j] = gy;
        double rx = 0.0, ry = 0.0, energy = 0.0;
        pulls_out[j] = 0;
        if (J.status[j] != BarJointStatus::broken)
          {
            const auto [ux, uy] = crossing_direction(j);
            along_x_now[j] = ux, along_y_now[j] = uy;
            const double w = gx * ux + gy * uy; // opening along the bar
            if (J.status[j] == BarJointStatus::bonded)
              {
                // The concrete joint there has reached its strength once its normal
                // opening passes delta_t: from then on the crack is open for good.
                double opening = w;
                const unsigned int e0 = J.edge_node0[j], e1 = J.edge_node1[j];
                if (e0 != e1)
                  {
                    const double dx = x[e1] - x[e0], dy = y[e1] - y[e0];
                    const double len = std::sqrt(dx * dx + dy * dy);
                    if (len > 0.0)
                      opening = (gx * dy - gy * dx) / len; // outward normal of side A's edge
                  }
                if (opening > J.opening_limit[j])
                  J.status[j] = BarJointStatus::open, J.work_at_opening[j] = J.work[j];
              }
            if (J.status[j] == BarJointStatus::bonded)
              {
                const double vx = -uy, vy = ux;
                const double t  = gx * vx + gy * vy; // transverse displacement
                const double N = J.axial_penalty[j] * w, V = J.transverse_penalty[j] * t;
                energy = 0.5 * (N * w + V * t);
                rx = N * ux + V * vx, ry = N * uy + V * vy;
              }
            else
              opening_now[j] = w, pulls_out[j] = 1;
          }
        force_x_now[j] = rx, force_y_now[j] = ry, energy_now[j] = energy;
      }

    // The open crossings of a bond window pull out as one crack of their summed opening
    // W_j: the slip law of crossing j (its own steel and bond state) gives the force
    // F_j(W_j), and each of the window's m_j crossings carries the share F_j / m_j of it.
    // The forces are then the gradient of Psi = sum_j psi_j(W_j) / m_j, psi_j' = F_j
    // (doc/theory/reinforcement.md 5.9): symmetric, so no cycle of openings gains energy.
    for (unsigned int j = 0; j < J.n; ++j)
      {
        if (!pulls_out[j])
          continue;
        double W = 0.0, m = 0.0; // the weighted sum of the openings and of the weights
        for (unsigned int i = J.window_begin[j]; i < J.window_begin[j + 1]; ++i)
          if (const unsigned int k = J.window_member[i]; pulls_out[k])
            W += J.window_weight[i] * opening_now[k], m += J.window_weight[i];
        const double ux = along_x_now[j], uy = along_y_now[j];
        const double t  = gap_y_now[j] * ux - gap_x_now[j] * uy; // transverse displacement
        const BondSlipLaw &bond  = bond_laws[J.bond_law[j]];
        const SteelLaw    &steel = steel_laws[J.steel_law[j]];
        // pull-out from each face: half the opening along the bar; slip of an isolated
        // crack: the measured one over alpha (eq. 12)
        const double pullout = 0.5 * W;
        const double slip    = bond.normalized_slip(pullout) / J.adjacent_factor[j];
        const double strain  = bond.strain_at_crack(J.bond[j], slip);
        const double cap     = bond.dowel_plastic_shear();
        const double dowel   = std::clamp(bond.dowel_shear_force(t), -cap, cap);
        const double factor  = axial_yield_factor_from_moment_ratio(std::abs(dowel) / cap, J.yield_weight[j]);
        const double sigma   = steel.update(J.steel[j], strain, factor);
        J.slip[j]            = pullout;
        if (J.steel[j].ruptured)
          J.status[j] = BarJointStatus::broken, J.dowel_force[j] = 0.0, window_share[j] = 0.0;
        else
          window_share[j] = J.area[j] * sigma / m, J.dowel_force[j] = J.count[j] * dowel;
      }

    double joint_stored = 0.0, joint_work = 0.0, largest_strain = 0.0;
    unsigned int open = 0, broken = 0, joints_yielded = 0;
    for (unsigned int j = 0; j < J.n; ++j)
      {
        double rx = force_x_now[j], ry = force_y_now[j];
        if (pulls_out[j] && J.status[j] != BarJointStatus::broken)
          {
            double N = 0.0; // the sum of the shares of the windows that hold j
            for (unsigned int i = J.window_begin[j]; i < J.window_begin[j + 1]; ++i)
              if (const unsigned int k = J.window_member[i]; pulls_out[k])
                N += J.window_weight[i] * window_share[k];
            const double V  = J.dowel_force[j];
            const double ux = along_x_now[j], uy = along_y_now[j];
            rx = N * ux - V * uy, ry = N * uy + V * ux;
          }
        const double gx = gap_x_now[j], gy = gap_y_now[j];
        // work done on the joint in this step, trapezoidal like the integrator's
        J.work[j] += 0.5 * ((J.resist_x[j] + rx) * (gx - J.gap_x[j]) + (J.resist_y[j] + ry) * (gy - J.gap_y[j]));
        J.gap_x[j] = gx, J.gap_y[j] = gy, J.resist_x[j] = rx, J.resist_y[j] = ry;
        for (unsigned int k = 0; k < 3; ++k)
          {
            fx[J.node_a[k][j]] += J.weight_a[k][j] * rx, fy[J.node_a[k][j]] += J.weight_a[k][j] * ry;
            fx[J.node_b[k][j]] -= J.weight_b[k][j] * rx, fy[J.node_b[k][j]] -= J.weight_b[k][j] * ry;
          }
        if (with_energy)
          {
            // Recoverable: the penalty energy while bonded; after opening the work done
            // on the pre-yield (reversible) slip law; everything else is dissipated.
            double energy = energy_now[j];
            if (J.status[j] == BarJointStatus::open)
              {
                ++open;
                if (J.bond[j].max_strain <= steel_laws[J.steel_law[j]].yield_strain() &&
                    J.steel[j].plastic_strain == 0.0)
                  energy = std::max(0.0, J.work[j] - J.work_at_opening[j]);
              }
            broken += J.status[j] == BarJointStatus::broken;
            joints_yielded += J.steel[j].plastic_strain != 0.0;
            if (J.status[j] != BarJointStatus::bonded)
              largest_strain = std::max(largest_strain, J.steel[j].strain);
            joint_stored += energy;
            joint_work += J.work[j];
          }
      }

    if (with_energy)
      {
        stored       = element_stored + joint_stored;
        dissipated   = element_dissipated + (joint_work - joint_stored);
        plastic_work = element_plastic;
        joint_dissipated = joint_work - joint_stored;
        n_yielded = yielded, n_ruptured = ruptured, n_open = open, n_broken = broken;
        n_joints_yielded = joints_yielded, largest_crack_strain = largest_strain;
      }
  }

  void
  RebarPass::history_names(std::vector<std::string> &names) const
  {
    for (const char *n : {"bar_stored_J", "bar_dissipated_J", "bar_plastic_work_J",
                          "bar_joint_dissipated_J", "bar_elements_yielded", "bar_elements_ruptured",
                          "bar_joints_open", "bar_joints_yielded", "bar_joints_broken",
                          "bar_largest_crack_strain"})
      names.emplace_back(n);
    for (const auto &name : bar_names)
      names.push_back("bar_" + name + "_largest_crack_strain");
    for (const auto &p : probes)
      {
        names.push_back(p.name + "_element_strain");
        names.push_back(p.name + "_crack_strain");
        names.push_back(p.name + "_crack_force_N");
      }
  }

  void
  RebarPass::history_values(std::vector<double> &values) const
  {
    values.insert(values.end(), {stored, dissipated, plastic_work, joint_dissipated,
                                 double(n_yielded), double(n_ruptured), double(n_open),
                                 double(n_joints_yielded), double(n_broken), largest_crack_strain});
    // per bar entry: a scan of the bar joints, only when a history row is written
    const std::size_t first = values.size();
    values.resize(first + bar_names.size(), 0.0);
    for (unsigned int j = 0; j < bar_joints.n; ++j)
      if (bar_joints.status[j] != BarJointStatus::bonded)
        values[first + bar_joints.bar[j]] = std::max(values[first + bar_joints.bar[j]], bar_joints.steel[j].strain);
    for (const auto &p : probes)
      {
        values.push_back(elements.steel[p.element].strain);
        values.push_back(p.joint >= 0 ? joint_strain(p.joint) : elements.steel[p.element].strain);
        values.push_back(p.joint >= 0 ? joint_axial_force(p.joint) : 0.0);
      }
  }

  std::pair<double, double>
  RebarPass::crossing_direction(const unsigned int j) const
  {
    return mean_direction(direction_x.data(), direction_y.data(), bar_joints.element_a[j],
                          bar_joints.element_b[j]);
  }

  double
  RebarPass::joint_axial_force(const unsigned int j) const
  {
    const auto &J        = bar_joints;
    const auto [ux, uy]  = crossing_direction(j);
    return J.resist_x[j] * ux + J.resist_y[j] * uy;
  }

  void
  RebarPass::add_stiffness_terms(std::vector<RankOneStiffness> &terms, const std::vector<double> &X,
                                 const std::vector<double> &Y) const
  {
    const auto &E = elements;
    std::vector<double> ux(E.n), uy(E.n); // reference direction of each element
    for (unsigned int e = 0; e < E.n; ++e)
      {
        double lx = 0.0, ly = 0.0;
        for (unsigned int a = 0; a < 3; ++a)
          lx += E.weight_change[a][e] * X[E.node[a][e]], ly += E.weight_change[a][e] * Y[E.node[a][e]];
        const double l = std::sqrt(lx * lx + ly * ly);
        ux[e] = lx / l, uy[e] = ly / l;
        // axial E_s A / L on the elongation u . sum_a w_a x_a
        RankOneStiffness t;
        t.n_nodes = 3;
        t.k       = steel_laws[E.steel_law[e]].elastic_modulus() * E.area[e] / E.length[e];
        for (unsigned int a = 0; a < 3; ++a)
          t.node[a] = E.node[a][e], t.gx[a] = E.weight_change[a][e] * ux[e],
          t.gy[a] = E.weight_change[a][e] * uy[e];
        terms.push_back(t);
      }
    const auto &J = bar_joints;
    for (unsigned int j = 0; j < J.n; ++j)
      {
        const BondSlipLaw &bond = bond_laws[J.bond_law[j]];
        const double E_s = steel_laws[J.steel_law[j]].elastic_modulus();
        // d N / d w of the open joint at zero slip: A E_s (1/2) K_fc / (2 D alpha); in a
        // bond window of m crossings the coupled stiffness is at most m times that on
        // each crossing's own opening (Cauchy-Schwarz on the summed opening). The weights
        // are symmetric, so a crossing's weight in the windows that hold it is the sum
        // over its own window.
        double weight_in_windows = 0.0;
        for (unsigned int i = J.window_begin[j]; i < J.window_begin[j + 1]; ++i)
          weight_in_windows += J.window_weight[i];
        const double slip_tangent = weight_in_windows * J.area[j] * E_s * bond.strength_factor_kfc() /
                                    (4.0 * bond.bar_diameter() * J.adjacent_factor[j]);
        // along the bar: the bonded penalty or the open joint's slip tangent; across it: the
        // bonded penalty or the dowels
        // (the reference directions: the bound is taken on the undeformed bars)
        const auto [vx, vy] = mean_direction(ux.data(), uy.data(), J.element_a[j], J.element_b[j]);
        const double directions[2][3] = {
          {vx, vy, std::max(J.axial_penalty[j], slip_tangent)},
          {-vy, vx, std::max(J.transverse_penalty[j], J.count[j] * bond.dowel_shear_stiffness())}};
        for (const auto &[dx, dy, k] : directions)
          {
            // the gap x_B - x_A along (dx, dy)
            RankOneStiffness t;
            t.n_nodes = 6;
            t.k       = k;
            for (unsigned int a = 0; a < 3; ++a)
              {
                t.node[a]     = J.node_a[a][j], t.gx[a] = -J.weight_a[a][j] * dx, t.gy[a] = -J.weight_a[a][j] * dy;
                t.node[3 + a] = J.node_b[a][j], t.gx[3 + a] = J.weight_b[a][j] * dx,
                t.gy[3 + a] = J.weight_b[a][j] * dy;
              }
            terms.push_back(t);
          }
      }
  }

  double
  RebarPass::element_state(const unsigned int e) const
  {
    return elements.steel[e].ruptured ? 2.0 : elements.steel[e].plastic_strain != 0.0 ? 1.0 : 0.0;
  }

  double
  RebarPass::joint_strain(const unsigned int j) const
  {
    const auto &J = bar_joints;
    if (J.status[j] != BarJointStatus::bonded)
      return J.steel[j].strain;
    return 0.5 * (elements.steel[J.element_a[j]].strain + elements.steel[J.element_b[j]].strain);
  }
  void
  RebarPass::save(checkpoint::CheckpointWriter &file, const std::string &prefix) const
  {
    checkpoint::Scope out(file, prefix);
    const auto       &E = elements;
    const auto       &J = bar_joints;
    out.write("element_steel", E.steel);
    out.write("element_stress", E.stress);
    out.write("direction_x", direction_x);
    out.write("direction_y", direction_y);
    out.write("joint_status", J.status);
    out.write("joint_steel", J.steel);
    out.write("joint_bond", J.bond);
    out.write("joint_gap_x", J.gap_x);
    out.write("joint_gap_y", J.gap_y);
    out.write("joint_resist_x", J.resist_x);
    out.write("joint_resist_y", J.resist_y);
    out.write("joint_work", J.work);
    out.write("joint_work_at_opening", J.work_at_opening);
    out.write("joint_slip", J.slip);
    out.write("joint_dowel_force", J.dowel_force);
    out.write("energies", std::vector<double>{stored, dissipated, plastic_work, joint_dissipated,
                                              largest_crack_strain});
    out.write("counts", std::vector<unsigned int>{n_yielded, n_ruptured, n_open, n_broken, n_joints_yielded});
  }

  void
  RebarPass::load(const checkpoint::CheckpointReader &file, const std::string &prefix)
  {
    const checkpoint::Scope in(file, prefix);
    auto                   &E = elements;
    auto                   &J = bar_joints;
    in.read_sized("element_steel", E.steel, E.n);
    in.read_sized("element_stress", E.stress, E.n);
    in.read_sized("direction_x", direction_x, E.n);
    in.read_sized("direction_y", direction_y, E.n);
    in.read_sized("joint_status", J.status, J.n);
    in.read_sized("joint_steel", J.steel, J.n);
    in.read_sized("joint_bond", J.bond, J.n);
    in.read_sized("joint_gap_x", J.gap_x, J.n);
    in.read_sized("joint_gap_y", J.gap_y, J.n);
    in.read_sized("joint_resist_x", J.resist_x, J.n);
    in.read_sized("joint_resist_y", J.resist_y, J.n);
    in.read_sized("joint_work", J.work, J.n);
    in.read_sized("joint_work_at_opening", J.work_at_opening, J.n);
    in.read_sized("joint_slip", J.slip, J.n);
    in.read_sized("joint_dowel_force", J.dowel_force, J.n);
    std::vector<double> e;
    in.read_sized("energies", e, 5);
    stored = e[0], dissipated = e[1], plastic_work = e[2], joint_dissipated = e[3], largest_crack_strain = e[4];
    std::vector<unsigned int> c;
    in.read_sized("counts", c, 5);
    n_yielded = c[0], n_ruptured = c[1], n_open = c[2], n_broken = c[3], n_joints_yielded = c[4];
  }
} // namespace rc_fdem::rebar
