#include <rc_fdem/app/build_bonded_bars.h>
#include <rc_fdem/app/build_reinforcement.h>
#include <rc_fdem/base/input_error.h>
#include <rc_fdem/rebar/bar_embedding.h>
#include <rc_fdem/rebar/bond_slip_law.h>

#include <algorithm>
#include <cmath>

namespace rc_fdem::app
{
  std::unique_ptr<rebar::BondedBarPass>
  build_bonded_bars(const Scene &scene, const Model &model)
  {
    const auto &input = scene.reinforcement;
    const bool  any   = std::any_of(input.bars.begin(), input.bars.end(), [](const BarLineInput &b) {
      return b.bond_model == BarLineInput::BondModel::bond_slip;
    });
    if (!any)
      return nullptr;

    const auto &mesh = model.mesh;
    auto        pass = std::make_unique<rebar::BondedBarPass>();
    for (const auto &s : input.steels)
      pass->steel_laws.push_back(rebar::make_steel_law(s.law)); // checked when read
    if (scene.gravity)
      pass->gravity_x = scene.gravity_x, pass->gravity_y = scene.gravity_y;
    const rebar::BarEmbedder embedder({mesh.reference_x.data(), mesh.reference_y.data(), mesh.n_triangles});

    auto &N = pass->nodes;
    auto &S = pass->segments;
    auto &K = pass->kinks;
    for (unsigned int line = 0; line < input.bars.size(); ++line)
      {
        const auto &bar = input.bars[line];
        pass->bar_names.push_back(bar.name);
        if (bar.bond_model != BarLineInput::BondModel::bond_slip)
          continue;
        const auto       &steel   = input.steels[bar.steel];
        const std::string section = "Bar " + bar.name;

        for (unsigned int copy = 0; copy < bar.copies; ++copy)
          {
            const rebar::EmbeddedBar embedded = embed_bar_copy(scene, model, embedder, bar, copy);
            const auto              &host_material =
              scene.fracture[scene.bodies[mesh.triangle_body[embedded.elements.front().triangle]].material];
            if (copy == 0)
              {
                // one bond law per line, from the concrete it starts in
                rebar::BondStressSlipParameters p;
                const double f_c = host_material.compressive_strength;
                p.bond_strength  = bar.bond_strength > 0.0 ? bar.bond_strength : 2.5e6 * std::sqrt(f_c / 1e6);
                p.peak_slip      = bar.bond_peak_slip;
                p.plateau_end    = 2.0 * bar.bond_peak_slip;
                p.residual_slip  = 10.0 * bar.bond_peak_slip;
                try
                  {
                    pass->bond_laws.push_back(rebar::make_bond_stress_slip_law(p));
                  }
                catch (const std::invalid_argument &e)
                  {
                    throw InputError(scene.file, section + "/Bond strength", e.what());
                  }
              }
            const unsigned int bond_law = pass->bond_laws.size() - 1;

            const double       length     = embedded.length;
            const unsigned int n_segments = std::max(1u, static_cast<unsigned int>(std::lround(length / bar.node_spacing)));
            const double       h          = length / n_segments;
            const unsigned int first      = N.n;
            const double       perimeter  = M_PI * bar.diameter * bar.count;
            const double       foundation = rebar::dowel_foundation_modulus(host_material.compressive_strength,
                                                                      bar.diameter, bar.foundation_coefficient) *
                                      bar.diameter * bar.count; // N/m per m of bar
            unsigned int element = 0; // the embedded piece the node lies in
            for (unsigned int k = 0; k <= n_segments; ++k)
              {
                const double t = static_cast<double>(k) / n_segments;
                while (element + 1 < embedded.elements.size() && embedded.elements[element].t_end < t)
                  ++element;
                const auto  &el = embedded.elements[element];
                const double span = el.t_end - el.t_begin;
                const double f    = span > 0.0 ? std::clamp((t - el.t_begin) / span, 0.0, 1.0) : 0.0;
                N.reference_x.push_back((1.0 - t) * embedded.start.x + t * embedded.end.x);
                N.reference_y.push_back((1.0 - t) * embedded.start.y + t * embedded.end.y);
                for (unsigned int a = 0; a < 3; ++a)
                  {
                    N.host_node[a].push_back(mesh.node(el.triangle, a));
                    N.host_weight[a].push_back((1.0 - f) * el.weights_begin[a] + f * el.weights_end[a]);
                  }
                {
                  // D_m^-1 T: the bar's unit direction T in the host triangle's reference edges
                  const unsigned int i0 = mesh.node(el.triangle, 0), i1 = mesh.node(el.triangle, 1),
                                     i2 = mesh.node(el.triangle, 2);
                  const double e1x = mesh.reference_x[i1] - mesh.reference_x[i0], e1y = mesh.reference_y[i1] - mesh.reference_y[i0];
                  const double e2x = mesh.reference_x[i2] - mesh.reference_x[i0], e2y = mesh.reference_y[i2] - mesh.reference_y[i0];
                  const double Tx = (embedded.end.x - embedded.start.x) / length, Ty = (embedded.end.y - embedded.start.y) / length;
                  const double det = e1x * e2y - e2x * e1y;
                  N.host_direction[0].push_back((e2y * Tx - e2x * Ty) / det);
                  N.host_direction[1].push_back((-e1y * Tx + e1x * Ty) / det);
                }
                const double share = (k == 0 || k == n_segments) ? 0.5 * h : h;
                N.mass.push_back(steel.density * bar.total_area() * share);
                N.bond_area.push_back(perimeter * share);
                N.foundation_stiffness.push_back(foundation * share);
                N.bond_law.push_back(bond_law);
                ++N.n;
              }
            const double inertia = M_PI * std::pow(bar.diameter, 4) / 64.0 * bar.count;
            for (unsigned int k = 0; k < n_segments; ++k)
              {
                S.node0.push_back(first + k), S.node1.push_back(first + k + 1);
                S.length.push_back(h), S.area.push_back(bar.total_area());
                S.steel_law.push_back(bar.steel), S.bar.push_back(line);
                ++S.n;
              }
            for (unsigned int k = 1; k < n_segments; ++k)
              {
                K.node_before.push_back(first + k - 1), K.node.push_back(first + k);
                K.node_after.push_back(first + k + 1);
                K.segment_before.push_back(S.n - n_segments + k - 1);
                K.segment_after.push_back(S.n - n_segments + k);
                K.stiffness.push_back(steel.law.elastic_modulus * inertia / h);
                K.plastic_moment.push_back(steel.law.yield_stress * std::pow(bar.diameter, 3) / 6.0 * bar.count);
                ++K.n;
              }
          }
      }
    // A bar node in the box of a fixed constraint (a symmetry plane, a clamped face) is
    // held as the concrete there is: a half model cut through a bar keeps the bar whole.
    N.held_x.assign(N.n, 0), N.held_y.assign(N.n, 0);
    for (unsigned int c = 0; c < model.constraints.size(); ++c)
      {
        const auto &held = model.constraints[c];
        if (held.selector.kind != loading::NodeSelector::Kind::box)
          continue;
        for (unsigned int i = 0; i < N.n; ++i)
          {
            const double x = N.reference_x[i], y = N.reference_y[i];
            const bool   inside = x >= held.selector.lower[0] && x <= held.selector.upper[0] &&
                                y >= held.selector.lower[1] && y <= held.selector.upper[1] &&
                                (held.selector.body < 0 ||
                                 static_cast<int>(mesh.triangle_body[N.host_node[0][i] % mesh.n_triangles]) ==
                                   held.selector.body);
            if (!inside)
              continue;
            if (held.moves())
              throw InputError(scene.file, "Constraint " + held.name,
                               "its box holds a node of a bar with 'Bond model = bond-slip', and it "
                               "moves: a bar's own nodes can be held still (a symmetry plane), not driven");
            N.held_x[i] |= held.constrain_x, N.held_y[i] |= held.constrain_y;
          }
      }
    pass->initialise_state();
    return pass;
  }
} // namespace rc_fdem::app
