#pragma once

#include <algorithm>

#include <cmath>

/**
 * Distributed potential contact force between two triangles, penalty method
 * (Munjiza & Andrews, IJNME 49 (2000) 1377), plus Coulomb friction by a tangential
 * penalty. Header-only, allocation-free, no virtual calls, SI units.
 * Method, equations as implemented and choices: doc/theory/contact_forces.md.
 *
 * Potential of a triangle: phi(x) = 3 min(N0, N1, N2) inside it (N_i the barycentric
 * coordinates), 1 at the centroid, 0 on the boundary; linear on each of the three
 * sub-triangles (centroid, j, k), where phi = 3 N_i.
 *
 * Pair energy   E = p_n t_h \int_{C cap T} (phi_C + phi_T) dA          [J]
 * Nodal forces  f = -dE/dx exactly (not an approximation of it): for each triangle P
 * of the pair, with Q the other one,
 *   f_Pa = p_n t_h [ sum_m 3 grad N^P_m \int_{s^P_m cap Q} N^P_a dA
 *                    - sum_edges \int_{edge cap Q} phi_Q N^P_a n_edge ds ],
 * all integrals exact (clipped polygons and segments, linear integrands).
 * Consequences: zero force and energy when the triangles do not overlap (also when
 * they only share an edge or a vertex), total force and moment zero to round-off,
 * swapping contactor and target swaps the forces bit for bit.
 */
namespace rc_fdem::contact
{
  /** Corner coordinates of a triangle [m], either orientation. */
  struct TriangleCorners
  {
    double x[3], y[3];
  };

  /** Result of `potential_contact`. Node k < 3: contactor corner k; k >= 3: target corner k - 3. */
  struct ContactResult
  {
    double fx[6], fy[6];      ///< nodal forces [N]
    double normal_force;      ///< |total force on the contactor| [N]
    double normal_x, normal_y; ///< unit direction of the total force on the contactor (0, 0 if none)
    double energy;            ///< penetration (penalty) energy of the pair [J]
    double overlap_area;      ///< area of the overlap [m^2]
    double point_x, point_y;  ///< centroid of the overlap: where friction acts [m]
    double contactor_weights[3]; ///< barycentric coordinates of the point in the contactor
    double target_weights[3];    ///< barycentric coordinates of the point in the target
  };

  namespace potential_contact_detail
  {
    /** Barycentric coordinates of a non-degenerate triangle. N_i = (cx (y - yj) - cy (x - xj)) * inv2a,
     *  (cx, cy) = corner k - corner j, j = i + 1, k = i + 2; exactly zero on the corners j and
     *  k (tested explicitly: with fused multiply-add the products need not cancel). */
    struct Barycentric
    {
      double xj[3], yj[3], xk[3], yk[3], cx[3], cy[3];
      double inv_twice_area;

      double
      operator()(const int i, const double x, const double y) const
      {
        if ((x == xj[i] && y == yj[i]) || (x == xk[i] && y == yk[i]))
          return 0.0;
        return (cx[i] * (y - yj[i]) - cy[i] * (x - xj[i])) * inv_twice_area;
      }
      /** d N_i / dx, d N_i / dy. */
      double
      gx(const int i) const
      {
        return -cy[i] * inv_twice_area;
      }
      double
      gy(const int i) const
      {
        return cx[i] * inv_twice_area;
      }
    };

