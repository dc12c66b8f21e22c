// ctest-labels: sequence
// Impact sequences (doc/impact_sequences.md) on the small beam of
// tests/scenes/impact_sequence: three impacts, each starting from the state the last
// one left; the settling stage against a long free run; 'include' fragments.
#include <rc_fdem/app/scene.h>
#include <rc_fdem/app/simulation.h>
#include <rc_fdem/base/input_error.h>

#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace rc_fdem;

namespace
{
  const std::filesystem::path scenes = std::filesystem::absolute(
    std::filesystem::path(__FILE__).parent_path().parent_path() / "scenes" / "impact_sequence");

  // Runs `scene` into a fresh folder of the test's working directory.
  app::RunSummary
  run(app::Scene scene, const std::string &name, const unsigned int threads = 2)
  {
    scene.output.directory = (std::filesystem::current_path() / "impact_sequence_test_out" / name).string();
    std::filesystem::remove_all(scene.output.directory);
    app::Simulation simulation(scene, threads);
    simulation.set_progress_interval(1e9);
    return simulation.run();
  }

  // One column of a history.csv, by name.
  std::vector<double>
  column(const std::string &file, const std::string &name)
  {
    std::ifstream in(file);
    std::string   line, cell;
    std::getline(in, line);
    std::istringstream header(line);
    int                index = -1;
    for (int i = 0; std::getline(header, cell, ','); ++i)
      if (cell == name)
        index = i;
    EXPECT_GE(index, 0) << name << " is no column of " << file;
    std::vector<double> values;
    while (std::getline(in, line))
      {
        std::istringstream row(line);
        for (int i = 0; std::getline(row, cell, ','); ++i)
          if (i == index)
            values.push_back(std::stod(cell));
      }
    return values;
  }
} // namespace

TEST(ImpactSequence, EachStageStartsFromThePreviousState)
{
  const app::Scene scene = app::read_scene((scenes / "scene.prm").string());
  ASSERT_EQ(scene.impacts.stages.size(), 3u);
  const app::RunSummary summary = run(scene, "three_impacts");
  const auto           &stages  = summary.stages;
  ASSERT_EQ(stages.size(), 3u);
  const std::string history =
    (std::filesystem::current_path() / "impact_sequence_test_out" / "three_impacts" / "history.csv").string();
  const auto stage_column      = column(history, "stage");
  const auto deflection_column = column(history, "midspan_deflection");
  const auto time_column       = column(history, "time_s");
  const auto settling_column   = column(history, "settling_J");
  ASSERT_EQ(stage_column.size(), deflection_column.size());

  const double masses[] = {5.0, 14.0, 14.0};
  double       settling_total = 0.0;
  for (unsigned int k = 0; k < 3; ++k)
    {
      const auto &r  = stages[k];
      const auto &in = scene.impacts.stages[k];
      SCOPED_TRACE("stage " + std::to_string(k + 1));
      EXPECT_EQ(r.drop_mass, masses[k]);
      // the stage ended by its rest criterion, within its maximum duration
      EXPECT_EQ(r.end_reason, "at rest");
      EXPECT_LE(r.end_time - r.start_time, in.maximum_duration + summary.dt);
      EXPECT_GE(r.end_time - r.weight_lifted_at, in.rest_time - summary.dt);
      // continuity: each stage starts where the last one ended, from its state
      if (k > 0)
        {
          EXPECT_EQ(r.start_time, stages[k - 1].end_time);
          EXPECT_GE(r.broken_joints, stages[k - 1].broken_joints);
          EXPECT_GE(r.yielded_bars, stages[k - 1].yielded_bars);
          // the first history row of this stage deflects as the last stage left the beam
          unsigned int first = 0;
          while (first < stage_column.size() && stage_column[first] < k + 1)
            ++first;
          ASSERT_LT(first, stage_column.size());
          EXPECT_LT(time_column[first] - r.start_time, 2e-4);
          EXPECT_NEAR(-deflection_column[first], stages[k - 1].residual_midspan_displacement,
                      0.02 * stages[k - 1].residual_midspan_displacement + 1e-6);
          EXPECT_GT(r.peak_midspan_displacement, stages[k - 1].residual_midspan_displacement);
        }
      // plausible figures (the first, light impact leaves the beam nearly as it was)
      EXPECT_GE(r.residual_midspan_displacement, k == 0 ? -1e-5 : 1e-5);
      EXPECT_GT(r.peak_midspan_displacement, r.residual_midspan_displacement);
      EXPECT_GT(r.time_of_peak, 0.0);
      EXPECT_LT(r.time_of_peak, r.weight_lifted_at - r.start_time + 0.02);
      EXPECT_GT(r.peak_impact_force, 0.0);
      EXPECT_GT(r.peak_support_reaction, 0.0);
      EXPECT_GT(r.weight_lifted_at, r.start_time);
      EXPECT_LT(r.weight_lifted_at, r.end_time);
      EXPECT_GT(r.settling_energy, 0.0);
      EXPECT_LT(r.energy_residual, 6e-3);
      EXPECT_GT(r.wall_time, 0.0);
      settling_total += r.settling_energy;
    }
  EXPECT_GT(stages[1].broken_joints, 0u);
  EXPECT_GT(stages[2].broken_joints, stages[1].broken_joints);
  EXPECT_GT(stages[2].residual_midspan_displacement, stages[1].residual_midspan_displacement);
  // the settling work is booked in the ledger's own column; its last row is written during
  // the run's last step, before the last stage's end books that step's work (about 1e-6
  // of the total here), so the two agree to that
  EXPECT_LE(settling_column.back(), settling_total);
  EXPECT_NEAR(settling_column.back(), settling_total, 1e-5 * settling_total);
  for (unsigned int i = 1; i < stage_column.size(); ++i)
    EXPECT_GE(stage_column[i], stage_column[i - 1]);
  EXPECT_EQ(stage_column.front(), 1.0);
  EXPECT_EQ(stage_column.back(), 3.0);
  EXPECT_LT(summary.max_relative_residual, 6e-3);
}

