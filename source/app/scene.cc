#include <rc_fdem/app/effects.h>
#include <rc_fdem/app/gmsh_check.h>
#include <rc_fdem/app/name_lists.h>
#include <rc_fdem/app/plausibility.h>
#include <rc_fdem/app/scene.h>
#include <rc_fdem/app/scene_file_scan.h>
#include <rc_fdem/base/input_error.h>
#include <rc_fdem/base/parameter_binding.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/base/utilities.h>

// boost's property tree includes boost/bind.hpp, which asks for this (or prints a note)
#define BOOST_BIND_GLOBAL_PLACEHOLDERS
#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <ostream>
#include <sstream>

namespace rc_fdem::app
{
  namespace
  {
    using dealii::ParameterHandler;
    namespace Patterns = dealii::Patterns;

    const Patterns::List name_list(Patterns::Anything(), 0, Patterns::List::max_int_value, ",");

    // the names a scene writes for a body's role and bearing (also in messages)
    const std::vector<std::pair<std::string, BodyRole>> role_names = {
      {"deformable", BodyRole::deformable},
      {"drop-weight", BodyRole::drop_weight},
      {"impact plate", BodyRole::impact_plate},
      {"support", BodyRole::support},
      {"hold-down", BodyRole::hold_down}};
    const std::vector<std::pair<std::string, Bearing>> bearing_names = {
      {"fixed", Bearing::fixed}, {"pin", Bearing::pin}, {"roller", Bearing::roller}};

    template <typename Enum>
    const std::string &
    name_of(const std::vector<std::pair<std::string, Enum>> &names, const Enum value)
    {
      return std::find_if(names.begin(), names.end(), [&](const auto &n) { return n.second == value; })
        ->first;
    }

    /** The top-level entries of a scene as written: its name and the name lists. */
    struct NameLists
    {
      std::string        name = "scene";
      std::string        materials, bodies, constraints, probes;
      ReinforcementLists reinforcement;
    };

    void
    declare_lists(ParameterHandler &prm, NameLists &lists)
    {
      add_parameter(prm, "Name", lists.name,
                    "Name of the scene; the default output folder is output/<Name>.",
                    Patterns::Anything());
      add_parameter(prm, "Materials", lists.materials,
                    "Names of the materials; each has a subsection 'Material <name>'.", name_list);
      add_parameter(prm, "Bodies", lists.bodies,
                    "Names of the bodies; each has a subsection 'Body <name>'.", name_list);
      add_parameter(prm, "Constraints", lists.constraints,
                    "Names of the constraints (supports, prescribed velocities); each "
                    "has a subsection 'Constraint <name>'.",
                    name_list);
      add_parameter(prm, "Probes", lists.probes,
                    "Names of the history probes; each has a subsection 'Probe <name>'.", name_list);
      declare_reinforcement_lists(prm, lists.reinforcement);
    }

