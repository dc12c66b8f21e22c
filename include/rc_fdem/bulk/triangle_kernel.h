#pragma once

#include <rc_fdem/bulk/cst_kinematics.h>
#include <rc_fdem/bulk/triangle_set.h>
#include <rc_fdem/joints/edge_force_slots.h>
#include <rc_fdem/time/nodal_state.h>

#include <cstddef>
#include <vector>

namespace rc_fdem::bulk
{
  /** What one explicit step needs besides the state. */
  struct StepInput
  {
    double dt;         // s
    double gravity_x;  // m/s^2
    double gravity_y;
    // the velocity update takes kick_fraction dt: 1/2 in the first step, which starts
    // the leapfrog from v(0) (v(1/2) = v(0) + dt a(0) / 2), 1 after
    double kick_fraction = 1.0;
    // nodal loads of force passes (contact, bars), read only (the passes' thread clears
    // them before it adds the next step's); null without
    const double *load_x = nullptr, *load_y = nullptr;
    // with_mass_damping: f = -rate m v(n - 1/2) on every free direction (inverse mass
    // > 0), 1/s: an impact sequence's settling between impacts
    double mass_damping_rate = 0.0;
  };

  /** What the triangle pass sums over its range besides the update. */
  struct StepSums
  {
    // -sum f_visc . v(n) (W), v(n) the mean of the half-step velocities; 0 without damping
    double viscous_power = 0.0;
    // with_mass_damping: sum f_d . v(n + 1/2) of the mass damping's forces f_d (W, <= 0),
    // and the kinetic energy of v(n + 1/2), J
    double mass_damping_power = 0.0, kinetic_energy = 0.0;
  };

