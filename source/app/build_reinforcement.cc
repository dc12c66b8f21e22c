#include <rc_fdem/app/build_reinforcement.h>
#include <rc_fdem/base/input_error.h>
#include <rc_fdem/rebar/bar_embedding.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <map>
#include <stdexcept>

namespace rc_fdem::app
{
  namespace
  {
    // Barycentric weights of q in triangle e at the reference positions, clamped to
    // [0, 1] and renormalised (q lies on the triangle's boundary up to rounding).
    std::array<double, 3>
    weights_in(const mesh::DiscreteMesh &mesh, const unsigned int e, const double qx, const double qy)
    {
      const unsigned int i0 = mesh.node(e, 0), i1 = mesh.node(e, 1), i2 = mesh.node(e, 2);
      const double x0 = mesh.reference_x[i0], y0 = mesh.reference_y[i0];
      const double x1 = mesh.reference_x[i1] - x0, y1 = mesh.reference_y[i1] - y0;
      const double x2 = mesh.reference_x[i2] - x0, y2 = mesh.reference_y[i2] - y0;
      const double px = qx - x0, py = qy - y0;
      const double det = x1 * y2 - x2 * y1;
      std::array<double, 3> w;
      w[1] = std::max(0.0, (px * y2 - x2 * py) / det);
      w[2] = std::max(0.0, (x1 * py - px * y1) / det);
      w[0] = std::max(0.0, 1.0 - w[1] - w[2]);
      const double sum = w[0] + w[1] + w[2];
      for (auto &v : w)
        v /= sum;
      return w;
    }
  } // namespace

  rebar::EmbeddedBar
  embed_bar_copy(const Scene &scene, const Model &model, const rebar::BarEmbedder &embedder,
                 const BarLineInput &bar, const unsigned int copy)
  {
    const auto &mesh = model.mesh;
    const std::string section = "Bar " + bar.name;
    const rebar::Point2 start{bar.start_x + copy * bar.offset_x, bar.start_y + copy * bar.offset_y};
    const rebar::Point2 end{bar.end_x + copy * bar.offset_x, bar.end_y + copy * bar.offset_y};
    const std::string name =
      bar.name + (bar.copies > 1 ? " (copy " + std::to_string(copy + 1) + ")" : "");
    rebar::EmbeddedBar embedded;
    try
      {
        embedded = embedder.embed(name, start, end);
      }
    catch (const std::invalid_argument &e)
      {
        throw InputError(scene.file, section + "/Start point, End point", e.what());
      }
    // A bar is reinforcement of a deformable body (the concrete), not of the plate,
    // the drop-weight or a support that it may run into.
    for (const auto &el : embedded.elements)
      if (const auto &host = scene.bodies[mesh.triangle_body[el.triangle]];
          host.role != BodyRole::deformable)
        throw InputError(scene.file, section + "/Start point, End point",
                         "rebar '" + name + "' runs through body '" + host.name +
                           "', which is not a deformable body (a plate, drop-weight, "
                           "support or hold-down): bars reinforce the concrete only");
    // The bar's two sides (the axis shifted by the radius) must be in the concrete
    // too: a bar on a face, or with less cover than its radius, would be half outside.
    {
      const double length = std::hypot(end.x - start.x, end.y - start.y);
      const double r = 0.5 * bar.diameter;
      const double nx = -(end.y - start.y) / length * r, ny = (end.x - start.x) / length * r;
      for (const double side : {-1.0, 1.0})
        try
          {
            embedder.embed(name, {start.x + side * nx, start.y + side * ny},
                           {end.x + side * nx, end.y + side * ny});
          }
        catch (const std::invalid_argument &)
          {
            std::ostringstream problem;
            problem << "rebar '" << name << "' lies on a face of the concrete or has less "
                    << "cover than its radius (" << r << " m): its side "
                    << (side < 0 ? "right" : "left") << " of the axis leaves the concrete";
            throw InputError(scene.file, section + "/Start point, End point", problem.str());
          }
    }
    return embedded;
  }

