#include <rc_fdem/time/failure_diagnosis.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rc_fdem
{
  namespace
  {
    const char *
    mode_name(const joints::JointDamageMode m)
    {
      switch (m)
        {
          case joints::JointDamageMode::intact:
            return "intact";
          case joints::JointDamageMode::tension:
            return "tension";
          case joints::JointDamageMode::shear:
            return "shear";
          default:
            return "mixed";
        }
    }

    // det F of triangle e: current edge matrix times the inverse reference one
    double
    jacobian(const bulk::TriangleSet &T, const NodalState &s, const unsigned int e)
    {
      const unsigned int n = T.n_triangles;
      const double ax = s.x[n + e] - s.x[e], ay = s.y[n + e] - s.y[e];
      const double bx = s.x[2 * n + e] - s.x[e], by = s.y[2 * n + e] - s.y[e];
      const double det_current   = ax * by - ay * bx;
      const double det_reference = T.inv_a[e] * T.inv_d[e] - T.inv_b[e] * T.inv_c[e];
      return det_current * det_reference;
    }
  } // namespace

  StateExtremes
  find_state_extremes(const bulk::TriangleSet &triangles, const NodalState &state)
  {
    StateExtremes r;
    for (unsigned int i = 0; i < state.n_nodes(); ++i)
      {
        const double v = std::hypot(state.vx[i], state.vy[i]);
        if (!(v <= r.largest_speed)) // NaN counts as the fastest
          r.largest_speed = v, r.fastest_node = i;
      }
    for (unsigned int e = 0; e < triangles.n_triangles; ++e)
      {
        const double J = jacobian(triangles, state, e);
        r.n_inverted += !(J > 0.0);
        if (!(J >= r.smallest_jacobian))
          r.smallest_jacobian = J, r.most_distorted = e;
      }
    return r;
  }

  std::string
  describe_failure_site(const bulk::TriangleSet &triangles, const NodalState &state,
                        const std::vector<double> &reference_x, const std::vector<double> &reference_y,
                        const std::vector<joints::ConcreteJointGroup> *fracture_groups)
  {
    std::ostringstream out;
    out.precision(4);
    const unsigned int n = triangles.n_triangles;
    const StateExtremes x = find_state_extremes(triangles, state);
    const auto         centroid = [&](const unsigned int e) {
      std::ostringstream c;
      c.precision(4);
      c << "(" << (reference_x[e] + reference_x[n + e] + reference_x[2 * n + e]) / 3.0 << ", "
        << (reference_y[e] + reference_y[n + e] + reference_y[2 * n + e]) / 3.0 << ") m";
      return c.str();
    };
    if (n > 0)
      {
        const unsigned int e = x.fastest_node % n;
        out << "\n  fastest node: " << x.largest_speed << " m/s, corner " << x.fastest_node / n
            << " of triangle " << e << " (reference centroid " << centroid(e) << ")";
        out << "\n  most distorted triangle: " << x.most_distorted << " (reference centroid "
            << centroid(x.most_distorted) << "), det F = " << x.smallest_jacobian << "; "
            << x.n_inverted << " triangle(s) inverted";
      }
    if (fracture_groups)
      {
        // the joints of largest recoverable energy, largest first
        struct Site
        {
          double                            energy;
          const joints::ConcreteJointGroup *group;
          unsigned int                      joint, point;
        };
        constexpr unsigned int n_listed = 3;
        std::vector<Site>      top;
        for (const auto &g : *fracture_groups)
          for (unsigned int j = 0; j < g.joints.n_joints; ++j)
            for (unsigned int p = 0; p < 2; ++p)
              {
                const joints::ConcreteJointPoint pt = g.points[2 * j + p];
                const double psi = 0.5 * g.joints.area[j] *
                                   joints::recoverable_energy_density(g.law, g.joints.element_size[j],
                                                                      pt.opening, pt.sliding, pt.law);
                const bool same_joint = !top.empty() && top.back().group == &g && top.back().joint == j;
                if (same_joint)
                  {
                    if (!(psi <= top.back().energy))
                      top.back() = {psi, &g, j, p};
                    continue;
                  }
                top.push_back({psi, &g, j, p});
                std::sort(top.begin(), top.end(), [](const Site &a, const Site &b) {
                  return !(a.energy <= b.energy); // NaN first
                });
                if (top.size() > n_listed)
                  top.pop_back();
              }
        for (const Site &site : top)
          {
            const auto  &g  = *site.group;
            const joints::ConcreteJointPoint pt = g.points[2 * site.joint + site.point];
            const auto  &J  = g.joints;
            const unsigned int j = site.joint;
            const unsigned int nodes[4] = {J.node_a0[j], J.node_a1[j], J.node_b0[j], J.node_b1[j]};
            double mx = 0.0, my = 0.0;
            for (const unsigned int i : nodes)
              mx += 0.25 * reference_x[i], my += 0.25 * reference_y[i];
            // turn of face B relative to face A since the start, degrees
            const auto angle = [&](const unsigned int a, const unsigned int b) {
              return std::atan2(state.y[b] - state.y[a], state.x[b] - state.x[a]) -
                     std::atan2(reference_y[b] - reference_y[a], reference_x[b] - reference_x[a]);
            };
            double turn = (angle(nodes[2], nodes[3]) - angle(nodes[0], nodes[1])) * 180.0 / M_PI;
            turn = std::remainder(turn, 360.0);
            out << "\n  concrete joint point, recoverable energy " << site.energy << " J: material '"
                << g.material_name << "', mesh joint " << g.mesh_joint[j] << " point " << site.point
                << " at (" << mx << ", " << my << ") m, h = " << J.element_size[j] << " m: opening "
                << pt.opening << " m, sliding " << pt.sliding << " m, faces turned " << turn
                << " deg apart, traction " << pt.normal_traction << " / " << pt.shear_traction
                << " Pa, damage " << pt.law.damage << " (" << mode_name(joints::damage_mode(pt.law))
                << "), strength factor " << pt.law.strength_factor;
          }
      }
    return out.str();
  }
} // namespace rc_fdem
