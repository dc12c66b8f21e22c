#include <rc_fdem/time/critical_time_step.h>
#include <rc_fdem/bulk/shape_gradients.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace rc_fdem
{
  namespace
  {
    constexpr unsigned int max_dofs = 8; // a joint: four nodes, two components

    /** An element's linearised stiffness and viscosity, dense, dofs (node 0 x, node 0 y, node 1 x, ...). */
    struct ElementMatrices
    {
      unsigned int n_dofs = 0;
      double       K[max_dofs][max_dofs]{};
      double       C[max_dofs][max_dofs]{};
      bool         damped = false;
    };

    // V0 B^T D B of a triangle for D = [[d11, d12, 0], [d12, d11, 0], [0, 0, d33]] (Voigt xx, yy, xy)
    void
    add_triangle_matrix(const double (&g)[3][2], const double d11, const double d12, const double d33,
                        const double volume, double (&out)[max_dofs][max_dofs])
    {
      double B[3][6];
      bulk::strain_displacement(g, B);
      const double D[3][3] = {{d11, d12, 0.0}, {d12, d11, 0.0}, {0.0, 0.0, d33}};
      for (unsigned int i = 0; i < 6; ++i)
        for (unsigned int j = 0; j < 6; ++j)
          {
            double k = 0.0;
            for (unsigned int p = 0; p < 3; ++p)
              for (unsigned int q = 0; q < 3; ++q)
                k += B[p][i] * D[p][q] * B[q][j];
            out[i][j] = volume * k;
          }
    }

    ElementMatrices
    triangle_matrices(const bulk::TriangleSet &t, const unsigned int e)
    {
      ElementMatrices m;
      m.n_dofs             = 6;
      double g[3][2];
      bulk::shape_gradients(t, e, g);
      add_triangle_matrix(g, t.lambda[e] + 2.0 * t.mu[e], t.lambda[e], t.mu[e], t.volume[e], m.K);
      // the viscous Cauchy stress is eta D (cst_kinematics.h): xy entry eta / 2 on engineering shear
      const double eta = t.viscosity[e];
      if (eta > 0.0)
        add_triangle_matrix(g, eta, 0.0, 0.5 * eta, t.volume[e], m.C), m.damped = true;
      return m;
    }

    // The joint's penalty at its two Gauss points, in the reference frame; nodes a0, a1, b0, b1,
    // the separation at a point w (b0 - a0) + (1 - w) (b1 - a1) (joint_set.h).
    ElementMatrices
    joint_matrices(const joints::JointSet &joints, const unsigned int j, const double kn, const double kt,
                   const std::vector<double> &X, const std::vector<double> &Y)
    {
      ElementMatrices m;
      m.n_dofs             = 8;
      const unsigned int a0 = joints.node_a0[j], a1 = joints.node_a1[j];
      double tx = X[a1] - X[a0], ty = Y[a1] - Y[a0];
      const double l = std::sqrt(tx * tx + ty * ty);
      tx /= l, ty /= l;
      const double nx = ty, ny = -tx;
      const double D[2][2] = {{kn * nx * nx + kt * tx * tx, (kn - kt) * nx * ny},
                              {(kn - kt) * nx * ny, kn * ny * ny + kt * ty * ty}};
      for (const double w : joints::gauss_weight_first_end)
        {
          const double s[4] = {-w, -(1.0 - w), w, 1.0 - w}; // weight of each node in the separation
          for (unsigned int p = 0; p < 4; ++p)
            for (unsigned int q = 0; q < 4; ++q)
              for (unsigned int r = 0; r < 2; ++r)
                for (unsigned int c = 0; c < 2; ++c)
                  m.K[2 * p + r][2 * q + c] += 0.5 * joints.area[j] * s[p] * s[q] * D[r][c];
        }
      return m;
    }

    // positive root of a dt^2 + b dt = m (a, b >= 0)
    double
    root(const double a, const double b, const double m)
    {
      if (a <= 0.0 && b <= 0.0)
        return std::numeric_limits<double>::infinity();
      return 2.0 * m / (b + std::sqrt(b * b + 4.0 * a * m));
    }

    // Is M - dt/2 C - dt^2/4 K positive definite on the element's active dofs (Cholesky)?
    bool
    positive_definite(const ElementMatrices &e, const double *mass, const bool *active, const double dt,
                      const bool with_damping)
    {
      const unsigned int n = e.n_dofs;
      double             L[max_dofs][max_dofs];
      const double       c = with_damping ? 0.5 * dt : 0.0, k = 0.25 * dt * dt;
      for (unsigned int i = 0; i < n; ++i)
        {
          if (!active[i])
            continue;
          for (unsigned int j = 0; j <= i; ++j)
            {
              if (!active[j])
                continue;
              double s = (i == j ? mass[i] : 0.0) - c * e.C[i][j] - k * e.K[i][j];
              for (unsigned int p = 0; p < j; ++p)
                if (active[p])
                  s -= L[i][p] * L[j][p];
              if (i == j)
                {
                  if (!(s > 1e-13 * mass[i]))
                    return false;
                  L[i][i] = std::sqrt(s);
                }
              else
                L[i][j] = s / L[j][j];
            }
        }
      return true;
    }

    /**
     * The element's largest stable step with `mass` (its share per dof): bisection between its
     * own Gershgorin bound (safe) and the bound of its diagonal (necessary).
     */
    double
    element_limit(const ElementMatrices &e, const double *mass, const bool with_damping)
    {
      const unsigned int n = e.n_dofs;
      bool               active[max_dofs];
      double             lo = std::numeric_limits<double>::infinity(), hi = lo;
      for (unsigned int i = 0; i < n; ++i)
        {
          double row_k = 0.0, row_c = 0.0;
          for (unsigned int j = 0; j < n; ++j)
            row_k += std::abs(e.K[i][j]), row_c += with_damping ? std::abs(e.C[i][j]) : 0.0;
          active[i] = row_k > 0.0 || row_c > 0.0;
          if (!active[i])
            continue;
          lo = std::min(lo, root(0.25 * row_k, 0.5 * row_c, mass[i]));
          hi = std::min(hi, root(0.25 * e.K[i][i], with_damping ? 0.5 * e.C[i][i] : 0.0, mass[i]));
        }
      if (!std::isfinite(lo))
        return lo;
      for (int iteration = 0; iteration < 30 && hi > lo * (1.0 + 1e-7); ++iteration)
        {
          const double mid = 0.5 * (lo + hi);
          (positive_definite(e, mass, active, mid, with_damping) ? lo : hi) = mid;
        }
      return lo;
    }
  } // namespace

  CriticalTimeStep
  critical_time_step(const bulk::TriangleSet             &triangles,
                     const joints::JointSet              &joints,
                     const std::vector<double>           &kn,
                     const std::vector<double>           &kt,
                     const NodalState                    &state,
                     const std::vector<double>           &reference_x,
                     const std::vector<double>           &reference_y,
                     const std::vector<double>           *extra_stiffness,
                     const std::vector<RankOneStiffness> *rank_one,
                     const unsigned int                   n_threads)
  {
    const unsigned int n = triangles.n_triangles, n_nodes = 3 * n, n_joints = joints.n_joints;
    // the elements: triangles, joints, the bars' rank-one terms, then one diagonal term per
    // node with a force-pass bound
    const unsigned int n_rank_one  = rank_one ? rank_one->size() : 0;
    const unsigned int first_rank  = n + n_joints, first_extra = first_rank + n_rank_one;
    std::vector<unsigned int> extra_nodes;
    if (extra_stiffness)
      for (unsigned int node = 0; node < n_nodes; ++node)
        if ((*extra_stiffness)[node] > 0.0)
          extra_nodes.push_back(node);
    const unsigned int n_elements = first_extra + extra_nodes.size();
    auto nodes_of = [&](const unsigned int e, unsigned int (&out)[6]) -> unsigned int {
      if (e < n)
        {
          out[0] = e, out[1] = n + e, out[2] = 2 * n + e;
          return 3;
        }
      if (e < first_rank)
        {
          const unsigned int j = e - n;
          out[0] = joints.node_a0[j], out[1] = joints.node_a1[j];
          out[2] = joints.node_b0[j], out[3] = joints.node_b1[j];
          return 4;
        }
      if (e < first_extra)
        {
          const RankOneStiffness &r = (*rank_one)[e - first_rank];
          std::copy(r.node.begin(), r.node.begin() + r.n_nodes, out);
          return r.n_nodes;
        }
      out[0] = extra_nodes[e - first_extra];
      return 1;
    };
    auto kind_of = [&](const unsigned int e) {
      return e < n           ? CriticalTimeStep::Limit::triangle :
             e < first_rank  ? CriticalTimeStep::Limit::joint :
             e < first_extra ? CriticalTimeStep::Limit::bar :
                               CriticalTimeStep::Limit::force_passes;
    };
    auto matrices = [&](const unsigned int e) {
      if (e < n)
        return triangle_matrices(triangles, e);
      return joint_matrices(joints, e - n, kn[e - n], kt[e - n], reference_x, reference_y);
    };
    // g of a rank-one term by local dof; the diagonal term as g = (1, 1), which gives the
    // same row sums and limit
    auto rank_one_g = [&](const unsigned int e, double (&g)[12]) -> double {
      if (e >= first_extra)
        {
          g[0] = g[1] = 1.0;
          return (*extra_stiffness)[extra_nodes[e - first_extra]];
        }
      const RankOneStiffness &r = (*rank_one)[e - first_rank];
      for (unsigned int a = 0; a < r.n_nodes; ++a)
        g[2 * a] = r.gx[a], g[2 * a + 1] = r.gy[a];
      return r.k;
    };
    // the largest stable step of element e with `mass` per local dof
    auto element_step = [&](const unsigned int e, const double *mass, const bool with_damping) {
      if (e < first_rank)
        return element_limit(matrices(e), mass, with_damping);
      double             g[12];
      const double       k = rank_one_g(e, g);
      unsigned int       nodes[6];
      const unsigned int n_dofs = 2 * nodes_of(e, nodes);
      double             lambda = 0.0; // k g^T M^-1 g, the one non-zero eigenvalue
      if (e >= first_extra)
        lambda = k / std::min(mass[0], mass[1]); // two separate springs, one per component
      else
        for (unsigned int i = 0; i < n_dofs; ++i)
          if (g[i] != 0.0)
            lambda += k * g[i] * g[i] / mass[i];
      return lambda > 0.0 ? 2.0 / std::sqrt(lambda) : std::numeric_limits<double>::infinity();
    };
    // element e's share of the mass of its dof d: share[offset[e] + d]
    std::vector<unsigned int> offset(n_elements + 1, 0);
    for (unsigned int e = 0; e < n_elements; ++e)
      {
        unsigned int nodes[6];
        offset[e + 1] = offset[e] + 2 * nodes_of(e, nodes);
      }

    // Row sums per element dof and per node dof: the per-node (Gershgorin) bound.
    std::vector<double> row_k(offset.back()), row_c(offset.back());
#pragma omp parallel for num_threads(n_threads) schedule(static)
    for (unsigned int e = 0; e < n_elements; ++e)
      if (e < first_rank)
        {
          const ElementMatrices m = matrices(e);
          for (unsigned int i = 0; i < m.n_dofs; ++i)
            {
              double k = 0.0, c = 0.0;
              for (unsigned int j = 0; j < m.n_dofs; ++j)
                k += std::abs(m.K[i][j]), c += std::abs(m.C[i][j]);
              row_k[offset[e] + i] = k, row_c[offset[e] + i] = c;
            }
        }
      else
        {
          double       g[12];
          const double k      = rank_one_g(e, g);
          const bool   spring = e >= first_extra;
          double       sum    = 0.0;
          for (unsigned int i = offset[e]; i < offset[e + 1]; ++i)
            sum += std::abs(g[i - offset[e]]);
          for (unsigned int i = offset[e]; i < offset[e + 1]; ++i)
            row_k[i] = spring ? k : k * std::abs(g[i - offset[e]]) * sum, row_c[i] = 0.0;
        }
    std::vector<double> node_k(2 * n_nodes, 0.0), node_c(2 * n_nodes, 0.0);
    for (unsigned int e = 0; e < n_elements; ++e)
      {
        unsigned int       nodes[6];
        const unsigned int n_local = nodes_of(e, nodes);
        for (unsigned int a = 0; a < n_local; ++a)
          for (unsigned int c = 0; c < 2; ++c)
            node_k[2 * nodes[a] + c] += row_k[offset[e] + 2 * a + c],
              node_c[2 * nodes[a] + c] += row_c[offset[e] + 2 * a + c];
      }
    CriticalTimeStep result{std::numeric_limits<double>::infinity(), 0, CriticalTimeStep::Limit::triangle};
    unsigned int     row_sum_dof = 0;
    for (unsigned int d = 0; d < 2 * n_nodes; ++d)
      {
        const double dt = root(0.25 * node_k[d], 0.5 * node_c[d], state.mass[d / 2]);
        if (dt < result.dt_critical)
          result.dt_critical = dt, row_sum_dof = d;
      }
    result.dt_row_sum    = result.dt_critical;
    result.limiting_node = row_sum_dof / 2;
    {
      // what dominates the row sum at the limiting node, and the viscous term's share there
      const unsigned int d = row_sum_dof;
      double             by_kind[4] = {};
      for (unsigned int e = 0; e < n_elements; ++e)
        {
          unsigned int       nodes[6];
          const unsigned int n_local = nodes_of(e, nodes);
          for (unsigned int a = 0; a < n_local; ++a)
            if (nodes[a] == d / 2)
              by_kind[int(kind_of(e))] += row_k[offset[e] + 2 * a + d % 2];
        }
      result.limit = CriticalTimeStep::Limit(std::max_element(by_kind, by_kind + 4) - by_kind);
      result.damping_factor = result.dt_critical / root(0.25 * node_k[d], 0.0, state.mass[d / 2]);
    }
    if (!std::isfinite(result.dt_critical))
      return result;

    // First split: in proportion to each element's demand dt/2 |C| + dt^2/4 |K| at the row-sum bound.
    std::vector<double> share(offset.back());
    const double        t0 = result.dt_row_sum;
    for (unsigned int i = 0; i < offset.back(); ++i)
      share[i] = 0.5 * t0 * row_c[i] + 0.25 * t0 * t0 * row_k[i];
    std::vector<double> limit(n_elements);
    std::vector<double> node_share(2 * n_nodes);
    auto normalise = [&]() {
      std::fill(node_share.begin(), node_share.end(), 0.0);
      for (unsigned int e = 0; e < n_elements; ++e)
        {
          unsigned int       nodes[6];
          const unsigned int n_local = nodes_of(e, nodes);
          for (unsigned int a = 0; a < n_local; ++a)
            for (unsigned int c = 0; c < 2; ++c)
              node_share[2 * nodes[a] + c] += share[offset[e] + 2 * a + c];
        }
      for (unsigned int e = 0; e < n_elements; ++e)
        {
          unsigned int       nodes[6];
          const unsigned int n_local = nodes_of(e, nodes);
          for (unsigned int a = 0; a < n_local; ++a)
            for (unsigned int c = 0; c < 2; ++c)
              {
                const double total = node_share[2 * nodes[a] + c];
                share[offset[e] + 2 * a + c] = total > 0.0 ? share[offset[e] + 2 * a + c] / total : 0.0;
              }
        }
    };
    normalise();
    constexpr unsigned int max_rounds = 8;
    for (unsigned int round = 0; round < max_rounds; ++round)
      {
#pragma omp parallel for num_threads(n_threads) schedule(dynamic, 256)
        for (unsigned int e = 0; e < n_elements; ++e)
          {
            unsigned int          nodes[6];
            const unsigned int    n_local = nodes_of(e, nodes);
            std::array<double, 12> mass{};
            for (unsigned int a = 0; a < n_local; ++a)
              for (unsigned int c = 0; c < 2; ++c)
                mass[2 * a + c] = share[offset[e] + 2 * a + c] * state.mass[nodes[a]];
            limit[e] = element_step(e, mass.data(), true);
          }
        const unsigned int worst = std::min_element(limit.begin(), limit.end()) - limit.begin();
        const double       dt    = limit[worst];
        if (dt > result.dt_critical)
          {
            const double gain    = dt / result.dt_critical;
            result.dt_critical   = dt;
            result.mass_splits   = round + 1;
            unsigned int nodes[6];
            nodes_of(worst, nodes);
            result.limiting_node = nodes[0];
            result.limit         = kind_of(worst);
            std::array<double, 12> mass{};
            for (unsigned int i = 0; i < offset[worst + 1] - offset[worst]; ++i)
              mass[i] = share[offset[worst] + i] * state.mass[nodes[i / 2]];
            result.damping_factor = dt / element_step(worst, mass.data(), false);
            if (round > 0 && gain < 1.0001)
              break;
          }
        else if (round > 0)
          break;
        // move mass from the elements with a margin to those that set the limit; the square
        // because an undamped element's limit grows with the root of its mass
        for (unsigned int e = 0; e < n_elements; ++e)
          if (std::isfinite(limit[e]))
            for (unsigned int i = offset[e]; i < offset[e + 1]; ++i)
              share[i] *= (dt / limit[e]) * (dt / limit[e]);
        normalise();
      }
    return result;
  }
} // namespace rc_fdem
