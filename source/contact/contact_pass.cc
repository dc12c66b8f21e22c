#include <rc_fdem/contact/contact_pass.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace rc_fdem::contact
{
  namespace
  {
    std::uint64_t
    key_of(const unsigned int a, const unsigned int b)
    {
      return (std::uint64_t(a) << 32) | b;
    }

    // A body name as a column name: no commas or spaces in a CSV header.
    std::string
    column_name(std::string name)
    {
      for (char &c : name)
        if (c == ' ' || c == ',' || c == '\t')
          c = '_';
      return name;
    }

    // Below this many pairs a second thread costs more than it saves. Most pairs are
    // rejected by the box and edge tests in a few ns, so the bar is high: measured on
    // SS2a with 2 threads (session 11), 1 031 pairs ran in 61 us per step on one thread
    // and 86 us on two, 3 400 pairs in 321 us on one and 287 us on two. (768, not the
    // break-even near 2 000 pairs: tests/scenes/contact_determinism, about 1 600 pairs,
    // must still run its pairs on 2 threads in app.determinism.contact.)
    constexpr unsigned int min_pairs_per_thread = 768;

    // Allowance [m] for rounding in a gap and a travel: coordinates of order 1 m carry
    // errors near 1e-16 m, so a pair is skipped only if its boxes are surely apart.
    constexpr double gap_rounding = 1e-9;
  } // namespace

  ContactPass::ContactPass(ContactSetup s)
    : setup(std::move(s))
    , n_triangles(setup.n_triangles)
    , n_bodies(setup.body_names.size())
  {
    if (!(setup.buffer > 0.0) || setup.normal_penalty.size() != n_bodies * n_bodies ||
        !(*std::min_element(setup.normal_penalty.begin(), setup.normal_penalty.end()) > 0.0))
      throw std::invalid_argument("contact needs a positive buffer and normal penalties");
    bonded_neighbour.assign(3 * n_triangles, none);
    for (const auto &j : setup.joints)
      {
        bonded_neighbour[3 * j.triangle_a + j.edge_a] = j.triangle_b;
        bonded_neighbour[3 * j.triangle_b + j.edge_b] = j.triangle_a;
      }
    longest_edge = std::move(setup.longest_edge);
    // the triangles around each mesh vertex (each triangle owns its corners' nodes)
    const unsigned int n_vertices =
      setup.node_vertex.empty() ? 0 : *std::max_element(setup.node_vertex.begin(), setup.node_vertex.end()) + 1;
    vertex_star_offset.assign(n_vertices + 1, 0);
    for (const unsigned int v : setup.node_vertex)
      ++vertex_star_offset[v + 1];
    for (unsigned int v = 0; v < n_vertices; ++v)
      vertex_star_offset[v + 1] += vertex_star_offset[v];
    vertex_star.resize(setup.node_vertex.size());
    {
      std::vector<unsigned int> fill(vertex_star_offset.begin(), vertex_star_offset.end() - 1);
      for (unsigned int e = 0; e < n_triangles; ++e) // increasing triangles in every star
        for (unsigned int k = 0; k < 3; ++k)
          vertex_star[fill[setup.node_vertex[k * n_triangles + e]]++] = e;
    }
    candidate_of_triangle.assign(n_triangles, none);
    std::vector<bool> is_candidate(n_triangles, false);
    for (const auto &f : setup.free_edges)
      is_candidate[f.triangle] = true;
    for (unsigned int e = 0; e < n_triangles; ++e)
      if (is_candidate[e])
        {
          candidate_of_triangle[e] = candidates.size();
          candidates.push_back(e);
        }

    body_pair_of.assign(n_bodies * n_bodies, none);
    for (unsigned int a = 0; a < n_bodies; ++a)
      for (unsigned int b = a + 1; b < n_bodies; ++b)
        if (!(setup.body_fixed[a] && setup.body_fixed[b]))
          {
            body_pair_of[a * n_bodies + b] = body_pairs.size();
            body_pairs.emplace_back(a, b);
          }
    for (auto *v : {&body_pair_force_x, &body_pair_force_y, &body_pair_impulse_x, &body_pair_impulse_y})
      v->assign(body_pairs.size(), 0.0);
  }

  bool
  ContactPass::joined(const unsigned int a, const unsigned int b) const
  {
    return bonded_neighbour[3 * a] == b || bonded_neighbour[3 * a + 1] == b ||
           bonded_neighbour[3 * a + 2] == b;
  }

  unsigned int
  ContactPass::shared_vertices(const unsigned int a, const unsigned int b) const
  {
    unsigned int shared = 0;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        shared += setup.node_vertex[i * n_triangles + a] == setup.node_vertex[j * n_triangles + b];
    return shared;
  }

  unsigned int
  ContactPass::body_pair_index(const unsigned int a, const unsigned int b) const
  {
    return body_pair_of[a * n_bodies + b];
  }

  void
  ContactPass::attach_fracture_groups(std::vector<joints::ConcreteJointGroup> &groups)
  {
    fracture_groups = &groups;
    broken_seen.resize(groups.size(), 0); // a second solver on the same model goes on from here
  }

  void
  ContactPass::open_broken_faces(const bool scan_damage)
  {
    bool opened = false;
    auto admit  = [&](const unsigned int e) {
      if (candidate_of_triangle[e] == none)
        {
          candidate_of_triangle[e] = 0; // renumbered below
          candidates.push_back(e);
          opened = true;
        }
    };
    // A crack along a joint ends in the joint's two vertices, and every triangle around
    // them touches it there: a fragment's corner can slip into such a triangle past that
    // vertex though none of the triangle's own joints has broken. So the stars of both
    // vertices join, not only the joint's two triangles; a pair first found deep in
    // overlap would get its penalty energy from nothing (session 13: 963 J at once in
    // SS2a's third impact, a corner 1.2 mm inside a triangle beside a crack's vertex).
    auto admit_joint = [&](const mesh::DiscreteMesh::JointTopology &topo) {
      for (const unsigned int k : {topo.edge_a, (topo.edge_a + 1) % 3})
        {
          const unsigned int v = setup.node_vertex[k * n_triangles + topo.triangle_a];
          for (unsigned int i = vertex_star_offset[v]; i < vertex_star_offset[v + 1]; ++i)
            admit(vertex_star[i]);
        }
    };
    if (!fracture_groups)
      return;
    for (unsigned int g = 0; g < fracture_groups->size(); ++g)
      {
        const auto &group  = (*fracture_groups)[g];
        const auto &broken = group.broken;
        for (; broken_seen[g] < broken.size(); ++broken_seen[g])
          {
            const auto &topo = setup.joints[broken[broken_seen[g]].mesh_joint];
            bonded_neighbour[3 * topo.triangle_a + topo.edge_a] = none;
            bonded_neighbour[3 * topo.triangle_b + topo.edge_b] = none;
            admit_joint(topo);
            need_detection = true; // the two faces are a new pair
          }
        // Triangles beside a softening joint join the search before they part: a crushed
        // zone distorts its triangles until non-neighbours overlap, and a pair found
        // already deep in overlap would get its penalty energy from nothing.
        if (scan_damage)
          for (unsigned int j = 0; j < group.joints.n_joints; ++j)
            if (group.points.damage[2 * j] > 0.0 || group.points.damage[2 * j + 1] > 0.0)
              {
                admit_joint(setup.joints[group.mesh_joint[j]]);
              }
      }
    if (!opened)
      return;
    // keep the list increasing: pair order, and so every sum, depends on the triangles only
    std::sort(candidates.begin(), candidates.end());
    for (unsigned int i = 0; i < candidates.size(); ++i)
      candidate_of_triangle[candidates[i]] = i;
    need_detection = true;
  }

  void
  ContactPass::detect(const NodalState &state)
  {
    const unsigned int n = candidates.size();
    boxes.resize(n);
    for (unsigned int i = 0; i < n; ++i)
      {
        const unsigned int e  = candidates[i];
        const double       x0 = state.x[e], x1 = state.x[n_triangles + e], x2 = state.x[2 * n_triangles + e];
        const double       y0 = state.y[e], y1 = state.y[n_triangles + e], y2 = state.y[2 * n_triangles + e];
        boxes.x_min[i] = std::min({x0, x1, x2}), boxes.x_max[i] = std::max({x0, x1, x2});
        boxes.y_min[i] = std::min({y0, y1, y2}), boxes.y_max[i] = std::max({y0, y1, y2});
      }
    nbs.detect(boxes, setup.buffer, candidate_pairs);

    // carry the friction springs of pairs that stay candidates
    std::unordered_map<std::uint64_t, double> springs;
    for (unsigned int p = 0; p < pair_key.size(); ++p)
      if (pair_friction[p].slip != 0.0)
        springs.emplace(pair_key[p], pair_friction[p].slip);
    pair_key.clear();
    pair_friction.clear();
    pair_gap.clear();
    const auto &body = setup.triangle_body;
    for (const auto &[i, j] : candidate_pairs)
      {
        const unsigned int a = candidates[i], b = candidates[j]; // a < b
        const unsigned int ba = body[a], bb = body[b];
        if (ba == bb ? (!setup.body_fractures[ba] || joined(a, b) || shared_vertices(a, b) == 1) :
                       (setup.body_fixed[ba] && setup.body_fixed[bb]))
          continue;
        pair_key.push_back(key_of(a, b));
        // the gap between the boxes; a pair apart loses its spring, as the box test would
        // clear it at its first evaluation
        pair_gap.push_back(std::max({boxes.x_min[j] - boxes.x_max[i], boxes.x_min[i] - boxes.x_max[j],
                                     boxes.y_min[j] - boxes.y_max[i], boxes.y_min[i] - boxes.y_max[j]}));
        const auto it = springs.find(pair_key.back());
        pair_friction.push_back({it == springs.end() || pair_gap.back() > gap_rounding ? 0.0 : it->second});
      }
    const unsigned int n_pairs = pair_key.size();
    pair_result.resize(n_pairs);
    pair_dissipation.resize(n_pairs);
    pair_spring_energy.resize(n_pairs);
    pair_touching.assign(n_pairs, 0); // a pair that is not evaluated is not touching
    need_detection = false;
    ++detections;
  }

  void
  ContactPass::follow_fracture(const NodalState & /*state*/)
  {
    open_broken_faces(steps % damage_scan_interval == 0);
  }

  void
  ContactPass::add_forces(const NodalState &state, NodalLoads &loads, const double /*time*/,
                          const double dt, const bool /*with_energy*/)
  {
    const unsigned int n_candidates = candidates.size();
    candidate_node_x.resize(3 * n_candidates);
    candidate_node_y.resize(3 * n_candidates);
    for (unsigned int a = 0; a < 3; ++a)
      for (unsigned int i = 0; i < n_candidates; ++i)
        {
          candidate_node_x[a * n_candidates + i] = state.x[a * n_triangles + candidates[i]];
          candidate_node_y[a * n_candidates + i] = state.y[a * n_triangles + candidates[i]];
        }
    const double travel       = RedetectionTrigger::allowed_travel(setup.buffer);
    const double moved_square = trigger.largest_travel_squared(candidate_node_x, candidate_node_y);
    const bool   detected     = need_detection || !(moved_square <= travel * travel);
    if (detected)
      {
        detect(state);
        trigger.record(candidate_node_x, candidate_node_y);
        reach = 0.0;
      }
    reach = std::max(reach, (detected ? 0.0 : 2.0 * std::sqrt(moved_square)) + gap_rounding);
    const unsigned int n_pairs = pair_key.size();
    unsigned int near_pairs = 0;
    for (unsigned int p = 0; p < n_pairs; ++p)
      near_pairs += pair_gap[p] <= reach;

    const unsigned int n       = n_triangles;
    const double       t_h = setup.thickness, mu = setup.friction_coefficient;
    const double       spring_per_penalty = setup.tangential_penalty_ratio * t_h;
    const auto        &body = setup.triangle_body;
    // inside the solver's parallel region the pass runs on the thread that took it
    const int threads =
      omp_in_parallel() ? 1 : std::max(1u, std::min(setup.n_threads, near_pairs / min_pairs_per_thread));
#pragma omp parallel for schedule(static) num_threads(threads)
    for (unsigned int p = 0; p < n_pairs; ++p)
      {
        if (pair_gap[p] > reach)
          continue;
        const unsigned int a = pair_key[p] >> 32, b = pair_key[p] & 0xffffffffu;
        TriangleCorners    c, t;
        for (unsigned int k = 0; k < 3; ++k)
          {
            c.x[k] = state.x[k * n + a], c.y[k] = state.y[k * n + a];
            t.x[k] = state.x[k * n + b], t.y[k] = state.y[k * n + b];
          }
        pair_dissipation[p] = pair_spring_energy[p] = 0.0;
        // most candidates of a detection are not touching
        ContactResult &r = pair_result[p];
        if (clearly_separated(c, t))
          {
            pair_touching[p]       = 0;
            pair_friction[p].slip  = 0.0;
            continue;
          }
        const double p_n = setup.normal_penalty[body[a] * n_bodies + body[b]];
        r                = potential_contact(c, t, p_n, t_h);
        pair_touching[p] = r.normal_force > 0.0;
        if (mu > 0.0)
          {
            double vx[6], vy[6];
            for (unsigned int k = 0; k < 3; ++k)
              {
                vx[k] = state.vx[k * n + a], vy[k] = state.vy[k * n + a];
                vx[3 + k] = state.vx[k * n + b], vy[3 + k] = state.vy[k * n + b];
              }
            const double ds = r.normal_force > 0.0 ? tangential_slip_increment(r, vx, vy, dt) : 0.0;
            const auto   f  = coulomb_friction(pair_friction[p], ds, r.normal_force,
                                               spring_per_penalty * p_n, mu);
            if (f.tangential_force != 0.0)
              add_tangential_force(r, f.tangential_force);
            pair_dissipation[p]   = f.dissipation;
            pair_spring_energy[p] = f.elastic_energy;
          }
      }

    // in pair order: the same sums on any number of threads
    penalty_energy = friction_spring_energy = 0.0;
    active_pairs        = 0;
    largest_penetration = 0.0;
    std::fill(body_pair_force_x.begin(), body_pair_force_x.end(), 0.0);
    std::fill(body_pair_force_y.begin(), body_pair_force_y.end(), 0.0);
    for (unsigned int p = 0; p < n_pairs; ++p)
      {
        if (!pair_touching[p])
          continue;
        const ContactResult &r = pair_result[p];
        const unsigned int   a = pair_key[p] >> 32, b = pair_key[p] & 0xffffffffu;
        double               fa_x = 0.0, fa_y = 0.0, fb_x = 0.0, fb_y = 0.0;
        for (unsigned int k = 0; k < 3; ++k)
          {
            loads.fx[k * n + a] += r.fx[k], loads.fy[k * n + a] += r.fy[k];
            loads.fx[k * n + b] += r.fx[3 + k], loads.fy[k * n + b] += r.fy[3 + k];
            fa_x += r.fx[k], fa_y += r.fy[k], fb_x += r.fx[3 + k], fb_y += r.fy[3 + k];
          }
        penalty_energy += r.energy;
        friction_spring_energy += pair_spring_energy[p];
        friction_dissipation += pair_dissipation[p];
        ++active_pairs;
        largest_penetration =
          std::max(largest_penetration, r.overlap_area / std::min(longest_edge[a], longest_edge[b]));
        if (body[a] != body[b])
          {
            const bool         a_first = body[a] < body[b];
            const unsigned int q = a_first ? body_pair_index(body[a], body[b]) : body_pair_index(body[b], body[a]);
            if (q != none)
              {
                // on the second body of the pair, by the first
                body_pair_force_x[q] += a_first ? fb_x : fa_x;
                body_pair_force_y[q] += a_first ? fb_y : fa_y;
              }
          }
      }
    pair_evaluations += n_pairs;
    near_evaluations += near_pairs;
    touching_evaluations += active_pairs;
    ++steps;
    for (unsigned int q = 0; q < body_pairs.size(); ++q)
      {
        body_pair_impulse_x[q] += dt * body_pair_force_x[q];
        body_pair_impulse_y[q] += dt * body_pair_force_y[q];
      }
  }

  void
  ContactPass::value_between(const unsigned int from, const unsigned int on,
                             const std::vector<double> &on_second_x,
                             const std::vector<double> &on_second_y, double &x, double &y) const
  {
    const unsigned int q = from < on ? body_pair_index(from, on) : body_pair_index(on, from);
    x = y = 0.0;
    if (q == none)
      return;
    const double sign = from < on ? 1.0 : -1.0; // a pair records what acts on its second body
    x = sign * on_second_x[q], y = sign * on_second_y[q];
  }

  void
  ContactPass::force_between(const unsigned int from, const unsigned int on, double &fx, double &fy) const
  {
    value_between(from, on, body_pair_force_x, body_pair_force_y, fx, fy);
  }

  void
  ContactPass::impulse_between(const unsigned int from, const unsigned int on, double &ix, double &iy) const
  {
    value_between(from, on, body_pair_impulse_x, body_pair_impulse_y, ix, iy);
  }

  std::string
  ContactPass::report() const
  {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer,
                  "contact: %u candidate triangles, %lu detections, %.1f candidate pairs per step, "
                  "%.1f near enough to be evaluated, %.1f touching",
                  n_candidates(), detections, double(pair_evaluations) / std::max(1UL, steps),
                  double(near_evaluations) / std::max(1UL, steps),
                  double(touching_evaluations) / std::max(1UL, steps));
    return buffer;
  }

  void
  ContactPass::history_names(std::vector<std::string> &names) const
  {
    names.push_back("contact_energy_J");
    names.push_back("friction_dissipation_J");
    names.push_back("contact_pairs");
    for (const auto &[a, b] : body_pairs)
      {
        const std::string pair = column_name(setup.body_names[a]) + "_on_" + column_name(setup.body_names[b]);
        names.push_back("contact_force_x_" + pair + "_N");
        names.push_back("contact_force_y_" + pair + "_N");
        names.push_back("contact_impulse_x_" + pair + "_Ns");
        names.push_back("contact_impulse_y_" + pair + "_Ns");
      }
  }

  void
  ContactPass::history_values(std::vector<double> &values) const
  {
    values.push_back(penalty_energy + friction_spring_energy);
    values.push_back(friction_dissipation);
    values.push_back(active_pairs);
    for (unsigned int q = 0; q < body_pairs.size(); ++q)
      {
        values.push_back(body_pair_force_x[q]);
        values.push_back(body_pair_force_y[q]);
        values.push_back(body_pair_impulse_x[q]);
        values.push_back(body_pair_impulse_y[q]);
      }
  }

  void
  ContactPass::cell_fields(std::vector<std::pair<std::string, std::vector<double>>> &fields) const
  {
    std::vector<double> pairs(n_triangles, 0.0), force(n_triangles, 0.0), penetration(n_triangles, 0.0);
    for (unsigned int p = 0; p < pair_key.size(); ++p)
      if (pair_touching[p])
        {
          const ContactResult &r = pair_result[p];
          const unsigned int   a = pair_key[p] >> 32, b = pair_key[p] & 0xffffffffu;
          const double         depth = r.overlap_area / std::min(longest_edge[a], longest_edge[b]);
          for (const unsigned int e : {a, b})
            {
              pairs[e] += 1.0;
              force[e] += r.normal_force;
              penetration[e] = std::max(penetration[e], depth);
            }
        }
    fields.emplace_back("contact_pairs", std::move(pairs));
    fields.emplace_back("contact_normal_force", std::move(force));
    fields.emplace_back("contact_penetration", std::move(penetration));
  }
  void
  ContactPass::save(checkpoint::CheckpointWriter &file, const std::string &prefix) const
  {
    checkpoint::Scope out(file, prefix);
    out.write("candidates", candidates);
    out.write("candidate_of_triangle", candidate_of_triangle);
    out.write("bonded_neighbour", bonded_neighbour);
    out.write("broken_seen", broken_seen);
    out.write("trigger_x", trigger.recorded_x());
    out.write("trigger_y", trigger.recorded_y());
    out.write("trigger_has_record", static_cast<unsigned char>(trigger.has_record()));
    out.write("need_detection", static_cast<unsigned char>(need_detection));
    out.write("counters",
              std::vector<unsigned long>{detections, pair_evaluations, touching_evaluations, steps, near_evaluations});
    out.write("pair_key", pair_key);
    out.write("pair_friction", pair_friction);
    out.write("pair_dissipation", pair_dissipation);
    out.write("pair_spring_energy", pair_spring_energy);
    out.write("pair_touching", pair_touching);
    out.write("body_pair_force_x", body_pair_force_x);
    out.write("body_pair_force_y", body_pair_force_y);
    out.write("body_pair_impulse_x", body_pair_impulse_x);
    out.write("body_pair_impulse_y", body_pair_impulse_y);
    out.write("energies", std::vector<double>{penalty_energy, friction_spring_energy, friction_dissipation,
                                              largest_penetration});
    out.write("active_pairs", active_pairs);
  }

  void
  ContactPass::load(const checkpoint::CheckpointReader &file, const std::string &prefix)
  {
    const checkpoint::Scope in(file, prefix);
    in.read("candidates", candidates);
    in.read_sized("candidate_of_triangle", candidate_of_triangle, n_triangles);
    in.read_sized("bonded_neighbour", bonded_neighbour, 3 * n_triangles);
    in.read_sized("broken_seen", broken_seen, fracture_groups ? fracture_groups->size() : broken_seen.size());
    std::vector<double> x, y;
    in.read("trigger_x", x);
    in.read_sized("trigger_y", y, x.size());
    trigger.restore(std::move(x), std::move(y), in.read_value<unsigned char>("trigger_has_record"));
    need_detection = in.read_value<unsigned char>("need_detection");
    std::vector<unsigned long> counters;
    in.read("counters", counters);
    if (counters.size() != 4 && counters.size() != 5)
      in.read_sized("counters", counters, 5); // names the size it expected
    detections = counters[0], pair_evaluations = counters[1], touching_evaluations = counters[2],
    steps = counters[3];
    // written before the skin: every candidate pair was evaluated
    near_evaluations = counters.size() == 5 ? counters[4] : pair_evaluations;
    in.read("pair_key", pair_key);
    const std::size_t n_pairs = pair_key.size();
    in.read_sized("pair_friction", pair_friction, n_pairs);
    in.read_sized("pair_dissipation", pair_dissipation, n_pairs);
    in.read_sized("pair_spring_energy", pair_spring_energy, n_pairs);
    in.read_sized("pair_touching", pair_touching, n_pairs);
    pair_result.resize(n_pairs); // written before it is read, every step
    // every pair evaluated until the next detection, as before the skin existed: the
    // results do not depend on it, so the checkpoint need not carry it
    pair_gap.assign(n_pairs, -std::numeric_limits<double>::infinity());
    reach = 0.0;
    in.read_sized("body_pair_force_x", body_pair_force_x, body_pairs.size());
    in.read_sized("body_pair_force_y", body_pair_force_y, body_pairs.size());
    in.read_sized("body_pair_impulse_x", body_pair_impulse_x, body_pairs.size());
    in.read_sized("body_pair_impulse_y", body_pair_impulse_y, body_pairs.size());
    std::vector<double> energies;
    in.read_sized("energies", energies, 4);
    penalty_energy = energies[0], friction_spring_energy = energies[1], friction_dissipation = energies[2],
    largest_penetration = energies[3];
    active_pairs = in.read_value<unsigned int>("active_pairs");
  }
} // namespace rc_fdem::contact
