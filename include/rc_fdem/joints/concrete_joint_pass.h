#pragma once

// The joint pass of concrete joints (doc/theory/concrete_joint.md, "In the time loop"):
// for joints [begin, end) of a group, the separations at the two Gauss points from
// the current mid-line frame (as the elastic pass), the concrete law with the
// point's history, forces into the joint's four edge slots, and the work of the
// step by the trapezoid rule over the separation increment.
//
// Most points are intact and below both elastic limits, where the law is the
// parabola of eq. 2 in tension and linear in sliding, and leaves the state alone.
// The pass therefore runs in chunks of joints, in four loops (doc/performance.md,
// "Fracture"):
//   0. with the rate effect, the points' last opening, factor and damage into chunk arrays
//      (the points are a structure of arrays, ConcreteJointPoints);
//   1. frame, separations and the intact elastic tractions (vectorised), with a
//      flag on every point below both elastic limits; with the rate effect, loop
//      1b does the tractions, at the strength factor of the tabulated DIF (no pow);
//   1c. the points sorted once into lists: the damaged ones (0 < D < 1) go through the
//      law's softened branch, vectorised over their list (detail::SoftenedLaw), where their
//      damage does not grow;
//   2. the full law (damage growth, exp, mixed mode, strain rate) for the other listed
//      points, after the frames of the joints turned apart or broken at both points;
//   3. forces into the slots (vectorised);
//   4. work of the step and the points' last separation and traction (vectorised), the
//      work summed in joint order.
// The arithmetic is the law's own, operation for operation: the results are the
// same bits as calling evaluate_concrete_joint() at every point.

#include <rc_fdem/joints/concrete_joint_group.h>

#include <algorithm>
#include <cmath>

namespace rc_fdem::joints
{
  namespace detail
  {
    /** Joints per chunk: the scratch arrays (about 18 kB) stay in the L1 cache. */
    inline constexpr unsigned int concrete_pass_chunk = 128;

    /**
     * A joint whose faces have turned apart by more than this (0.05 rad, 2.9 degrees)
     * is broken at both points. A crack that carries tension keeps its faces nearly
     * parallel: both points below the critical opening delta_c (about 50 um for the
     * Toronto concrete) allow a turn of at most 2 delta_c / (0.58 h), 0.007 rad at h =
     * 25 mm, and the triangles' own strains turn an edge by about 0.01 rad. A larger
     * turn with a point still intact is a hinge about that Gauss point, which the
     * two-point rule cannot represent (doc/verification_stability.md 3).
     */
    inline constexpr double cos_turn_limit = 0.99875026039496628; // cos(0.05)

    /**
     * evaluate_concrete_joint() for a point with D = 0 and strength factor 1 (no
     * strain-rate effect), written out so that the joint loop can vectorise it:
     * the same operations in the same order (detail::current_strength, then the
     * law's intact branch), hence the same bits. `below_limits` is false where the
     * full law must run instead (past an elastic limit, or NaN). The law would also
     * store strength_factor = 1 in the state; without the rate effect it already is.
     */
    struct IntactElasticLaw
    {
      double tensile_strength, cohesion, friction_coefficient, normal_penalty, tangential_penalty;
      double inv_tensile_limit_per_size;

      explicit IntactElasticLaw(const ConcreteJointParameters &p)
        : tensile_strength(p.tensile_strength)
        , cohesion(p.cohesion)
        , friction_coefficient(p.friction_coefficient)
        , normal_penalty(p.normal_penalty)
        , tangential_penalty(p.tangential_penalty)
        , inv_tensile_limit_per_size(p.inv_tensile_limit_per_size)
      {}

      struct Result
      {
        double normal, shear;
        bool   below_limits;
      };

      /**
       * coupled() at a strength factor k >= 1 of the rate effect: the law's operations at
       * that factor (detail::current_strength), hence the same bits. k = 1 gives coupled().
       */
      Result
      coupled_at_factor(const double h, const double opening, const double sliding, const double k) const
      {
        const double inv_h       = 1.0 / h;
        const double stiffness   = normal_penalty * inv_h;
        const double compression = stiffness * std::max(-opening, 0.0);
        const double shear_strength = k * (cohesion + friction_coefficient * compression);
        const double inv_k          = 1.0 / k;
        const double x = opening * (inv_tensile_limit_per_size * inv_k * inv_h);
        const double tangential_stiffness = tangential_penalty * inv_h;
        const double elastic_shear        = tangential_stiffness * std::abs(sliding);
        const double normal = opening < 0.0 ? stiffness * opening : (k * tensile_strength) * x * (2.0 - x);
        const bool below_limits = (x <= 1.0) & (elastic_shear <= shear_strength); // &: no branch
        return {normal, tangential_stiffness * sliding, below_limits};
      }