    void
    declare_global_sections(ParameterHandler &prm, Scene &scene)
    {
      prm.enter_subsection("Model");
      add_selection(prm, "Plane model", scene.plane,
                    {{"plane stress", material::PlaneModel::plane_stress},
                     {"plane strain", material::PlaneModel::plane_strain}},
                    "2D idealisation of the triangles.");
      add_parameter(prm, "Thickness", scene.thickness,
                    "Out-of-plane thickness (the beam width) [m].", Patterns::Double(0.0));
      add_parameter(prm, "Gravity", scene.gravity,
                    "Switch gravity on. Off, the time step runs no gravity instructions.",
                    Patterns::Bool());
      add_parameter(prm, "Maximum triangles", scene.max_triangles,
                    "Largest number of triangles the scene may make, checked before "
                    "meshing (an element size given in mm instead of m would otherwise "
                    "fill the memory) [-].",
                    Patterns::Double(1.0), "2e6");
      add_parameter(prm, "Allow implausible values", scene.allow_implausible_values,
                    "For experts: run although entries lie outside their plausible "
                    "ranges (each range is given with its entry); the run then lists the "
                    "values it allowed.",
                    Patterns::Bool());
      add_pair(prm, "Gravitational acceleration", scene.gravity_x, scene.gravity_y,
               "Acceleration of gravity x, y [m/s^2].");
      prm.leave_subsection();

      // the effects' own sections (contact's), in the table's order
      for (const auto &effect : effects())
        if (effect.declare_entries)
          effect.declare_entries(prm, scene);

      prm.enter_subsection("Time");
      add_parameter(prm, "End time", scene.time.end_time, "Simulated time [s].",
                    Patterns::Double(0.0), "1e-3");
      add_parameter(prm, "Time step", scene.time.time_step,
                    "Time step [s]. 0: 'Safety factor' x dt_critical. A value above "
                    "dt_critical is refused.",
                    Patterns::Double(0.0));
      add_parameter(prm, "Safety factor", scene.time.safety_factor,
                    "Automatic time step as a fraction of dt_critical [-]. Above 1 the "
                    "step is past the proven stability bound (the run warns): for "
                    "finding where a scene really goes unstable (doc/performance.md).",
                    Patterns::Double(0.0, 4.0));
      add_parameter(prm, "Energy residual bound", scene.time.energy_residual_bound,
                    "The run stops with an error when |energy residual| exceeds this "
                    "fraction of the largest energy seen in the run [-].",
                    Patterns::Double(0.0));
      prm.leave_subsection();

      prm.enter_subsection("Output");
      add_parameter(prm, "Directory", scene.output.directory,
                    "Output folder; empty: output/<Name>. Relative to the working directory.",
                    Patterns::Anything());
      add_parameter(prm, "VTU interval", scene.output.vtu_interval,
                    "Time between VTU snapshots [s]; 0: first and last state only.",
                    Patterns::Double(0.0));
      add_parameter(prm, "History interval", scene.output.history_interval,
                    "Time between history rows and energy checks [s]; 0: every 100 steps.",
                    Patterns::Double(0.0));
      add_parameter(prm, "Checkpoint interval", scene.output.checkpoint_interval,
                    "Time between checkpoints (checkpoint.h5 in the output folder) [s]; 0: "
                    "only at the end of the run and on SIGINT/SIGTERM.",
                    Patterns::Double(0.0));
      add_parameter(prm, "Crack pictures", scene.output.crack_pictures,
                    "At the end of a finished run, draw the crack pattern after each impact "
                    "and the midspan deflection and impact force against time into "
                    "<Directory>/pictures/ (scripts/crack_pictures.py; needs /usr/bin/python3 "
                    "with python3-matplotlib, else the command is printed; its failure never "
                    "fails the run).",
                    Patterns::Bool());
      prm.leave_subsection();
    }

    // `material`: the 'Material' entry as written, resolved by read_scene
    void
    declare_body(ParameterHandler &prm, Body &body, std::string &material)
    {
      add_parameter(prm, "Material", material, "Material of the body (a name from 'Materials').",
                    Patterns::Anything());
      add_parameter(prm, "Initial velocity", body.initial_velocity,
                    "Initial velocity x; y as functions of the reference position x, y "
                    "(muparser syntax, constant pi) [m/s], e.g. '0; -8' or '-w*y; w*x'.",
                    Patterns::Anything());
      add_selection(prm, "Role", body.role, role_names,
                    "What the body is for. support, hold-down: fixed in space (rigid and "
                    "immobile), carrying loads only through contact. drop-weight: a "
                    "deformable body whose density follows from 'Mass'. deformable, impact "
                    "plate: ordinary bodies.");
      add_selection(prm, "Bearing", body.bearing, bearing_names,
                    "Supports and hold-downs: how the body is held. fixed: a rigid block "
                    "fixed in space (it clamps what it bears where it touches over a "
                    "width). pin: an elastic body held in x and y at the vertex nearest "
                    "to 'Bearing point', free to turn about it; roller: held there in y "
                    "only, free to turn and to slide in x.");
      add_parameter(prm, "Bearing point", body.bearing_point,
                    "Pin or roller bearing: the point x, y [m] (in the scene, after "
                    "'Offset') whose nearest vertex of the body is held, e.g. the bottom "
                    "centre of a support block or the top centre of a hold-down.",
                    Patterns::List(Patterns::Double(), 2, 2, ","));
      add_parameter(prm, "Mass", body.mass,
                    "Mass of the body [kg]; its material's density is replaced by mass / "
                    "(area x thickness). 0: from the density. Required for a drop-weight.",
                    Patterns::Double(0.0));
      body.mesh.declare_parameters(prm);
    }

    /** The names of a scene's repeated subsections, from pass 1. */
    struct SectionNames
    {
      std::vector<std::string> materials, bodies, constraints, probes;
      ReinforcementNames       reinforcement;
      unsigned int             n_impacts = 0;
    };