    /** False if the triangle is degenerate (twice its area below 1e-14 of its largest edge squared). */
    inline bool
    make_barycentric(const TriangleCorners &p, Barycentric &b)
    {
      double longest = 0.0;
      for (int i = 0; i < 3; ++i)
        {
          const int j = (i + 1) % 3, k = (i + 2) % 3;
          b.xj[i]     = p.x[j];
          b.yj[i]     = p.y[j];
          b.xk[i]     = p.x[k];
          b.yk[i]     = p.y[k];
          b.cx[i]     = p.x[k] - p.x[j];
          b.cy[i]     = p.y[k] - p.y[j];
          const double l2 = b.cx[i] * b.cx[i] + b.cy[i] * b.cy[i];
          longest         = l2 > longest ? l2 : longest;
        }
      // 2A, positive for counter-clockwise corners
      const double twice_area = b.cx[1] * b.cy[2] - b.cy[1] * b.cx[2];
      if (!(std::abs(twice_area) > 1e-14 * longest))
        return false;
      b.inv_twice_area = 1.0 / twice_area;
      return true;
    }

    /** Convex polygon of at most 9 vertices (a triangle clipped by three half-planes has at most 6). */
    struct Polygon
    {
      double x[9], y[9];
      int    n;
    };

    /**
     * Writes into `out` the part of `in` where N_b of `q` is > 0 (Sutherland-Hodgman,
     * strict). Into a second buffer rather than in place: copying the polygon back
     * stalled on store forwarding and took a fifth of the pair's time (session 16).
     */
    inline void
    clip(const Polygon &in, const double *g, Polygon &out); // g: N_b at in's vertices

    inline void
    clip(const Polygon &in, const Barycentric &q, const int b, Polygon &out)
    {
      double g[9];
      for (int v = 0; v < in.n; ++v)
        g[v] = q(b, in.x[v], in.y[v]);
      clip(in, g, out);
    }

    inline void
    clip(const Polygon &in, const double *g, Polygon &out)
    {
      out.n = 0;
      bool any_inside = false;
      for (int v = 0; v < in.n; ++v)
        any_inside = any_inside || g[v] > 0.0;
      if (!any_inside)
        return;
      for (int v = 0; v < in.n; ++v)
        {
          const int  w    = v + 1 == in.n ? 0 : v + 1;
          const bool in_v = g[v] > 0.0, in_w = g[w] > 0.0;
          if (in_v)
            {
              out.x[out.n] = in.x[v];
              out.y[out.n] = in.y[v];
              ++out.n;
            }
          if (in_v != in_w)
            {
              // a corner exactly on the line is kept exactly, not re-interpolated: mesh
              // neighbours (shared corners) then give an empty overlap, not a sliver
              if (g[w] == 0.0)
                {
                  out.x[out.n] = in.x[w];
                  out.y[out.n] = in.y[w];
                }
              else if (g[v] == 0.0)
                {
                  out.x[out.n] = in.x[v];
                  out.y[out.n] = in.y[v];
                }
              else
                {
                  const double s = g[v] / (g[v] - g[w]);
                  out.x[out.n]   = in.x[v] + s * (in.x[w] - in.x[v]);
                  out.y[out.n]   = in.y[v] + s * (in.y[w] - in.y[v]);
                }
              ++out.n;
            }
        }
    }

    /** Unsigned area and first moments (\int x dA, \int y dA) of a polygon. */
    inline void
    polygon_moments(const Polygon &poly, double &area, double &mx, double &my)
    {
      double a2 = 0.0, sx = 0.0, sy = 0.0;
      for (int v = 0; v < poly.n; ++v)
        {
          const int    w     = v + 1 == poly.n ? 0 : v + 1;
          const double cross = poly.x[v] * poly.y[w] - poly.x[w] * poly.y[v];
          a2 += cross;
          sx += (poly.x[v] + poly.x[w]) * cross;
          sy += (poly.y[v] + poly.y[w]) * cross;
        }
      const double sign = a2 < 0.0 ? -1.0 : 1.0;
      area              = 0.5 * sign * a2;
      mx                = sign * sx / 6.0;
      my                = sign * sy / 6.0;
    }

