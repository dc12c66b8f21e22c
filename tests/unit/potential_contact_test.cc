// ctest-labels: contact unit
// Unit tests of the potential contact kernel (doc/theory/contact_forces.md): exact zero
// without overlap, momentum and moment to round-off, the closed form of a flat overlap,
// symmetry under a swap, force = -dE/dx, and Coulomb friction by a tangential penalty.

#include <rc_fdem/contact/potential_contact.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using rc_fdem::contact::ContactResult;
using rc_fdem::contact::FrictionState;
using rc_fdem::contact::TriangleCorners;
using rc_fdem::contact::add_tangential_force;
using rc_fdem::contact::clearly_separated;
using rc_fdem::contact::coulomb_friction;
using rc_fdem::contact::potential_contact;
using rc_fdem::contact::tangential_slip_increment;

namespace
{
  constexpr double p_n       = 2.0e10; // Pa
  constexpr double thickness = 0.15;   // m

  TriangleCorners
  tri(double x0, double y0, double x1, double y1, double x2, double y2)
  {
    return TriangleCorners{{x0, x1, x2}, {y0, y1, y2}};
  }

  double
  twice_area(const TriangleCorners &t)
  {
    return (t.x[1] - t.x[0]) * (t.y[2] - t.y[0]) - (t.x[2] - t.x[0]) * (t.y[1] - t.y[0]);
  }

  /** Random triangle with corners in [x0, x0 + s] x [y0, y0 + s], not too flat, either orientation. */
  TriangleCorners
  random_triangle(std::mt19937_64 &rng, double x0, double y0, double s)
  {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (;;)
      {
        TriangleCorners t{};
        for (int a = 0; a < 3; ++a)
          {
            t.x[a] = x0 + s * u(rng);
            t.y[a] = y0 + s * u(rng);
          }
        if (std::abs(twice_area(t)) > 0.1 * s * s)
          return t;
      }
  }

  /** Random overlapping pair (overlap area > 1e-4 of the scale squared). */
  void
  random_overlapping_pair(std::mt19937_64 &rng, TriangleCorners &c, TriangleCorners &t)
  {
    for (;;)
      {
        c = random_triangle(rng, 0.0, 0.0, 1.0);
        t = random_triangle(rng, 0.4, 0.3, 1.0);
        if (potential_contact(c, t, p_n, thickness).overlap_area > 1e-4)
          return;
      }
  }

  double
  max_abs_force(const ContactResult &r)
  {
    double m = 0.0;
    for (int a = 0; a < 6; ++a)
      m = std::max({m, std::abs(r.fx[a]), std::abs(r.fy[a])});
    return m;
  }

  void
  expect_exactly_zero(const ContactResult &r)
  {
    for (int a = 0; a < 6; ++a)
      {
        EXPECT_EQ(r.fx[a], 0.0) << "node " << a;
        EXPECT_EQ(r.fy[a], 0.0) << "node " << a;
      }
    EXPECT_EQ(r.energy, 0.0);
    EXPECT_EQ(r.normal_force, 0.0);
    EXPECT_EQ(r.overlap_area, 0.0);
  }

  double &
  coordinate(TriangleCorners &c, TriangleCorners &t, int k)
  {
    // k = 0..11: x of node k/2 (0-2 contactor, 3-5 target) if k even, y if odd
    const int node = k / 2;
    TriangleCorners &tr = node < 3 ? c : t;
    return k % 2 == 0 ? tr.x[node % 3] : tr.y[node % 3];
  }

  /** Flat overlap: target (-a, 0), (0, -h), (a, 0) (top edge y = 0), contactor with its
   *  bottom edge at y = -d, half-width b > a, apex height H above that edge. */
  void
  flat_pair(double a, double h, double b, double H, double d, TriangleCorners &c, TriangleCorners &t)
  {
    t = tri(-a, 0.0, 0.0, -h, a, 0.0);
    c = tri(-b, -d, b, -d, 0.0, H - d);
  }

  /** Closed form (theory note, section 4): total force on the contactor, y component. */
  double
  flat_force(double a, double h, double H, double d)
  {
    return 3.0 * p_n * thickness *
           ((2.0 * a * d - a * d * d / h) / H + (2.0 * a * d - 4.0 * a * d * d / h) / h);
  }
} // namespace

