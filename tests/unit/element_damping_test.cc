// The viscosity that damps a triangle's highest free mode at a given ratio of critical
// (`Element damping ratio`): the mode against the triangle's dense 6 x 6 eigenproblem
// (LAPACK), its scaling with the element size, and the input rule that the two damping
// entries exclude each other.
// ctest-labels: elastic unit
#include <gtest/gtest.h>

#include <rc_fdem/base/input_error.h>
#include <rc_fdem/bulk/element_damping.h>
#include <rc_fdem/bulk/shape_gradients.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/lac/vector.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "scene_fixture.h"

using namespace rc_fdem;

namespace
{
  constexpr double young = 38.8e9, nu = 0.2, density = 2400.0, thickness = 0.25;
  // plane stress Lame constants
  constexpr double lambda = young * nu / (1.0 - nu * nu), mu = young / (2.0 * (1.0 + nu));

  struct Triangle
  {
    double grad[3][2];
    double volume;
  };

  Triangle
  triangle(const double x[3], const double y[3])
  {
    const double X1 = x[1] - x[0], Y1 = y[1] - y[0], X2 = x[2] - x[0], Y2 = y[2] - y[0];
    const double det = X1 * Y2 - X2 * Y1;
    const double a = Y2 / det, b = -X2 / det, c = -Y1 / det, d = X1 / det;
    return {{{-a - c, -b - d}, {a, b}, {c, d}}, 0.5 * det * thickness};
  }

  // V B^T D B for D = [[d11, d12, 0], [d12, d11, 0], [0, 0, d33]], assembled directly
  dealii::FullMatrix<double>
  matrix(const Triangle &t, const double d11, const double d12, const double d33)
  {
    dealii::FullMatrix<double> B(3, 6), D(3, 3), DB(3, 6), K(6, 6);
    for (unsigned int a = 0; a < 3; ++a)
      {
        B(0, 2 * a) = t.grad[a][0], B(1, 2 * a + 1) = t.grad[a][1];
        B(2, 2 * a) = t.grad[a][1], B(2, 2 * a + 1) = t.grad[a][0];
      }
    D(0, 0) = D(1, 1) = d11, D(0, 1) = D(1, 0) = d12, D(2, 2) = d33;
    D.mmult(DB, B);
    B.Tmmult(K, DB);
    K *= t.volume;
    return K;
  }

  void
  check_against_lapack(const char *name, const double x[3], const double y[3])
  {
    const Triangle t    = triangle(x, y);
    const double   m    = density * t.volume / 3.0;
    const auto     mode = bulk::triangle_highest_mode(t.grad, lambda, mu, t.volume, m);
    // the dense eigenproblem K phi = omega^2 m phi
    dealii::LAPACKFullMatrix<double> K(6);
    K = matrix(t, lambda + 2.0 * mu, lambda, mu);
    dealii::Vector<double>     values;
    dealii::FullMatrix<double> vectors;
    K.compute_eigenvalues_symmetric(-1.0, 1e30, 0.0, values, vectors);
    const unsigned int top   = values.size() - 1; // ascending
    const double       omega = std::sqrt(values[top] / m);
    // the viscous stress eta D: diag(1, 1, 1/2) on (xx, yy, engineering xy), per unit eta
    const auto C = matrix(t, 1.0, 0.0, 0.5);
    double     cphi = 0.0, phiphi = 0.0;
    for (unsigned int i = 0; i < 6; ++i)
      {
        phiphi += vectors(i, top) * vectors(i, top);
        for (unsigned int j = 0; j < 6; ++j)
          cphi += vectors(i, top) * C(i, j) * vectors(j, top);
      }
    const double ratio_per_eta = cphi / (2.0 * m * omega * phiphi);
    std::printf("%s: omega %.6e rad/s (LAPACK %.6e), damping ratio per Pa s %.6e (LAPACK %.6e)\n",
                name, mode.omega, omega, mode.ratio_per_viscosity, ratio_per_eta);
    EXPECT_NEAR(mode.omega, omega, 1e-10 * omega);
    EXPECT_NEAR(mode.ratio_per_viscosity, ratio_per_eta, 1e-9 * ratio_per_eta);
    // and the second highest mode is not the one found (the top mode is simple here)
    EXPECT_LT(values[top - 1], 0.999 * values[top]);
  }
} // namespace