    /** Narrows [t_lo, t_hi] to where g0 + (g1 - g0) t is inside (> 0, or >= 0 if `closed`).
     *  False if nothing is left. */
    inline bool
    clip_parameter(const double g0, const double g1, const bool closed, double &t_lo, double &t_hi)
    {
      const bool in0 = closed ? g0 >= 0.0 : g0 > 0.0;
      const bool in1 = closed ? g1 >= 0.0 : g1 > 0.0;
      if (!in0 && !in1)
        return false;
      if (in0 && in1)
        return true;
      const double t = g0 / (g0 - g1);
      if (in0)
        t_hi = t < t_hi ? t : t_hi;
      else
        t_lo = t > t_lo ? t : t_lo;
      return t_hi > t_lo;
    }

    /**
     * Forces on the three corners of P (force per p_n t_h), the part of the energy from
     * phi_P (per p_n t_h), and the area and first moments of P cap Q.
     */
    inline void
    one_side(const TriangleCorners &p,
             const Barycentric     &bp,
             const Barycentric     &bq,
             double                *fx,
             double                *fy,
             double                &energy,
             double                &area,
             double                &mx,
             double                &my)
    {
      const double xc = (p.x[0] + p.x[1] + p.x[2]) / 3.0;
      const double yc = (p.y[0] + p.y[1] + p.y[2]) / 3.0;
      for (int a = 0; a < 3; ++a)
        fx[a] = fy[a] = 0.0;
      energy = area = mx = my = 0.0;
      // Q's coordinates at P's corners and centroid, each found once (both terms use them)
      double at_corner[3][3], at_centre[3]; // [b][corner]: N^Q_b
      for (int b = 0; b < 3; ++b)
        {
          for (int v = 0; v < 3; ++v)
            at_corner[b][v] = bq(b, p.x[v], p.y[v]);
          at_centre[b] = bq(b, xc, yc);
        }

      // Area term: P's own potential over P cap Q, sub-triangle by sub-triangle.
      for (int m = 0; m < 3; ++m)
        {
          const int j = (m + 1) % 3, k = (m + 2) % 3;
          Polygon   sub, once;
          sub.n = 3;
          sub.x[0] = xc, sub.y[0] = yc;
          sub.x[1] = p.x[j], sub.y[1] = p.y[j];
          sub.x[2] = p.x[k], sub.y[2] = p.y[k];
          Polygon poly; // sub clipped by Q's three lines, through two buffers
          const double g[3] = {at_centre[0], at_corner[0][j], at_corner[0][k]};
          clip(sub, g, once);
          clip(once, bq, 1, sub);
          clip(sub, bq, 2, poly);
          if (poly.n < 3)
            continue;
          double s_area, s_mx, s_my;
          polygon_moments(poly, s_area, s_mx, s_my);
          area += s_area;
          mx += s_mx;
          my += s_my;
          // \int N_a dA = N_a at the centroid times the area, N_a linear
          const double gx = 3.0 * bp.gx(m), gy = 3.0 * bp.gy(m);
          for (int a = 0; a < 3; ++a)
            {
              const double integral = bp.gx(a) * (s_mx - bp.xj[a] * s_area) +
                                      bp.gy(a) * (s_my - bp.yj[a] * s_area);
              fx[a] += gx * integral;
              fy[a] += gy * integral;
              if (a == m)
                energy += 3.0 * integral;
            }
        }

      // Edge term: P's edges inside Q, Q's potential, outward normal n = -grad N^P_i / |grad N^P_i|.
      for (int i = 0; i < 3; ++i)
        {
          const int    j = (i + 1) % 3, k = (i + 2) % 3;
          const double ex = p.x[k] - p.x[j], ey = p.y[k] - p.y[j];
          const double length = std::sqrt(ex * ex + ey * ey);
          const double ngx = bp.gx(i), ngy = bp.gy(i);
          const double inv_norm = 1.0 / std::sqrt(ngx * ngx + ngy * ngy);
          const double nx = -ngx * inv_norm, ny = -ngy * inv_norm;
          double       n0[3], n1[3]; // N^Q at the edge's ends (t = 0 at corner j, t = 1 at k)
          for (int b = 0; b < 3; ++b)
            n0[b] = at_corner[b][j], n1[b] = at_corner[b][k];
          double int_j = 0.0, int_k = 0.0; // \int phi_Q N_j ds, \int phi_Q N_k ds
          for (int m = 0; m < 3; ++m)       // sub-triangle m of Q: phi_Q = 3 N^Q_m
            {
              double t_lo = 0.0, t_hi = 1.0;
              if (!clip_parameter(n0[m], n1[m], false, t_lo, t_hi))
                continue;
              bool inside = true;
              for (int o = 0; o < 3 && inside; ++o)
                if (o != m) // N_o - N_m >= 0; a segment exactly on the dividing line goes to the lower index
                  {
                    const double g0 = n0[o] - n0[m], g1 = n1[o] - n1[m];
                    if (g0 == 0.0 && g1 == 0.0)
                      inside = m < o;
                    else
                      inside = clip_parameter(g0, g1, true, t_lo, t_hi);
                  }
              if (!inside || !(t_hi > t_lo))
                continue;
              const double f0 = 3.0 * (n0[m] + (n1[m] - n0[m]) * t_lo);
              const double f1 = 3.0 * (n0[m] + (n1[m] - n0[m]) * t_hi);
              const double ls = length * (t_hi - t_lo);
              // \int f w ds for linear f, w: ls / 6 (2 f0 w0 + f0 w1 + f1 w0 + 2 f1 w1)
              const double wk0 = t_lo, wk1 = t_hi, wj0 = 1.0 - t_lo, wj1 = 1.0 - t_hi;
              int_k += ls / 6.0 * (2.0 * f0 * wk0 + f0 * wk1 + f1 * wk0 + 2.0 * f1 * wk1);
              int_j += ls / 6.0 * (2.0 * f0 * wj0 + f0 * wj1 + f1 * wj0 + 2.0 * f1 * wj1);
            }
          fx[j] -= int_j * nx;
          fy[j] -= int_j * ny;
          fx[k] -= int_k * nx;
          fy[k] -= int_k * ny;
        }
    }
  } // namespace potential_contact_detail