  std::unique_ptr<rebar::RebarPass>
  build_reinforcement(const Scene &scene, const Model &model, std::vector<RankOneStiffness> &stiffness_terms)
  {
    const auto &input = scene.reinforcement;
    if (input.empty())
      return nullptr;

    const auto &mesh = model.mesh;
    const unsigned int n = mesh.n_triangles;
    auto pass = std::make_unique<rebar::RebarPass>();
    for (const auto &s : input.steels)
      pass->steel_laws.push_back(rebar::make_steel_law(s.law)); // checked when read
    const rebar::BarEmbedder embedder({mesh.reference_x.data(), mesh.reference_y.data(), n});

    auto area_of = [&](const unsigned int e) { return model.triangles.volume[e] / scene.thickness; };
    auto material_of = [&](const unsigned int e) { return scene.bodies[mesh.triangle_body[e]].material; };
    // one bond-slip law per (bar line, concrete material): K_fc and L_c depend on f_c
    std::map<std::pair<unsigned int, unsigned int>, unsigned int> bond_law_of;

    auto &E = pass->elements;
    auto &J = pass->bar_joints;
    unsigned int embedded_lines = 0;
    unsigned int physical_bar = 0; // each copy of each line: the crossings that may pull out together
    for (unsigned int line = 0; line < input.bars.size(); ++line)
      {
        const auto &bar     = input.bars[line];
        const auto &steel   = input.steels[bar.steel];
        const std::string section = "Bar " + bar.name;
        pass->bar_names.push_back(bar.name); // every line, so that a line's index names it
        if (bar.bond_model != BarLineInput::BondModel::crack_slip)
          continue; // its own pass (build_bonded_bars.h)
        ++embedded_lines;
        auto bond_law = [&](const unsigned int material) {
          const auto key = std::make_pair(line, material);
          const auto it  = bond_law_of.find(key);
          if (it != bond_law_of.end())
            return it->second;
          rebar::BondSlipParameters p;
          p.bar_diameter                  = bar.diameter;
          p.concrete_compressive_strength = scene.fracture[material].compressive_strength;
          p.steel_elastic_modulus         = steel.law.elastic_modulus;
          p.steel_yield_stress            = steel.law.yield_stress;
          p.steel_ultimate_stress         = steel.law.ultimate_stress;
          p.hardening_onset_strain        = steel.law.hardening_onset_strain;
          p.curvature_length              = bar.curvature_length > 0.0 ?
                                              bar.curvature_length :
                                              rebar::curvature_length_on_elastic_foundation(
                                                bar.diameter, steel.law.elastic_modulus,
                                                rebar::dowel_foundation_modulus(p.concrete_compressive_strength,
                                                                                bar.diameter,
                                                                                bar.foundation_coefficient));
          p.unloading_beta              = steel.unloading_beta;
          p.post_yield_slip_coefficient = steel.post_yield_slip_coefficient;
          try
            {
              pass->bond_laws.push_back(rebar::make_bond_slip_law(p));
            }
          catch (const std::invalid_argument &e)
            {
              throw InputError(scene.file, section, e.what());
            }
          return bond_law_of[key] = pass->bond_laws.size() - 1;
        };

        double best_element = std::numeric_limits<double>::infinity();
        double longest_element = 0.0; // of the bar line: how far a probe may be from it
        double best_joint   = std::numeric_limits<double>::infinity();
        rebar::BarStrainProbe probe{"bar_" + bar.name, 0, -1};
        for (unsigned int copy = 0; copy < bar.copies; ++copy)
          {
            const rebar::Point2 start{bar.start_x + copy * bar.offset_x, bar.start_y + copy * bar.offset_y};
            const rebar::Point2 end{bar.end_x + copy * bar.offset_x, bar.end_y + copy * bar.offset_y};
            const rebar::EmbeddedBar embedded = embed_bar_copy(scene, model, embedder, bar, copy);
            const unsigned int first = E.n;
            for (const auto &el : embedded.elements)
              {
                const unsigned int e = el.triangle;
                for (unsigned int a = 0; a < 3; ++a)
                  {
                    E.node[a].push_back(mesh.node(e, a));
                    E.weight_begin[a].push_back(el.weights_begin[a]);
                    E.weight_change[a].push_back(el.weights_end[a] - el.weights_begin[a]);
                  }
                E.length.push_back(el.length);
                longest_element = std::max(longest_element, el.length);
                E.area.push_back(bar.total_area());
                E.steel_law.push_back(bar.steel);
                E.bar.push_back(line);
                if (bar.probe)
                  {
                    const double tm = 0.5 * (el.t_begin + el.t_end);
                    const double d  = std::hypot(start.x + tm * (end.x - start.x) - bar.probe_x,
                                                 start.y + tm * (end.y - start.y) - bar.probe_y);
                    if (d < best_element)
                      best_element = d, probe.element = E.n;
                  }
                ++E.n;
              }
            for (const auto &c : embedded.crossings)
              {
                const unsigned int ta = c.triangle_before, tb = c.triangle_after;
                const auto wa = weights_in(mesh, ta, c.point.x, c.point.y);
                const auto wb = weights_in(mesh, tb, c.point.x, c.point.y);
                for (unsigned int a = 0; a < 3; ++a)
                  {
                    J.node_a[a].push_back(mesh.node(ta, a)), J.weight_a[a].push_back(wa[a]);
                    J.node_b[a].push_back(mesh.node(tb, a)), J.weight_b[a].push_back(wb[a]);
                  }
                J.element_a.push_back(first + c.element_before);
                J.element_b.push_back(first + c.element_after);
                // element size across the edge, as for the concrete joint: (A_a + A_b) / L
                double h = std::sqrt(area_of(ta) + area_of(tb));
                if (c.edge_before >= 0)
                  {
                    const unsigned int e0 = mesh.node(ta, c.edge_before), e1 = mesh.node(ta, (c.edge_before + 1) % 3);
                    J.edge_node0.push_back(e0), J.edge_node1.push_back(e1);
                    h = (area_of(ta) + area_of(tb)) /
                        std::hypot(mesh.reference_x[e1] - mesh.reference_x[e0],
                                   mesh.reference_y[e1] - mesh.reference_y[e0]);
                  }
                else
                  J.edge_node0.push_back(0), J.edge_node1.push_back(0);
                const unsigned int material = material_of(ta);
                const auto &concrete = scene.materials[material];
                const auto &fracture = scene.fracture[material];
                // The paper's stress-ratio condition: bar joint and concrete joint stresses
                // along the bar stand in the ratio E_s / E_c of the elements they join.
                const double ratio = steel.law.elastic_modulus / concrete.young_modulus;
                J.axial_penalty.push_back(bar.total_area() * ratio * concrete.joint_normal_penalty / h);
                J.transverse_penalty.push_back(bar.total_area() * ratio * concrete.joint_tangential_penalty / h);
                // No joint between two bodies: a crack from the start. Elastic joints never open.
                const bool jointed = mesh.triangle_body[ta] == mesh.triangle_body[tb];
                J.opening_limit.push_back(!jointed          ? -std::numeric_limits<double>::infinity() :
                                          fracture.enabled ? 2.0 * h * fracture.tensile_strength /
                                                               concrete.joint_normal_penalty :
                                                             std::numeric_limits<double>::infinity());
                // l_cr: the member's crack spacing if the scene gives it, else the paper's h / 2
                const double crack_spacing = bar.crack_spacing > 0.0 ? bar.crack_spacing : 0.5 * h;
                J.adjacent_factor.push_back(rebar::adjacent_crack_factor(crack_spacing, bar.diameter));
                J.area.push_back(bar.total_area());
                J.count.push_back(bar.count);
                J.yield_weight.push_back(bar.curvature_yield_weight);
                J.steel_law.push_back(bar.steel);
                J.bond_law.push_back(bond_law(material));
                J.bar.push_back(line);
                J.position.push_back(c.t * embedded.length);
                const bool in_zones = bar.pull_out != BarLineInput::PullOutZone::crossing;
                J.zone_reach.push_back(in_zones ? 0.25 * crack_spacing : 0.0);
                J.bar_copy.push_back(physical_bar);
                J.zone_tapered.push_back(bar.pull_out == BarLineInput::PullOutZone::tapered);
                if (bar.probe)
                  {
                    const double d = std::hypot(c.point.x - bar.probe_x, c.point.y - bar.probe_y);
                    if (d < best_joint)
                      best_joint = d, probe.joint = J.n;
                  }
                ++J.n;
              }
            ++physical_bar;
          }
        if (bar.probe)
          {
            // The probe snaps to the nearest element's middle: one on the bar is at most
            // half an element from it. Farther than an element it is not on the bar.
            if (best_element > longest_element)
              {
                std::ostringstream problem;
                problem << "the point (" << bar.probe_x << ", " << bar.probe_y << ") is "
                        << best_element << " m from the nearest element of the bar, more than "
                        << "its longest element (" << longest_element
                        << " m): a strain probe must lie on the bar";
                throw InputError(scene.file, section + "/Strain probe", problem.str());
              }
            pass->probes.push_back(probe);
          }
      }
    if (embedded_lines == 0)
      return nullptr;
    pass->initialise_state();
    pass->add_stiffness_terms(stiffness_terms, mesh.reference_x, mesh.reference_y);
    return pass;
  }
} // namespace rc_fdem::app