// ------------------------------------------------------------------ no overlap

TEST(PotentialContact, NoOverlapGivesExactlyZero)
{
  const TriangleCorners c = tri(0.0, 0.0, 1.0, 0.0, 0.0, 1.0);
  // far apart
  expect_exactly_zero(potential_contact(c, tri(5.0, 5.0, 6.0, 5.0, 5.0, 6.0), p_n, thickness));
  // bounding boxes overlap, triangles separated by the line x + y = 1
  expect_exactly_zero(potential_contact(c, tri(1.0, 0.2, 1.0, 1.0, 0.2, 1.0), p_n, thickness));
  // mesh neighbours: a shared edge, then only a shared vertex
  expect_exactly_zero(potential_contact(c, tri(1.0, 0.0, 1.0, 1.0, 0.0, 1.0), p_n, thickness));
  expect_exactly_zero(potential_contact(c, tri(1.0, 0.0, 2.0, 0.0, 1.5, 1.0), p_n, thickness));
  expect_exactly_zero(potential_contact(c, tri(0.0, 1.0, 1.0, 1.0, 0.5, 2.0), p_n, thickness));
}

TEST(PotentialContact, RandomNeighboursSharingAnEdgeGiveExactlyZero)
{
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 1000; ++n)
    {
      // corners 0, 1 shared; the third corners on opposite sides of the shared edge
      const double x0 = u(rng), y0 = u(rng), x1 = u(rng) + 2.0, y1 = u(rng);
      const double ex = x1 - x0, ey = y1 - y0, s = 0.2 + std::abs(u(rng)), q = u(rng);
      const double mx = x0 + (0.5 + 0.4 * q) * ex, my = y0 + (0.5 + 0.4 * q) * ey;
      const TriangleCorners c = tri(x0, y0, x1, y1, mx - s * ey, my + s * ex);
      const TriangleCorners t = tri(x1, y1, x0, y0, mx + s * ey - 0.3 * q * ex, my - s * ex - 0.3 * q * ey);
      expect_exactly_zero(potential_contact(c, t, p_n, thickness));
    }
}

// The contact pass skips pairs that clearly_separated() finds apart: for them the
// potential must be exactly zero, and overlapping pairs must never be taken as apart.
TEST(PotentialContact, ClearlySeparatedPairsHaveExactlyZeroPotential)
{
  const TriangleCorners c = tri(0.0, 0.0, 1.0, 0.0, 0.0, 1.0);
  EXPECT_TRUE(clearly_separated(c, tri(5.0, 5.0, 6.0, 5.0, 5.0, 6.0)));  // boxes apart
  EXPECT_TRUE(clearly_separated(c, tri(1.0, 0.2, 1.0, 1.0, 0.2, 1.0)));  // boxes overlap, x + y = 1 between
  EXPECT_FALSE(clearly_separated(c, tri(0.4, 0.4, 1.0, 0.4, 0.4, 1.0))); // overlapping
  // a shared edge is not "clearly" apart (no margin): the potential decides, and gives zero
  EXPECT_FALSE(clearly_separated(c, tri(1.0, 0.0, 1.0, 1.0, 0.0, 1.0)));

  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int separated = 0, not_separated_zero = 0;
  for (int n = 0; n < 20000; ++n)
    {
      // two triangles of size about 1 within a 2 x 2 square: every kind of configuration
      const TriangleCorners a = random_triangle(rng, 0.0, 0.0, 1.0);
      const TriangleCorners b = random_triangle(rng, 2.0 * u(rng) - 1.0, 2.0 * u(rng) - 1.0, 1.0);
      const ContactResult   r = potential_contact(a, b, p_n, thickness);
      const bool            apart = clearly_separated(a, b);
      EXPECT_EQ(apart, clearly_separated(b, a));
      if (apart)
        {
          ++separated;
          expect_exactly_zero(r);
        }
      else if (r.energy == 0.0)
        ++not_separated_zero;
    }
  // both kinds occur; two triangles apart have a separating axis among the box axes and
  // the edge normals, so a zero pair that the test misses is within 1e-8 of touching
  EXPECT_GT(separated, 5000);
  EXPECT_LE(not_separated_zero, 10);
  for (int n = 0; n < 2000; ++n)
    {
      TriangleCorners a, b;
      random_overlapping_pair(rng, a, b);
      EXPECT_FALSE(clearly_separated(a, b));
    }
}