  /**
   * True if a separating axis is found: the boxes of the two triangles do not overlap
   * (or only touch), or a line through an edge of either triangle has the other
   * triangle wholly beyond it, by more than 1e-8 of that edge's length (0.25 nm on a
   * 25 mm edge). Then potential_contact() is exactly zero: its clipping errs by
   * round-off, orders of magnitude below the margin, so every clipped polygon and edge
   * segment comes out empty. The boxes settle most pairs of a detection; the edges the
   * candidates of a fragmented zone, most of which are neighbours across open cracks
   * whose boxes overlap though the triangles do not.
   */
  inline bool
  clearly_separated(const TriangleCorners &c, const TriangleCorners &t) noexcept
  {
    if (std::max({c.x[0], c.x[1], c.x[2]}) <= std::min({t.x[0], t.x[1], t.x[2]}) ||
        std::max({t.x[0], t.x[1], t.x[2]}) <= std::min({c.x[0], c.x[1], c.x[2]}) ||
        std::max({c.y[0], c.y[1], c.y[2]}) <= std::min({t.y[0], t.y[1], t.y[2]}) ||
        std::max({t.y[0], t.y[1], t.y[2]}) <= std::min({c.y[0], c.y[1], c.y[2]}))
      return true;
    const auto beyond_an_edge_of = [](const TriangleCorners &p, const TriangleCorners &q) {
      for (int i = 0; i < 3; ++i)
        {
          const int    j = (i + 1) % 3, k = (i + 2) % 3;
          const double nx = p.y[j] - p.y[i], ny = p.x[i] - p.x[j]; // normal of edge i-j
          const double line     = nx * p.x[i] + ny * p.y[i];
          const double inward   = nx * p.x[k] + ny * p.y[k] > line ? 1.0 : -1.0; // p's side
          const double margin   = 1e-8 * (nx * nx + ny * ny);
          bool         all_beyond = true;
          for (int v = 0; v < 3 && all_beyond; ++v)
            all_beyond = inward * (nx * q.x[v] + ny * q.y[v] - line) < -margin;
          if (all_beyond)
            return true;
        }
      return false;
    };
    return beyond_an_edge_of(c, t) || beyond_an_edge_of(t, c);
  }

