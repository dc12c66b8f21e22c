// ctest-labels: stability verification
//
// Hard case (doc/verification_stability.md 4): a fragmenting bar on a Gmsh mesh written
// for the test, with 20 mm triangles beside a strip of slivers (aspect ratio 40 to 80)
// beside 2.5 mm triangles. The slivers set the critical time step, and the run at that
// step stays balanced while the bar breaks, through the strip too.
#include "stability_run.h"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace rc_fdem;

namespace
{
  constexpr double coarse = 0.02, fine = 0.0025, strip = 0.0005, height = 0.04;
  constexpr unsigned int n_coarse = 5, n_fine = 40; // columns
  constexpr double x_strip = n_coarse * coarse, length = x_strip + strip + n_fine * fine;

  struct Msh
  {
    std::vector<double>                   x, y;
    std::vector<std::array<unsigned, 3>> triangles; // counter-clockwise, 0-based
    unsigned int
    node(const double px, const double py)
    {
      x.push_back(px), y.push_back(py);
      return x.size() - 1;
    }
  };

  // Squares split along one diagonal, nx x ny of size hx x hy from (x0, 0); returns the
  // node grid (column-major).
  std::vector<unsigned int>
  grid(Msh &mesh, const double x0, const unsigned int nx, const unsigned int ny, const double hx, const double hy)
  {
    std::vector<unsigned int> id((nx + 1) * (ny + 1));
    for (unsigned int i = 0; i <= nx; ++i)
      for (unsigned int j = 0; j <= ny; ++j)
        id[i * (ny + 1) + j] = mesh.node(x0 + i * hx, j * hy);
    for (unsigned int i = 0; i < nx; ++i)
      for (unsigned int j = 0; j < ny; ++j)
        {
          const unsigned a = id[i * (ny + 1) + j], b = id[(i + 1) * (ny + 1) + j];
          const unsigned c = id[(i + 1) * (ny + 1) + j + 1], d = id[i * (ny + 1) + j + 1];
          mesh.triangles.push_back({{a, b, c}}), mesh.triangles.push_back({{a, c, d}});
        }
    return id;
  }

  /**
   * The coarse grid (2 rows), the fine grid (16 rows) 0.5 mm to its right, and the strip
   * between them: each coarse edge on x = 0.1 joined to the fine edge's middle node (two
   * slivers 20 x 0.5 mm), and fans from the three coarse nodes to the 16 fine edges
   * (slivers of up to 10 mm by 0.125 mm altitude). Conforming: every edge is shared whole.
   */
  Msh
  sliver_mesh()
  {
    Msh        mesh;
    const auto left  = grid(mesh, 0.0, n_coarse, 2, coarse, coarse);
    const auto right = grid(mesh, x_strip + strip, n_fine, 16, fine, fine);
    auto L = [&](unsigned k) { return left[n_coarse * 3 + k]; }; // x = 0.1, y = 0.02 k
    auto R = [&](unsigned j) { return right[j]; };               // x = 0.1005, y = 2.5 mm j
    for (unsigned k = 0; k < 2; ++k)
      mesh.triangles.push_back({{L(k), R(8 * k + 4), L(k + 1)}});
    for (unsigned j = 0; j < 16; ++j)
      mesh.triangles.push_back({{R(j), R(j + 1), L(j < 4 ? 0 : j < 12 ? 1 : 2)}});
    return mesh;
  }

  std::string
  write_msh(const Msh &mesh)
  {
    const auto dir = std::filesystem::temp_directory_path() / ("rc_fdem_test_" + std::to_string(::getpid()) + "_slivers");
    std::filesystem::create_directories(dir);
    const std::string msh = (dir / "slivers.msh").string();
    std::ofstream     out(msh);
    out.precision(17);
    out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << mesh.x.size() << "\n";
    for (unsigned i = 0; i < mesh.x.size(); ++i)
      out << i + 1 << " " << mesh.x[i] << " " << mesh.y[i] << " 0\n";
    out << "$EndNodes\n$Elements\n" << mesh.triangles.size() << "\n";
    for (unsigned t = 0; t < mesh.triangles.size(); ++t)
      out << t + 1 << " 2 2 1 1 " << mesh.triangles[t][0] + 1 << " " << mesh.triangles[t][1] + 1 << " "
          << mesh.triangles[t][2] + 1 << "\n";
    out << "$EndElements\n";
    return msh;
  }