// ------------------------------------------------------------------ conservation

TEST(PotentialContact, MomentumAndMomentConservedForRandomPairs)
{
  std::mt19937_64 rng(1);
  for (int n = 0; n < 2000; ++n)
    {
      TriangleCorners c, t;
      random_overlapping_pair(rng, c, t);
      const ContactResult r     = potential_contact(c, t, p_n, thickness);
      const double        scale = max_abs_force(r);
      ASSERT_GT(scale, 0.0);
      double sx = 0.0, sy = 0.0, moment = 0.0, moment_about_far_point = 0.0;
      for (int a = 0; a < 6; ++a)
        {
          const double x = a < 3 ? c.x[a] : t.x[a - 3], y = a < 3 ? c.y[a] : t.y[a - 3];
          sx += r.fx[a];
          sy += r.fy[a];
          moment += x * r.fy[a] - y * r.fx[a];
          moment_about_far_point += (x + 3.0) * r.fy[a] - (y - 7.0) * r.fx[a];
        }
      EXPECT_LT(std::abs(sx), 2e-12 * scale);
      EXPECT_LT(std::abs(sy), 2e-12 * scale);
      EXPECT_LT(std::abs(moment), 2e-12 * scale);
      EXPECT_LT(std::abs(moment_about_far_point), 2e-11 * scale);
      // repulsive: the contactor is pushed away from the target's centroid side, and E > 0
      EXPECT_GT(r.energy, 0.0);
      EXPECT_NEAR(r.normal_x * r.normal_x + r.normal_y * r.normal_y, 1.0, 1e-14);
      double wc = 0.0, wt = 0.0;
      for (int a = 0; a < 3; ++a)
        {
          EXPECT_GE(r.contactor_weights[a], -1e-12);
          EXPECT_GE(r.target_weights[a], -1e-12);
          wc += r.contactor_weights[a];
          wt += r.target_weights[a];
        }
      EXPECT_NEAR(wc, 1.0, 1e-12);
      EXPECT_NEAR(wt, 1.0, 1e-12);
    }
}

TEST(PotentialContact, SwappingContactorAndTargetSwapsTheForces)
{
  std::mt19937_64 rng(2);
  for (int n = 0; n < 500; ++n)
    {
      TriangleCorners c, t;
      random_overlapping_pair(rng, c, t);
      const ContactResult r = potential_contact(c, t, p_n, thickness);
      const ContactResult s = potential_contact(t, c, p_n, thickness);
      for (int a = 0; a < 3; ++a)
        {
          EXPECT_EQ(r.fx[a], s.fx[3 + a]);
          EXPECT_EQ(r.fy[a], s.fy[3 + a]);
          EXPECT_EQ(r.fx[3 + a], s.fx[a]);
          EXPECT_EQ(r.fy[3 + a], s.fy[a]);
          EXPECT_EQ(r.contactor_weights[a], s.target_weights[a]);
        }
      EXPECT_EQ(r.energy, s.energy);
      EXPECT_EQ(r.normal_force, s.normal_force);
      EXPECT_EQ(r.normal_x, -s.normal_x);
      EXPECT_EQ(r.normal_y, -s.normal_y);
    }
}

