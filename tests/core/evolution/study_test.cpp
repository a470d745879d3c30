#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/evolution/study_aggregate.hpp"
#include "core/evolution/study_report.hpp"
#include "core/evolution/study_run.hpp"
#include "core/evolution/upright.hpp"
#include "core/io/atomic_write.hpp"
#include "core/io/project_files.hpp"
#include "core/sim/compile.hpp"
#include "core/util/vec_math.hpp"

namespace gac::evolution {
namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kMaxEvaluations = 200;

Project loadSample(const std::string& name) {
  auto project = io::loadProject(fs::path(GAC_SOURCE_DIR) / "samples" / name);
  EXPECT_TRUE(project.ok()) << project.diagnostics().toString();
  return project.value();
}

sim::Model compileSample(const std::string& name) {
  auto model = sim::compile(loadSample(name));
  EXPECT_TRUE(model.ok()) << model.diagnostics().toString();
  return model.value();
}

// A fresh scratch folder per test, removed afterwards.
class StudyRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    work_ = fs::temp_directory_path() /
            ("gac-study-test-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(work_);
  }
  void TearDown() override { fs::remove_all(work_); }

  StudyRun run(const std::string& sample, std::uint64_t seed, const std::string& folder, RunBudget budget) {
    auto result = runStudyRun(studyProject(loadSample(sample), seed), RunDirectory{work_ / folder}, budget, 2);
    EXPECT_TRUE(result.ok()) << result.diagnostics().toString();
    EXPECT_FALSE(result.diagnostics().hasErrors()) << result.diagnostics().toString();
    return result.value();
  }

  fs::path work_;
};

// The log's evaluations column (7th) of every generation.
std::vector<std::uint64_t> loggedEvaluations(const fs::path& log) {
  std::ifstream stream(log);
  std::string line;
  std::getline(stream, line);  // header
  std::vector<std::uint64_t> evaluations;
  while (std::getline(stream, line)) {
    std::istringstream fields(line);
    std::string field;
    for (int i = 0; i < 7; ++i) std::getline(fields, field, ',');
    evaluations.push_back(std::stoull(field));
  }
  return evaluations;
}

TEST(StudyUpright, TiltOfKnownOrientations) {
  EXPECT_DOUBLE_EQ(tiltDegrees(Quat{}), 0.0);
  EXPECT_NEAR(tiltDegrees(quatFromAxisAngle({1, 0, 0}, radians(40))), 40.0, 1e-9);
  EXPECT_NEAR(tiltDegrees(quatFromAxisAngle({0, 0, 1}, radians(-75))), 75.0, 1e-9);
  EXPECT_NEAR(tiltDegrees(quatFromAxisAngle({1, 0, 0}, radians(180))), 180.0, 1e-9);
  // Turning about the vertical tilts nothing, whatever the tilt before it.
  EXPECT_NEAR(tiltDegrees(quatFromAxisAngle({0, 1, 0}, radians(120))), 0.0, 1e-9);
  EXPECT_NEAR(tiltDegrees(quatFromAxisAngle({0, 1, 0}, radians(120)) *
                          quatFromAxisAngle({1, 0, 0}, radians(40))),
              40.0, 1e-9);
  EXPECT_TRUE(std::isnan(tiltDegrees(Quat{NAN, 0, 0, 1})));

  sim::Trajectory trajectory;
  for (double degrees : {0.0, 12.0, 40.0, 25.0}) {
    sim::SimFrame frame;
    frame.orientations = {Quat{}, quatFromAxisAngle({0, 0, 1}, radians(degrees))};
    trajectory.frames.push_back(frame);
  }
  EXPECT_NEAR(worstTiltDegrees(trajectory, 1), 40.0, 1e-9);
  EXPECT_DOUBLE_EQ(worstTiltDegrees(trajectory, 0), 0.0);
}

fitness::ValuationPlan planOf(const Project& project, const sim::Model& model) {
  std::vector<std::string> names;
  for (const auto& body : model.bodies) names.push_back(body.name);
  auto plan = fitness::ValuationPlan::compile(project.task, names);
  EXPECT_TRUE(plan.ok()) << plan.diagnostics().toString();
  return plan.value();
}