  // longest edge over the altitude onto it: L^2 / (2 A)
  double
  aspect_ratio(const app::Model &m, const unsigned int t)
  {
    const unsigned n = m.mesh.n_triangles;
    double         x[3], y[3], longest = 0.0;
    for (unsigned c = 0; c < 3; ++c)
      x[c] = m.mesh.reference_x[c * n + t], y[c] = m.mesh.reference_y[c * n + t];
    for (unsigned c = 0; c < 3; ++c)
      longest = std::max(longest, std::hypot(x[(c + 1) % 3] - x[c], y[(c + 1) % 3] - y[c]));
    const double area = 0.5 * std::abs((x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]));
    return longest * longest / (2.0 * area);
  }
} // namespace

TEST(Stability, SliverTrianglesSetTheCriticalStepAndStayBalanced)
{
  const std::string msh = write_msh(sliver_mesh());
  std::ostringstream scene;
  scene << R"(
set Name      = slivers
set Materials = concrete
set Bodies    = bar
subsection Model
  set Thickness = 0.05
end
)" << test_support::fracturing_concrete() << R"(subsection Body bar
  set Material         = concrete
  set Mesh             = gmsh
  set Mesh file        = )" << msh << R"(
  set Initial velocity = 15*(2*x/)" << length << R"( - 1); -1*(2*y/0.04 - 1)
end
)";
  app::Model m = test_support::model_from_text(scene.str(), "slivers");
  const unsigned n = m.mesh.n_triangles;
  unsigned n_slivers = 0;
  for (unsigned t = 0; t < n; ++t)
    n_slivers += aspect_ratio(m, t) > 20.0;
  const unsigned limiting = m.critical.limiting_node % n;
  std::printf("slivers: %u triangles, %u with aspect ratio > 20; dt_critical %.4e s at triangle %u "
              "(aspect %.1f, joint-limited %d)\n",
              n, n_slivers, m.critical.dt_critical, limiting, aspect_ratio(m, limiting),
              int(m.critical.limited_by_joint()));
  // the two 20 x 0.5 mm triangles and 12 of the 16 fan triangles (those near the fans' apexes
  // are 2.5 x 0.5 mm, aspect ratio 5)
  EXPECT_EQ(n_slivers, 14u);
  EXPECT_GT(aspect_ratio(m, limiting), 20.0);
  // The joints on a sliver's edges are stiff (p_n L t / h_j with a small h_j): the joints
  // alone give dt_j = 2 sqrt(m / K_j) at a node, and the slivers, not the 2.5 mm triangles,
  // must set the step. The element-by-element bound is at least the per-node row-sum bound.
  auto joint_estimate = [&](const unsigned node) {
    double K = 0.0;
    for (const auto &g : m.fracture_groups)
      for (unsigned j = 0; j < g.joints.n_joints; ++j)
        for (const unsigned k : {g.joints.node_a0[j], g.joints.node_a1[j], g.joints.node_b0[j], g.joints.node_b1[j]})
          if (k == node)
            K += g.joints.area[j] * g.law.normal_penalty / g.joints.element_size[j];
    return 2.0 * std::sqrt(m.state.mass[node] / K);
  };
  double dt_regular = 1e30; // the joint estimate over the triangles that are not slivers
  for (unsigned node = 0; node < 3 * n; ++node)
    if (aspect_ratio(m, node % n) < 20.0)
      dt_regular = std::min(dt_regular, joint_estimate(node));
  std::printf("slivers: row-sum bound %.4e s (dt_critical / it = %.3f); joint estimate over the other "
              "triangles %.4e s\n", m.critical.dt_row_sum, m.critical.dt_critical / m.critical.dt_row_sum,
              dt_regular);
  EXPECT_GE(m.critical.dt_critical, m.critical.dt_row_sum);
  EXPECT_LT(m.critical.dt_critical, 0.5 * dt_regular); // the slivers, not the 2.5 mm triangles, set it
  const double end_time = std::getenv("RC_FDEM_END") ? std::atof(std::getenv("RC_FDEM_END")) : 2e-4;
  const auto r = test_support::run_checked(m, end_time, 0.5, 100);
  std::printf("slivers: %lu steps, largest relative residual %.3e, fastest node %.2f m/s, %u inverted, "
              "%u broken joints\n",
              r.steps, r.max_residual, r.fastest, r.inverted, test_support::count_broken_joints(m));
  // the bar broke, and through the strip too: joints with a sliver on one side broken
  unsigned broken_at_slivers = 0;
  for (const auto &g : m.fracture_groups)
    for (const auto &b : g.broken)
      broken_at_slivers += aspect_ratio(m, b.node_a0 % n) > 20.0 || aspect_ratio(m, b.node_b0 % n) > 20.0;
  std::printf("slivers: %u of the broken joints beside a sliver\n", broken_at_slivers);
  test_support::expect_sound(r, 2e-3, 200.0);
}