// Dynamic relaxation must not change where the beam comes to rest: the heavy impact on
// the undamaged beam with the scene's viscous settling damping and with kinetic damping
// (from the lift, and after the beam's first rebound),
// against the same impact left to ring down for 50 ms by the concrete's own viscous
// damping, whose mean deflection over its last 20 ms (about five periods of the first
// mode) is where it oscillates about. Kinetic damping needs no coefficient and must come
// to rest sooner than the viscous 300 1/s (which is about a fifth of critical here).
TEST(ImpactSequence, SettlingGivesTheResidualDeflectionOfALongFreeRun)
{
  app::Scene settled = app::read_scene((scenes / "scene.prm").string());
  settled.impacts.stages.erase(settled.impacts.stages.begin()); // the 14 kg impact first
  settled.impacts.stages.resize(1);
  app::Scene kinetic = settled;
  kinetic.impacts.stages[0].settling_damping = 0.0;
  kinetic.impacts.stages[0].settling_method  = app::SettlingMethod::kinetic;
  app::Scene rebound = kinetic;
  rebound.impacts.stages[0].settling_start = app::SettlingStart::rebound;
  app::Scene free_run = settled;
  free_run.impacts.stages[0].settling_damping = 0.0;
  free_run.impacts.stages[0].rest_time = free_run.impacts.stages[0].rest_kinetic_energy =
    free_run.impacts.stages[0].rest_midspan_velocity = 0.0;
  free_run.impacts.stages[0].maximum_duration = 0.05;
  const auto a = run(settled, "settled").stages.at(0);
  const auto k = run(kinetic, "kinetic");
  const auto r = run(rebound, "rebound").stages.at(0);
  const auto b = run(free_run, "free_run").stages.at(0);
  EXPECT_EQ(a.end_reason, "at rest");
  EXPECT_EQ(k.stages.at(0).end_reason, "at rest");
  EXPECT_EQ(b.end_reason, "maximum duration");
  EXPECT_EQ(b.settling_energy, 0.0);
  const auto out   = std::filesystem::current_path() / "impact_sequence_test_out" / "free_run" / "history.csv";
  const auto time  = column(out.string(), "time_s");
  const auto u     = column(out.string(), "midspan_deflection");
  double     sum   = 0.0;
  unsigned   count = 0;
  for (unsigned int i = 0; i < time.size(); ++i)
    if (time[i] >= b.end_time - 0.02)
      sum -= u[i], ++count;
  ASSERT_GT(count, 100u);
  const double free_mean = sum / count;
  const auto  &c         = k.stages.at(0);
  std::cout << "residual midspan deflection: viscous settling " << 1e3 * a.residual_midspan_displacement
            << " mm at " << 1e3 * a.end_time << " ms (peak " << 1e3 * a.peak_midspan_displacement
            << " mm, settling " << a.settling_energy << " J), kinetic damping "
            << 1e3 * c.residual_midspan_displacement << " mm at " << 1e3 * c.end_time << " ms (settling "
            << c.settling_energy << " J), kinetic after the rebound " << 1e3 * r.residual_midspan_displacement
            << " mm at " << 1e3 * r.end_time << " ms (settling " << r.settling_energy << " J), free run " << 1e3 * free_mean << " mm (mean of its last 20 ms), "
            << 1e3 * b.residual_midspan_displacement << " mm at " << 1e3 * b.end_time << " ms\n";
  EXPECT_GT(a.residual_midspan_displacement, 0.02 * a.peak_midspan_displacement);
  EXPECT_NEAR(a.residual_midspan_displacement, free_mean, 0.1 * free_mean + 1e-5);
  // kinetic damping: the same impact (the peak comes as the weight is lifted), the same
  // rest state, sooner
  EXPECT_NEAR(c.peak_midspan_displacement, a.peak_midspan_displacement, 0.01 * a.peak_midspan_displacement);
  EXPECT_NEAR(c.residual_midspan_displacement, free_mean, 0.1 * free_mean + 1e-5);
  EXPECT_LT(c.end_time, a.end_time);
  EXPECT_GT(c.settling_energy, 0.0);
  EXPECT_LT(k.max_relative_residual, 6e-3); // the resets are booked as work: the ledger closes
  // after the free rebound: the same impact, a settling that starts later and takes less
  // (the rebound's energy went into the cracks and the concrete). It stops the beam on its
  // way back down from the rebound's top, at the equilibrium of the descending branch,
  // which the open cracks' friction and interlock hold above the level the free run rings
  // about (0.85 of it; the settling from the lift stops it on the way up, at 1.03 of it;
  // doc/impact_sequences.md, session 24)
  EXPECT_EQ(r.end_reason, "at rest");
  EXPECT_EQ(r.peak_midspan_displacement, c.peak_midspan_displacement);
  EXPECT_LT(r.residual_midspan_displacement, free_mean);
  EXPECT_GT(r.residual_midspan_displacement, 0.8 * free_mean);
  EXPECT_GT(r.settling_energy, 0.0);
  EXPECT_LT(r.settling_energy, c.settling_energy);
}

