#include <rc_fdem/app/body_overlap.h>
#include <rc_fdem/app/effects.h>
#include <rc_fdem/app/model.h>
#include <rc_fdem/base/input_error.h>

#include <deal.II/base/function_parser.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace rc_fdem::app
{
  namespace
  {
    // 4 significant digits, whatever the size: "4021", "3.162e-08" (a wave of 0.00003 m/s
    // must not print as 0)
    std::string
    significant(const double x)
    {
      std::ostringstream out;
      out << std::setprecision(4) << x;
      return out.str();
    }

    void
    build_triangles(const Scene &scene, Model &model)
    {
      const auto        &mesh = model.mesh;
      const unsigned int n    = mesh.n_triangles;
      auto              &t    = model.triangles;
      t.n_triangles           = n;
      for (auto *v : {&t.inv_a, &t.inv_b, &t.inv_c, &t.inv_d, &t.volume, &t.lambda, &t.mu, &t.viscosity})
        v->resize(n);
      model.state.resize(mesh.n_nodes());
      // a body given its mass (a drop-weight) gets the density that gives it
      std::vector<double> body_area(scene.bodies.size(), 0.0);
      for (unsigned int e = 0; e < n; ++e)
        {
          const unsigned int i0 = mesh.node(e, 0), i1 = mesh.node(e, 1), i2 = mesh.node(e, 2);
          body_area[mesh.triangle_body[e]] +=
            0.5 * ((mesh.reference_x[i1] - mesh.reference_x[i0]) * (mesh.reference_y[i2] - mesh.reference_y[i0]) -
                   (mesh.reference_x[i2] - mesh.reference_x[i0]) * (mesh.reference_y[i1] - mesh.reference_y[i0]));
        }
      for (unsigned int e = 0; e < n; ++e)
        {
          const unsigned int i0 = mesh.node(e, 0), i1 = mesh.node(e, 1), i2 = mesh.node(e, 2);
          const double X1 = mesh.reference_x[i1] - mesh.reference_x[i0];
          const double Y1 = mesh.reference_y[i1] - mesh.reference_y[i0];
          const double X2 = mesh.reference_x[i2] - mesh.reference_x[i0];
          const double Y2 = mesh.reference_y[i2] - mesh.reference_y[i0];
          const double det = X1 * Y2 - X2 * Y1; // > 0: counter-clockwise
          // Dm = [[X1, X2], [Y1, Y2]], Dm^-1 = [[Y2, -X2], [-Y1, X1]] / det
          t.inv_a[e] = Y2 / det, t.inv_b[e] = -X2 / det;
          t.inv_c[e] = -Y1 / det, t.inv_d[e] = X1 / det;
          t.volume[e] = 0.5 * det * scene.thickness;
          const auto &m  = scene.materials[scene.bodies[mesh.triangle_body[e]].material];
          t.lambda[e]    = m.lame_lambda(scene.plane);
          t.mu[e]        = m.shear_modulus();
          const auto  &body    = scene.bodies[mesh.triangle_body[e]];
          const double density = body.mass > 0.0 ?
                                   body.mass / (body_area[mesh.triangle_body[e]] * scene.thickness) :
                                   m.density;
          for (const unsigned int i : {i0, i1, i2})
            {
              model.state.mass[i]           = density * t.volume[e] / 3.0;
              model.state.inverse_mass_x[i] = 1.0 / model.state.mass[i];
              model.state.inverse_mass_y[i] = model.state.inverse_mass_x[i];
              model.state.x[i]              = mesh.reference_x[i];
              model.state.y[i]              = mesh.reference_y[i];
            }
        }
    }

    void
    build_joints(const Scene &scene, Model &model)
    {
      const auto        &mesh = model.mesh;
      const unsigned int n    = mesh.n_triangles;
      auto              &J    = model.joints;
      J.n_joints              = mesh.joints.size();
      for (auto *v : {&J.node_a0, &J.node_a1, &J.node_b0, &J.node_b1, &J.slot_a0, &J.slot_a1,
                      &J.slot_b0, &J.slot_b1})
        v->resize(J.n_joints);
      J.area.resize(J.n_joints);
      J.element_size.resize(J.n_joints);
      model.bond_law.normal_stiffness.resize(J.n_joints);
      model.bond_law.tangential_stiffness.resize(J.n_joints);
      using Slots = joints::EdgeForceSlots;
      for (unsigned int j = 0; j < J.n_joints; ++j)
        {
          const auto &topo = mesh.joints[j];
          const unsigned int ta = topo.triangle_a, ka = topo.edge_a;
          const unsigned int tb = topo.triangle_b, kb = topo.edge_b;
          // Side B runs the shared edge the other way: its node kb lies on a1.
          J.node_a0[j] = mesh.node(ta, ka);
          J.node_a1[j] = mesh.node(ta, (ka + 1) % 3);
          J.node_b0[j] = mesh.node(tb, (kb + 1) % 3);
          J.node_b1[j] = mesh.node(tb, kb);
          J.slot_a0[j] = Slots::index(n, ta, ka, 0);
          J.slot_a1[j] = Slots::index(n, ta, ka, 1);
          J.slot_b0[j] = Slots::index(n, tb, kb, 1);
          J.slot_b1[j] = Slots::index(n, tb, kb, 0);
          const double length = std::hypot(mesh.reference_x[J.node_a1[j]] - mesh.reference_x[J.node_a0[j]],
                                           mesh.reference_y[J.node_a1[j]] - mesh.reference_y[J.node_a0[j]]);
          J.area[j] = length * scene.thickness;
          // h: the mean height of the two triangles over the shared edge, i.e. the
          // element size across the joint, (A_a + A_b) / L.
          const double area_a = model.triangles.volume[ta] / scene.thickness;
          const double area_b = model.triangles.volume[tb] / scene.thickness;
          J.element_size[j]   = (area_a + area_b) / length;
          const auto &m = scene.materials[scene.bodies[mesh.triangle_body[ta]].material];
          model.bond_law.normal_stiffness[j]     = m.joint_normal_penalty / J.element_size[j];
          model.bond_law.tangential_stiffness[j] = m.joint_tangential_penalty / J.element_size[j];
        }
      model.slots.resize(J.n_joints > 0 ? n : 0);
    }

    /**
     * A nearest-vertex selector takes the nearest vertex however far it is: a point
     * farther from it than the size of the triangle there lies outside the bodies
     * (a slip of units or of coordinates), and is refused.
     */
    void
    check_snap_distance(const loading::NodeSelector &selector, const std::vector<unsigned int> &nodes,
                        const Model &model, const std::string &file, const std::string &section,
                        const std::string &entry = "Point")
    {
      if (selector.kind != loading::NodeSelector::Kind::nearest_vertex || nodes.empty())
        return;
      const auto        &mesh = model.mesh;
      const unsigned int i    = nodes.front();
      const unsigned int e    = i % mesh.n_triangles; // the triangle owning node i
      double             size = 0.0;
      for (unsigned int a = 0; a < 3; ++a)
        {
          const unsigned int p = mesh.node(e, a), q = mesh.node(e, (a + 1) % 3);
          size = std::max(size, std::hypot(mesh.reference_x[q] - mesh.reference_x[p],
                                           mesh.reference_y[q] - mesh.reference_y[p]));
        }
      const double distance = std::hypot(selector.point[0] - mesh.reference_x[i],
                                         selector.point[1] - mesh.reference_y[i]);
      if (distance <= size)
        return;
      std::ostringstream problem;
      problem << "the vertex nearest to (" << selector.point << ") is at (" << mesh.reference_x[i]
              << " " << mesh.reference_y[i] << "), " << distance
              << " m away, farther than the size of the triangle there (" << size
              << " m): the point lies outside the bodies";
      throw InputError(file, section + "/" + entry, problem.str());
    }

    void
    apply_initial_velocities(const Scene &scene, Model &model)
    {
      for (unsigned int b = 0; b < scene.bodies.size(); ++b)
        {
          dealii::FunctionParser<2> velocity(2);
          velocity.initialize("x,y", scene.bodies[b].initial_velocity, {{"pi", M_PI}});
          const auto  &body  = scene.bodies[b];
          const double wave  = scene.materials[body.material].dilatational_wave_speed(scene.plane);
          const std::string entry = "Body " + body.name + "/Initial velocity";
          for (unsigned int i = 0; i < model.mesh.n_nodes(); ++i)
            if (model.mesh.triangle_body[i % model.mesh.n_triangles] == b)
              {
                const dealii::Point<2> p(model.mesh.reference_x[i], model.mesh.reference_y[i]);
                model.state.vx[i] = velocity.value(p, 0);
                model.state.vy[i] = velocity.value(p, 1);
                const double speed = std::hypot(model.state.vx[i], model.state.vy[i]);
                if (std::isfinite(speed) && speed <= wave)
                  continue;
                std::ostringstream where;
                where << "'" << body.initial_velocity << "' gives (" << model.state.vx[i] << ", "
                      << model.state.vy[i] << ") m/s at (" << p << ")";
                if (!std::isfinite(speed))
                  throw InputError(scene.file, entry, where.str() + ", which is not finite");
                // Faster than the material's own waves, the model cannot mean anything.
                throw InputError(scene.file, entry,
                                 where.str() + ": faster than the dilatational wave of " +
                                   scene.materials[body.material].name + " (" +
                                   significant(wave) + " m/s), beyond what the model can represent");
              }
        }
    }
  } // namespace

  Model
  build_model(const Scene &scene, const unsigned int n_threads)
  {
    Model model;
    for (unsigned int b = 0; b < scene.bodies.size(); ++b)
      mesh::append_body_mesh(scene.bodies[b].mesh, b, scene.file, "Body " + scene.bodies[b].name,
                             model.soup);
    check_body_overlaps(scene, model.soup);
    std::vector<std::string> body_entries;
    for (const auto &b : scene.bodies)
      body_entries.push_back("Body " + b.name + (b.mesh.kind == mesh::BodyMeshSource::Kind::gmsh ?
                                                   "/Mesh file ('" + b.mesh.file + "')" : "/Mesh"));
    model.mesh = mesh::build_discrete_mesh(model.soup, scene.file, body_entries);
    build_triangles(scene, model);
    build_joints(scene, model);
    apply_initial_velocities(scene, model);

    model.constraints = scene.constraints;
    for (auto &c : model.constraints)
      {
        c.apply(model.mesh, model.state, scene.file, "Constraint " + c.name);
        check_snap_distance(c.selector, c.nodes, model, scene.file, "Constraint " + c.name);
      }
    // pin and roller bearings: the body is elastic, held at one vertex (every copy of
    // it) like a constraint, so what it bears can turn on it (and slide on a roller)
    for (unsigned int b = 0; b < scene.bodies.size(); ++b)
      if (const Body &body = scene.bodies[b]; body.bearing != Bearing::fixed)
        {
          loading::Constraint held;
          held.name           = body.name + " bearing";
          held.selector.kind  = loading::NodeSelector::Kind::nearest_vertex;
          held.selector.point = body.bearing_point;
          held.selector.body  = int(b);
          held.constrain_x    = body.bearing == Bearing::pin;
          held.constrain_y    = true;
          const std::string section = "Body " + body.name;
          held.apply(model.mesh, model.state, scene.file, section);
          check_snap_distance(held.selector, held.nodes, model, scene.file, section, "Bearing point");
          model.constraints.push_back(std::move(held));
        }
    // supports and hold-downs with a fixed bearing: fixed in space, rigid
    for (unsigned int i = 0; i < model.mesh.n_nodes(); ++i)
      if (scene.bodies[model.mesh.triangle_body[i % model.mesh.n_triangles]].fixed())
        {
          model.state.vx[i] = model.state.vy[i] = 0.0;
          model.state.inverse_mass_x[i] = model.state.inverse_mass_y[i] = 0.0;
        }
    model.probes = scene.probes;
    for (auto &p : model.probes)
      {
        p.setup(model.mesh, scene.file, "Probe " + p.name);
        if (p.quantity != output::Probe::Quantity::reaction)
          check_snap_distance(p.selector, p.nodes, model, scene.file, "Probe " + p.name);
      }

    // the effects the scene asks for (effects.h): each prepares its part of the model
    // and adds its stiffness for dt_critical, and is built once the bound is known, in
    // the table's order (fracture before the force passes, which follow its groups)
    std::vector<std::unique_ptr<EffectBuilder>> planned;
    EffectStiffness                             stiffness;
    for (const Effect &effect : effects())
      if (auto builder = effect.plan(scene, model, n_threads))
        {
          builder->prepare(model);
          builder->add_stiffness(stiffness);
          planned.push_back(std::move(builder));
        }
    model.critical = critical_time_step(model.triangles, model.joints,
                                        model.bond_law.normal_stiffness,
                                        model.bond_law.tangential_stiffness, model.state,
                                        model.mesh.reference_x, model.mesh.reference_y,
                                        stiffness.per_node.empty() ? nullptr : &stiffness.per_node,
                                        stiffness.rank_one.empty() ? nullptr : &stiffness.rank_one, n_threads);
    for (auto &builder : planned)
      if (auto pass = builder->build(model))
        model.force_passes.push_back(std::move(pass));
    if (!model.force_passes.empty())
      model.loads.resize(model.mesh.n_nodes());
    return model;
  }
} // namespace rc_fdem::app