  /**
   * Potential contact force between a contactor and a target triangle, symmetric in
   * the two. `normal_penalty` p_n [Pa], `thickness` t_h [m]. A degenerate triangle
   * (zero area) gives a zero result. The force on the contactor as a whole points
   * away from the target; for a flat overlap of depth d and length L between edges
   * whose opposite corners are at heights H_C and H_T, it is about
   * 3 p_n t_h L d (1 / H_C + 1 / H_T) (exact form in the theory note).
   */
  inline ContactResult
  potential_contact(const TriangleCorners &contactor,
                    const TriangleCorners &target,
                    const double           normal_penalty,
                    const double           thickness) noexcept
  {
    using namespace potential_contact_detail;
    ContactResult r{};
    // Local origin halfway between the centroids (the same when the two are swapped):
    // areas of small overlaps far from the global origin keep their digits.
    const double ox = 0.5 * ((contactor.x[0] + contactor.x[1] + contactor.x[2]) / 3.0 +
                             (target.x[0] + target.x[1] + target.x[2]) / 3.0);
    const double oy = 0.5 * ((contactor.y[0] + contactor.y[1] + contactor.y[2]) / 3.0 +
                             (target.y[0] + target.y[1] + target.y[2]) / 3.0);
    TriangleCorners c, t;
    for (int a = 0; a < 3; ++a)
      {
        c.x[a] = contactor.x[a] - ox;
        c.y[a] = contactor.y[a] - oy;
        t.x[a] = target.x[a] - ox;
        t.y[a] = target.y[a] - oy;
      }
    Barycentric bc, bt;
    if (!make_barycentric(c, bc) || !make_barycentric(t, bt))
      return r;
    double e_c, e_t, area_c, mx_c, my_c, area_t, mx_t, my_t;
    one_side(c, bc, bt, r.fx, r.fy, e_c, area_c, mx_c, my_c);
    one_side(t, bt, bc, r.fx + 3, r.fy + 3, e_t, area_t, mx_t, my_t);
    const double scale = normal_penalty * thickness;
    for (int a = 0; a < 6; ++a)
      {
        r.fx[a] *= scale;
        r.fy[a] *= scale;
      }
    r.energy = scale * (e_c + e_t);
    // both sides tile the same overlap; the average is symmetric in the two triangles
    r.overlap_area = 0.5 * (area_c + area_t);
    if (r.overlap_area > 0.0)
      {
        const double px = 0.5 * (mx_c + mx_t) / r.overlap_area;
        const double py = 0.5 * (my_c + my_t) / r.overlap_area;
        for (int a = 0; a < 3; ++a)
          {
            r.contactor_weights[a] = bc(a, px, py);
            r.target_weights[a]    = bt(a, px, py);
          }
        r.point_x = px + ox;
        r.point_y = py + oy;
      }
    // direction from the difference of the two totals: antisymmetric under a swap
    const double sx = 0.5 * ((r.fx[0] + r.fx[1] + r.fx[2]) - (r.fx[3] + r.fx[4] + r.fx[5]));
    const double sy = 0.5 * ((r.fy[0] + r.fy[1] + r.fy[2]) - (r.fy[3] + r.fy[4] + r.fy[5]));
    r.normal_force  = std::sqrt(sx * sx + sy * sy);
    if (r.normal_force > 0.0)
      {
        r.normal_x = sx / r.normal_force;
        r.normal_y = sy / r.normal_force;
      }
    return r;
  }

