#pragma once

#include <rc_fdem/contact/nbs_detector.h>
#include <rc_fdem/contact/potential_contact.h>
#include <rc_fdem/joints/concrete_joint_group.h>
#include <rc_fdem/mesh/discrete_mesh.h>
#include <rc_fdem/time/force_pass.h>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace rc_fdem::contact
{
  /** What the contact pass needs to know of the scene, fixed at set-up. */
  struct ContactSetup
  {
    // copies of the mesh's topology: the pass must not point into a Model that moves
    unsigned int                                 n_triangles = 0;
    std::vector<unsigned int>                    triangle_body;
    std::vector<unsigned int>                    node_vertex;  // per node: its mesh vertex
    std::vector<double>                          longest_edge; // per triangle, m
    std::vector<mesh::DiscreteMesh::JointTopology> joints;
    std::vector<mesh::DiscreteMesh::FreeEdge>      free_edges;
    std::vector<std::string> body_names;
    std::vector<bool>        body_fixed;        // supports: never move, never tested against each other
    std::vector<bool>        body_fractures;    // its fragments may touch each other
    // per pair of bodies (a * n_bodies + b, symmetric): p_n [Pa]; the sticking friction
    // spring is p_t = tangential_penalty_ratio p_n t [N/m]
    std::vector<double> normal_penalty;
    double tangential_penalty_ratio = 1.0;
    double friction_coefficient = 0.0; // mu
    double thickness            = 1.0; // m
    double buffer               = 0.0; // m, > 0
    unsigned int n_threads      = 1;
  };

  /**
   * Contact between triangles (paper 2.2): NBS search over the triangles that can
   * touch, the potential contact force of each pair with a Coulomb friction spring,
   * the forces added to the nodal loads before the triangle pass.
   *
   * Which triangles: those with a free edge, and every triangle around the two vertices
   * of every joint that softens or has broken (taken from the fracture groups the solver attaches: broken joints every step,
   * softening ones every damage_scan_interval steps). Which pairs: triangles
   * of different bodies, unless both are fixed supports; triangles of the same body
   * only if it fractures, and they are not joined by an intact joint and do not
   * share a single vertex (such neighbours overlap by the joints' deformation only,
   * and the faces of a crack through that vertex meet in the edge pairs beside it).
   * An intact interior is never searched.
   *
   * The search is redone only when a candidate node has moved half the buffer since
   * the last one, or a joint broke (doc/theory/contact_detection.md). Pair forces are
   * computed in parallel into per-pair results and added to the nodes in pair order:
   * the same sums on any number of threads.
   */
  class ContactPass final : public ForcePass
  {
  public:
    explicit ContactPass(ContactSetup setup);

    void
    add_forces(const NodalState &state, NodalLoads &loads, double time, double dt,
               bool with_energy) override;
    double
    stored_energy() const override
    {
      return penalty_energy + friction_spring_energy;
    }
    double
    dissipated_energy() const override
    {
      return friction_dissipation;
    }

    /** New broken joints (and, every few steps, damaged ones) join the pass. */
    void
    follow_fracture(const NodalState &state) override;

    bool
    follows_fracture() const override
    {
      return true;
    }

    std::string
    effect_name() const override
    {
      return "contact (NBS search, penalty, friction)";
    }

    void
    history_names(std::vector<std::string> &names) const override;
    void
    history_values(std::vector<double> &values) const override;
    void
    save(checkpoint::CheckpointWriter &file, const std::string &prefix) const override;
    void
    load(const checkpoint::CheckpointReader &file, const std::string &prefix) override;
    void
    cell_fields(std::vector<std::pair<std::string, std::vector<double>>> &fields) const override;
    std::string
    report() const override;
    void
    attach_fracture_groups(std::vector<joints::ConcreteJointGroup> &groups) override;

    /** Total contact force of the last step by body `from` on body `on` [N]. */
    void
    force_between(unsigned int from, unsigned int on, double &fx, double &fy) const;
    /** Its time integral since the start [N s]. */
    void
    impulse_between(unsigned int from, unsigned int on, double &ix, double &iy) const;

    unsigned int
    n_candidates() const
    {
      return candidates.size();
    }
    unsigned long
    n_detections() const
    {
      return detections;
    }
    unsigned int
    n_active_pairs() const
    {
      return active_pairs;
    }
    /**
     * Largest penetration of the last step, estimated per pair as the overlap area
     * over the shorter of the two longest edges [m]: exact for two edges lying flat
     * on each other along an element edge, low for a corner poking in.
     */
    double
    max_penetration() const
    {
      return largest_penetration;
    }

  private:
    static constexpr unsigned int none = ~0u;
    // steps between scans of the fracture groups for softening joints: a joint's damage
    // grows over many steps, so a triangle joins the search long before it parts
    static constexpr unsigned int damage_scan_interval = 16;

    // damage_scan: also admit the triangles of softening joints (every few steps)
    void
    open_broken_faces(bool scan_damage);
    void
    detect(const NodalState &state);
    bool
    joined(unsigned int a, unsigned int b) const;
    unsigned int
    shared_vertices(unsigned int a, unsigned int b) const;
    unsigned int
    body_pair_index(unsigned int a, unsigned int b) const; // a < b, none if not recorded
    void
    value_between(unsigned int from, unsigned int on, const std::vector<double> &on_second_x,
                  const std::vector<double> &on_second_y, double &x, double &y) const;

    ContactSetup setup;
    unsigned int n_triangles;
    unsigned int n_bodies;

    // candidate triangles in increasing order, and where each triangle is in that list
    std::vector<unsigned int> candidates;
    std::vector<unsigned int> candidate_of_triangle;
    // per triangle edge (3 e + k): the triangle it is joined to by an intact joint
    std::vector<unsigned int> bonded_neighbour;
    std::vector<joints::ConcreteJointGroup> *fracture_groups = nullptr; // attached by the solver
    std::vector<unsigned int> broken_seen; // per fracture group: broken joints opened so far
    std::vector<double>       longest_edge; // per triangle, reference, m
    // per mesh vertex v: the triangles around it, vertex_star[vertex_star_offset[v] ...]
    std::vector<unsigned int> vertex_star_offset, vertex_star;

    NbsDetector                nbs;
    RedetectionTrigger         trigger;
    BoundingBoxes              boxes;
    std::vector<CandidatePair> candidate_pairs;
    std::vector<double>        candidate_node_x, candidate_node_y;
    bool                       need_detection = true;
    unsigned long              detections     = 0;
    unsigned long              pair_evaluations = 0, touching_evaluations = 0, steps = 0;

    // pairs of triangles to evaluate (triangle ids, first < second) with their friction spring
    std::vector<std::uint64_t>  pair_key;
    std::vector<FrictionState>  pair_friction;
    std::vector<ContactResult>  pair_result;
    std::vector<double>         pair_dissipation, pair_spring_energy;
    std::vector<unsigned char>  pair_touching;
    // Pairs whose boxes were apart at the detection cannot touch before their nodes have
    // moved half that gap (a Verlet skin per pair): a step evaluates only the pairs whose
    // gap [m] at the detection (<= 0 where the boxes overlapped) is within `reach`, twice
    // the largest travel of a node since then. A skipped pair is one the box test would
    // reject: the same results as evaluating every pair.
    std::vector<double> pair_gap;
    double              reach = 0.0; // m; grows, never shrinks, between detections
    unsigned long       near_evaluations = 0;

    // body pairs (a < b) whose forces are recorded
    std::vector<unsigned int> body_pair_of; // n_bodies^2, none if not recorded
    std::vector<std::pair<unsigned int, unsigned int>> body_pairs;
    std::vector<double> body_pair_force_x, body_pair_force_y;     // on the second by the first
    std::vector<double> body_pair_impulse_x, body_pair_impulse_y;

    double       penalty_energy = 0.0, friction_spring_energy = 0.0, friction_dissipation = 0.0;
    unsigned int active_pairs = 0;
    double       largest_penetration = 0.0;
  };
} // namespace rc_fdem::contact
