#include <rc_fdem/app/body_overlap.h>
#include <rc_fdem/app/force_pass_effects.h>
#include <rc_fdem/app/model.h>
#include <rc_fdem/bulk/element_damping.h>
#include <rc_fdem/bulk/shape_gradients.h>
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
          t.viscosity[e] = m.viscous_damping;
          if (m.element_damping_ratio > 0.0)
            {
              double grad[3][2];
              bulk::shape_gradients(t, e, grad);
              const auto mode = bulk::triangle_highest_mode(grad, t.lambda[e], t.mu[e], t.volume[e],
                                                            density * t.volume[e] / 3.0);
              t.viscosity[e] = bulk::viscosity_for_damping_ratio(mode, m.element_damping_ratio);
            }
          if (m.damped())
            model.damping = true;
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

    // The scene entry that a message of the concrete joint law's set-up is about.
    std::string
    fracture_entry(const std::string &message)
    {
      const std::pair<const char *, const char *> names[] = {
        {"mode-I fracture energy", "Fracture energy mode I"},
        {"mode-II fracture energy", "Fracture energy mode II"},
        {"tensile strength", "Tensile strength"},
        {"cohesion", "Cohesion"},
        {"friction", "Friction coefficient"},
        {"normal penalty", "Joint normal penalty"},
        {"tangential penalty", "Joint tangential penalty"},
        {"max strength factor", "Maximum strength factor"},
        {"reload stiffness", "Reload stiffness ratio"},
        {"compressive strength", "Compressive strength"},
        {"aggregate size", "Aggregate size"},
        {"max strain rate", "Maximum strain rate"}};
      for (const auto &[key, entry] : names)
        if (message.find(key) != std::string::npos)
          return entry;
      return "Fracture";
    }

    /**
     * Moves the joints of fracturing materials out of the elastic set into one
     * concrete group per material, keeping the order. A scene without fracture
     * leaves the elastic set exactly as it was built.
     */
    void
    build_fracture_groups(const Scene &scene, Model &model)
    {
      std::vector<int> group_of_material(scene.materials.size(), -1);
      for (unsigned int m = 0; m < scene.materials.size(); ++m)
        if (scene.fracture[m].enabled)
          {
            group_of_material[m] = model.fracture_groups.size();
            model.fracture_groups.emplace_back();
            model.fracture_groups.back().material_name = scene.materials[m].name;
          }
      if (model.fracture_groups.empty())
        return;

      const joints::JointSet all  = model.joints;
      const auto             bond = model.bond_law;
      joints::JointSet      &E    = model.joints;
      E = joints::JointSet{};
      model.bond_law = joints::ElasticBondLaw{};
      for (unsigned int j = 0; j < all.n_joints; ++j)
        {
          const unsigned int material =
            scene.bodies[model.mesh.triangle_body[model.mesh.joints[j].triangle_a]].material;
          if (group_of_material[material] < 0)
            {
              E.push_back(all, j);
              model.bond_law.normal_stiffness.push_back(bond.normal_stiffness[j]);
              model.bond_law.tangential_stiffness.push_back(bond.tangential_stiffness[j]);
              continue;
            }
          auto &g = model.fracture_groups[group_of_material[material]];
          g.joints.push_back(all, j);
          g.mesh_joint.push_back(j);
        }

      for (unsigned int m = 0; m < scene.materials.size(); ++m)
        {
          if (group_of_material[m] < 0)
            continue;
          const auto &f       = scene.fracture[m];
          const auto &elastic = scene.materials[m];
          auto       &g       = model.fracture_groups[group_of_material[m]];
          g.points.assign(2 * g.joints.n_joints);
          joints::ConcreteJointProperties in;
          in.tensile_strength        = f.tensile_strength;
          in.cohesion                = f.cohesion;
          in.friction_coefficient    = f.friction_coefficient;
          in.fracture_energy_mode_I  = f.fracture_energy_mode_I;
          in.fracture_energy_mode_II = f.fracture_energy_mode_II;
          in.normal_penalty          = elastic.joint_normal_penalty;
          in.tangential_penalty      = elastic.joint_tangential_penalty;
          in.max_strength_factor     = f.strain_rate_effect ? f.max_strength_factor : 1.0;
          in.reload_stiffness_ratio  = f.cyclic ? f.reload_stiffness_ratio : 1.0;
          in.max_element_size        = 0.0;
          for (const double h : g.joints.element_size)
            in.max_element_size = std::max(in.max_element_size, h);
          if (g.joints.n_joints == 0) // no joint to check the energies against
            in.max_element_size = 1e-300;
          const std::string section = "Material " + elastic.name + "/";
          try
            {
              g.law = joints::make_concrete_joint_parameters(in);
              if (f.strain_rate_effect)
                g.dif = joints::make_tensile_dif_parameters(f.compressive_strength, f.max_strain_rate);
              g.aggregate_interlock = f.aggregate_interlock;
              if (f.aggregate_interlock)
                g.interlock = joints::make_aggregate_interlock_parameters(f.compressive_strength,
                                                                          f.aggregate_size);
            }
          catch (const std::invalid_argument &e)
            {
              throw InputError(scene.file, section + fracture_entry(e.what()), e.what());
            }
          g.max_factor_rate    = f.max_factor_rate;
          g.shear_softening    = f.shear_softening;
          g.strain_rate_effect = f.strain_rate_effect;
          g.select_passes();
        }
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

    model.gravity   = scene.gravity;
    model.gravity_x = scene.gravity ? scene.gravity_x : 0.0;
    model.gravity_y = scene.gravity ? scene.gravity_y : 0.0;
    // the force passes the scene asks for (force_pass_effects.h), each adding its
    // stiffness for dt_critical, built once the fracture groups exist
    std::vector<std::unique_ptr<ForcePassBuilder>> planned;
    ForcePassStiffness                             stiffness;
    for (const ForcePassEffect &effect : force_pass_effects())
      if (auto builder = effect.plan(scene, model, n_threads))
        builder->add_stiffness(stiffness), planned.push_back(std::move(builder));
    model.critical = critical_time_step(model.triangles, model.joints,
                                        model.bond_law.normal_stiffness,
                                        model.bond_law.tangential_stiffness, model.state,
                                        model.mesh.reference_x, model.mesh.reference_y,
                                        stiffness.per_node.empty() ? nullptr : &stiffness.per_node,
                                        stiffness.rank_one.empty() ? nullptr : &stiffness.rank_one, n_threads);
    // after dt_critical, which takes every joint's initial (penalty) stiffness
    build_fracture_groups(scene, model);
    for (auto &builder : planned)
      model.force_passes.push_back(builder->build(model));
    if (!model.force_passes.empty())
      model.loads.resize(model.mesh.n_nodes());
    return model;
  }
} // namespace rc_fdem::app
