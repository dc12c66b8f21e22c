#pragma once

// Dynamic increase factor (DIF) of the tensile strength of concrete, paper eqs. (6-7)
// in the form of Malvar & Ross, ACI Materials Journal 95(6) 1998 (CEB-FIP MC 1990):
//   DIF = (rate / rate_s)^delta            for rate <= 1/s
//   DIF = beta (rate / rate_s)^(1/3)       for rate >  1/s
//   log10 beta = 6 delta - 2,  delta = 1 / (1 + 8 f'c / f'c0),  rate_s = 1e-6/s, f'c0 = 10 MPa.
// The paper's eq. (7) prints delta = 1 / (1 + (8 f'c - f'c0)), a misprint; we follow
// Malvar & Ross. The branches meet exactly at 1/s: beta 1e6^(1/3) = 10^(6 delta - 2 + 2)
// = 1e6^delta (only the slope in log-log changes, from delta to 1/3).
// SI units: strain rate 1/s, strength Pa. See doc/theory/concrete_joint.md.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace rc_fdem::joints
{
  inline constexpr double dif_static_strain_rate             = 1.0e-6; // rate_s, 1/s
  inline constexpr double dif_transition_strain_rate         = 1.0; // 1/s, where the branches meet
  inline constexpr double dif_reference_compressive_strength = 10.0e6; // f'c0, Pa
  inline constexpr double dif_default_max_strain_rate = 160.0; // 1/s, top of the tested range

  /**
   * Brackets of the DIF for the limiter's shortcut (rate_limited_dynamic_factor()):
   * rate / rate_s from 1 to 2^48 (far past any rate cap) in octaves of 64 steps, each
   * spanning a DIF ratio of 2^(delta / 64), about 1.0003.
   */
  inline constexpr int dif_octaves = 48, dif_steps_per_octave = 64;
  inline constexpr int dif_brackets = dif_octaves * dif_steps_per_octave;

  /** Precomputed constants of the tensile DIF. */
  struct TensileDifParameters
  {
    double exponent;        // delta, -
    double beta;            // -
    double max_strain_rate; // rates above are treated as this one, 1/s
    // DIF at rate / rate_s = 2^e (1 + k / 64), bracket b = 64 e + k, widened by 1e-14
    // down (below) and up (above): in bracket b the DIF lies in [below[b], above[b + 1]]
    // (it rises with the rate; the widening covers pow's sub-ulp error)
    std::vector<double> bracket_below, bracket_above;
  };

  inline double
  tensile_dynamic_increase_factor(const TensileDifParameters &p, double strain_rate) noexcept;

  /**
   * compressive_strength: static compressive strength f'c, Pa (the paper writes
   * f'c = f_c + 8 MPa for a characteristic f_c; pass the mean value). Throws
   * std::invalid_argument for a non-positive strength or a cap below rate_s.
   */
  inline TensileDifParameters
  make_tensile_dif_parameters(const double compressive_strength,
                              const double max_strain_rate = dif_default_max_strain_rate)
  {
    if (!(compressive_strength > 0.0) || !std::isfinite(compressive_strength))
      {
        std::ostringstream message;
        message
            << "dynamic increase factor: compressive strength f'c must be positive and finite, got "
            << compressive_strength;
        throw std::invalid_argument(message.str());
      }
    if (!(max_strain_rate > dif_static_strain_rate) || !std::isfinite(max_strain_rate))
      throw std::invalid_argument("dynamic increase factor: max strain rate must be finite and "
                                  "above the static rate 1e-6/s");
    const double delta =
        1.0 / (1.0 + 8.0 * compressive_strength / dif_reference_compressive_strength);
    TensileDifParameters p{delta, std::pow(10.0, 6.0 * delta - 2.0), max_strain_rate, {}, {}};
    p.bracket_below.resize(dif_brackets + 1), p.bracket_above.resize(dif_brackets + 1);
    for (int b = 0; b <= dif_brackets; ++b)
      {
        const double ratio = std::ldexp(1.0 + double(b % dif_steps_per_octave) / dif_steps_per_octave,
                                        b / dif_steps_per_octave);
        const double dif   = tensile_dynamic_increase_factor(p, dif_static_strain_rate * ratio);
        p.bracket_below[b] = dif * (1.0 - 1e-14);
        p.bracket_above[b] = dif * (1.0 + 1e-14);
      }
    return p;
  }

  /** DIF >= 1 at a strain rate, 1/s; rates at or below 1e-6/s (and NaN) give 1. */
  inline double
  tensile_dynamic_increase_factor(const TensileDifParameters &p, const double strain_rate) noexcept
  {
    // closing, at rest or slower than rate_s: pow(1, delta) is exactly 1, so skip it (in a
    // vibrating beam about half the points every step)
    if (strain_rate <= dif_static_strain_rate)
      return 1.0;
    const double rate  = std::min(p.max_strain_rate, std::max(dif_static_strain_rate, strain_rate));
    const double ratio = rate / dif_static_strain_rate;
    return rate <= dif_transition_strain_rate ? std::pow(ratio, p.exponent)
                                              : p.beta * std::cbrt(ratio);
  }

  /**
   * Rate limiter for a factor carried from step to step: moves `previous` towards
   * `target` by at most `max_change` (>= 0), so that one noisy strain-rate sample
   * cannot make the strength jump. For a limit per unit time pass rate_limit * dt.
   * Same as std::clamp(target, previous - max_change, previous + max_change).
   */
  inline double
  limit_factor_change(const double previous, const double target, const double max_change) noexcept
  {
    return std::min(previous + max_change, std::max(previous - max_change, target));
  }

  /**
   * rate_limited_dynamic_factor() without branches and without pow, for a loop that
   * vectorises: the same bits wherever `known` comes out true. Known are the rates at
   * or below rate_s (the DIF is 1) and those whose bracket lies wholly past the
   * limiter's bounds; elsewhere the DIF needs pow. `below` / `above`: the parameters'
   * bracket tables. (`known` is an argument, not a member of a returned struct, and
   * the index a 64-bit min / max, not a ternary: so GCC 12 vectorises the caller.)
   */
  inline double
  rate_limited_dynamic_factor_without_pow(const double *below, const double *above,
                                          const double max_strain_rate, const double strain_rate,
                                          const double previous, const double max_change,
                                          bool &known) noexcept
  {
    const double       up = previous + max_change, down = previous - max_change;
    const double       ratio   = std::min(max_strain_rate, strain_rate) / dif_static_strain_rate;
    const std::int64_t bits    = __builtin_bit_cast(std::int64_t, ratio);
    const std::int64_t bracket = ((bits >> 46) & 0x1ffff) - 1023 * dif_steps_per_octave;
    const std::int64_t b = std::min<std::int64_t>(dif_brackets - 1, std::max<std::int64_t>(0, bracket));
    const bool   in_table = b == bracket; // b: a valid index in every lane
    const bool   slow     = !(strain_rate > dif_static_strain_rate); // also NaN: the DIF is 1
    const double lowest = below[b], highest = above[b + 1]; // the DIF in the bracket
    const bool   rises  = in_table & (lowest >= up);
    const bool   falls  = in_table & (highest <= down);
    known               = slow | rises | falls;
    return slow ? std::min(up, std::max(down, 1.0)) : rises ? up : down;
  }

  /**
   * limit_factor_change(previous, tensile_dynamic_increase_factor(p, strain_rate),
   * max_change), bit for bit, without `pow` where the limiter clamps anyway: the
   * octave of the rate brackets the DIF (parameters' octave tables), and when the
   * bracket lies wholly above previous + max_change (or below previous - max_change)
   * the result is that bound whatever the exact DIF. In an impact most intact points
   * open faster or slower than their factor can follow, so most take this path.
   */
  inline double
  rate_limited_dynamic_factor(const TensileDifParameters &p, const double strain_rate,
                              const double previous, const double max_change) noexcept
  {
    bool         known;
    const double factor = rate_limited_dynamic_factor_without_pow(
      p.bracket_below.data(), p.bracket_above.data(), p.max_strain_rate, strain_rate, previous,
      max_change, known);
    return known ? factor :
                   limit_factor_change(previous, tensile_dynamic_increase_factor(p, strain_rate), max_change);
  }
} // namespace rc_fdem::joints