TEST(PotentialContact, OrientationOfTheCornersDoesNotMatter)
{
  std::mt19937_64 rng(3);
  for (int n = 0; n < 200; ++n)
    {
      TriangleCorners c, t;
      random_overlapping_pair(rng, c, t);
      const ContactResult r = potential_contact(c, t, p_n, thickness);
      TriangleCorners     c2 = c; // corners 1 and 2 swapped: the other orientation
      std::swap(c2.x[1], c2.x[2]);
      std::swap(c2.y[1], c2.y[2]);
      const ContactResult s     = potential_contact(c2, t, p_n, thickness);
      const double        scale = max_abs_force(r);
      const int           map[6] = {0, 2, 1, 3, 4, 5};
      for (int a = 0; a < 6; ++a)
        {
          EXPECT_NEAR(r.fx[a], s.fx[map[a]], 1e-12 * scale);
          EXPECT_NEAR(r.fy[a], s.fy[map[a]], 1e-12 * scale);
        }
      EXPECT_NEAR(r.energy, s.energy, 1e-12 * p_n * thickness * 1.0 /* m^2 */);
    }
}

TEST(PotentialContact, FarFromTheOriginKeepsItsDigits)
{
  const double a = 0.05, h = 0.2, b = 0.08, H = 0.06, d = 1e-6; // 5 cm elements, 1 um overlap
  TriangleCorners c, t;
  flat_pair(a, h, b, H, d, c, t);
  for (int k = 0; k < 3; ++k)
    {
      c.x[k] += 1234.5, t.x[k] += 1234.5;
      c.y[k] -= 678.9, t.y[k] -= 678.9;
    }
  const ContactResult r        = potential_contact(c, t, p_n, thickness);
  const double        expected = flat_force(a, h, H, d);
  EXPECT_NEAR(r.fy[0] + r.fy[1] + r.fy[2], expected, 1e-6 * expected);
  EXPECT_NEAR(r.point_x, 1234.5, 1e-9);
  EXPECT_NEAR(r.point_y, -678.9 - 0.5 * d, 1e-9);
}

// ------------------------------------------------------------------ closed form

TEST(PotentialContact, FlatOverlapMatchesClosedFormAndIsLinearInDepth)
{
  const double a = 0.5, h = 2.0, b = 0.8, H = 0.6; // m
  double       previous = 0.0;
  for (const double d : {1e-5, 2e-5, 1e-4, 1e-3, 1e-2, 2e-2})
    {
      TriangleCorners c, t;
      flat_pair(a, h, b, H, d, c, t);
      const ContactResult r  = potential_contact(c, t, p_n, thickness);
      const double        fx = r.fx[0] + r.fx[1] + r.fx[2];
      const double        fy = r.fy[0] + r.fy[1] + r.fy[2];
      const double        expected = flat_force(a, h, H, d);
      EXPECT_NEAR(fy, expected, 1e-10 * expected) << "d = " << d;
      EXPECT_NEAR(fx, 0.0, 1e-10 * expected);
      EXPECT_NEAR(r.normal_force, expected, 1e-10 * expected);
      EXPECT_NEAR(r.normal_y, 1.0, 1e-12);
      // leading term 3 p_n t L d (1/H + 1/h), L = 2a: linear in d
      const double linear = 3.0 * p_n * thickness * 2.0 * a * d * (1.0 / H + 1.0 / h);
      EXPECT_NEAR(fy / linear, 1.0, 3.0 * d / h) << "d = " << d;
      EXPECT_NEAR(r.overlap_area, 2.0 * a * d - a * d * d / h, 1e-12);
      if (d == 2e-5)
        {
          EXPECT_NEAR(fy / previous, 2.0, 1e-4);
        }
      previous = fy;
    }
}

TEST(PotentialContact, FlatOverlapIsAStiffnessThatAWrongKernelMisses)
{
  // One-sided variants (only the target's potential, or only the contactor's) give
  // 3 p_n t L d / H_T or / H_C: with H_C != H_T both differ from the sum by far.
  const double a = 0.5, h = 2.0, b = 0.8, H = 0.6, d = 1e-4;
  TriangleCorners c, t;
  flat_pair(a, h, b, H, d, c, t);
  const ContactResult r  = potential_contact(c, t, p_n, thickness);
  const double        fy = r.fy[0] + r.fy[1] + r.fy[2];
  EXPECT_NEAR(fy / (p_n * thickness * d), 3.0 * 2.0 * a * (1.0 / H + 1.0 / h), 1e-3);
  // each target node pushed down; the two top corners equally
  EXPECT_NEAR(r.fy[3] + r.fy[4] + r.fy[5], -fy, 1e-12 * fy);
  EXPECT_NEAR(r.fy[3], r.fy[5], 1e-10 * fy);
  EXPECT_NEAR(r.fx[3], -r.fx[5], 1e-10 * fy);
}

