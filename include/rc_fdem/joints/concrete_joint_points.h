#pragma once

#include <rc_fdem/joints/concrete_joint_law.h>

#include <cstddef>
#include <vector>

namespace rc_fdem::joints
{
  /**
   * One integration point of a concrete joint: the law's history plus the separation
   * and traction of the last pass, which give the opening rate (strength factor) and
   * the trapezoid of traction over the separation increment (work done on the joint).
   * The value type of ConcreteJointPoints, which stores the points as arrays.
   */
  struct ConcreteJointPoint
  {
    ConcreteJointState law;
    double             opening = 0.0, sliding = 0.0;               // m, at the last pass
    double             normal_traction = 0.0, shear_traction = 0.0; // Pa, at the last pass
    // Broken at both points, the joint measures in face A's frame from then on
    // (concrete_joint_pass.h, loop 2); set on both points at the switch.
    bool in_face_a_frame = false;
  };

  /**
   * The points of a group's live joints, two per joint (index 2 j + p), as one array per
   * member (structure of arrays): the joint pass reads and writes the separations,
   * tractions, damage and factor of every point every step in vectorised loops, and
   * touches the rest of the law's history only at the few points that soften.
   * `points[q]` is a copy of point q (const, so that writing to it does not compile);
   * `set(q, point)` writes one.
   */
  struct ConcreteJointPoints
  {
    // ConcreteJointState, member by member
    std::vector<double> damage, strength_factor, normal_envelope_opening, normal_residual_fraction,
      shear_secant_fraction, tension_share;
    std::vector<double>        opening, sliding, normal_traction, shear_traction;
    std::vector<unsigned char> in_face_a_frame;

    std::size_t
    size() const
    {
      return damage.size();
    }

    ConcreteJointState
    law(const std::size_t q) const
    {
      return {damage[q],
              strength_factor[q],
              normal_envelope_opening[q],
              normal_residual_fraction[q],
              shear_secant_fraction[q],
              tension_share[q]};
    }

    void
    set_law(const std::size_t q, const ConcreteJointState &s)
    {
      damage[q] = s.damage, strength_factor[q] = s.strength_factor;
      normal_envelope_opening[q] = s.normal_envelope_opening;
      normal_residual_fraction[q] = s.normal_residual_fraction;
      shear_secant_fraction[q] = s.shear_secant_fraction, tension_share[q] = s.tension_share;
    }

    const ConcreteJointPoint
    operator[](const std::size_t q) const
    {
      return {law(q), opening[q], sliding[q], normal_traction[q], shear_traction[q], in_face_a_frame[q] != 0};
    }

    void
    set(const std::size_t q, const ConcreteJointPoint &p)
    {
      set_law(q, p.law);
      opening[q] = p.opening, sliding[q] = p.sliding;
      normal_traction[q] = p.normal_traction, shear_traction[q] = p.shear_traction;
      in_face_a_frame[q] = p.in_face_a_frame;
    }

    /** n points, each `value`. */
    void
    assign(const std::size_t n, const ConcreteJointPoint &value = {})
    {
      const ConcreteJointState &s = value.law;
      damage.assign(n, s.damage), strength_factor.assign(n, s.strength_factor);
      normal_envelope_opening.assign(n, s.normal_envelope_opening);
      normal_residual_fraction.assign(n, s.normal_residual_fraction);
      shear_secant_fraction.assign(n, s.shear_secant_fraction), tension_share.assign(n, s.tension_share);
      opening.assign(n, value.opening), sliding.assign(n, value.sliding);
      normal_traction.assign(n, value.normal_traction), shear_traction.assign(n, value.shear_traction);
      in_face_a_frame.assign(n, value.in_face_a_frame);
    }

    /** Keeps the first n points (the compaction of broken joints). */
    void
    truncate(const std::size_t n)
    {
      for_each_array([n](auto &v) { v.resize(n); });
    }

    /** Point `from` copied to `to` (the compaction of broken joints). */
    void
    move(const std::size_t from, const std::size_t to)
    {
      for_each_array([from, to](auto &v) { v[to] = v[from]; });
    }

    /** Every point, as values (tests compare states before and after a pass). */
    std::vector<ConcreteJointPoint>
    to_vector() const
    {
      std::vector<ConcreteJointPoint> all;
      all.reserve(size());
      for (std::size_t q = 0; q < size(); ++q)
        all.push_back((*this)[q]);
      return all;
    }

  private:
    /** f(array) for every member array. */
    template <typename F>
    void
    for_each_array(F f)
    {
      for (auto *v : {&damage, &strength_factor, &normal_envelope_opening, &normal_residual_fraction,
                      &shear_secant_fraction, &tension_share, &opening, &sliding, &normal_traction,
                      &shear_traction})
        f(*v);
      f(in_face_a_frame);
    }
  };
} // namespace rc_fdem::joints