      /** normal_only() at a strength factor k >= 1 (see coupled_at_factor()). */
      Result
      normal_only_at_factor(const double h, const double opening, const double sliding, const double k) const
      {
        const double inv_h     = 1.0 / h;
        const double stiffness = normal_penalty * inv_h;
        const double inv_k     = 1.0 / k;
        const double x         = opening * (inv_tensile_limit_per_size * inv_k * inv_h);
        const double normal = opening < 0.0 ? stiffness * opening : (k * tensile_strength) * x * (2.0 - x);
        return {normal, tangential_penalty / h * sliding, x <= 1.0};
      }

      /** With shear softening: eq. 2 in tension, sliding linear up to the Mohr-Coulomb strength.
       *  (k = 1: the products with k are exact, so these are the bits of the law at factor 1.) */
      Result
      coupled(const double h, const double opening, const double sliding) const
      {
        return coupled_at_factor(h, opening, sliding, 1.0);
      }

      /** Without shear softening: the law sees no sliding; sliding is the penalty p_t / h. */
      Result
      normal_only(const double h, const double opening, const double sliding) const
      {
        return normal_only_at_factor(h, opening, sliding, 1.0);
      }
    };

    /**
     * evaluate_concrete_joint() for a damaged point (0 < D < 1) whose damage does not grow
     * in this evaluation, written out so that a loop over such points can vectorise: the
     * same operations in the same order (current_strength at the frozen factor, the trial
     * damage, then the law's normal and shear branches), hence the same bits. `z` is
     * max(hordijk_z(D), 0), which the caller finds outside the vector loop (exp). `grows`
     * is 1 where the trial damage exceeds D: the caller then runs the law itself and ignores
     * the rest. Without shear softening the law sees no sliding (`sliding_seen` 0), as the
     * pass calls it.
     */
    struct SoftenedLaw
    {
      // a copy of the law's constants, made once outside the loop: read through a
      // reference inside a branch, a constant became a masked load, which stops GCC 12
      // from vectorising
      ConcreteJointParameters p;

      explicit SoftenedLaw(const ConcreteJointParameters &parameters)
        : p(parameters)
      {}

      struct Result
      {
        double normal, shear, residual_fraction, secant_fraction;
        double grows; // 1 or 0 (a bool stops GCC 12 from vectorising the caller's loop)
      };

      Result
      evaluate(const double h, const double normal_opening, const double sliding_seen, const double damage,
               const double k, const double z, const double envelope_opening, const double residual_fraction,
               const double secant_fraction) const
      {
        // current_strength() with D > 0: the frozen factor k
        const double inv_h             = 1.0 / h;
        const double stiffness         = p.normal_penalty * inv_h;
        const double compression       = stiffness * std::max(-normal_opening, 0.0);
        const double shear_strength    = k * (p.cohesion + p.friction_coefficient * compression);
        const double inv_k             = 1.0 / k;
        const double tangential        = p.tangential_penalty * inv_h;
        const double tensile           = k * p.tensile_strength;
        const double tensile_limit     = p.tensile_limit_per_size * k * h;
        const double inv_tensile_limit = p.inv_tensile_limit_per_size * inv_k * inv_h;
        const double shear_limit       = h * shear_strength * p.inv_tangential_penalty;
        // evaluate_concrete_joint()
        const double slip          = std::abs(sliding_seen);
        const double x             = normal_opening * inv_tensile_limit;
        const double elastic_shear = tangential * slip;
        const double inv_normal_length = k / (p.normal_softening_a - p.normal_softening_b * h * k * k);
        const double inv_shear_length  = k / (p.shear_softening_a - p.shear_softening_b * h * k * k);
        const double xi_n  = std::max(normal_opening - tensile_limit, 0.0) * inv_normal_length;
        const double xi_s  = std::max(slip - shear_limit, 0.0) * inv_shear_length;
        const double trial = std::sqrt(xi_n * xi_n + xi_s * xi_s);
        const double grows = trial > damage ? 1.0 : 0.0;
        const double r     = normal_opening <= 0.0 ? 0.0 : residual_fraction;
        const double x_env = envelope_opening * inv_tensile_limit;
        const double inv_c = r > 0.0 ? p.inv_reload_stiffness_ratio : 1.0;
        // (the divisions of secant_ratio() and of the secant's drop are done whatever the
        // branch, then selected: GCC does not if-convert a division, which may trap)
        const double inv_x_env = 1.0 / std::max(x_env, 1.0);
        const double secant    = x_env < 1.0 ? 2.0 - x_env : inv_x_env; // secant_ratio(x_env)
        const double line      = secant * std::max(x - r * x_env, 0.0) * inv_c;
        const double tension   = z * tensile * std::min(prepeak_shape(x), line);
        const double normal    = normal_opening < 0.0 ? stiffness * normal_opening : tension;
        const double dropped   = shear_strength / elastic_shear;
        const double fraction  = secant_fraction * elastic_shear > shear_strength ? dropped : secant_fraction;
        const double shear = z * fraction * elastic_shear;
        return {normal, std::copysign(shear, sliding_seen), r, fraction, grows};
      }
    };
  } // namespace detail