  /**
   * The fused triangle step for triangles [begin, end): internal force of each
   * finite-strain CST (elastic + optional viscous part), plus the bond forces its
   * edges received from the joint pass, plus gravity, then the central-difference
   * update of the triangle's own three nodes (with_loads: plus the nodal loads of
   * the force passes, which it only reads):
   *   v(n+1/2) = v(n-1/2) + dt f(n) / m,   x(n+1) = x(n) + dt v(n+1/2),
   * with v(1/2) = v(0) + dt f(0) / (2 m) in the first step (StepInput::kick_fraction).
   * Race-free without atomics because every triangle owns its nodes. The effects
   * are template arguments, so a scene without damping, gravity or joints runs a
   * kernel that has none of their instructions.
   *
   * with_mass_damping adds the force -rate m v(n - 1/2) on the free directions to the
   * passes' loads, where the settling pass of an impact sequence used to add it (the
   * same sums, so the same bits), and sums its power and the kinetic energy after the
   * update, which the sequence's rest criterion and ledger need: no pass over the nodes
   * of its own, and no second core reading all of them.
   *
   * Returns the range's sums (StepSums).
   */
  template <bool with_damping, bool with_gravity, bool with_joints, bool with_loads = false,
            bool with_mass_damping = false>
  StepSums
  advance_triangles(const unsigned int            begin,
                    const unsigned int            end,
                    const TriangleSet            &triangles,
                    const joints::EdgeForceSlots &slots,
                    const StepInput              &step,
                    NodalState                   &state)
  {
    const std::size_t n = triangles.n_triangles;
    // One restrict pointer per corner stream, indexed by the triangle: the loop then
    // reads and writes contiguous memory (through index arithmetic like n + e, or
    // through struct members, GCC falls back to gathers and scatters).
    double *const __restrict x0 = state.x.data(), *const __restrict x1 = x0 + n,
                             *const __restrict x2 = x1 + n;
    double *const __restrict y0 = state.y.data(), *const __restrict y1 = y0 + n,
                             *const __restrict y2 = y1 + n;
    double *const __restrict u0 = state.vx.data(), *const __restrict u1 = u0 + n,
                             *const __restrict u2 = u1 + n;
    double *const __restrict w0 = state.vy.data(), *const __restrict w1 = w0 + n,
                             *const __restrict w2 = w1 + n;
    double *const __restrict fx0 = state.fx.data(), *const __restrict fx1 = fx0 + n,
                             *const __restrict fx2 = fx1 + n;
    double *const __restrict fy0 = state.fy.data(), *const __restrict fy1 = fy0 + n,
                             *const __restrict fy2 = fy1 + n;
    const double *const __restrict m0 = state.mass.data(), *const __restrict m1 = m0 + n,
                                   *const __restrict m2 = m1 + n;
    const double *const __restrict ix0 = state.inverse_mass_x.data(),
                                   *const __restrict ix1 = ix0 + n, *const __restrict ix2 = ix1 + n;
    const double *const __restrict iy0 = state.inverse_mass_y.data(),
                                   *const __restrict iy1 = iy0 + n, *const __restrict iy2 = iy1 + n;
    const double *const __restrict ia  = triangles.inv_a.data();
    const double *const __restrict ib  = triangles.inv_b.data();
    const double *const __restrict ic  = triangles.inv_c.data();
    const double *const __restrict id  = triangles.inv_d.data();
    const double *const __restrict vol = triangles.volume.data();
    const double *const __restrict lam = triangles.lambda.data();
    const double *const __restrict mu  = triangles.mu.data();
    const double *const __restrict eta = triangles.viscosity.data();
    // Edge slots (k, end) as six contiguous streams; unused without joints.
    const double *const __restrict sx0 = slots.fx.data(), *const __restrict sx1 = sx0 + n,
                                   *const __restrict sx2 = sx1 + n, *const __restrict sx3 = sx2 + n,
                                   *const __restrict sx4 = sx3 + n, *const __restrict sx5 = sx4 + n;
    const double *const __restrict sy0 = slots.fy.data(), *const __restrict sy1 = sy0 + n,
                                   *const __restrict sy2 = sy1 + n, *const __restrict sy3 = sy2 + n,
                                   *const __restrict sy4 = sy3 + n, *const __restrict sy5 = sy4 + n;
    // (no arithmetic on the null pointers of a scene without loads)
    const double *const __restrict lx0 = step.load_x, *const __restrict lx1 = with_loads ? lx0 + n : lx0,
                                   *const __restrict lx2 = with_loads ? lx1 + n : lx0;
    const double *const __restrict ly0 = step.load_y, *const __restrict ly1 = with_loads ? ly0 + n : ly0,
                                   *const __restrict ly2 = with_loads ? ly1 + n : ly0;
    (void)lx0, (void)lx1, (void)lx2, (void)ly0, (void)ly1, (void)ly2;
    const double dt = step.dt, gx = step.gravity_x, gy = step.gravity_y;
    const double dt_kick = step.kick_fraction * step.dt;
    const double rate = step.mass_damping_rate;
    (void)eta, (void)gx, (void)gy, (void)m0, (void)m1, (void)m2, (void)rate;
    (void)sx0, (void)sx1, (void)sx2, (void)sx3, (void)sx4, (void)sx5;
    (void)sy0, (void)sy1, (void)sy2, (void)sy3, (void)sy4, (void)sy5;

    double viscous_power = 0.0, damping_power = 0.0, kinetic = 0.0;
#pragma omp simd reduction(+ : viscous_power, damping_power, kinetic)
    for (std::size_t e = begin; e < end; ++e)
      {
        const Matrix2 F = edge_map(x1[e] - x0[e], y1[e] - y0[e], x2[e] - x0[e],
                                   y2[e] - y0[e], ia[e], ib[e], ic[e], id[e]);
        double        energy_density;
        const Matrix2 S = svk_second_piola(F, lam[e], mu[e], energy_density);
        // First Piola-Kirchhoff stress P = F S.
        const double Pxx = F.xx * S.xx + F.xy * S.yx, Pxy = F.xx * S.xy + F.xy * S.yy;
        const double Pyx = F.yx * S.xx + F.yy * S.yx, Pyy = F.yx * S.xy + F.yy * S.yy;
        // f_a = -V0 P grad N_a; grad N_1 = (a, b), grad N_2 = (c, d), f_0 = -f_1 - f_2.
        const double V   = vol[e];
        double       f1x = -V * (Pxx * ia[e] + Pxy * ib[e]);
        double       f1y = -V * (Pyx * ia[e] + Pyy * ib[e]);
        double       f2x = -V * (Pxx * ic[e] + Pxy * id[e]);
        double       f2y = -V * (Pyx * ic[e] + Pyy * id[e]);
        double       f0x = -f1x - f2x;
        double       f0y = -f1y - f2y;
        double fv0x = 0.0, fv0y = 0.0, fv1x = 0.0, fv1y = 0.0, fv2x = 0.0, fv2y = 0.0;
        if constexpr (with_damping)
          {
            const Matrix2 F_dot = edge_map(u1[e] - u0[e], w1[e] - w0[e],
                                           u2[e] - u0[e], w2[e] - w0[e],
                                           ia[e], ib[e], ic[e], id[e]);
            const Matrix2 Pv = viscous_first_piola(F, F_dot, eta[e]);
            fv1x = -V * (Pv.xx * ia[e] + Pv.xy * ib[e]);
            fv1y = -V * (Pv.yx * ia[e] + Pv.yy * ib[e]);
            fv2x = -V * (Pv.xx * ic[e] + Pv.xy * id[e]);
            fv2y = -V * (Pv.yx * ic[e] + Pv.yy * id[e]);
            fv0x = -fv1x - fv2x, fv0y = -fv1y - fv2y;
            f0x += fv0x, f0y += fv0y, f1x += fv1x, f1y += fv1y, f2x += fv2x, f2y += fv2y;
            // Dissipation -f_v . v(n) dt with v(n) the mean of the two half-step
            // velocities: this half uses v(n - 1/2), the other half follows the update.
            viscous_power -= 0.5 * (fv0x * u0[e] + fv0y * w0[e] + fv1x * u1[e] +
                                    fv1y * w1[e] + fv2x * u2[e] + fv2y * w2[e]);
          }
        if constexpr (with_joints)
          {
            // Edge k carries slot (k, 0) at node k and slot (k, 1) at node k + 1.
            f0x += sx0[e] + sx5[e], f0y += sy0[e] + sy5[e];
            f1x += sx1[e] + sx2[e], f1y += sy1[e] + sy2[e];
            f2x += sx3[e] + sx4[e], f2y += sy3[e] + sy4[e];
          }
        // the mass damping's forces, as the settling pass computed them (its sign and
        // product order), from v(n - 1/2), before the update
        double d0x = 0.0, d0y = 0.0, d1x = 0.0, d1y = 0.0, d2x = 0.0, d2y = 0.0;
        if constexpr (with_mass_damping)
          {
            d0x = ix0[e] > 0.0 ? -rate * m0[e] * u0[e] : 0.0, d0y = iy0[e] > 0.0 ? -rate * m0[e] * w0[e] : 0.0;
            d1x = ix1[e] > 0.0 ? -rate * m1[e] * u1[e] : 0.0, d1y = iy1[e] > 0.0 ? -rate * m1[e] * w1[e] : 0.0;
            d2x = ix2[e] > 0.0 ? -rate * m2[e] * u2[e] : 0.0, d2y = iy2[e] > 0.0 ? -rate * m2[e] * w2[e] : 0.0;
            // the last term of the loads' sum, as the pass that came last added it
            f0x += (with_loads ? lx0[e] : 0.0) + d0x, f0y += (with_loads ? ly0[e] : 0.0) + d0y;
            f1x += (with_loads ? lx1[e] : 0.0) + d1x, f1y += (with_loads ? ly1[e] : 0.0) + d1y;
            f2x += (with_loads ? lx2[e] : 0.0) + d2x, f2y += (with_loads ? ly2[e] : 0.0) + d2y;
          }
        else if constexpr (with_loads)
          {
            f0x += lx0[e], f0y += ly0[e], f1x += lx1[e], f1y += ly1[e];
            f2x += lx2[e], f2y += ly2[e];
          }
        if constexpr (with_gravity)
          {
            f0x += m0[e] * gx, f0y += m0[e] * gy;
            f1x += m1[e] * gx, f1y += m1[e] * gy;
            f2x += m2[e] * gx, f2y += m2[e] * gy;
          }
        fx0[e] = f0x, fy0[e] = f0y, fx1[e] = f1x, fy1[e] = f1y;
        fx2[e] = f2x, fy2[e] = f2y;
        u0[e] += dt_kick * ix0[e] * f0x, w0[e] += dt_kick * iy0[e] * f0y;
        u1[e] += dt_kick * ix1[e] * f1x, w1[e] += dt_kick * iy1[e] * f1y;
        u2[e] += dt_kick * ix2[e] * f2x, w2[e] += dt_kick * iy2[e] * f2y;
        x0[e] += dt * u0[e], y0[e] += dt * w0[e];
        x1[e] += dt * u1[e], y1[e] += dt * w1[e];
        x2[e] += dt * u2[e], y2[e] += dt * w2[e];
        if constexpr (with_damping)
          viscous_power -= 0.5 * (fv0x * u0[e] + fv0y * w0[e] + fv1x * u1[e] +
                                  fv1y * w1[e] + fv2x * u2[e] + fv2y * w2[e]);
        if constexpr (with_mass_damping)
          {
            // the force of this step moves through v(n + 1/2) dt
            damping_power += d0x * u0[e] + d0y * w0[e] + d1x * u1[e] + d1y * w1[e] + d2x * u2[e] + d2y * w2[e];
            kinetic += 0.5 * m0[e] * (u0[e] * u0[e] + w0[e] * w0[e]) + 0.5 * m1[e] * (u1[e] * u1[e] + w1[e] * w1[e]) +
                       0.5 * m2[e] * (u2[e] * u2[e] + w2[e] * w2[e]);
          }
      }
    return {viscous_power, damping_power, kinetic};
  }

  /** Elastic (stored) energy of triangles [begin, end) at the current positions, J. */
  double
  strain_energy(unsigned int begin, unsigned int end, const TriangleSet &triangles,
                const NodalState &state);

  /** Cauchy stress (elastic + viscous) of each triangle, Pa. */
  void
  cauchy_stress(const TriangleSet &triangles, const NodalState &state,
                std::vector<double> &sxx, std::vector<double> &syy, std::vector<double> &sxy);
} // namespace rc_fdem::bulk
