#include <rc_fdem/time/critical_time_step.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace rc_fdem
{
  namespace
  {
    // Absolute row sums of V0 B^T C B for the six dofs of one triangle, with
    // C = [[c11, c12, 0], [c12, c11, 0], [0, 0, c33]] in Voigt order (xx, yy, xy).
    std::array<double, 6>
    row_sums(const double g[3][2], const double c11, const double c12, const double c33,
             const double volume)
    {
      double B[3][6] = {};
      for (unsigned int a = 0; a < 3; ++a)
        {
          B[0][2 * a]     = g[a][0];
          B[1][2 * a + 1] = g[a][1];
          B[2][2 * a]     = g[a][1];
          B[2][2 * a + 1] = g[a][0];
        }
      const double C[3][3] = {{c11, c12, 0.0}, {c12, c11, 0.0}, {0.0, 0.0, c33}};
      std::array<double, 6> sums{};
      for (unsigned int i = 0; i < 6; ++i)
        for (unsigned int j = 0; j < 6; ++j)
          {
            double k = 0.0;
            for (unsigned int p = 0; p < 3; ++p)
              for (unsigned int q = 0; q < 3; ++q)
                k += B[p][i] * C[p][q] * B[q][j];
            sums[i] += std::abs(volume * k);
          }
      return sums;
    }
  } // namespace

  CriticalTimeStep
  critical_time_step(const bulk::TriangleSet   &triangles,
                     const joints::JointSet    &joints,
                     const std::vector<double> &kn,
                     const std::vector<double> &kt,
                     const NodalState          &state,
                     const std::vector<double> &reference_x,
                     const std::vector<double> &reference_y,
                     const std::vector<double> *extra_stiffness)
  {
    const unsigned int  n = triangles.n_triangles;
    std::vector<double> stiffness(6 * n, 0.0), damping(6 * n, 0.0), joint_part(6 * n, 0.0);
    auto dof = [n](const unsigned int node, const unsigned int component) {
      (void)n;
      return 2 * node + component;
    };
    for (unsigned int e = 0; e < n; ++e)
      {
        const double a = triangles.inv_a[e], b = triangles.inv_b[e];
        const double c = triangles.inv_c[e], d = triangles.inv_d[e];
        const double g[3][2] = {{-a - c, -b - d}, {a, b}, {c, d}};
        const double lambda = triangles.lambda[e], mu = triangles.mu[e];
        const auto   k = row_sums(g, lambda + 2.0 * mu, lambda, mu, triangles.volume[e]);
        const double eta = triangles.viscosity[e];
        const auto   v = row_sums(g, eta, 0.0, 0.5 * eta, triangles.volume[e]);
        for (unsigned int corner = 0; corner < 3; ++corner)
          for (unsigned int comp = 0; comp < 2; ++comp)
            {
              stiffness[dof(corner * n + e, comp)] += k[2 * corner + comp];
              damping[dof(corner * n + e, comp)] += v[2 * corner + comp];
            }
      }
    for (unsigned int j = 0; j < joints.n_joints; ++j)
      {
        // Reference frame of the joint: tangent from a0 to a1.
        const unsigned int a0 = joints.node_a0[j], a1 = joints.node_a1[j];
        double tx = reference_x[a1] - reference_x[a0], ty = reference_y[a1] - reference_y[a0];
        const double l = std::sqrt(tx * tx + ty * ty);
        tx /= l, ty /= l;
        const double nx = ty, ny = -tx;
        const double kxx = kn[j] * nx * nx + kt[j] * tx * tx;
        const double kyy = kn[j] * ny * ny + kt[j] * ty * ty;
        const double kxy = std::abs((kn[j] - kt[j]) * nx * ny);
        // Row sum of the joint matrix at any of its four nodes (Gauss weights sum to one).
        const double row_x = joints.area[j] * (std::abs(kxx) + kxy);
        const double row_y = joints.area[j] * (std::abs(kyy) + kxy);
        for (const unsigned int node : {joints.node_a0[j], joints.node_a1[j], joints.node_b0[j],
                                        joints.node_b1[j]})
          {
            joint_part[dof(node, 0)] += row_x;
            joint_part[dof(node, 1)] += row_y;
          }
      }

    CriticalTimeStep result{std::numeric_limits<double>::infinity(), 0.0, 0, false};
    for (unsigned int node = 0; node < 3 * n; ++node)
      for (unsigned int comp = 0; comp < 2; ++comp)
        {
          const double m      = state.mass[node];
          const double extra  = extra_stiffness ? (*extra_stiffness)[node] : 0.0;
          const double k      = stiffness[dof(node, comp)] + joint_part[dof(node, comp)] + extra;
          const double omega  = std::sqrt(k / m);
          const double xi     = 0.5 * damping[dof(node, comp)] / m / omega;
          const double dt     = 2.0 / omega * (std::sqrt(1.0 + xi * xi) - xi);
          if (dt < result.dt_critical)
            result = {dt,
                      omega,
                      node,
                      joint_part[dof(node, comp)] > std::max(stiffness[dof(node, comp)], extra),
                      extra > std::max(stiffness[dof(node, comp)], joint_part[dof(node, comp)]),
                      std::sqrt(1.0 + xi * xi) - xi};
        }
    return result;
  }
} // namespace rc_fdem