  // ------------------------------------------------------------------ friction

  /** Per-pair friction state: elastic tangential displacement of the contactor
   *  relative to the target, along the tangent (-normal_y, normal_x) [m]. */
  struct FrictionState
  {
    double slip = 0.0;
  };

  struct FrictionResult
  {
    double tangential_force; ///< on the contactor along the tangent [N] (target: the opposite)
    double dissipation;      ///< friction work dissipated in this increment [J], >= 0
    double elastic_energy;   ///< 1/2 p_t slip^2 stored in the tangential spring after the update [J]
    bool   sliding;
  };

  /**
   * Coulomb friction by a tangential penalty with return mapping. Trial slip
   * s = state.slip + slip_increment, trial force -p_t s; if |p_t s| <= mu |f_n| it
   * sticks (state.slip = s), else it slides: force -mu |f_n| sign(s), state.slip =
   * mu |f_n| / p_t sign(s), dissipation mu |f_n| (|s| - mu |f_n| / p_t).
   * With no normal force the state is reset to zero and the force is zero.
   * `tangential_penalty` p_t [N/m], `friction_coefficient` mu [-].
   */
  inline FrictionResult
  coulomb_friction(FrictionState &state,
                   const double   slip_increment,
                   const double   normal_force,
                   const double   tangential_penalty,
                   const double   friction_coefficient) noexcept
  {
    FrictionResult r{0.0, 0.0, 0.0, false};
    if (!(normal_force != 0.0) || !(tangential_penalty > 0.0))
      {
        state.slip = 0.0;
        return r;
      }
    const double s   = state.slip + slip_increment;
    const double cap = friction_coefficient * std::abs(normal_force);
    if (tangential_penalty * std::abs(s) <= cap)
      {
        state.slip         = s;
        r.tangential_force = -tangential_penalty * s;
      }
    else
      {
        const double sign     = s < 0.0 ? -1.0 : 1.0;
        const double s_cap    = cap / tangential_penalty;
        state.slip            = sign * s_cap;
        r.tangential_force    = -sign * cap;
        r.dissipation         = cap * (std::abs(s) - s_cap);
        r.sliding             = true;
      }
    r.elastic_energy = 0.5 * tangential_penalty * state.slip * state.slip;
    return r;
  }

  /**
   * Tangential slip increment at the contact point: ((v_C - v_T) . t) dt, with
   * t = (-normal_y, normal_x) and the velocities interpolated at the point by the
   * barycentric weights. vx, vy: the six corner velocities in the order of the result.
   */
  inline double
  tangential_slip_increment(const ContactResult &c,
                            const double        *vx,
                            const double        *vy,
                            const double         dt) noexcept
  {
    double ux = 0.0, uy = 0.0;
    for (int a = 0; a < 3; ++a)
      {
        ux += c.contactor_weights[a] * vx[a] - c.target_weights[a] * vx[3 + a];
        uy += c.contactor_weights[a] * vy[a] - c.target_weights[a] * vy[3 + a];
      }
    return (-c.normal_y * ux + c.normal_x * uy) * dt;
  }

  /**
   * Adds the friction force: `tangential_force` along t on the contactor, its opposite
   * on the target, both at the contact point, distributed by the barycentric weights
   * (zero total force and zero total moment).
   */
  inline void
  add_tangential_force(ContactResult &c, const double tangential_force) noexcept
  {
    const double tx = -c.normal_y * tangential_force, ty = c.normal_x * tangential_force;
    for (int a = 0; a < 3; ++a)
      {
        c.fx[a] += c.contactor_weights[a] * tx;
        c.fy[a] += c.contactor_weights[a] * ty;
        c.fx[3 + a] -= c.target_weights[a] * tx;
        c.fy[3 + a] -= c.target_weights[a] * ty;
      }
  }
} // namespace rc_fdem::contact