  template <bool shear_softening, bool strain_rate_effect, bool with_energy>
  void
  concrete_joint_chunk(const unsigned int first, const unsigned int end, ConcreteJointGroup &g,
                       const NodalState &state, EdgeForceSlots &slots, const double dt,
                       ConcretePassBlock &result)
  {
    constexpr unsigned int chunk = detail::concrete_pass_chunk;
    const unsigned int     n     = end - first;

    const double *const __restrict x  = state.x.data();
    const double *const __restrict y  = state.y.data();
    double *const __restrict       sx = slots.fx.data();
    double *const __restrict       sy = slots.fy.data();
    const JointSet                &J  = g.joints;
    const unsigned int *const __restrict na0 = J.node_a0.data() + first;
    const unsigned int *const __restrict na1 = J.node_a1.data() + first;
    const unsigned int *const __restrict nb0 = J.node_b0.data() + first;
    const unsigned int *const __restrict nb1 = J.node_b1.data() + first;
    const unsigned int *const __restrict sa0 = J.slot_a0.data() + first;
    const unsigned int *const __restrict sa1 = J.slot_a1.data() + first;
    const unsigned int *const __restrict sb0 = J.slot_b0.data() + first;
    const unsigned int *const __restrict sb1 = J.slot_b1.data() + first;
    const double *const __restrict area         = J.area.data() + first;
    const double *const __restrict element_size = J.element_size.data() + first;
    // the points' arrays from this chunk's first point on (point p of joint i: 2 i + p)
    ConcreteJointPoints &P = g.points; // (used through the pointers below only)
    double *const __restrict damage          = P.damage.data() + 2 * first;
    double *const __restrict strength_factor = P.strength_factor.data() + 2 * first;
    double *const __restrict last_o          = P.opening.data() + 2 * first;
    double *const __restrict last_s          = P.sliding.data() + 2 * first;
    double *const __restrict last_sigma      = P.normal_traction.data() + 2 * first;
    double *const __restrict last_tau        = P.shear_traction.data() + 2 * first;
    unsigned char *const __restrict face_a_frame = P.in_face_a_frame.data() + 2 * first;
    double *const __restrict envelope_opening  = P.normal_envelope_opening.data() + 2 * first;
    double *const __restrict residual_fraction = P.normal_residual_fraction.data() + 2 * first;
    double *const __restrict secant_fraction   = P.shear_secant_fraction.data() + 2 * first;
    double *const __restrict tension_share     = P.tension_share.data() + 2 * first;
    const ConcreteJointParameters  &law         = g.law;
    const detail::IntactElasticLaw  intact_law(law);
    constexpr double w0 = gauss_weight_first_end[0], w1 = gauss_weight_first_end[1];

    // Per joint of the chunk: the frame; per point ([p][i]): separations, tractions
    // and whether the point is below both elastic limits.
    alignas(64) double tangent_x[chunk], tangent_y[chunk], midline_length[chunk]; // loop 1's frame
    alignas(64) double opening[2][chunk], sliding[2][chunk];
    alignas(64) double normal[2][chunk], shear[2][chunk];
    alignas(64) bool   below_elastic_limits[2][chunk];
    // 1: the mid-line frame's couple; 0: broken at both points, face A's frame (loop 3b)
    alignas(64) double point_forces[chunk];
    alignas(64) bool   turned_apart[chunk]; // faces turned apart past the limit
    unsigned int       in_face_a[chunk], n_in_face_a = 0; // joints measured in face A's frame
    // with the rate effect: per point, the last opening, factor and damage, and the
    // factor of this pass where loop 1b found it (the damage as a double, not an
    // intact flag: a bool array stops GCC from vectorising loop 1b)
    alignas(64) double last_opening[2][chunk], last_factor[2][chunk], last_damage[2][chunk];
    alignas(64) double new_factor[2][chunk];
    constexpr bool     rate_in_loop_1 = strain_rate_effect && !with_energy;

    const double inv_dt = 1.0 / dt;
    // per unit time, not per step: the DIF rises alike on every mesh and time step
    const double max_factor_change = g.max_factor_rate * dt;

    // 0. With the rate effect, what loop 1b needs of the points' history, per point
    //    index p (the points' arrays interleave the two; strided loads in loop 1b
    //    would stop it from vectorising).
    if constexpr (rate_in_loop_1)
      for (unsigned int p = 0; p < 2; ++p)
#pragma omp simd
        for (unsigned int i = 0; i < n; ++i)
          {
            last_opening[p][i] = last_o[2 * i + p], last_factor[p][i] = strength_factor[2 * i + p];
            last_damage[p][i] = damage[2 * i + p];
          }

    // 1. Frame and separations; the tractions of intact points below their limits
    //    (with the rate effect: loop 1b).
#pragma omp simd
    for (unsigned int i = 0; i < n; ++i)
      {
        const auto [tx, ty, d0x, d0y, d1x, d1y, length] = joint_geometry(x, y, na0[i], na1[i], nb0[i], nb1[i]);
        tangent_x[i] = tx, tangent_y[i] = ty, midline_length[i] = length;
        point_forces[i] = 1.0;
        {
          const double ax = x[na1[i]] - x[na0[i]], ay = y[na1[i]] - y[na0[i]];
          const double bx = x[nb1[i]] - x[nb0[i]], by = y[nb1[i]] - y[nb0[i]];
          turned_apart[i] = ax * bx + ay * by <
                            detail::cos_turn_limit * std::sqrt((ax * ax + ay * ay) * (bx * bx + by * by));
        }
        for (unsigned int p = 0; p < 2; ++p)
          {
            const double w  = p == 0 ? w0 : w1;
            const double dx = w * d0x + (1.0 - w) * d1x, dy = w * d0y + (1.0 - w) * d1y;
            const double o = dx * ty - dy * tx, s = dx * tx + dy * ty;
            opening[p][i] = o, sliding[p][i] = s;
            if constexpr (strain_rate_effect || with_energy)
              below_elastic_limits[p][i] = false; // energy steps are rare; the rate: loop 1b
            else
              {
                const auto t = shear_softening ? intact_law.coupled(element_size[i], o, s) :
                                                 intact_law.normal_only(element_size[i], o, s);
                normal[p][i] = t.normal, shear[p][i] = t.shear;
                below_elastic_limits[p][i] = t.below_limits;
              }
          }
      }

    // 1b. With the rate effect, per point: the factor (the tabulated DIF, no pow), the
    //     law's clamp of it (current_strength) and the intact tractions at that factor.
    //     (A loop of its own: inside loop 1 the tables' gathers stop GCC from vectorising.)
    if constexpr (rate_in_loop_1)
      for (unsigned int p = 0; p < 2; ++p)
        {
          const double *const __restrict dif_lower = g.dif.lower_branch.data();
          const double *const __restrict dif_upper = g.dif.upper_branch.data();
          const std::int64_t             dif_last  = g.dif.last_interval;
#pragma omp simd
          for (unsigned int i = 0; i < n; ++i)
            {
              const double o = opening[p][i], s = sliding[p][i], h = element_size[i];
              const double rate   = (o - last_opening[p][i]) * inv_dt / h;
              const double factor = rate_limited_dynamic_factor(dif_lower, dif_upper, dif_last,
                                                                g.dif.max_strain_rate, rate,
                                                                last_factor[p][i], max_factor_change);
              const double k = std::min(law.max_strength_factor, std::max(1.0, factor));
              const auto   t = shear_softening ? intact_law.coupled_at_factor(h, o, s, k) :
                                                 intact_law.normal_only_at_factor(h, o, s, k);
              normal[p][i] = t.normal, shear[p][i] = t.shear, new_factor[p][i] = k;
              below_elastic_limits[p][i] = t.below_limits & (last_damage[p][i] == 0.0);
            }
        }

    // Which points need more than loop 1's tractions, listed once (no branch per point):
    // the damaged points (0 < D < 1) of joints whose faces have not turned apart go to the
    // vectorised softened branch (1c), every other point that is not intact and below both
    // elastic limits, or whose joint turned apart, to the law (2). With the rate effect an
    // intact point below its limits keeps loop 1b's factor. (The damage is read here, not
    // in loop 1: its strided load stopped GCC from vectorising loop 1.)
    alignas(64) int softened[2 * chunk], at_law[2 * chunk];
    unsigned int    n_softened = 0, n_at_law = 0;
    for (unsigned int q = 0; q < 2 * n; ++q)
      {
        const unsigned int i = q >> 1, p = q & 1;
        const double       d       = damage[q];
        const bool         turned  = turned_apart[i];
        const bool         elastic = below_elastic_limits[p][i] & (d == 0.0) & !turned;
        const bool         soft    = !with_energy & (d > 0.0) & (d < 1.0) & !turned;
        softened[n_softened] = int(q), n_softened += soft;
        at_law[n_at_law] = int(q), n_at_law += !elastic & !soft;
        if constexpr (rate_in_loop_1)
          strength_factor[q] = elastic ? new_factor[p][i] : strength_factor[q];
      }

    // 1c. The damaged points: the law's softened branch, vectorised over their list
    //     (SoftenedLaw); where the damage would grow, the law (2) runs instead. In a
    //     cracked beam a fifth of the points are damaged, and the scalar law at each,
    //     with its five divisions, was about 40 % of the pass (doc/performance.md).
    if (n_softened > 0)
      {
        alignas(64) double z[2 * chunk];
        for (unsigned int m = 0; m < n_softened; ++m)
          z[m] = std::max(hordijk_z(damage[softened[m]], law.hordijk_tail), 0.0);
        alignas(64) double s_normal[2 * chunk], s_shear[2 * chunk], s_residual[2 * chunk], s_secant[2 * chunk];
        alignas(64) double s_grows[2 * chunk];
        const detail::SoftenedLaw      softened_law(law);
        const double *const __restrict open_pq  = &opening[0][0];
        const double *const __restrict slide_pq = &sliding[0][0];
#pragma omp simd
        for (unsigned int m = 0; m < n_softened; ++m)
          {
            const int    q = softened[m], i = q >> 1, pq = (q & 1) * int(chunk) + i;
            const double s_seen = shear_softening ? slide_pq[pq] : 0.0;
            const auto   r = softened_law.evaluate(element_size[i], open_pq[pq], s_seen, damage[q], strength_factor[q],
                                                   z[m], envelope_opening[q], residual_fraction[q], secant_fraction[q]);
            s_normal[m] = r.normal, s_shear[m] = r.shear;
            s_residual[m] = r.residual_fraction, s_secant[m] = r.secant_fraction;
            s_grows[m] = r.grows;
          }
        for (unsigned int m = 0; m < n_softened; ++m)
          {
            const unsigned int q = softened[m], i = q >> 1, p = q & 1;
            if (s_grows[m] != 0.0)
              {
                at_law[n_at_law++] = int(q); // (points are independent: any order)
                continue;
              }
            normal[p][i] = s_normal[m];
            if constexpr (shear_softening)
              shear[p][i] = s_shear[m], secant_fraction[q] = s_secant[m];
            else
              shear[p][i] = law.tangential_penalty / element_size[i] * sliding[p][i];
            residual_fraction[q] = s_residual[m];
          }
      }

    // 2. The full law where damage can grow, or has: the original per-point code.
    //    2a. Joints turned apart or broken at both points (rare): their frame.
    for (unsigned int i = 0; i < n; ++i)
      {
        if (!turned_apart[i] && !(damage[2 * i] >= 1.0 && damage[2 * i + 1] >= 1.0))
          continue;
        // Broken at both points, the joint is only the faces' compression, and the
        // mid-line is no frame for it: a fragment that turns about the joint makes the
        // faces antiparallel, the mid-line vanishes and its normal flips (the 600 kg
        // SS1a blow-up, doc/verification_stability.md 3). Face A's own frame cannot
        // flip. At the switch the last separations are moved into the new frame (by
        // the difference of the two frames now), so that the trapezoid's increment
        // stays the old frame's.
        if (turned_apart[i]) // a hinge about one point: see detail::cos_turn_limit
          damage[2 * i] = damage[2 * i + 1] = 1.0;
        if (damage[2 * i] >= 1.0 && damage[2 * i + 1] >= 1.0) // both broken (is_broken())
          {
            [[maybe_unused]] const auto [tx, ty, d0x, d0y, d1x, d1y, face_length] =
              face_a_geometry(x, y, na0[i], na1[i], nb0[i], nb1[i]);
            const bool switching = !face_a_frame[2 * i];
            tangent_x[i] = tx, tangent_y[i] = ty;
            point_forces[i] = 0.0;
            in_face_a[n_in_face_a++] = i;
            for (unsigned int p = 0; p < 2; ++p)
              {
                const double        w     = p == 0 ? w0 : w1;
                const double dx = w * d0x + (1.0 - w) * d1x, dy = w * d0y + (1.0 - w) * d1y;
                const double o = dx * ty - dy * tx, s = dx * tx + dy * ty;
                if (switching)
                  {
                    last_o[2 * i + p] += o - opening[p][i], last_s[2 * i + p] += s - sliding[p][i];
                    face_a_frame[2 * i + p] = 1;
                  }
                opening[p][i] = o, sliding[p][i] = s;
              }
          }
      }
    //    2b. The listed points.
    for (unsigned int m = 0; m < n_at_law; ++m)
      {
        const unsigned int q = at_law[m], i = q >> 1, p = q & 1;
        const double        h     = element_size[i];
        const double        o = opening[p][i], s = sliding[p][i];
        ConcreteJointState  state{damage[q],           strength_factor[q],
                                 envelope_opening[q],  residual_fraction[q],
                                 secant_fraction[q],   tension_share[q]};
        double              factor = 1.0;
        if constexpr (strain_rate_effect)
          if (state.damage == 0.0) // frozen by the law once softening starts
            {
              // strain rate = opening rate / h; closing counts as no rate
              const double rate = (o - last_o[q]) * inv_dt / h;
              factor = rate_limited_dynamic_factor(g.dif, rate, state.strength_factor,
                                                   max_factor_change);
            }
        if constexpr (shear_softening)
          {
            const JointTraction t = evaluate_concrete_joint(law, h, o, s, factor, state);
            normal[p][i] = t.normal, shear[p][i] = t.shear;
          }
        else
          {
            // sliding is elastic (penalty p_t / h) and does not damage the joint
            const JointTraction t = evaluate_concrete_joint(law, h, o, 0.0, factor, state);
            normal[p][i] = t.normal;
            shear[p][i]  = is_broken(state) ? 0.0 : law.tangential_penalty / h * s;
          }
        if constexpr (with_energy)
          {
            double psi;
            if constexpr (shear_softening)
              psi = recoverable_energy_density(law, h, o, s, state);
            else
              psi = recoverable_energy_density(law, h, o, 0.0, state) +
                    (is_broken(state) ? 0.0 : 0.5 * shear[p][i] * s);
            result.recoverable += 0.5 * area[i] * psi;
          }
        damage[q] = state.damage, strength_factor[q] = state.strength_factor;
        envelope_opening[q] = state.normal_envelope_opening;
        residual_fraction[q] = state.normal_residual_fraction;
        secant_fraction[q] = state.shear_secant_fraction, tension_share[q] = state.tension_share;
      }

    // 3. Forces into the slots: (sigma n + tau t) x area / 2 per point, shared by the ends.
#pragma omp simd
    for (unsigned int i = 0; i < n; ++i)
      {
        const double tx = tangent_x[i], ty = tangent_y[i];
        const double half_area = 0.5 * area[i];
        double       f0x = 0.0, f0y = 0.0, f1x = 0.0, f1y = 0.0;
        for (unsigned int p = 0; p < 2; ++p)
          {
            const double w     = p == 0 ? w0 : w1;
            const double sigma = normal[p][i], tau = shear[p][i];
            const double Fx    = half_area * (sigma * ty + tau * tx);
            const double Fy    = half_area * (-sigma * tx + tau * ty);
            f0x += w * Fx, f0y += w * Fy;
            f1x += (1.0 - w) * Fx, f1y += (1.0 - w) * Fy;
          }
        // the frame turns with the mid-line m: dW/dtheta = sum (area/2)(sigma s - tau o);
        // its gradient is -/+ C n / (2 |m|) at the first / second ends of both faces
        const double C  = half_area * (normal[0][i] * sliding[0][i] - shear[0][i] * opening[0][i] +
                                      normal[1][i] * sliding[1][i] - shear[1][i] * opening[1][i]);
        // (0 for joints broken at both points, whatever |m|, which may vanish there)
        const double k = point_forces[i] * 0.5 * C / (midline_length[i] + (1.0 - point_forces[i]));
        const double cx = k * ty, cy = -k * tx; // k n
        sx[sa0[i]] = f0x - cx, sy[sa0[i]] = f0y - cy;
        sx[sa1[i]] = f1x + cx, sy[sa1[i]] = f1y + cy;
        sx[sb0[i]] = -f0x - cx, sy[sb0[i]] = -f0y - cy;
        sx[sb1[i]] = -f1x + cx, sy[sb1[i]] = -f1y + cy;
      }

    // 3b. Face A's frame turns with face A alone: d o / d theta_A = s, and the
    //     gradient of the compression energy adds a couple on A's ends, -c n at a0 and
    //     +c n at a1, c = sum over the points of (area / 2) sigma s / |a1 - a0| (the
    //     shear of a broken point is zero). Without it a pressed, sliding plug did
    //     work the ledger did not see.
    for (unsigned int k = 0; k < n_in_face_a; ++k)
      {
        const unsigned int i  = in_face_a[k];
        const double       ax = x[na1[i]] - x[na0[i]], ay = y[na1[i]] - y[na0[i]];
        const double       c  = 0.5 * area[i] / std::sqrt(ax * ax + ay * ay) *
                         (normal[0][i] * sliding[0][i] + normal[1][i] * sliding[1][i]);
        const double nx = tangent_y[i], ny = -tangent_x[i];
        sx[sa0[i]] -= c * nx, sy[sa0[i]] -= c * ny;
        sx[sa1[i]] += c * nx, sy[sa1[i]] += c * ny;
      }

    // 4. Work of the step per joint and the points' new last values (vectorised), then
    //    the sum of the work in joint order (4b: the same sums as a serial loop).
    alignas(64) double joint_work[chunk];
#pragma omp simd
    for (unsigned int i = 0; i < n; ++i)
      {
        const double half_area = 0.5 * area[i];
        double       work      = 0.0;
        for (unsigned int p = 0; p < 2; ++p)
          {
            const unsigned int q = 2 * i + p;
            const double       o = opening[p][i], s = sliding[p][i];
            const double       sigma = normal[p][i], tau = shear[p][i];
            // trapezoid of traction over the separation increment of this step
            work += half_area * (0.5 * (sigma + last_sigma[q]) * (o - last_o[q]) +
                                 0.5 * (tau + last_tau[q]) * (s - last_s[q]));
            last_o[q] = o, last_s[q] = s;
            last_sigma[q] = sigma, last_tau[q] = tau;
          }
        joint_work[i] = work;
      }
    for (unsigned int i = 0; i < n; ++i)
      {
        result.work += joint_work[i];
        result.n_broken += is_removable(damage[2 * i], last_o[2 * i], damage[2 * i + 1], last_o[2 * i + 1]);
      }
  }

  template <bool shear_softening, bool strain_rate_effect, bool with_energy>
  ConcretePassBlock
  concrete_joint_pass(const unsigned int begin, const unsigned int end, ConcreteJointGroup &g,
                      const NodalState &state, EdgeForceSlots &slots, const double dt)
  {
    ConcretePassBlock result;
    for (unsigned int first = begin; first < end; first += detail::concrete_pass_chunk)
      concrete_joint_chunk<shear_softening, strain_rate_effect, with_energy>(
        first, std::min(end, first + detail::concrete_pass_chunk), g, state, slots, dt, result);
    return result;
  }
} // namespace rc_fdem::joints