    /** One object per name in `items`, each declaring its subsection '<prefix><name>'. */
    template <typename Item>
    void
    declare_named_sections(ParameterHandler &prm, const std::string &prefix,
                           const std::vector<std::string> &names, std::vector<Item> &items)
    {
      items.resize(names.size());
      for (unsigned int i = 0; i < names.size(); ++i)
        {
          items[i].name = names[i];
          prm.enter_subsection(prefix + names[i]);
          items[i].declare_parameters(prm);
          prm.leave_subsection();
        }
    }

    /**
     * Declares every entry of a scene, bound to `scene`: one material, body, constraint,
     * probe, steel, bar line and impact per name (the vectors are sized here and must
     * not change size until the file is parsed). `lists` and `body_materials` take the
     * entries that are read as text first.
     */
    void
    declare_scene(ParameterHandler &prm, const SectionNames &names, Scene &scene, NameLists &lists,
                  std::vector<std::string> &body_materials)
    {
      declare_lists(prm, lists);
      declare_global_sections(prm, scene);
      scene.materials.resize(names.materials.size());
      scene.fracture.resize(names.materials.size());
      for (unsigned int i = 0; i < names.materials.size(); ++i)
        {
          scene.materials[i].name = names.materials[i];
          prm.enter_subsection("Material " + names.materials[i]);
          scene.materials[i].declare_parameters(prm);
          scene.fracture[i].declare_parameters(prm);
          prm.leave_subsection();
        }
      scene.bodies.resize(names.bodies.size());
      body_materials.resize(names.bodies.size());
      for (unsigned int i = 0; i < names.bodies.size(); ++i)
        {
          scene.bodies[i].name = names.bodies[i];
          prm.enter_subsection("Body " + names.bodies[i]);
          declare_body(prm, scene.bodies[i], body_materials[i]);
          prm.leave_subsection();
        }
      declare_named_sections(prm, "Constraint ", names.constraints, scene.constraints);
      declare_named_sections(prm, "Probe ", names.probes, scene.probes);
      declare_reinforcement_sections(prm, names.reinforcement, scene.reinforcement);
      declare_impact_sections(prm, names.n_impacts, scene.impacts);
    }



    // Entries that were renamed or replaced: a scene written for an earlier version
    // gets the new name and how to convert, not just "no entry with name <...>".
    struct RenamedEntry
    {
      const char *old_name, *new_name, *how;
    };
    const RenamedEntry renamed_entries[] = {
      {"Maximum strength factor change per step", "Maximum strength factor rate",
       "a rate per unit time [1/s] instead of a change per step, so that the limit does not depend on dt: "
       "the old value divided by the run's dt (the old default 1e-3 at dt = 8e-8 s is the new default 1.25e4 1/s)"},
    };

    // deal.II's "No entry with name <X> was declared ...", with the replacement of X
    // when X was renamed.
    std::string
    with_renamed_hint(const std::string &message)
    {
      const std::string key = "No entry with name <";
      const auto        at  = message.find(key);
      if (at == std::string::npos)
        return message;
      const auto        close = message.find('>', at + key.size());
      const std::string name  = message.substr(at + key.size(), close == std::string::npos ? 0 : close - at - key.size());
      for (const auto &r : renamed_entries)
        if (name == r.old_name)
          return message + " '" + r.old_name + "' was replaced by '" + r.new_name + "': " + r.how + ".";
      return message;
    }

    void
    parse_file(ParameterHandler &prm, const std::string &file, const bool skip_undefined)
    {
      try
        {
          // fragments named relative to the scene's folder (deal.II would open them
          // relative to the working directory); a file without include lines is read as is
          if (const std::string text = text_with_resolved_includes(file); text.empty())
            prm.parse_input(file, "", skip_undefined);
          else
            {
              std::istringstream in(text);
              prm.parse_input(in, file, "", skip_undefined);
            }
        }
      catch (const dealii::ExceptionBase &e)
        {
          throw InputError(file, "", with_renamed_hint(deal_ii_message(e)));
        }
    }

    // Keeps std::cerr quiet while alive: deal.II's FunctionParser prints muparser's
    // report there before it throws; the InputError says it in one line instead.
    class SilencedCerr
    {
    public:
      SilencedCerr()
        : old(std::cerr.rdbuf(swallowed.rdbuf()))
      {}
      ~SilencedCerr()
      {
        std::cerr.rdbuf(old);
      }

    private:
      std::ostringstream swallowed;
      std::streambuf    *old;
    };

