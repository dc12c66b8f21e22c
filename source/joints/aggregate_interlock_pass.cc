#include <rc_fdem/joints/aggregate_interlock_pass.h>
#include <rc_fdem/joints/joint_set.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rc_fdem::joints
{
  AggregateInterlockPass::AggregateInterlockPass(const unsigned int n_triangles)
    : n_triangles(n_triangles)
  {}

  void
  AggregateInterlockPass::attach_fracture_groups(std::vector<ConcreteJointGroup> &groups)
  {
    fracture_groups = &groups;
    taken_up.resize(groups.size(), 0); // a second solver on the same model goes on from here
  }

  void
  AggregateInterlockPass::take_up_broken_joints(const NodalState &state)
  {
    if (!fracture_groups)
      return;
    for (unsigned int g = 0; g < fracture_groups->size(); ++g)
      {
        const ConcreteJointGroup &source = (*fracture_groups)[g];
        const auto               &broken = source.broken;
        if (!source.aggregate_interlock)
          {
            taken_up[g] = broken.size();
            continue;
          }
        const double p_t = source.law.tangential_penalty;
        for (; taken_up[g] < broken.size(); ++taken_up[g])
          {
            const BrokenJoint &b = broken[taken_up[g]];
            node_a0.push_back(b.node_a0), node_a1.push_back(b.node_a1);
            node_b0.push_back(b.node_b0), node_b1.push_back(b.node_b1);
            group.push_back(g);
            half_area.push_back(0.5 * b.area);
            stiffness.push_back(p_t / b.element_size);
            separated.push_back(0);
            // the spring starts unstressed at the sliding it broke with
            const JointGeometry j = joint_geometry(state.x.data(), state.y.data(), b.node_a0,
                                                   b.node_a1, b.node_b0, b.node_b1);
            for (unsigned int p = 0; p < 2; ++p)
              {
                const double w  = gauss_weight_first_end[p];
                const double dx = w * j.d0x + (1.0 - w) * j.d1x, dy = w * j.d0y + (1.0 - w) * j.d1y;
                points.push_back({dx * j.tx + dy * j.ty, dx, dy, 0.0, 0.0, 0.0});
              }
            ++n_taken_up;
          }
      }
  }

  void
  AggregateInterlockPass::let_go_of_separated_joints()
  {
    unsigned int kept = 0;
    for (unsigned int i = 0; i < node_a0.size(); ++i)
      {
        if (separated[i])
          {
            // its spring energy, if any is left, is lost with it: work - stored counts it
            ++n_let_go;
            continue;
          }
        node_a0[kept] = node_a0[i], node_a1[kept] = node_a1[i];
        node_b0[kept] = node_b0[i], node_b1[kept] = node_b1[i];
        group[kept] = group[i], half_area[kept] = half_area[i], stiffness[kept] = stiffness[i];
        points[2 * kept] = points[2 * i], points[2 * kept + 1] = points[2 * i + 1];
        separated[kept] = 0;
        ++kept;
      }
    for (auto *v : {&node_a0, &node_a1, &node_b0, &node_b1, &group})
      v->resize(kept);
    half_area.resize(kept), stiffness.resize(kept), separated.resize(kept);
    points.resize(2 * kept);
  }

  void
  AggregateInterlockPass::follow_fracture(const NodalState &state)
  {
    take_up_broken_joints(state);
  }

  void
  AggregateInterlockPass::add_forces(const NodalState &state, NodalLoads &loads, const double /*time*/,
                                     const double /*dt*/, const bool /*with_energy*/)
  {
    constexpr unsigned int prefetch_distance = 8;
    const double *const x = state.x.data();
    const double *const y = state.y.data();
    bool         any_separated = false;
    stored = 0.0;
    const unsigned int n_joints = node_a0.size();
    for (unsigned int i = 0; i < n_joints; ++i)
      {
        // The nodes are scattered over the beam and the other thread moved half of them
        // last step: fetch a few joints ahead, so that the misses overlap.
        if (const unsigned int k = i + prefetch_distance; k < n_joints)
          for (const unsigned int v : {node_a0[k], node_a1[k], node_b0[k], node_b1[k]})
            {
              __builtin_prefetch(x + v), __builtin_prefetch(y + v);
              __builtin_prefetch(loads.fx.data() + v, 1), __builtin_prefetch(loads.fy.data() + v, 1);
            }
        const AggregateInterlockParameters &law = (*fracture_groups)[group[i]].interlock;
        const unsigned int a0 = node_a0[i], a1 = node_a1[i], b0 = node_b0[i], b1 = node_b1[i];
        const JointGeometry j = joint_geometry(x, y, a0, a1, b0, b1);
        const double        a2 = law.aggregate_size * law.aggregate_size;
        double       f0 = 0.0, f1 = 0.0; // shear force on the two ends of side A, along t
        unsigned int far_points = 0;
        for (unsigned int p = 0; p < 2; ++p)
          {
            InterlockPoint &point = points[2 * i + p];
            const double    w     = gauss_weight_first_end[p];
            const double    dx = w * j.d0x + (1.0 - w) * j.d1x, dy = w * j.d0y + (1.0 - w) * j.d1y;
            const double    opening = dx * j.ty - dy * j.tx, sliding = dx * j.tx + dy * j.ty;
            const double    tau = interlock_shear(law, stiffness[i], opening, sliding, point);
            // trapezoid of the traction over the gap increment: the work the joint's forces
            // take from the nodes
            work += half_area[i] * 0.5 *
                    ((tau * j.tx + point.traction_x) * (dx - point.gap_x) +
                     (tau * j.ty + point.traction_y) * (dy - point.gap_y));
            stored += half_area[i] * 0.5 * tau * tau / stiffness[i];
            point.gap_x = dx, point.gap_y = dy, point.shear = tau;
            point.traction_x = tau * j.tx, point.traction_y = tau * j.ty;
            const double F = half_area[i] * tau;
            f0 += w * F, f1 += (1.0 - w) * F;
            far_points += dx * dx + dy * dy >= a2;
          }
        // tau > 0 where side B is ahead of A along t: it pulls A forward and B back
        loads.fx[a0] += f0 * j.tx, loads.fy[a0] += f0 * j.ty;
        loads.fx[a1] += f1 * j.tx, loads.fy[a1] += f1 * j.ty;
        loads.fx[b0] -= f0 * j.tx, loads.fy[b0] -= f0 * j.ty;
        loads.fx[b1] -= f1 * j.tx, loads.fy[b1] -= f1 * j.ty;
        if (far_points == 2)
          separated[i] = 1, any_separated = true;
      }
    if (any_separated)
      let_go_of_separated_joints();
  }

  double
  AggregateInterlockPass::largest_shear() const
  {
    double largest = 0.0;
    for (const auto &p : points)
      largest = std::max(largest, std::abs(p.shear));
    return largest;
  }

  double
  AggregateInterlockPass::total_shear_force() const
  {
    double total = 0.0;
    for (unsigned int i = 0; i < node_a0.size(); ++i)
      total += half_area[i] * (points[2 * i].shear + points[2 * i + 1].shear);
    return total;
  }

  void
  AggregateInterlockPass::history_names(std::vector<std::string> &names) const
  {
    names.push_back("interlock_energy_J");
    names.push_back("interlock_dissipation_J");
    names.push_back("interlock_joints");
    names.push_back("interlock_largest_shear_Pa");
  }

  void
  AggregateInterlockPass::history_values(std::vector<double> &values) const
  {
    values.push_back(stored);
    values.push_back(work - stored);
    values.push_back(n_active());
    values.push_back(largest_shear());
  }

  std::string
  AggregateInterlockPass::report() const
  {
    char buffer[200];
    std::snprintf(buffer, sizeof buffer,
                  "aggregate interlock: %lu broken joints taken up, %lu let go (faces apart by "
                  "more than the aggregate size), %u active",
                  n_taken_up, n_let_go, n_active());
    return buffer;
  }

  void
  AggregateInterlockPass::cell_fields(std::vector<std::pair<std::string, std::vector<double>>> &fields) const
  {
    // per triangle: the largest |shear stress| carried across its broken edges
    std::vector<double> shear(n_triangles, 0.0);
    const unsigned int  n = n_triangles;
    for (unsigned int i = 0; i < node_a0.size(); ++i)
      {
        const double tau = std::max(std::abs(points[2 * i].shear), std::abs(points[2 * i + 1].shear));
        for (const unsigned int node : {node_a0[i], node_b0[i]})
          shear[node % n] = std::max(shear[node % n], tau); // node = vertex * n + triangle
      }
    fields.emplace_back("interlock_shear", std::move(shear));
  }
  void
  AggregateInterlockPass::save(checkpoint::CheckpointWriter &file, const std::string &prefix) const
  {
    checkpoint::Scope out(file, prefix);
    out.write("taken_up", taken_up);
    out.write("node_a0", node_a0);
    out.write("node_a1", node_a1);
    out.write("node_b0", node_b0);
    out.write("node_b1", node_b1);
    out.write("group", group);
    out.write("half_area", half_area);
    out.write("stiffness", stiffness);
    out.write("points", points);
    out.write("separated", separated);
    out.write("energies", std::vector<double>{work, stored});
    out.write("counts", std::vector<unsigned long>{n_taken_up, n_let_go});
  }

  void
  AggregateInterlockPass::load(const checkpoint::CheckpointReader &file, const std::string &prefix)
  {
    const checkpoint::Scope in(file, prefix);
    in.read_sized("taken_up", taken_up, fracture_groups ? fracture_groups->size() : taken_up.size());
    in.read("node_a0", node_a0);
    const std::size_t n = node_a0.size();
    in.read_sized("node_a1", node_a1, n);
    in.read_sized("node_b0", node_b0, n);
    in.read_sized("node_b1", node_b1, n);
    in.read_sized("group", group, n);
    in.read_sized("half_area", half_area, n);
    in.read_sized("stiffness", stiffness, n);
    in.read_sized("points", points, 2 * n);
    in.read_sized("separated", separated, n);
    std::vector<double> e;
    in.read_sized("energies", e, 2);
    work = e[0], stored = e[1];
    std::vector<unsigned long> c;
    in.read_sized("counts", c, 2);
    n_taken_up = c[0], n_let_go = c[1];
  }
} // namespace rc_fdem::joints