// ------------------------------------------------------------------ energy

TEST(PotentialContact, ForceIsMinusTheGradientOfTheEnergy)
{
  std::mt19937_64 rng(4);
  for (int n = 0; n < 200; ++n)
    {
      TriangleCorners c, t;
      random_overlapping_pair(rng, c, t);
      const ContactResult r     = potential_contact(c, t, p_n, thickness);
      const double        scale = max_abs_force(r);
      const double        step  = 1e-6;
      for (int k = 0; k < 12; ++k)
        {
          TriangleCorners cp = c, tp = t, cm = c, tm = t;
          coordinate(cp, tp, k) += step;
          coordinate(cm, tm, k) -= step;
          const double dE = (potential_contact(cp, tp, p_n, thickness).energy -
                             potential_contact(cm, tm, p_n, thickness).energy) /
                            (2.0 * step);
          const double f = k % 2 == 0 ? r.fx[k / 2] : r.fy[k / 2];
          EXPECT_NEAR(f, -dE, 2e-6 * scale) << "pair " << n << " coordinate " << k;
        }
    }
}

TEST(PotentialContact, FlatOverlapEnergyIntegratesTheForce)
{
  // E(d) = \int_0^d F(s) ds, F the closed form (rigid approach of the contactor)
  const double a = 0.5, h = 2.0, b = 0.8, H = 0.6, d = 1e-3;
  TriangleCorners c, t;
  flat_pair(a, h, b, H, d, c, t);
  const double expected = 3.0 * p_n * thickness *
                          ((a * d * d - a * d * d * d / (3.0 * h)) / H +
                           (a * d * d - 4.0 * a * d * d * d / (3.0 * h)) / h);
  EXPECT_NEAR(potential_contact(c, t, p_n, thickness).energy, expected, 1e-10 * expected);
}

// ------------------------------------------------------------------ friction

TEST(CoulombFriction, StickBelowTheCapSlideAtTheCap)
{
  const double p_t = 1.0e6, mu = 0.5, f_n = 1000.0; // cap 500 N, elastic limit 5e-4 m
  FrictionState state;
  auto r = coulomb_friction(state, 1e-4, f_n, p_t, mu);
  EXPECT_DOUBLE_EQ(r.tangential_force, -100.0);
  EXPECT_EQ(r.dissipation, 0.0);
  EXPECT_FALSE(r.sliding);
  EXPECT_DOUBLE_EQ(state.slip, 1e-4);
  r = coulomb_friction(state, 3e-4, -f_n, p_t, mu); // |f_n| counts
  EXPECT_DOUBLE_EQ(r.tangential_force, -400.0);
  EXPECT_DOUBLE_EQ(state.slip, 4e-4);
  // past the cap: force mu |f_n|, state reset to the cap, dissipation mu |f_n| * excess
  r = coulomb_friction(state, 6e-4, f_n, p_t, mu);
  EXPECT_TRUE(r.sliding);
  EXPECT_DOUBLE_EQ(r.tangential_force, -500.0);
  EXPECT_DOUBLE_EQ(state.slip, 5e-4);
  EXPECT_NEAR(r.dissipation, 500.0 * (1e-3 - 5e-4), 1e-15);
  EXPECT_DOUBLE_EQ(r.elastic_energy, 0.5 * p_t * 5e-4 * 5e-4);
  // reversal: sticks again from the capped state
  r = coulomb_friction(state, -2e-4, f_n, p_t, mu);
  EXPECT_FALSE(r.sliding);
  EXPECT_DOUBLE_EQ(r.tangential_force, -300.0);
  // slide the other way
  r = coulomb_friction(state, -1.3e-3, f_n, p_t, mu);
  EXPECT_TRUE(r.sliding);
  EXPECT_DOUBLE_EQ(r.tangential_force, 500.0);
  EXPECT_DOUBLE_EQ(state.slip, -5e-4);
  EXPECT_NEAR(r.dissipation, 500.0 * (1e-3 - 5e-4), 1e-12);
  // out of contact: state reset
  r = coulomb_friction(state, 1e-4, 0.0, p_t, mu);
  EXPECT_EQ(r.tangential_force, 0.0);
  EXPECT_EQ(state.slip, 0.0);
}

