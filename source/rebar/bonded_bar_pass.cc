#include <rc_fdem/base/text_format.h>
#include <rc_fdem/rebar/bonded_bar_pass.h>

#include <algorithm>
#include <cmath>

namespace rc_fdem::rebar
{
  void
  BondedBarPass::initialise_state()
  {
    auto &N = nodes;
    N.x = N.reference_x, N.y = N.reference_y;
    N.vx.assign(N.n, 0.0), N.vy.assign(N.n, 0.0);
    N.bond.assign(N.n, BondStressState{});
    N.held_x.resize(N.n, 0), N.held_y.resize(N.n, 0);
    N.inverse_mass_x.resize(N.n), N.inverse_mass_y.resize(N.n);
    for (unsigned int i = 0; i < N.n; ++i)
      N.inverse_mass_x[i] = N.held_x[i] ? 0.0 : 1.0 / N.mass[i],
      N.inverse_mass_y[i] = N.held_y[i] ? 0.0 : 1.0 / N.mass[i];
    segments.steel.assign(segments.n, SteelState{});
    kinks.plastic_angle.assign(kinks.n, 0.0);
    kinks.plastic_work.assign(kinks.n, 0.0);
    force_x.assign(N.n, 0.0), force_y.assign(N.n, 0.0);
  }

