#pragma once
// Bond stress against slip along a bar that has its own nodes (doc/theory/bonded_bars.md):
// the bar slides in the concrete around it, and the bond stress tau on its surface
// follows the local slip s. Not the paper's model (which has no slip between cracks):
// it is the alternative a `Bar <name>/Bond model = bond-slip` line uses.
//
// Monotonic envelope, fib Model Code 2010 (6.1.1, good bond, pull-out: confined
// concrete), with a linear start so that the stiffness at zero slip is finite:
//   s <= s_e        tau = K_0 s,                K_0 = tau_env(s_e) / s_e
//   s_e < s <= s_1  tau = tau_max (s / s_1)^alpha
//   s_1 < s <= s_2  tau = tau_max
//   s_2 < s <= s_3  tau = tau_max - (tau_max - tau_f) (s - s_2) / (s_3 - s_2)
//   s > s_3         tau = tau_f
// Unloading and reloading are elastic with K_0; the envelope is the yield curve of an
// isotropic plasticity in the accumulated plastic slip kappa: tau_y(kappa) is the
// envelope's tau at the slip s with s - tau_env(s) / K_0 = kappa, so monotonic loading
// follows the envelope exactly and every reversal unloads with K_0. Units SI.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace rc_fdem::rebar
{
  struct BondStressSlipParameters
  {
    double bond_strength   = 0.;    ///< tau_max [Pa]
    double peak_slip       = 1e-3;  ///< s_1 [m]
    double plateau_end     = 2e-3;  ///< s_2 [m]
    double residual_slip   = 1e-2;  ///< s_3 [m] (the clear rib spacing in MC 2010)
    double exponent        = 0.4;   ///< alpha
    double residual_ratio  = 0.4;   ///< tau_f / tau_max
    double elastic_slip    = 5e-5;  ///< s_e [m]: end of the linear start
  };

  /** History of one bond point. Trivially copyable. */
  struct BondStressState
  {
    double slip          = 0.; ///< total slip of the last update [m]
    double plastic_slip  = 0.; ///< s_p [m]
    double accumulated   = 0.; ///< kappa = integral of |d s_p| [m]
    double dissipated    = 0.; ///< integral of tau d s_p, trapezoidal [J/m^2]
    double limit         = -1.; ///< tau_y(kappa) [Pa], cached; < 0: not set yet
  };
  static_assert(std::is_trivially_copyable_v<BondStressState>);

  class BondStressSlipLaw
  {
  public:
    explicit BondStressSlipLaw(const BondStressSlipParameters &p)
      : tau_max(p.bond_strength)
      , s1(p.peak_slip)
      , s2(p.plateau_end)
      , s3(p.residual_slip)
      , alpha(p.exponent)
      , tau_f(p.residual_ratio * p.bond_strength)
      , s_e(p.elastic_slip)
    {
      K0 = envelope(s_e) / s_e;
    }

    /** tau_env(s), s >= 0 [Pa]. */
    double
    envelope(const double s) const
    {
      if (s <= s_e)
        return tau_max * std::pow(s_e / s1, alpha) * (s / s_e);
      if (s <= s1)
        return tau_max * std::pow(s / s1, alpha);
      if (s <= s2)
        return tau_max;
      if (s <= s3)
        return tau_max - (tau_max - tau_f) * (s - s2) / (s3 - s2);
      return tau_f;
    }

    /** d tau_env / d s, s > s_e [Pa/m]. */
    double
    envelope_slope(const double s) const
    {
      if (s <= s1)
        return alpha * tau_max * std::pow(s / s1, alpha) / s;
      if (s <= s2 || s > s3)
        return 0.;
      return -(tau_max - tau_f) / (s3 - s2);
    }

    /** Stiffness at zero slip and of every unloading [Pa/m = N/m^3]. */
    double
    elastic_stiffness() const
    {
      return K0;
    }

    /** Largest tangent anywhere (the elastic one): what bounds the time step. */
    double
    largest_tangent() const
    {
      return K0;
    }

    /** Yield stress at accumulated plastic slip kappa [Pa]. */
    double
    yield_stress(const double kappa) const
    {
      if (kappa <= 0.)
        return envelope(s_e);
      return envelope(slip_at_plastic_slip(kappa));
    }

    /** Advance to total slip `s` and return tau [Pa]. Allocation-free, inline. */
    double
    update(BondStressState &state, const double s) const
    {
      const double old_tau = K0 * (state.slip - state.plastic_slip);
      state.slip = s;
      const double trial = K0 * (s - state.plastic_slip);
      if (state.limit < 0.)
        state.limit = yield_stress(state.accumulated);
      const double limit = state.limit;
      if (std::abs(trial) <= limit)
        return trial;
      // return mapping: |trial| - K0 dl = tau_y(kappa + dl), tau_y changes slowly against K0
      const double sign = trial > 0. ? 1. : -1.;
      double dl = (std::abs(trial) - limit) / K0;
      for (int it = 0; it < 30; ++it)
        {
          const double kappa = state.accumulated + dl;
          const double g     = std::abs(trial) - K0 * dl - yield_stress(kappa);
          const double slope = yield_slope(kappa);
          const double step  = g / (K0 + slope);
          dl += step;
          dl = std::max(dl, 0.);
          if (std::abs(step) <= 1e-14 * (s1 + std::abs(dl)))
            break;
        }
      const double new_plastic = state.plastic_slip + sign * dl;
      const double tau         = K0 * (s - new_plastic);
      state.dissipated += 0.5 * (old_tau + tau) * (new_plastic - state.plastic_slip);
      state.plastic_slip = new_plastic;
      state.accumulated += dl;
      state.limit = yield_stress(state.accumulated);
      return tau;
    }

    /** tau of the last update [Pa]. */
    double
    stress(const BondStressState &state) const
    {
      return K0 * (state.slip - state.plastic_slip);
    }

    /** Recoverable energy per unit bond area [J/m^2]. */
    double
    elastic_energy_density(const BondStressState &state) const
    {
      const double tau = stress(state);
      return tau * tau / (2. * K0);
    }

  private:
    double tau_max, s1, s2, s3, alpha, tau_f, s_e, K0 = 0.;

    // The envelope's slip s >= s_e with s - tau_env(s) / K0 = kappa: increasing in s
    // (tau_env' < K0 beyond s_e), found by Newton from the right side of the root.
    double
    slip_at_plastic_slip(const double kappa) const
    {
      double s = std::max(s_e, kappa + tau_max / K0);
      for (int it = 0; it < 50; ++it)
        {
          const double g     = s - envelope(s) / K0 - kappa;
          const double slope = 1. - envelope_slope(s) / K0;
          const double step  = g / slope;
          s                  = std::max(s_e, s - step);
          if (std::abs(step) <= 1e-15 * (s + s1))
            break;
        }
      return s;
    }

    // d tau_y / d kappa = tau_env' / (1 - tau_env' / K0)
    double
    yield_slope(const double kappa) const
    {
      if (kappa <= 0.)
        return envelope_slope(s_e * (1. + 1e-12)) / (1. - envelope_slope(s_e * (1. + 1e-12)) / K0);
      const double d = envelope_slope(slip_at_plastic_slip(kappa));
      return d / (1. - d / K0);
    }
  };

  /** A law from user input; throws std::invalid_argument naming the problem. */
  inline BondStressSlipLaw
  make_bond_stress_slip_law(const BondStressSlipParameters &p)
  {
    auto positive = [](const double v, const char *what) {
      if (!(v > 0.) || !std::isfinite(v))
        throw std::invalid_argument(std::string(what) + " must be positive and finite");
    };
    positive(p.bond_strength, "the bond strength");
    positive(p.peak_slip, "the slip at the bond strength");
    positive(p.elastic_slip, "the elastic slip");
    if (!(p.elastic_slip < p.peak_slip))
      throw std::invalid_argument("the elastic slip must be smaller than the slip at the bond strength");
    if (!(p.plateau_end >= p.peak_slip && p.residual_slip > p.plateau_end))
      throw std::invalid_argument("the slips must satisfy s_1 <= s_2 < s_3");
    if (!(p.exponent > 0. && p.exponent < 1.))
      throw std::invalid_argument("the envelope's exponent must lie in (0, 1)");
    if (!(p.residual_ratio >= 0. && p.residual_ratio <= 1.))
      throw std::invalid_argument("the residual bond ratio must lie in [0, 1]");
    return BondStressSlipLaw(p);
  }
} // namespace rc_fdem::rebar