TEST(StudyUpright, TheUprightBodyIsTheTasksElseTheTorsoElseNotApplicable) {
  Project one = loadSample("1dof");
  const sim::Model blocks = compileSample("1dof");
  EXPECT_FALSE(uprightBodyFor(blocks, planOf(one, blocks)).has_value());
  Project walker = loadSample("7dof");
  walker.task.upright.clear();
  const sim::Model humanoid = compileSample("7dof");
  const auto body = uprightBodyFor(humanoid, planOf(walker, humanoid));
  ASSERT_TRUE(body.has_value());
  EXPECT_EQ(humanoid.bodies[static_cast<std::size_t>(*body)].name, "torso");
  walker.task.upright = {UprightRequirement{"pelvis", 30.0, 0.0, {}}};
  const auto pelvis = uprightBodyFor(humanoid, planOf(walker, humanoid));
  ASSERT_TRUE(pelvis.has_value());
  EXPECT_EQ(humanoid.bodies[static_cast<std::size_t>(*pelvis)].name, "pelvis");
}

TEST(StudyCriteria, SuccessAndUpright) {
  EXPECT_TRUE(walksUpright(0, 30.0, 2.0, false));
  EXPECT_FALSE(walksUpright(1, 5.0, 0.0, false));
  EXPECT_FALSE(walksUpright(0, 30.5, 0.0, false));
  EXPECT_FALSE(walksUpright(0, 5.0, 2.1, false));
  EXPECT_FALSE(walksUpright(0, 5.0, 0.0, true));
  EXPECT_FALSE(walksUpright(0, NAN, 0.0, false));
  EXPECT_TRUE(isSuccess(0.99, true, false));
  EXPECT_FALSE(isSuccess(1.0, true, false));
  EXPECT_FALSE(isSuccess(0.5, false, false));
  EXPECT_TRUE(isSuccess(0.5, std::nullopt, false));   // upright n/a
  EXPECT_FALSE(isSuccess(0.5, std::nullopt, true));
  EXPECT_FALSE(isSuccess(std::nullopt, std::nullopt, false));  // no final target
}

TEST(StudyAggregate, Medians) {
  EXPECT_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_EQ(median({NAN, 5.0}), 5.0);
  EXPECT_FALSE(median({}).has_value());
}

