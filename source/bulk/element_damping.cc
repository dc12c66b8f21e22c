#include <rc_fdem/bulk/element_damping.h>
#include <rc_fdem/bulk/shape_gradients.h>

#include <deal.II/base/symmetric_tensor.h>

#include <cmath>

namespace rc_fdem::bulk
{
  TriangleHighestMode
  triangle_highest_mode(const double (&grad)[3][2], const double lambda, const double mu,
                        const double volume, const double node_mass)
  {
    double B[3][6];
    strain_displacement(grad, B);
    // elastic D = L L^T (Cholesky of [[l + 2m, l, 0], [l, l + 2m, 0], [0, 0, m]])
    const double l11 = std::sqrt(lambda + 2.0 * mu), l21 = lambda / l11;
    const double l22 = std::sqrt(lambda + 2.0 * mu - l21 * l21), l33 = std::sqrt(mu);
    const double L[3][3] = {{l11, 0.0, 0.0}, {l21, l22, 0.0}, {0.0, 0.0, l33}};
    // K = V B^T D B has the nonzero eigenvalues of V S, S = L^T (B B^T) L (3 x 3), and
    // the eigenvector phi = B^T L u for S u = s u
    double G[3][3] = {};
    for (unsigned int p = 0; p < 3; ++p)
      for (unsigned int q = 0; q < 3; ++q)
        for (unsigned int i = 0; i < 6; ++i)
          G[p][q] += B[p][i] * B[q][i];
    dealii::SymmetricTensor<2, 3> S;
    for (unsigned int p = 0; p < 3; ++p)
      for (unsigned int q = p; q < 3; ++q)
        {
          double s = 0.0;
          for (unsigned int i = 0; i < 3; ++i)
            for (unsigned int j = 0; j < 3; ++j)
              s += L[i][p] * G[i][j] * L[j][q];
          S[p][q] = s;
        }
    const auto   top = dealii::eigenvectors(S, dealii::SymmetricTensorEigenvectorMethod::jacobi)[0];
    const double s   = top.first;
    double       Lu[3];
    for (unsigned int i = 0; i < 3; ++i)
      Lu[i] = L[i][0] * top.second[0] + L[i][1] * top.second[1] + L[i][2] * top.second[2];
    // B phi = G L u, and phi^T phi = u^T S u = s (u of unit length)
    double strain[3];
    for (unsigned int p = 0; p < 3; ++p)
      strain[p] = G[p][0] * Lu[0] + G[p][1] * Lu[1] + G[p][2] * Lu[2];
    // the viscous stress per unit eta on (xx, yy, engineering xy) is diag(1, 1, 1/2)
    const double c = volume * (strain[0] * strain[0] + strain[1] * strain[1] + 0.5 * strain[2] * strain[2]) / s;
    TriangleHighestMode mode;
    mode.omega               = std::sqrt(volume * s / node_mass);
    mode.ratio_per_viscosity = c / (2.0 * node_mass * mode.omega);
    return mode;
  }
} // namespace rc_fdem::bulk