  void
  BondedBarPass::add_forces(const NodalState &state, NodalLoads &loads, const double, const double dt,
                            const bool with_energy)
  {
    auto         &N  = nodes;
    const double *cx = state.x.data(), *cy = state.y.data();
    double       *lx = loads.fx.data(), *ly = loads.fy.data();
    double       *fx = force_x.data(), *fy = force_y.data();

    // the bars' weight
    for (unsigned int i = 0; i < N.n; ++i)
      fx[i] = N.mass[i] * gravity_x, fy[i] = N.mass[i] * gravity_y;

    // Steel segments: N = A sigma(l / L - 1) along the current chord.
    auto        &S             = segments;
    double       steel_energy  = 0.0, steel_lost = 0.0, strain_max = 0.0;
    unsigned int yielded = 0, ruptured = 0;
    for (unsigned int k = 0; k < S.n; ++k)
      {
        const unsigned int a = S.node0[k], b = S.node1[k];
        const double       dx = N.x[b] - N.x[a], dy = N.y[b] - N.y[a];
        const double       l  = std::sqrt(dx * dx + dy * dy);
        const SteelLaw    &law    = steel_laws[S.steel_law[k]];
        const double       stress = law.update(S.steel[k], l / S.length[k] - 1.0);
        const double       f      = stress * S.area[k] / l;
        fx[a] += f * dx, fy[a] += f * dy;
        fx[b] -= f * dx, fy[b] -= f * dy;
        if (with_energy)
          {
            const double volume = S.area[k] * S.length[k];
            steel_energy += law.elastic_energy_density(S.steel[k]) * volume;
            steel_lost += SteelLaw::dissipated_work(S.steel[k]) * volume;
            strain_max = std::max(strain_max, S.steel[k].strain);
            yielded += S.steel[k].plastic_strain != 0.0 && !S.steel[k].ruptured;
            ruptured += S.steel[k].ruptured;
          }
      }

    // Bending at the interior nodes: M = k (psi - psi_p), |M| <= M_p, with the turn from the
    // segment a before to the segment b after measured as psi = 2 tan(theta / 2) =
    // 2 (a x b) / (|a| |b| + a . b) (theta to third order, smooth, and without the atan2
    // that theta itself costs); forces -M d psi / dx, so that 1/2 k (psi - psi_p)^2 is the
    // springs' energy.
    auto  &K              = kinks;
    double bending_energy = 0.0, bending_lost = 0.0;
    for (unsigned int k = 0; k < K.n; ++k)
      {
        if (S.steel[K.segment_before[k]].ruptured || S.steel[K.segment_after[k]].ruptured)
          continue;
        const unsigned int p = K.node_before[k], i = K.node[k], q = K.node_after[k];
        const double       ax = N.x[i] - N.x[p], ay = N.y[i] - N.y[p];
        const double       bx = N.x[q] - N.x[i], by = N.y[q] - N.y[i];
        const double       a2 = ax * ax + ay * ay, b2 = bx * bx + by * by;
        const double       c = ax * by - ay * bx, L = std::sqrt(a2 * b2);
        const double       D = L + ax * bx + ay * by;
        const double       psi = 2.0 * c / D;
        double             M   = K.stiffness[k] * (psi - K.plastic_angle[k]);
        if (std::abs(M) > K.plastic_moment[k])
          {
            const double old_angle = K.plastic_angle[k];
            const double limit     = M > 0.0 ? K.plastic_moment[k] : -K.plastic_moment[k];
            K.plastic_angle[k]     = psi - limit / K.stiffness[k];
            K.plastic_work[k] += limit * (K.plastic_angle[k] - old_angle);
            M = limit;
          }
        // d psi / d a and d psi / d b, times M
        const double f   = 2.0 * M / (D * D);
        const double ra  = L / a2, rb = L / b2;
        const double dax = f * (by * D - c * (bx + ra * ax)), day = f * (-bx * D - c * (by + ra * ay));
        const double dbx = f * (-ay * D - c * (ax + rb * bx)), dby = f * (ax * D - c * (ay + rb * by));
        fx[q] -= dbx, fy[q] -= dby;
        fx[p] += dax, fy[p] += day;
        fx[i] -= dax - dbx, fy[i] -= day - dby;
        if (with_energy)
          {
            const double e = M / K.stiffness[k];
            bending_energy += 0.5 * K.stiffness[k] * e * e;
            bending_lost += K.plastic_work[k];
          }
      }

    // Bond: the node against its point of the concrete, along the bar (the bond law on
    // the slip) and across it (the foundation).
    double bond_energy = 0.0, bond_lost = 0.0, slip_max = 0.0;
    for (unsigned int i = 0; i < N.n; ++i)
      {
        // the bar's direction as the host triangle carries it, F T / |F T|: it depends on
        // the concrete only, so the node's bond force is the gradient of its potential (a
        // direction taken from the bar's own nodes makes the force follow the node and can
        // flutter where the slip is large)
        const unsigned int h0 = N.host_node[0][i], h1 = N.host_node[1][i], h2 = N.host_node[2][i];
        double             tx = N.host_direction[0][i] * (cx[h1] - cx[h0]) + N.host_direction[1][i] * (cx[h2] - cx[h0]);
        double             ty = N.host_direction[0][i] * (cy[h1] - cy[h0]) + N.host_direction[1][i] * (cy[h2] - cy[h0]);
        const double       tl = std::sqrt(tx * tx + ty * ty);
        tx /= tl, ty /= tl;
        const double       w0 = N.host_weight[0][i], w1 = N.host_weight[1][i], w2 = N.host_weight[2][i];
        const double       rx = N.x[i] - (w0 * cx[h0] + w1 * cx[h1] + w2 * cx[h2]);
        const double       ry = N.y[i] - (w0 * cy[h0] + w1 * cy[h1] + w2 * cy[h2]);
        const double       s  = rx * tx + ry * ty;   // slip along the bar
        const double       u  = -rx * ty + ry * tx;  // across it
        const BondStressSlipLaw &law = bond_laws[N.bond_law[i]];
        const double along  = law.update(N.bond[i], s) * N.bond_area[i];
        const double across = N.foundation_stiffness[i] * u;
        const double gx = along * tx - across * ty, gy = along * ty + across * tx;
        fx[i] -= gx, fy[i] -= gy;
        lx[h0] += w0 * gx, ly[h0] += w0 * gy;
        lx[h1] += w1 * gx, ly[h1] += w1 * gy;
        lx[h2] += w2 * gx, ly[h2] += w2 * gy;
        if (with_energy)
          {
            bond_energy += law.elastic_energy_density(N.bond[i]) * N.bond_area[i] +
                           0.5 * N.foundation_stiffness[i] * u * u;
            bond_lost += N.bond[i].dissipated * N.bond_area[i];
            slip_max = std::max(slip_max, std::abs(s));
          }
      }

    // The bar nodes' leapfrog step, x(n) -> x(n + 1); the energies at x(n) use
    // v(n) = (v(n - 1/2) + v(n + 1/2)) / 2, as the solver's.
    double kinetic_now = 0.0, potential = 0.0;
    for (unsigned int i = 0; i < N.n; ++i)
      {
        const double vx_old = N.vx[i], vy_old = N.vy[i];
        N.vx[i] += dt * fx[i] * N.inverse_mass_x[i];
        N.vy[i] += dt * fy[i] * N.inverse_mass_y[i];
        if (with_energy)
          {
            const double mx = 0.5 * (vx_old + N.vx[i]), my = 0.5 * (vy_old + N.vy[i]);
            kinetic_now += 0.5 * N.mass[i] * (mx * mx + my * my);
            potential -= N.mass[i] * (gravity_x * (N.x[i] - N.reference_x[i]) +
                                      gravity_y * (N.y[i] - N.reference_y[i]));
          }
        N.x[i] += dt * N.vx[i];
        N.y[i] += dt * N.vy[i];
      }

    if (with_energy)
      {
        kinetic = kinetic_now, steel_elastic = steel_energy, bond_elastic = bond_energy;
        bending_elastic = bending_energy;
        steel_dissipated = steel_lost, bond_dissipated = bond_lost, bending_dissipated = bending_lost;
        stored     = kinetic + steel_elastic + bond_elastic + bending_elastic + potential;
        dissipated = steel_dissipated + bond_dissipated + bending_dissipated;
        n_yielded = yielded, n_ruptured = ruptured;
        largest_strain = strain_max, largest_slip = slip_max;
      }
  }