    // Parses and evaluates the initial velocity once: deal.II compiles the expressions
    // only at the first evaluation, so a syntax error would otherwise surface in the
    // middle of building the model.
    void
    check_velocity_expression(const std::string &expression, const std::string &file,
                              const std::string &entry)
    {
      const std::string what =
        "'" + expression + "' is not two expressions of x, y separated by ';': ";
      try
        {
          SilencedCerr              quiet;
          dealii::FunctionParser<2> velocity(2);
          velocity.initialize("x,y", expression, {{"pi", M_PI}});
          velocity.value(dealii::Point<2>(0.0, 0.0), 0);
          velocity.value(dealii::Point<2>(0.0, 0.0), 1);
        }
      catch (const dealii::ExceptionBase &e)
        {
          throw InputError(file, entry, what + deal_ii_message(e));
        }
      catch (const std::exception &e)
        {
          throw InputError(file, entry, what + e.what());
        }
    }

    // ParameterHandler's tree names: every character but [a-zA-Z0-9] is '_' + 2 hex digits.
    std::string
    demangled(const std::string &name)
    {
      std::string out;
      for (std::size_t i = 0; i < name.size(); ++i)
        if (name[i] == '_' && i + 2 < name.size() && std::isxdigit(name[i + 1]) &&
            std::isxdigit(name[i + 2]))
          {
            out += static_cast<char>(std::strtol(name.substr(i + 1, 2).c_str(), nullptr, 16));
            i += 2;
          }
        else
          out += name[i];
      return out;
    }

    // The largest magnitude a number in a scene may have: far above every physical value
    // in SI units (penalties ~1e12 Pa), far below where products overflow.
    constexpr double largest_plausible = 1e16;

    // Every entry of the tree with its value; `path` is the section path so far.
    void
    collect_entries(const boost::property_tree::ptree &node, const std::string &path,
                    std::vector<EntryValue> &entries, std::vector<bool> &numeric)
    {
      for (const auto &[key, child] : node)
        {
          const std::string name = path + demangled(key);
          if (child.count("value") == 0 || child.count("pattern_description") == 0)
            {
              collect_entries(child, name + "/", entries, numeric);
              continue;
            }
          entries.push_back({name, child.get<std::string>("value")});
          numeric.push_back(child.get<std::string>("pattern_description").find("[Double") !=
                            std::string::npos);
        }
    }

    /**
     * Every number of every entry must be finite and of a size that can mean
     * something; returns every entry with its value (for the plausibility checks).
     */
    std::vector<EntryValue>
    checked_entries(const ParameterHandler &prm, const std::string &file)
    {
      std::stringstream json;
      prm.print_parameters(json, ParameterHandler::JSON);
      boost::property_tree::ptree tree;
      boost::property_tree::read_json(json, tree);
      std::vector<EntryValue> entries;
      std::vector<bool>       numeric;
      collect_entries(tree, "", entries, numeric);
      for (unsigned int i = 0; i < entries.size(); ++i)
        {
          if (!numeric[i])
            continue;
          std::stringstream items(entries[i].value);
          for (std::string item; std::getline(items, item, ',');)
            {
              const double x = std::strtod(item.c_str(), nullptr);
              if (!std::isfinite(x) || std::abs(x) > largest_plausible)
                {
                  std::ostringstream problem;
                  problem << "'" << entries[i].value << "' is no plausible value: " << x
                          << " is beyond any physical quantity of a scene (the largest "
                             "magnitude accepted is "
                          << largest_plausible << ")";
                  throw InputError(file, entries[i].name, problem.str());
                }
            }
        }
      return entries;
    }

    /**
     * ParameterHandler's listing with one more comment line before each entry that
     * has a plausible range.
     */
    std::string
    with_ranges(const std::string &listing)
    {
      std::istringstream in(listing);
      std::string        out, line, section;
      while (std::getline(in, line))
        {
          const auto first = line.find_first_not_of(' ');
          if (first != std::string::npos && line.compare(first, 11, "subsection ") == 0)
            section = line.substr(first + 11);
          else if (first != std::string::npos && line.substr(first) == "end")
            section.clear();
          else if (first != std::string::npos && line.compare(first, 4, "set ") == 0)
            {
              const auto        eq    = line.find('=');
              std::string       entry = line.substr(first + 4, eq - first - 4);
              while (!entry.empty() && entry.back() == ' ')
                entry.pop_back();
              if (const std::string range = plausible_range_text(section, entry); !range.empty())
                out += line.substr(0, first) + "# " + range + "\n";
            }
          out += line + "\n";
        }
      return out;
    }