// The sequence adds nothing that depends on the thread count (the contact pass of this
// scene evaluates its pairs on 2 threads): two short stages on 1 and 2 threads write the
// same history.csv, byte for byte, and the same stage figures.
TEST(ImpactSequence, SameResultsOnOneAndTwoThreads)
{
  app::Scene scene = app::read_scene((scenes / "scene.prm").string());
  scene.impacts.stages.resize(2);
  for (auto &stage : scene.impacts.stages)
    stage.maximum_duration = 0.008;
  const auto one = run(scene, "threads_1", 1).stages;
  const auto two = run(scene, "threads_2", 2).stages;
  ASSERT_EQ(one.size(), 2u);
  ASSERT_EQ(two.size(), 2u);
  for (unsigned int k = 0; k < 2; ++k)
    {
      EXPECT_EQ(one[k].end_reason, "maximum duration");
      EXPECT_EQ(one[k].end_step, two[k].end_step);
      EXPECT_EQ(one[k].weight_lifted_at, two[k].weight_lifted_at);
      EXPECT_EQ(one[k].peak_midspan_displacement, two[k].peak_midspan_displacement);
      EXPECT_EQ(one[k].residual_midspan_displacement, two[k].residual_midspan_displacement);
      EXPECT_EQ(one[k].peak_impact_force, two[k].peak_impact_force);
      EXPECT_EQ(one[k].peak_support_reaction, two[k].peak_support_reaction);
      EXPECT_EQ(one[k].broken_joints, two[k].broken_joints);
      EXPECT_EQ(one[k].settling_energy, two[k].settling_energy);
    }
  auto text = [](const std::string &run_name) {
    std::ifstream      in(std::filesystem::current_path() / "impact_sequence_test_out" / run_name / "history.csv");
    std::ostringstream all;
    all << in.rdbuf();
    return all.str();
  };
  const std::string a = text("threads_1");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == text("threads_2")) << "history.csv differs between 1 and 2 threads";
}