  double
  BondedBarPass::stop_own_nodes(const double dt)
  {
    auto  &N      = nodes;
    double energy = 0.0;
    for (unsigned int i = 0; i < N.n; ++i)
      {
        energy += 0.5 * N.mass[i] * (N.vx[i] * N.vx[i] + N.vy[i] * N.vy[i]);
        N.x[i] -= 0.5 * dt * N.vx[i], N.y[i] -= 0.5 * dt * N.vy[i];
        N.vx[i] = N.vy[i] = 0.0;
      }
    return energy;
  }

  double
  BondedBarPass::critical_time_step() const
  {
    const auto         &N = nodes;
    std::vector<double> row(N.n, 0.0);
    for (unsigned int k = 0; k < segments.n; ++k)
      {
        const double E   = steel_laws[segments.steel_law[k]].elastic_modulus();
        const double kax = E * segments.area[k] / segments.length[k];
        row[segments.node0[k]] += 2.0 * kax, row[segments.node1[k]] += 2.0 * kax;
      }
    for (unsigned int k = 0; k < kinks.n; ++k)
      {
        // K = k g g^T with |g| at the ends 1 / L and at the middle up to 1 / L_a + 1 / L_b;
        // a component's row sum is k |g_j| (sum of all |g| components, each <= sqrt 2 |g|)
        const double inv_a = 1.0 / segments.length[kinks.segment_before[k]];
        const double inv_b = 1.0 / segments.length[kinks.segment_after[k]];
        const double total = std::sqrt(2.0) * 2.0 * (inv_a + inv_b);
        row[kinks.node_before[k]] += kinks.stiffness[k] * inv_a * total;
        row[kinks.node_after[k]] += kinks.stiffness[k] * inv_b * total;
        row[kinks.node[k]] += kinks.stiffness[k] * (inv_a + inv_b) * total;
      }
    double omega2 = 0.0;
    for (unsigned int i = 0; i < N.n; ++i)
      {
        const double bond = bond_laws[N.bond_law[i]].largest_tangent() * N.bond_area[i];
        row[i] += std::max(bond, N.foundation_stiffness[i]);
        omega2 = std::max(omega2, row[i] / N.mass[i]);
      }
    return omega2 > 0.0 ? 2.0 / std::sqrt(omega2) : std::numeric_limits<double>::infinity();
  }