    std::string
    number(const double x)
    {
      std::ostringstream s;
      s << x;
      return s.str();
    }

    /**
     * The triangles the bodies will make, counted before meshing, against 'Model/Maximum
     * triangles'; a rectangle whose element size exceeds the rectangle itself is a
     * slip of units. Gmsh bodies: their triangles, counted by check_gmsh_file.
     */
    void
    check_triangle_count(const Scene &scene, const std::vector<double> &gmsh_triangles)
    {
      double total = 0.0;
      for (unsigned int b = 0; b < scene.bodies.size(); ++b)
        {
          const auto       &m     = scene.bodies[b].mesh;
          const std::string entry = "Body " + scene.bodies[b].name + "/Element size";
          double            n     = gmsh_triangles[b];
          if (m.kind == mesh::BodyMeshSource::Kind::rectangle)
            {
              const double w = m.upper_right[0] - m.lower_left[0];
              const double h = m.upper_right[1] - m.lower_left[1];
              if (m.element_size > std::max(w, h))
                throw InputError(scene.file, entry,
                                 number(m.element_size) + " m is larger than the rectangle itself (" +
                                   number(w) + " x " + number(h) + " m): at most " +
                                   number(std::max(w, h)) + " m (a size in mm instead of m?)");
              const double nx = std::ceil(w / m.element_size - 1e-9);
              const double ny = std::ceil(h / m.element_size - 1e-9);
              n               = 2.0 * nx * ny;
              if (n > scene.max_triangles)
                throw InputError(scene.file, entry,
                                 number(m.element_size) + " m would make " + number(n) +
                                   " triangles in this body (2 x " + number(nx) + " x " + number(ny) +
                                   "), more than 'Model/Maximum triangles' = " +
                                   number(scene.max_triangles) + "; use a larger element size or raise that entry");
            }
          total += n;
          if (total > scene.max_triangles)
            throw InputError(scene.file, m.kind == mesh::BodyMeshSource::Kind::rectangle ? entry :
                                                     "Body " + scene.bodies[b].name + "/Mesh file",
                             "the bodies up to this one would make " + number(total) +
                               " triangles, more than 'Model/Maximum triangles' = " +
                               number(scene.max_triangles));
        }
    }
  } // namespace

  // deal.II's message without its header of source files and line numbers.
  std::string
  deal_ii_message(const dealii::ExceptionBase &e)
  {
    std::ostringstream info;
    e.print_info(info);
    std::string text = info.str();
    // One line, single spaces.
    std::string line;
    for (const char c : text)
      if (c == '\n' || c == ' ' || c == '\t')
        {
          if (!line.empty() && line.back() != ' ')
            line += ' ';
        }
      else
        line += c;
    while (!line.empty() && line.back() == ' ')
      line.pop_back();
    return line;
  }

  void
  print_parameters(std::ostream &out)
  {
    const std::vector<std::string> one{"<name>"};
    const SectionNames             names{one, one, one, one, {one, one}, 0};
    Scene                          scene;
    NameLists                      lists;
    std::vector<std::string>       body_materials;
    ParameterHandler               prm;
    declare_scene(prm, names, scene, lists, body_materials);
    std::ostringstream listing;
    prm.print_parameters(listing, ParameterHandler::PRM | ParameterHandler::KeepDeclarationOrder);
    out << with_ranges(listing.str());
  }

