#include <rc_fdem/app/body_overlap.h>
#include <rc_fdem/base/input_error.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>
#include <vector>

namespace rc_fdem::app
{
  namespace
  {
    struct Triangle
    {
      double       x[3], y[3];
      double       x_min, x_max, y_min, y_max;
      unsigned int body;
    };

    /**
     * How deep triangles a and b overlap: the smallest overlap of their projections on
     * the six edge normals (separating axes); 0 or less: they are apart or only touch.
     */
    double
    overlap_depth(const Triangle &a, const Triangle &b)
    {
      double depth = 1e300;
      for (const Triangle *t : {&a, &b})
        for (int k = 0; k < 3; ++k)
          {
            const double ex = t->x[(k + 1) % 3] - t->x[k], ey = t->y[(k + 1) % 3] - t->y[k];
            const double length = std::hypot(ex, ey);
            const double nx = -ey / length, ny = ex / length;
            double       a_min = 1e300, a_max = -1e300, b_min = 1e300, b_max = -1e300;
            for (int i = 0; i < 3; ++i)
              {
                const double pa = a.x[i] * nx + a.y[i] * ny, pb = b.x[i] * nx + b.y[i] * ny;
                a_min = std::min(a_min, pa), a_max = std::max(a_max, pa);
                b_min = std::min(b_min, pb), b_max = std::max(b_max, pb);
              }
            depth = std::min(depth, std::min(a_max - b_min, b_max - a_min));
            if (depth <= 0.0)
              return depth;
          }
      return depth;
    }
  } // namespace

  void
  check_body_overlaps(const Scene &scene, const mesh::TriangleSoup &soup)
  {
    if (scene.bodies.size() < 2)
      return;
    std::vector<Triangle> triangles;
    triangles.reserve(soup.cells.size());
    double mean_size = 0.0;
    for (const auto &c : soup.cells)
      {
        Triangle t;
        for (int i = 0; i < 3; ++i)
          t.x[i] = soup.vertices[c.vertices[i]][0], t.y[i] = soup.vertices[c.vertices[i]][1];
        t.x_min = std::min({t.x[0], t.x[1], t.x[2]}), t.x_max = std::max({t.x[0], t.x[1], t.x[2]});
        t.y_min = std::min({t.y[0], t.y[1], t.y[2]}), t.y_max = std::max({t.y[0], t.y[1], t.y[2]});
        t.body = c.material_id;
        mean_size += std::max(t.x_max - t.x_min, t.y_max - t.y_min);
        triangles.push_back(t);
      }
    mean_size /= triangles.size();
    const double cell = mean_size;

    // grid cell -> triangles whose bounding box reaches into it
    std::unordered_map<long long, std::vector<unsigned int>> grid;
    auto key = [](const long long i, const long long j) { return i * 2000003LL + j; };
    auto index = [&](const double v) { return static_cast<long long>(std::floor(v / cell)); };
    for (unsigned int n = 0; n < triangles.size(); ++n)
      {
        const auto &t = triangles[n];
        const long long i0 = index(t.x_min), i1 = index(t.x_max), j0 = index(t.y_min), j1 = index(t.y_max);
        if ((i1 - i0 + 1) * (j1 - j0 + 1) > 10000) // one huge triangle: its own corner cell
          grid[key(i0, j0)].push_back(n);
        else
          for (long long i = i0; i <= i1; ++i)
            for (long long j = j0; j <= j1; ++j)
              grid[key(i, j)].push_back(n);
      }

    // the deepest overlap of each pair of bodies
    const unsigned int   n_bodies = scene.bodies.size();
    std::vector<double>  deepest(n_bodies * n_bodies, 0.0);
    std::vector<double>  where_x(n_bodies * n_bodies), where_y(n_bodies * n_bodies);
    for (const auto &[k, members] : grid)
      for (unsigned int p = 0; p < members.size(); ++p)
        for (unsigned int q = p + 1; q < members.size(); ++q)
          {
            const auto &a = triangles[members[p]], &b = triangles[members[q]];
            if (a.body == b.body || a.x_max <= b.x_min || b.x_max <= a.x_min ||
                a.y_max <= b.y_min || b.y_max <= a.y_min)
              continue;
            // touching (depth ~ round-off) is allowed
            const double tolerance = 1e-9 * std::max(a.x_max - a.x_min + a.y_max - a.y_min,
                                                     b.x_max - b.x_min + b.y_max - b.y_min);
            const double depth = overlap_depth(a, b);
            const unsigned int pair = std::min(a.body, b.body) * n_bodies + std::max(a.body, b.body);
            if (depth > tolerance && depth > deepest[pair])
              {
                deepest[pair] = depth;
                where_x[pair] = (a.x[0] + a.x[1] + a.x[2]) / 3.0;
                where_y[pair] = (a.y[0] + a.y[1] + a.y[2]) / 3.0;
              }
          }
    for (unsigned int a = 0; a < n_bodies; ++a)
      for (unsigned int b = a + 1; b < n_bodies; ++b)
        if (const double d = deepest[a * n_bodies + b]; d > 0.0)
          {
            std::ostringstream problem;
            problem << "bodies '" << scene.bodies[a].name << "' and '" << scene.bodies[b].name
                    << "' overlap, by up to " << d << " m near (" << where_x[a * n_bodies + b]
                    << ", " << where_y[a * n_bodies + b]
                    << "); bodies may touch but not overlap (check their corners, offsets or meshes)";
            throw InputError(scene.file, "Body " + scene.bodies[a].name + ", Body " + scene.bodies[b].name,
                             problem.str());
          }
  }
} // namespace rc_fdem::app