TEST(ElementDamping, HighestModeMatchesTheDenseEigenproblem)
{
  const double h = 0.025;
  const double ex[3] = {0.0, h, 0.5 * h}, ey[3] = {0.0, 0.0, 0.5 * std::sqrt(3.0) * h};
  check_against_lapack("equilateral", ex, ey);
  const double rx[3] = {0.0, h, 0.0}, ry[3] = {0.0, 0.0, h};
  check_against_lapack("right isosceles", rx, ry);
  const double sx[3] = {0.01, 0.05, 0.02}, sy[3] = {0.0, 0.004, 0.009}; // a sliver
  check_against_lapack("sliver", sx, sy);
}

TEST(ElementDamping, ViscosityGrowsWithTheElementSize)
{
  // the critical viscosity of a triangle of size h is about 2 h sqrt(E rho); twice the
  // triangle, twice the viscosity (to round-off)
  double eta[2];
  for (const unsigned int k : {0u, 1u})
    {
      const double h = 0.025 * (k + 1);
      const double x[3] = {0.0, h, 0.5 * h}, y[3] = {0.0, 0.0, 0.5 * std::sqrt(3.0) * h};
      const Triangle t = triangle(x, y);
      eta[k] = bulk::viscosity_for_damping_ratio(
        bulk::triangle_highest_mode(t.grad, lambda, mu, t.volume, density * t.volume / 3.0), 1.0);
    }
  const double scale = 2.0 * 0.025 * std::sqrt(young * density);
  std::printf("critical viscosity of an equilateral 25 mm triangle: %.4e Pa s = %.3f x 2 h sqrt(E rho)\n",
              eta[0], eta[0] / scale);
  EXPECT_NEAR(eta[1], 2.0 * eta[0], 1e-12 * eta[0]);
  EXPECT_GT(eta[0], 0.3 * scale);
  EXPECT_LT(eta[0], 3.0 * scale);
}

TEST(ElementDamping, SceneGivesEachTriangleItsViscosity)
{
  const std::string base = "set Name = block\nset Materials = concrete\nset Bodies = block\n"
                           "subsection Model\n set Thickness = 0.25\nend\n"
                           "subsection Body block\n set Material = concrete\n"
                           " set Upper right corner = 0.2, 0.1\n set Element size = 0.025\nend\n"
                           "subsection Material concrete\n set Young's modulus = 38.8e9\n"
                           " set Density = 2400\n";
  auto m = test_support::model_from_text(base + " set Element damping ratio = 0.5\nend\n", "damped_block");
  ASSERT_TRUE(m.damping);
  for (unsigned int e = 0; e < m.triangles.n_triangles; ++e)
    {
      const auto  &t = m.triangles;
      double grad[3][2];
      bulk::shape_gradients(t, e, grad);
      const auto mode = bulk::triangle_highest_mode(grad, t.lambda[e], t.mu[e], t.volume[e],
                                                    m.state.mass[m.mesh.node(e, 0)]);
      EXPECT_NEAR(t.viscosity[e] * mode.ratio_per_viscosity, 0.5, 1e-12) << "triangle " << e;
    }
  // the two entries exclude each other
  try
    {
      test_support::model_from_text(base + " set Element damping ratio = 0.5\n set Viscous damping = 5e5\nend\n",
                                    "both_dampings");
      ADD_FAILURE() << "both damping entries were accepted";
    }
  catch (const InputError &e)
    {
      EXPECT_EQ(e.entry, "Material concrete/Element damping ratio");
      EXPECT_NE(e.problem.find("Viscous damping"), std::string::npos) << e.problem;
    }
}