  Scene
  read_scene(const std::string &file)
  {
    if (!std::filesystem::is_regular_file(file) || !std::ifstream(file))
      throw InputError(file, "", "cannot open the scene file (no such readable file)");

    Scene scene;
    scene.file      = file;
    const auto slash = file.find_last_of('/');
    scene.directory = slash == std::string::npos ? "." : file.substr(0, slash);

    check_for_repetitions(file);

    // Pass 1: the lists of names, so that a subsection can be declared for each.
    SectionNames names;
    {
      ParameterHandler prm;
      NameLists        lists;
      declare_lists(prm, lists);
      parse_file(prm, file, true);
      names.materials     = checked_names(lists.materials, "Materials", file);
      names.bodies        = checked_names(lists.bodies, "Bodies", file);
      names.constraints   = checked_names(lists.constraints, "Constraints", file);
      names.probes        = checked_names(lists.probes, "Probes", file);
      names.reinforcement = reinforcement_names(lists.reinforcement, file);
      names.n_impacts     = count_impact_subsections(top_level_subsections(file), file);
    }
    if (names.materials.empty())
      throw InputError(file, "Materials", "lists no material");
    if (names.bodies.empty())
      throw InputError(file, "Bodies", "lists no body");

    // Pass 2: everything, strictly, into `scene`; then each part checks what it holds.
    ParameterHandler         prm;
    NameLists                lists;
    std::vector<std::string> body_materials; // per body, its 'Material' entry
    declare_scene(prm, names, scene, lists, body_materials);
    parse_file(prm, file, false);
    const auto entries = checked_entries(prm, file);
    for (const auto &e : entries)
      scene.entries.emplace_back(e.name, e.value);
    scene.implausible_values_allowed =
      check_plausibility(entries, scene.allow_implausible_values, file);

    scene.name = lists.name;
    if (scene.name.empty() || scene.name.find('/') != std::string::npos)
      throw InputError(file, "Name", "must be a non-empty name without '/'");

    if (scene.thickness <= 0.0)
      throw InputError(file, "Model/Thickness", "must be positive");

    for (const auto &effect : effects())
      if (effect.check_entries)
        effect.check_entries(scene);

    if (scene.time.end_time <= 0.0)
      throw InputError(file, "Time/End time", "must be positive");
    if (scene.time.safety_factor <= 0.0)
      throw InputError(file, "Time/Safety factor", "must be positive");

    if (scene.output.directory.empty())
      scene.output.directory = "output/" + scene.name;

    for (unsigned int i = 0; i < names.materials.size(); ++i)
      {
        const std::string section = "Material " + names.materials[i];
        scene.materials[i].check_parameters(file, section);
        scene.fracture[i].check_parameters(file, section);
      }
    std::vector<double> gmsh_triangles; // per body; 0 for rectangles
    for (unsigned int b = 0; b < names.bodies.size(); ++b)
      {
        Body             &body     = scene.bodies[b];
        const std::string section  = "Body " + body.name;
        const std::string &material = body_materials[b];
        const auto it = std::find(names.materials.begin(), names.materials.end(), material);
        if (it == names.materials.end())
          throw InputError(file, section + "/Material",
                           "'" + material + "' is not one of the materials listed in 'Materials'");
        body.material = it - names.materials.begin();
        check_velocity_expression(body.initial_velocity, file, section + "/Initial velocity");
        const std::string &role    = name_of(role_names, body.role);
        const std::string &bearing = name_of(bearing_names, body.bearing);
        if (body.bearing != Bearing::fixed && !body.supports())
          throw InputError(file, section + "/Bearing",
                           "a " + bearing + " bearing holds a support or a hold-down; this body's role is " +
                             role);
        if (body.bearing != Bearing::fixed && where_set(file, section + "/Bearing point") == std::nullopt)
          throw InputError(file, section + "/Bearing point",
                           "missing: a " + bearing + " bearing needs the point at which the body is held");
        if (body.role == BodyRole::drop_weight && body.mass <= 0.0)
          throw InputError(file, section + "/Mass", "a drop-weight needs its mass (> 0 kg)");
        if (body.fixed() && scene.fracture[body.material].enabled)
          throw InputError(file, section + "/Role",
                           "a " + role + " is fixed in space (rigid), but its material '" +
                             material + "' fractures: a rigid body cannot crack; give it the "
                             "role deformable (or impact plate), or a material without fracture");
        if (body.fixed() && body.mass > 0.0)
          throw InputError(file, section + "/Mass",
                           "a " + role + " is fixed in space; a mass means nothing for it");
        body.mesh.check_parameters(file, scene.directory, section);
        gmsh_triangles.push_back(body.mesh.kind == mesh::BodyMeshSource::Kind::gmsh ?
                                   check_gmsh_file(body.mesh.file, file, section + "/Mesh file") :
                                   0.0);
      }
    check_triangle_count(scene, gmsh_triangles);
    for (auto &c : scene.constraints)
      c.check_parameters(names.bodies, file, "Constraint " + c.name);
    for (auto &p : scene.probes)
      p.check_parameters(names.bodies, names.constraints, file, "Probe " + p.name);
    check_reinforcement(scene.reinforcement, names.reinforcement, file);
    check_impact_sections(scene.impacts, names.n_impacts, file);
    resolve_impact_parts(scene);
    return scene;
  }
} // namespace rc_fdem::app
