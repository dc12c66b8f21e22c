#pragma once

#include <rc_fdem/joints/edge_force_slots.h>
#include <rc_fdem/joints/joint_set.h>
#include <rc_fdem/time/nodal_state.h>

#include <cmath>

namespace rc_fdem::joints
{
  /**
   * Current frame of a joint: unit tangent t along the mid-line of the two faces
   * (from a0 to a1) and unit normal n = (t_y, -t_x), pointing out of side A; plus the
   * face-to-face gaps d0 = b0 - a0 and d1 = b1 - a1. Taking the frame from the
   * current mid-line makes the separations objective under rigid rotation.
   */
  struct JointFrame
  {
    double tx, ty, nx, ny;
    double d0x, d0y, d1x, d1y;

    Separation
    at_point(const unsigned int point) const
    {
      const double w  = gauss_weight_first_end[point];
      const double dx = w * d0x + (1.0 - w) * d1x;
      const double dy = w * d0y + (1.0 - w) * d1y;
      return {dx * nx + dy * ny, dx * tx + dy * ty};
    }
  };

  inline JointFrame
  joint_frame(const JointSet &joints, const unsigned int j, const double *x, const double *y)
  {
    const JointGeometry g = joint_geometry(x, y, joints.node_a0[j], joints.node_a1[j],
                                           joints.node_b0[j], joints.node_b1[j]);
    return {g.tx, g.ty, g.ty, -g.tx, g.d0x, g.d0y, g.d1x, g.d1y};
  }

  /**
   * Bond forces of joints [begin, end) into their edge slots. Tractions come from
   * the constitutive law at two Gauss points per joint; each point's force
   * (sigma n + tau t) x area / 2 is shared between the two ends by the linear shape
   * functions. The law is a template argument: one inlined call per point, no
   * virtual dispatch.
   */
  template <class Law>
  void
  compute_joint_forces(const unsigned int begin,
                       const unsigned int end,
                       const JointSet    &joints,
                       Law               &law,
                       const NodalState  &state,
                       EdgeForceSlots    &slots)
  {
    const double *const __restrict x  = state.x.data();
    const double *const __restrict y  = state.y.data();
    double *const __restrict       sx = slots.fx.data();
    double *const __restrict       sy = slots.fy.data();
    const unsigned int *const __restrict na0 = joints.node_a0.data();
    const unsigned int *const __restrict na1 = joints.node_a1.data();
    const unsigned int *const __restrict nb0 = joints.node_b0.data();
    const unsigned int *const __restrict nb1 = joints.node_b1.data();
    const unsigned int *const __restrict sa0 = joints.slot_a0.data();
    const unsigned int *const __restrict sa1 = joints.slot_a1.data();
    const unsigned int *const __restrict sb0 = joints.slot_b0.data();
    const unsigned int *const __restrict sb1 = joints.slot_b1.data();
    const double *const __restrict area = joints.area.data();
    auto                           kernel = law.kernel();
    constexpr double w0 = gauss_weight_first_end[0], w1 = gauss_weight_first_end[1];
    // Every slot belongs to exactly one joint, so iterations never write the same
    // place: the loop may be vectorised (gathers of positions, scatters of forces).
#pragma omp simd
    for (unsigned int j = begin; j < end; ++j)
      {
        [[maybe_unused]] const auto [tx, ty, d0x, d0y, d1x, d1y, length] =
          joint_geometry(x, y, na0[j], na1[j], nb0[j], nb1[j]);
        const double half_area = 0.5 * area[j];
        double f0x = 0.0, f0y = 0.0, f1x = 0.0, f1y = 0.0;
        for (unsigned int p = 0; p < 2; ++p)
          {
            const double w  = p == 0 ? w0 : w1;
            const double dx = w * d0x + (1.0 - w) * d1x, dy = w * d0y + (1.0 - w) * d1y;
            const Separation s{dx * ty - dy * tx, dx * tx + dy * ty};
            const auto   traction = kernel.traction(j, p, s);
            // Force of this point: (sigma n + tau t) x area / 2, shared by the ends.
            const double Fx = half_area * (traction.normal * ty + traction.shear * tx);
            const double Fy = half_area * (-traction.normal * tx + traction.shear * ty);
            f0x += w * Fx, f0y += w * Fy;
            f1x += (1.0 - w) * Fx, f1y += (1.0 - w) * Fy;
          }
        sx[sa0[j]] = f0x, sy[sa0[j]] = f0y;
        sx[sa1[j]] = f1x, sy[sa1[j]] = f1y;
        sx[sb0[j]] = -f0x, sy[sb0[j]] = -f0y;
        sx[sb1[j]] = -f1x, sy[sb1[j]] = -f1y;
      }
  }

  /** Recoverable energy of joints [begin, end) at the current positions, J. */
  template <class Law>
  double
  joint_stored_energy(const unsigned int begin, const unsigned int end,
                      const JointSet &joints, const Law &law, const NodalState &state)
  {
    double energy = 0.0;
    for (unsigned int j = begin; j < end; ++j)
      {
        const JointFrame frame = joint_frame(joints, j, state.x.data(), state.y.data());
        for (unsigned int p = 0; p < 2; ++p)
          energy += 0.5 * joints.area[j] * law.stored_energy_density(j, p, frame.at_point(p));
      }
    return energy;
  }
} // namespace rc_fdem::joints
