#include <rc_fdem/app/impact_input.h>
#include <rc_fdem/app/scene.h>
#include <rc_fdem/base/input_error.h>
#include <rc_fdem/base/parameter_binding.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace rc_fdem::app
{
  namespace
  {
    namespace Patterns = dealii::Patterns;

    std::string
    number(const double x)
    {
      std::ostringstream s;
      s << x;
      return s.str();
    }

    void
    declare_stage(dealii::ParameterHandler &prm, ImpactStageInput &s)
    {
      add_parameter(prm, "Drop-weight mass", s.mass,
                    "Mass of this impact's drop-weight [kg] (required). The weight keeps "
                    "the drop-weight body's shape; its density is scaled to the mass.",
                    Patterns::Double(0.0));
      add_parameter(prm, "Speed", s.speed,
                    "Downward speed of the drop-weight at the start of the stage [m/s] "
                    "(required, positive).",
                    Patterns::Double());
      add_parameter(prm, "Starting gap", s.gap,
                    "Gap between the drop-weight's bottom and the impact plate's current "
                    "top at the start of the stage [m] (positive).",
                    Patterns::Double());
      add_parameter(prm, "Maximum duration", s.maximum_duration,
                    "The stage ends at the latest after this time [s]; 0: no limit (then "
                    "the rest criterion must be given).",
                    Patterns::Double(0.0));
      add_parameter(prm, "Rest kinetic energy", s.rest_kinetic_energy,
                    "The beam is at rest when the kinetic energy of the model is below "
                    "this [J] ... (0: no rest criterion)",
                    Patterns::Double(0.0));
      add_parameter(prm, "Rest midspan velocity", s.rest_midspan_velocity,
                    "... and the speed of the midspan probe below this [m/s] ...",
                    Patterns::Double(0.0));
      add_parameter(prm, "Rest time", s.rest_time,
                    "... on every history row for this long [s]; the stage then ends. "
                    "Checked only after the drop-weight was lifted away.",
                    Patterns::Double(0.0));
      add_parameter(prm, "Settling damping", s.settling_damping,
                    "Mass-proportional damping alpha [1/s] (force -alpha m v on every "
                    "node) from the lifting of the drop-weight to the end of the stage: "
                    "dynamic relaxation to the residual state; its work is the ledger "
                    "term 'settling'. 0: none. For 'Settling method = viscous'.",
                    Patterns::Double(0.0));
      add_selection(prm, "Settling method", s.settling_method,
                    {{"viscous", SettlingMethod::viscous}, {"kinetic", SettlingMethod::kinetic}},
                    "How the beam is brought to rest once the drop-weight is lifted away. "
                    "viscous: the mass-proportional 'Settling damping'. kinetic: kinetic "
                    "damping (dynamic relaxation without a coefficient): the motion is "
                    "free, and at each peak of the kinetic energy of the free nodes' centre "
                    "of mass (the beam's slow motion, not the ringing of loose pieces) every free "
                    "node's velocity is set to zero; its work is the ledger term "
                    "'settling'. Leave 'Settling damping' at 0 with it.");
      add_selection(prm, "Settling start", s.settling_start,
                    {{"lift", SettlingStart::lift}, {"rebound", SettlingStart::rebound}},
                    "When the settling starts. lift: as the drop-weight is lifted away. "
                    "rebound: once the beam's first rebound after the lift has ended (the "
                    "midspan probe's velocity over 1 ms, upward, turns downward), or its "
                    "n-th with 'Rebounds before settling = n': the beam rebounds freely, as "
                    "a lightly damped beam does, and closes the cracks the impact opened, "
                    "before the settling takes its motion.");
      add_parameter(prm, "Rebounds before settling", s.rebounds_before_settling,
                    "With 'Settling start = rebound': how many tops of the beam's free "
                    "rebounds pass before the settling starts (1: the first). Each one more "
                    "costs a period of the beam's slowest mode and brings the residual "
                    "deflection closer to that of a free ring-down (doc/impact_sequences.md). Between two "
                    "tops the probe must move down faster than 'Rest midspan velocity'.",
                    Patterns::Integer(1, 100));
    }
  } // namespace

  unsigned int
  count_impact_subsections(const std::vector<std::string> &names, const std::string &file)
  {
    std::vector<unsigned int> numbers;
    for (const auto &name : names)
      if (name.rfind("Impact ", 0) == 0 && name != "Impact sequence")
        {
          const std::string k = name.substr(7);
          char             *end = nullptr;
          const long        n   = std::strtol(k.c_str(), &end, 10);
          if (k.empty() || *end != '\0' || n < 1 || n > 1000)
            throw InputError(file, name, "an impact subsection is named 'Impact <k>', k = 1, 2, ...");
          numbers.push_back(n);
        }
    std::sort(numbers.begin(), numbers.end());
    for (unsigned int i = 0; i < numbers.size(); ++i)
      if (numbers[i] != i + 1)
        throw InputError(file, "Impact " + std::to_string(i + 1),
                         "missing: the impacts must be numbered 1, 2, ... without gaps (found "
                         "'Impact " + std::to_string(numbers[i]) + "')");
    return numbers.size();
  }

  void
  declare_impact_sections(dealii::ParameterHandler &prm, const unsigned int n_impacts,
                          ImpactSequenceInput &in)
  {
    prm.enter_subsection("Impact sequence");
    add_parameter(prm, "Midspan probe", in.midspan_probe,
                  "Scenes with 'Impact <k>' subsections: the displacement probe (y) whose "
                  "peak, residual and speed the stages report and test (a name from "
                  "'Probes').",
                  Patterns::Anything());
    add_parameter(prm, "Removal lift", in.removal_lift,
                  "How far the drop-weight is lifted (and then held) once it has "
                  "rebounded off the plate, so that it does not strike again [m].",
                  Patterns::Double(0.0));
    prm.leave_subsection();
    // n = 0: the generic 'Impact <k>', bound to a stage that check_impact_sections drops
    in.stages.resize(std::max(n_impacts, 1u));
    for (unsigned int k = 1; k <= in.stages.size(); ++k)
      {
        prm.enter_subsection(n_impacts == 0 ? std::string("Impact <k>") : "Impact " + std::to_string(k));
        declare_stage(prm, in.stages[k - 1]);
        prm.leave_subsection();
      }
  }

  void
  check_impact_sections(ImpactSequenceInput &in, const unsigned int n_impacts, const std::string &file)
  {
    in.stages.resize(n_impacts);
    for (unsigned int k = 1; k <= n_impacts; ++k)
      {
        const std::string       section = "Impact " + std::to_string(k);
        const ImpactStageInput &s       = in.stages[k - 1];
        if (s.settling_method == SettlingMethod::kinetic && s.settling_damping > 0.0)
          throw InputError(file, section + "/Settling damping",
                           number(s.settling_damping) + " 1/s is a coefficient of the viscous "
                           "settling; 'Settling method = kinetic' takes none: leave it at 0, or "
                           "choose 'Settling method = viscous'");
        if (s.rebounds_before_settling != 1 && s.settling_start != SettlingStart::rebound)
          throw InputError(file, section + "/Rebounds before settling",
                           std::to_string(s.rebounds_before_settling) + " rebounds are counted only "
                           "with 'Settling start = rebound'; the settling starts at the lift here");
        if (s.mass <= 0.0)
          throw InputError(file, section + "/Drop-weight mass",
                           "missing: every impact needs the mass of its drop-weight (> 0 kg)");
        if (s.speed == 0.0)
          throw InputError(file, section + "/Speed",
                           "missing: every impact needs the drop-weight's downward speed (> 0 m/s)");
        if (s.speed < 0.0)
          throw InputError(file, section + "/Speed",
                           number(s.speed) + " m/s is not positive: give the downward speed "
                           "as a positive number (the weight always moves down)");
        if (s.gap <= 0.0)
          throw InputError(file, section + "/Starting gap",
                           number(s.gap) + " m is not positive: the drop-weight starts above the "
                           "plate, not touching or inside it");
        const bool any_rest =
          s.rest_kinetic_energy > 0.0 || s.rest_midspan_velocity > 0.0 || s.rest_time > 0.0;
        if (any_rest)
          for (const auto &[entry, value] :
               {std::pair<const char *, double>{"Rest kinetic energy", s.rest_kinetic_energy},
                {"Rest midspan velocity", s.rest_midspan_velocity},
                {"Rest time", s.rest_time}})
            if (value <= 0.0)
              throw InputError(file, section + "/" + entry,
                               "missing: the rest criterion needs 'Rest kinetic energy', 'Rest "
                               "midspan velocity' and 'Rest time' (each > 0)");
        if (!any_rest && s.maximum_duration <= 0.0)
          throw InputError(file, section,
                           "the stage has no end: give 'Maximum duration', or the rest criterion "
                           "('Rest kinetic energy', 'Rest midspan velocity', 'Rest time'), or both");
      }
  }

  void
  resolve_impact_parts(Scene &scene)
  {
    ImpactSequenceInput &in = scene.impacts;
    if (in.stages.empty())
      return;
    const std::string &file = scene.file;
    auto one_body = [&](const BodyRole role, const char *what) {
      int found = -1;
      for (unsigned int b = 0; b < scene.bodies.size(); ++b)
        if (scene.bodies[b].role == role)
          {
            if (found >= 0)
              throw InputError(file, "Bodies",
                               std::string("a scene with impacts has one ") + what + "; '" +
                                 scene.bodies[found].name + "' and '" + scene.bodies[b].name + "' are both one");
            found = b;
          }
      if (found < 0)
        throw InputError(file, "Bodies",
                         std::string("a scene with 'Impact <k>' subsections needs a body with the role ") + what);
      return static_cast<unsigned int>(found);
    };
    in.drop_weight = one_body(BodyRole::drop_weight, "drop-weight");
    in.plate       = one_body(BodyRole::impact_plate, "impact plate");
    if (in.midspan_probe.empty())
      throw InputError(file, "Impact sequence/Midspan probe",
                       "missing: a scene with impacts names the displacement probe at midspan");
    const auto it = std::find_if(scene.probes.begin(), scene.probes.end(),
                                 [&](const output::Probe &p) { return p.name == in.midspan_probe; });
    if (it == scene.probes.end())
      throw InputError(file, "Impact sequence/Midspan probe",
                       "'" + in.midspan_probe + "' is not one of the probes listed in 'Probes'");
    if (it->quantity != output::Probe::Quantity::displacement || it->component != 1)
      throw InputError(file, "Impact sequence/Midspan probe",
                       "'" + in.midspan_probe + "' must be a displacement probe of component y");
    in.probe = it - scene.probes.begin();
    double lightest = in.stages.front().mass;
    for (const auto &s : in.stages)
      lightest = std::min(lightest, s.mass);
    scene.bodies[in.drop_weight].mass = lightest;
  }
} // namespace rc_fdem::app
