#pragma once

#include <rc_fdem/bulk/triangle_set.h>

namespace rc_fdem::bulk
{
  /** Reference gradients of triangle e's three shape functions (rows of Dm^-1 and their negative sum), 1/m. */
  inline void
  shape_gradients(const TriangleSet &t, const unsigned int e, double (&g)[3][2])
  {
    g[0][0] = -t.inv_a[e] - t.inv_c[e], g[0][1] = -t.inv_b[e] - t.inv_d[e];
    g[1][0] = t.inv_a[e], g[1][1] = t.inv_b[e];
    g[2][0] = t.inv_c[e], g[2][1] = t.inv_d[e];
  }

  /** Strains (xx, yy, engineering xy) per nodal displacement (node 0 x, node 0 y, ...): B, 3 x 6. */
  inline void
  strain_displacement(const double (&g)[3][2], double (&B)[3][6])
  {
    for (unsigned int a = 0; a < 3; ++a)
      {
        B[0][2 * a] = g[a][0], B[0][2 * a + 1] = 0.0;
        B[1][2 * a] = 0.0, B[1][2 * a + 1] = g[a][1];
        B[2][2 * a] = g[a][1], B[2][2 * a + 1] = g[a][0];
      }
  }
} // namespace rc_fdem::bulk