  void
  BondedBarPass::add_concrete_stiffness(std::vector<double> &per_node) const
  {
    const auto &N = nodes;
    for (unsigned int i = 0; i < N.n; ++i)
      {
        const double k = std::max(bond_laws[N.bond_law[i]].largest_tangent() * N.bond_area[i],
                                  N.foundation_stiffness[i]);
        for (unsigned int a = 0; a < 3; ++a)
          per_node[N.host_node[a][i]] += 2.0 * k * N.host_weight[a][i];
      }
  }

  void
  BondedBarPass::history_names(std::vector<std::string> &names) const
  {
    for (const char *n : {"bonded_bar_kinetic", "bonded_bar_steel_elastic", "bonded_bar_bond_elastic",
                          "bonded_bar_bending_elastic", "bonded_bar_steel_dissipated",
                          "bonded_bar_bond_dissipated", "bonded_bar_bending_dissipated",
                          "bonded_bar_largest_strain", "bonded_bar_largest_slip"})
      names.emplace_back(n);
  }

  void
  BondedBarPass::history_values(std::vector<double> &values) const
  {
    for (const double v : {kinetic, steel_elastic, bond_elastic, bending_elastic, steel_dissipated,
                           bond_dissipated, bending_dissipated, largest_strain, largest_slip})
      values.push_back(v);
  }

  std::string
  BondedBarPass::report() const
  {
    std::string out = format("bonded bars: %u nodes, %u segments (%u yielded, %u ruptured), largest strain "
                             "%.3g, largest slip %.3g mm",
                             nodes.n, segments.n, n_yielded, n_ruptured, largest_strain, largest_slip * 1e3);
    // where the bars broke (the first few), so that a rupture can be found in the pictures
    unsigned int listed = 0;
    for (unsigned int k = 0; k < segments.n && listed < 4; ++k)
      if (segments.steel[k].ruptured)
        {
          const unsigned int a = segments.node0[k], b = segments.node1[k];
          out += format("%s %s at (%.3f, %.3f) m", listed == 0 ? "; ruptured:" : ",",
                        bar_names[segments.bar[k]].c_str(), 0.5 * (nodes.reference_x[a] + nodes.reference_x[b]),
                        0.5 * (nodes.reference_y[a] + nodes.reference_y[b]));
          ++listed;
        }
    return out;
  }

  void
  BondedBarPass::save(checkpoint::CheckpointWriter &file, const std::string &prefix) const
  {
    checkpoint::Scope out(file, prefix);
    out.write("x", nodes.x), out.write("y", nodes.y);
    out.write("vx", nodes.vx), out.write("vy", nodes.vy);
    out.write("bond", nodes.bond);
    out.write("steel", segments.steel);
    out.write("plastic_angle", kinks.plastic_angle);
    out.write("plastic_work", kinks.plastic_work);
    out.write("energies", std::vector<double>{stored, dissipated, kinetic, steel_elastic, bond_elastic,
                                              bending_elastic, steel_dissipated, bond_dissipated,
                                              bending_dissipated, largest_strain, largest_slip});
    out.write("counts", std::vector<unsigned int>{n_yielded, n_ruptured});
  }

  void
  BondedBarPass::load(const checkpoint::CheckpointReader &file, const std::string &prefix)
  {
    const checkpoint::Scope in(file, prefix);
    in.read_sized("x", nodes.x, nodes.n), in.read_sized("y", nodes.y, nodes.n);
    in.read_sized("vx", nodes.vx, nodes.n), in.read_sized("vy", nodes.vy, nodes.n);
    in.read_sized("bond", nodes.bond, nodes.n);
    in.read_sized("steel", segments.steel, segments.n);
    in.read_sized("plastic_angle", kinks.plastic_angle, kinks.n);
    in.read_sized("plastic_work", kinks.plastic_work, kinks.n);
    std::vector<double> e;
    in.read_sized("energies", e, 11);
    stored = e[0], dissipated = e[1], kinetic = e[2], steel_elastic = e[3], bond_elastic = e[4];
    bending_elastic = e[5], steel_dissipated = e[6], bond_dissipated = e[7], bending_dissipated = e[8];
    largest_strain = e[9], largest_slip = e[10];
    std::vector<unsigned int> c;
    in.read_sized("counts", c, 2);
    n_yielded = c[0], n_ruptured = c[1];
  }
} // namespace rc_fdem::rebar