TEST_F(StudyRunTest, RunsOnAnEvaluationBudgetAndMatchTheirSummaries) {
  const RunBudget budget{std::nullopt, kMaxEvaluations};
  std::vector<StudyRun> runs;
  for (std::uint64_t seed : {1u, 2u}) {
    const StudyRun study = run("1dof", seed, "seed" + std::to_string(seed), budget);
    SCOPED_TRACE("seed " + std::to_string(seed));
    auto summary = io::readRunSummary(study.directory.summary());
    ASSERT_TRUE(summary.ok()) << summary.diagnostics().toString();
    // The numbers are summary.json's, and simulating the best genome again gives its final error.
    EXPECT_EQ(study.summary, summary.value());
    EXPECT_EQ(summary->seed, seed);
    ASSERT_TRUE(study.best.final_error_percent.has_value());
    EXPECT_EQ(study.best.final_error_percent, summary->final_error_percent);
    EXPECT_EQ(study.best.blew_up, summary->blew_up);
    EXPECT_TRUE(summary->interrupted || study.end == RunEnd::GaFinished);
    // Stopped after the generation in which the evaluations reached the budget (unless solved first).
    const auto logged = loggedEvaluations(study.directory.log());
    ASSERT_EQ(logged.size(), static_cast<std::size_t>(summary->generations));
    EXPECT_EQ(logged.back(), summary->evaluations);
    if (study.end == RunEnd::EvaluationBudget) {
      EXPECT_GE(summary->evaluations, kMaxEvaluations);
      ASSERT_GE(logged.size(), 2u);
      EXPECT_LT(logged[logged.size() - 2], kMaxEvaluations);
    } else {
      EXPECT_EQ(study.end, RunEnd::GaFinished);
    }
    // The crossings: the last generation's error is the summary's, so a run that ends below
    // a threshold has crossed it, at an evaluation count it had.
    if (*summary->final_error_percent < kCloseErrorPercent) {
      EXPECT_TRUE(study.below_5.has_value());
    }
    if (*summary->final_error_percent < kSuccessErrorPercent) {
      EXPECT_TRUE(study.below_1.has_value());
    }
    if (study.below_1) {
      ASSERT_TRUE(study.below_5.has_value());
      EXPECT_LE(study.below_5->evaluations, study.below_1->evaluations);
    }
    for (const auto& crossing : {study.below_1, study.below_5})
      if (crossing) {
        EXPECT_LE(crossing->evaluations, summary->evaluations);
        EXPECT_EQ(logged.at(static_cast<std::size_t>(crossing->generation - 1)), crossing->evaluations);
      }
    // 1dof has no torso: upright does not apply and success is the error alone.
    EXPECT_FALSE(study.best.upright_body.has_value());
    EXPECT_FALSE(study.best.walks_upright.has_value());
    EXPECT_FALSE(study.best.worst_tilt_deg.has_value());
    EXPECT_EQ(study.best.success, *study.best.final_error_percent < 1.0 && !study.best.blew_up);
    runs.push_back(study);
  }

  // The same seed again gives the same numbers (all but the clock's).
  const StudyRun again = run("1dof", 1, "seed1-again", budget);
  const StudyRun& first = runs[0];
  EXPECT_EQ(again.summary.evaluations, first.summary.evaluations);
  EXPECT_EQ(again.summary.generations, first.summary.generations);
  EXPECT_EQ(again.summary.best_genome, first.summary.best_genome);
  EXPECT_EQ(again.summary.best_fitness, first.summary.best_fitness);
  EXPECT_EQ(again.best.final_error_percent, first.best.final_error_percent);
  EXPECT_EQ(again.best.non_foot_ground_contacts, first.best.non_foot_ground_contacts);
  EXPECT_EQ(again.best.max_joint_limit_violation_deg, first.best.max_joint_limit_violation_deg);
  EXPECT_EQ(again.end, first.end);
  auto evaluationsAt = [](const std::optional<ThresholdCrossing>& crossing) {
    return crossing ? std::optional<std::uint64_t>(crossing->evaluations) : std::nullopt;
  };
  EXPECT_EQ(evaluationsAt(again.below_1), evaluationsAt(first.below_1));
  EXPECT_EQ(evaluationsAt(again.below_5), evaluationsAt(first.below_5));

  // The aggregate and the files hold these numbers.
  const StudyAggregate aggregate = aggregateRuns(runs);
  EXPECT_EQ(aggregate.runs, 2);
  EXPECT_FALSE(aggregate.upright.has_value());
  EXPECT_EQ(aggregate.median_final_error_percent,
            (*runs[0].best.final_error_percent + *runs[1].best.final_error_percent) / 2.0);
  EXPECT_EQ(aggregate.worst_final_error_percent,
            std::max(*runs[0].best.final_error_percent, *runs[1].best.final_error_percent));
  const StudyHeader header{"2000-01-01 00:00:00 UTC", "host", 2, "gac study samples/1dof --seeds 2"};
  const ProjectStudy project{"1dof", "samples/1dof", budget, 2, runs};
  ASSERT_FALSE(writeStudyResults(work_, header, {project}).hasErrors());
  const std::string markdown = io::readTextFile(work_ / "results.md").value();
  EXPECT_NE(markdown.find("| 1dof | 2 | " + std::to_string(aggregate.successes) + "/2 |"), std::string::npos)
      << markdown;
  EXPECT_NE(markdown.find("host host, 2 cores: `gac study samples/1dof --seeds 2`"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| n/a |"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| 200 evaluations |"), std::string::npos) << markdown;
  const std::string json = io::readTextFile(work_ / "results.json").value();
  EXPECT_NE(json.find("\"upright_body\": null"), std::string::npos);
  EXPECT_NE(json.find("\"evaluations\": " + std::to_string(runs[1].summary.evaluations)), std::string::npos);
}

TEST_F(StudyRunTest, AWallClockBudgetStopsAfterTheGenerationThatSpentIt) {
  const StudyRun study = run("1dof", 3, "timed", RunBudget{1e-6, std::nullopt});
  EXPECT_EQ(study.end, RunEnd::TimeBudget);
  EXPECT_EQ(study.summary.generations, 1);
  EXPECT_TRUE(study.summary.interrupted);
}

TEST_F(StudyRunTest, RefusesADirectoryThatHoldsARun) {
  fs::create_directories(work_ / "taken");
  ASSERT_FALSE(io::writeFileAtomically(work_ / "taken" / "summary.json", "{}\n").hasErrors());
  auto again = runStudyRun(studyProject(loadSample("1dof"), 1), RunDirectory{work_ / "taken"},
                           RunBudget{1e-6, std::nullopt}, 1);
  ASSERT_FALSE(again.ok());
  EXPECT_NE(again.diagnostics().toString().find((work_ / "taken").string()), std::string::npos)
      << again.diagnostics().toString();
  EXPECT_NE(again.diagnostics().toString().find("already holds a run"), std::string::npos);
}

TEST(StudyBudget, Describes) {
  EXPECT_EQ(describeBudget({60.0, std::nullopt}), "60 s");
  EXPECT_EQ(describeBudget({std::nullopt, 150u}), "150 evaluations");
  EXPECT_EQ(describeBudget({2.5, 150u}), "2.5 s or 150 evaluations");
  EXPECT_EQ(describeBudget({}), "none");
}

}  // namespace
}  // namespace gac::evolution
