// `salient plan` (observability field, weak areas, cylinder placement from a
// SLAM run's landmark map) and `salient verify` (paired reruns with and
// without a placement).
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "progress.h"
#include "salient/io/atomic_file.h"
#include "salient/io/trajectory_io.h"
#include "salient/report/placement_io.h"
#include "salient/report/report.h"
#include "salient/report/survey.h"
#include "salient/viz/canvas.h"
#include "salient/world/plan_loader.h"

namespace salient::cli {
namespace {

struct PlanArgs {
  std::string map, slam, out;
  int k = 5;
  double target_fraction = 0.0;
  double radius_m = 0.1;
  double resolution_m = 0.05;
  uint64_t seed = 1;
};

struct VerifyArgs {
  std::string map, placement, out;
  int seeds = 10;
  uint64_t first_seed = 1;
  int threads = 0;
  double duration_s = 0.0;
  double surveyed_sigma_m = PlacementOptions{}.prior_sigma_m;
};

}  // namespace

void AddPlanCommand(CLI::App& app) {
  auto a = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "Observability field, weak SLAM-able areas and optimized cylinder placement");
  cmd->add_option("--map", a->map, "Floor plan (any supported format)")->required();
  cmd->add_option("--slam", a->slam, "Output folder of `salient slam` (landmarks.json)")
      ->required();
  auto* k = cmd->add_option("--k", a->k, "Number of cylinders")->capture_default_str();
  cmd->add_option("--target-fraction", a->target_fraction,
                  "Smallest k reaching this SLAM-able fraction (0..1)")
      ->excludes(k)
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--radius", a->radius_m, "Cylinder radius (m), within (0.03, 0.3)")
      ->capture_default_str()
      ->check(CLI::Range(0.031, 0.299));
  cmd->add_option("--resolution", a->resolution_m, "Field resolution (m)")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 1.0));
  cmd->add_option("--seed", a->seed, "Seed of the random baseline")->capture_default_str();
  cmd->add_option("--out", a->out, "Output folder")->required();
  cmd->callback([a]() {
    SurveyOptions o;
    o.plan_path = a->map;
    o.k = a->k;
    if (a->target_fraction > 0.0) o.target_fraction = a->target_fraction;
    o.seed = a->seed;
    o.placement.cylinder_radius_m = a->radius_m;
    o.field.resolution_m = a->resolution_m;
    SurveyResult r;
    r.options = o;
    r.plan = LoadPlanAnyFormat(a->map);
    r.slam.map = ReadLandmarkMap(a->slam + "/landmarks.json");
    r.slam.slam = ReadTum(a->slam + "/trajectory_slam.tum");
    // The run test of the field needs the run's P_vv along its path.
    const std::string timeseries = a->slam + "/timeseries.csv";
    if (std::filesystem::exists(timeseries)) {
      r.slam.steps = ReadSlamTimeseries(timeseries);
    } else if (!Globals().quiet) {
      std::fprintf(stderr, "salient: %s not found: the field is the prediction alone\n",
                   timeseries.c_str());
    }
    ComputeFieldAndPlacement(o, &r);
    WriteFieldOutputs(a->out, r);
    WriteFileAtomic(a->out + "/placement.yaml", PlacementYaml(r));
    const ReportOptions ro;
    WritePngAtomic(a->out + "/field.png", DrawFieldPanel(r, ro));
    WritePngAtomic(a->out + "/placement.png", DrawPlacementPanel(r, ro));
    std::printf(
        "plan %s: %zu cylinders, SLAM-able %.1f%% -> %.1f%% (predicted), %zu weak areas; "
        "%s/placement.yaml\n",
        r.plan.name.c_str(), r.optimized.positions.size(), 100 * r.slam_able_before,
        100 * r.slam_able_after_predicted, r.weak.areas.size(), a->out.c_str());
  });
}

void AddVerifyCommand(CLI::App& app) {
  auto a = std::make_shared<VerifyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "verify", "Rerun the route with M paired seeds with and without the placed cylinders");
  cmd->add_option("--map", a->map, "Floor plan (any supported format)")->required();
  cmd->add_option("--placement", a->placement, "placement.yaml of `salient plan`/`survey`")
      ->required();
  cmd->add_option("--seeds", a->seeds, "Paired seeds")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--first-seed", a->first_seed, "First seed")->capture_default_str();
  cmd->add_option("-j,--threads", a->threads, "Worker threads (0 = all cores)");
  cmd->add_option("--duration", a->duration_s, "Limit runs to this many seconds");
  cmd->add_option("--surveyed-sigma", a->surveyed_sigma_m,
                  "Placement sigma (m) of the cylinders, given to SLAM as surveyed landmarks; 0 = "
                  "unknown landmarks")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--out", a->out, "Output folder")->required();
  cmd->callback([a]() {
    SurveyResult r;
    r.plan = LoadPlanAnyFormat(a->map);
    const PlacementFile placement = ReadPlacementYaml(a->placement);
    VerificationArm with{"optimized", {}};
    for (const PlacedCylinder& c : placement.cylinders) with.cylinders.push_back(c.circle);
    ValidateCylinders(r.plan, with.cylinders, a->placement);
    VerificationOptions vo;
    vo.num_seeds = a->seeds;
    vo.first_seed = a->first_seed;
    vo.threads = a->threads;
    vo.simulator.duration_s = a->duration_s;
    vo.surveyed_cylinder_sigma_m = a->surveyed_sigma_m;
    Progress progress(Globals().quiet);
    vo.progress = [&progress](int done, int total) {
      progress.Update("verification", static_cast<double>(done) / total);
    };
    r.verification = Verify(r.plan, {{"none", {}}, with}, vo);
    progress.Finish();
    WriteFileAtomic(a->out + "/verification.json",
                    VerificationJson(r.verification, a->seeds).dump(2) + "\n");
    WritePngAtomic(a->out + "/det.png", DrawDetPanel(r, ReportOptions{}));
    std::printf("verify %s: %s\n", r.plan.name.c_str(), r.verification.verdict.c_str());
  });
}

}  // namespace salient::cli