TEST(CoulombFriction, WorkOfAMonotoneSlipIsStoredPlusDissipated)
{
  const double p_t = 3.0e7, mu = 0.3, f_n = 2.0e4, cap = mu * f_n, s_cap = cap / p_t;
  FrictionState state;
  double        work = 0.0, dissipated = 0.0, s = 0.0;
  const int     n = 1000;
  const double  ds = 3.0 * s_cap / n;
  for (int i = 0; i < n; ++i)
    {
      const double before = -p_t * std::min(s, s_cap); // force on the spring side at the start
      const auto   r      = coulomb_friction(state, ds, f_n, p_t, mu);
      // trapezoidal work done against the friction force over the increment
      work += -0.5 * (before + r.tangential_force) * ds;
      dissipated += r.dissipation;
      s += ds;
    }
  const double elastic = 0.5 * p_t * s_cap * s_cap;
  EXPECT_NEAR(dissipated, cap * (s - s_cap), 1e-9 * cap * s);
  EXPECT_NEAR(work, elastic + dissipated, 1e-3 * work);
}

TEST(CoulombFriction, AppliedFrictionConservesMomentumAndMoment)
{
  std::mt19937_64 rng(5);
  for (int n = 0; n < 200; ++n)
    {
      TriangleCorners c, t;
      random_overlapping_pair(rng, c, t);
      const ContactResult r0 = potential_contact(c, t, p_n, thickness);
      ContactResult       r  = r0;
      const double        f_t = 0.4 * r.normal_force;
      add_tangential_force(r, f_t);
      double sx = 0.0, sy = 0.0, m = 0.0, cx = 0.0, cy = 0.0;
      for (int a = 0; a < 6; ++a)
        {
          const double x = a < 3 ? c.x[a] : t.x[a - 3], y = a < 3 ? c.y[a] : t.y[a - 3];
          const double dx = r.fx[a] - r0.fx[a], dy = r.fy[a] - r0.fy[a];
          sx += dx;
          sy += dy;
          m += x * dy - y * dx;
          if (a < 3)
            cx += dx, cy += dy;
        }
      EXPECT_LT(std::abs(sx) + std::abs(sy), 1e-12 * f_t);
      EXPECT_LT(std::abs(m), 1e-12 * f_t);
      // on the contactor: f_t along t = (-n_y, n_x), perpendicular to the normal force
      EXPECT_NEAR(cx, -r.normal_y * f_t, 1e-12 * f_t);
      EXPECT_NEAR(cy, r.normal_x * f_t, 1e-12 * f_t);
      EXPECT_NEAR(cx * r.normal_x + cy * r.normal_y, 0.0, 1e-12 * f_t);
    }
}

TEST(CoulombFriction, SlipIncrementIsTheRelativeTangentialMotion)
{
  std::mt19937_64 rng(6);
  TriangleCorners c, t;
  random_overlapping_pair(rng, c, t);
  const ContactResult r  = potential_contact(c, t, p_n, thickness);
  const double        dt = 1e-6, tx = -r.normal_y, ty = r.normal_x;
  // common translation: no slip
  double vx[6], vy[6];
  for (int a = 0; a < 6; ++a)
    vx[a] = 3.0, vy[a] = -2.0;
  EXPECT_NEAR(tangential_slip_increment(r, vx, vy, dt), 0.0, 1e-20);
  // contactor moving at 2 m/s along t, target at rest; plus a normal component, which does not slip
  for (int a = 0; a < 6; ++a)
    {
      vx[a] = a < 3 ? 2.0 * tx + 5.0 * r.normal_x : 0.0;
      vy[a] = a < 3 ? 2.0 * ty + 5.0 * r.normal_y : 0.0;
    }
  EXPECT_NEAR(tangential_slip_increment(r, vx, vy, dt), 2.0 * dt, 1e-18);
}