// deal.II 9.4 reads 'include <file>' lines itself, but opens the file relative to the
// working directory; read_scene() takes it relative to the including scene.
TEST(SceneInclude, FragmentIsReadRelativeToTheScene)
{
  {
    // what deal.II does with an absolute path
    std::filesystem::create_directories("scene_include_test");
    const auto fragment = std::filesystem::absolute("scene_include_test/fragment.prm");
    std::ofstream(fragment) << "set b = 2\n";
    dealii::ParameterHandler prm;
    prm.declare_entry("a", "0", dealii::Patterns::Integer());
    prm.declare_entry("b", "0", dealii::Patterns::Integer());
    prm.parse_input_from_string("set a = 1\ninclude " + fragment.string() + "\n");
    EXPECT_EQ(prm.get_integer("a"), 1);
    EXPECT_EQ(prm.get_integer("b"), 2);
  }
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(std::filesystem::temp_directory_path()); // not the scene's folder
  const app::Scene scene = app::read_scene((scenes / "scene.prm").string());
  std::filesystem::current_path(cwd);
  EXPECT_EQ(scene.name, "impact_sequence");
  EXPECT_EQ(scene.bodies.size(), 7u);
  EXPECT_EQ(scene.materials.at(0).young_modulus, 30e9);
  EXPECT_EQ(scene.impacts.midspan_probe, "midspan_deflection");
  EXPECT_EQ(scene.impacts.stages.at(1).mass, 14.0);
  EXPECT_EQ(scene.bodies.at(scene.impacts.drop_weight).name, "weight");
  EXPECT_TRUE(scene.reinforcement.bars.size() == 3);

  // an entry set in the fragment and again in the scene is refused, naming both
  std::filesystem::create_directories("scene_include_test");
  std::filesystem::copy_file(scenes / "beam.prm", "scene_include_test/beam.prm",
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream("scene_include_test/twice.prm")
    << "set Name = twice\ninclude beam.prm\nset Probes = midspan_deflection\n";
  try
    {
      app::read_scene("scene_include_test/twice.prm");
      ADD_FAILURE() << "a repeated entry was accepted";
    }
  catch (const InputError &e)
    {
      EXPECT_EQ(e.entry, "Probes");
      EXPECT_NE(e.problem.find("set again on line 3 (first on line 9 of "), std::string::npos) << e.problem;
      EXPECT_NE(e.problem.find("beam.prm"), std::string::npos) << e.problem;
    }
  std::ofstream("scene_include_test/missing.prm") << "include no_such_fragment.prm\n";
  try
    {
      app::read_scene("scene_include_test/missing.prm");
      ADD_FAILURE() << "a missing fragment was accepted";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(e.problem.find("cannot open the fragment"), std::string::npos) << e.problem;
    }
}
