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
   * The kernel's DIF is tabulated: the exact DIF of each branch at the nodes
   * rate / rate_s = 2^e (1 + k / 256), linearly interpolated between them, the larger
   * of the two branches taken (their exact values meet at 1/s, below it the first is
   * the larger, above it the second). The relative error is below 5e-7 (h^2 f'' / 8
   * with 256 nodes per octave: 4.2e-7 for the cube root, 5e-8 for rate^delta), far
   * below the scatter of the fit; a point's factor needs no pow and the loop over the
   * intact points vectorises (doc/performance.md, "The rate effect tabulated").
   */
  inline constexpr int dif_nodes_per_octave_log2 = 8;
  inline constexpr int dif_nodes_per_octave      = 1 << dif_nodes_per_octave_log2;

  /** Precomputed constants of the tensile DIF. */
  struct TensileDifParameters
  {
    double exponent;        // delta, -
    double beta;            // -
    double max_strain_rate; // rates above are treated as this one, 1/s
    // the exact DIF of each branch at node b = 256 e + k, rate / rate_s = 2^e (1 + k / 256),
    // from rate_s up to the octave of max_strain_rate; intervals 0 ... last_interval
    std::vector<double> lower_branch, upper_branch;
    std::int64_t        last_interval = 0;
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
    TensileDifParameters p{delta, std::pow(10.0, 6.0 * delta - 2.0), max_strain_rate, {}, {}, 0};
    const int octaves = std::ilogb(max_strain_rate / dif_static_strain_rate) + 1;
    p.last_interval   = std::int64_t(octaves) * dif_nodes_per_octave - 1;
    p.lower_branch.resize(p.last_interval + 2), p.upper_branch.resize(p.last_interval + 2);
    for (std::int64_t b = 0; b <= p.last_interval + 1; ++b)
      {
        const double ratio = std::ldexp(1.0 + double(b % dif_nodes_per_octave) / dif_nodes_per_octave,
                                        int(b / dif_nodes_per_octave));
        p.lower_branch[b] = std::pow(ratio, p.exponent);
        p.upper_branch[b] = p.beta * std::cbrt(ratio);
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
   * The tabulated DIF (see dif_nodes_per_octave) at a strain rate, 1/s: 1 at or below
   * rate_s (and for NaN), the rate capped at max_strain_rate. Without branches, so that
   * a loop over points vectorises (gathers from the two branch tables); `lower`,
   * `upper` and `last_interval` are the parameters' tables.
   */
  inline double
  tabulated_dynamic_increase_factor(const double *lower, const double *upper,
                                    const std::int64_t last_interval, const double max_strain_rate,
                                    const double strain_rate) noexcept
  {
    constexpr int fraction_bits = 52 - dif_nodes_per_octave_log2; // mantissa bits below the node
    const double       ratio    = std::min(max_strain_rate, strain_rate) / dif_static_strain_rate;
    const std::int64_t bits     = __builtin_bit_cast(std::int64_t, ratio);
    const std::int64_t node     = (bits >> fraction_bits) - std::int64_t(1023) * dif_nodes_per_octave;
    // an index valid in every lane (rates below rate_s have none; they give 1 below)
    const std::int64_t b = std::min<std::int64_t>(last_interval, std::max<std::int64_t>(0, node));
    // the position in the interval, [0, 1): the bits below the node as the mantissa of a
    // number in [1, 2), minus 1 (exact; GCC 12 does not vectorise the int-to-double
    // conversion beside the ternary below)
    constexpr std::int64_t below_node = (std::int64_t(1) << fraction_bits) - 1, one = 0x3ff0000000000000;
    const double t = __builtin_bit_cast(double, ((bits & below_node) << dif_nodes_per_octave_log2) | one) - 1.0;
    const double first  = lower[b] + (lower[b + 1] - lower[b]) * t;
    const double second = upper[b] + (upper[b + 1] - upper[b]) * t;
    const bool   slow   = !(strain_rate > dif_static_strain_rate); // also NaN
    return slow ? 1.0 : std::max(first, second);
  }

  inline double
  tabulated_dynamic_increase_factor(const TensileDifParameters &p, const double strain_rate) noexcept
  {
    return tabulated_dynamic_increase_factor(p.lower_branch.data(), p.upper_branch.data(),
                                             p.last_interval, p.max_strain_rate, strain_rate);
  }

  /**
   * The factor a point carries into this step: the tabulated DIF of its strain rate,
   * reached from `previous` by at most `max_change` (limit_factor_change()). The same
   * operations in the vectorised pass and in the per-point law: the same bits.
   */
  inline double
  rate_limited_dynamic_factor(const double *lower, const double *upper, const std::int64_t last_interval,
                              const double max_strain_rate, const double strain_rate,
                              const double previous, const double max_change) noexcept
  {
    return limit_factor_change(
      previous, tabulated_dynamic_increase_factor(lower, upper, last_interval, max_strain_rate, strain_rate),
      max_change);
  }

  inline double
  rate_limited_dynamic_factor(const TensileDifParameters &p, const double strain_rate,
                              const double previous, const double max_change) noexcept
  {
    return rate_limited_dynamic_factor(p.lower_branch.data(), p.upper_branch.data(), p.last_interval,
                                       p.max_strain_rate, strain_rate, previous, max_change);
  }
} // namespace rc_fdem::joints
