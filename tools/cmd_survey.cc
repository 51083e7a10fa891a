// `salient survey`: the whole pipeline on one plan, and the placement report.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "commands.h"
#include "progress.h"
#include "salient/geometry/angles.h"
#include "salient/io/error.h"
#include "salient/report/report.h"
#include "salient/report/survey.h"

namespace salient::cli {
namespace {

struct SurveyArgs {
  std::string map = std::string(SALIENT_SOURCE_DIR) + "/maps/home.yaml";
  std::string log;
  std::string start;
  std::string out;
  int k = 5;
  double target_fraction = 0.0;
  int seeds = 10;
  uint64_t seed = 1;
  int threads = 0;
  double duration_s = 0.0;
  bool unknown_cylinders = false;
};

Pose2 ParseStart(const std::string& s) {
  std::istringstream in(s);
  double x, y, yaw;
  char c1, c2;
  if (!(in >> x >> c1 >> y >> c2 >> yaw) || c1 != ',' || c2 != ',' || !std::isfinite(x) ||
      !std::isfinite(y) || !std::isfinite(yaw)) {
    throw InputError("", 0, "--start",
                     "expected x,y,yaw (metres, metres, degrees), got '" + s + "'");
  }
  return {x, y, WrapAngle(DegToRad(yaw))};
}

std::string DefaultOut(const std::string& map) {
  std::string stem = map.substr(map.find_last_of('/') + 1);
  stem = stem.substr(0, stem.find('.'));
  return "output/" + stem;
}

}  // namespace

void AddSurveyCommand(CLI::App& app) {
  auto args = std::make_shared<SurveyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "survey",
      "Simulate (or read) an exploration, run SLAM, map, find weak areas, place and "
      "verify cylinders, write the report");
  cmd->add_option("--map", args->map, "Floor plan (native YAML, ARIA .map, ROS map YAML, DXF)")
      ->capture_default_str();
  cmd->add_option("--log", args->log, "A recorded exploration log instead of a simulated run");
  cmd->add_option("--start", args->start,
                  "Recorded run: start pose in the plan 'x,y,yaw_deg' (default: registration)");
  auto* k = cmd->add_option("--k", args->k, "Number of cylinders")->capture_default_str();
  cmd->add_option("--target-fraction", args->target_fraction,
                  "Smallest k reaching this SLAM-able fraction (0..1)")
      ->excludes(k)
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--seeds", args->seeds, "Verification seeds (paired)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--seed", args->seed, "Seed of the exploration run")->capture_default_str();
  cmd->add_option("-j,--threads", args->threads, "Worker threads (0 = all cores)");
  cmd->add_option("--duration", args->duration_s, "Limit simulated runs to this many seconds");
  cmd->add_flag("--unknown-cylinders", args->unknown_cylinders,
                "Verify with the cylinders as unknown landmarks (the paper's setting) instead of "
                "surveyed ones");
  cmd->add_option("--out", args->out, "Output folder (default: output/<plan name>)");
  cmd->callback([args]() {
    SurveyOptions o;
    o.surveyed_cylinders = !args->unknown_cylinders;
    o.plan_path = args->map;
    if (!args->log.empty()) o.log_path = args->log;
    if (!args->start.empty()) o.start_in_plan = ParseStart(args->start);
    o.k = args->k;
    if (args->target_fraction > 0.0) o.target_fraction = args->target_fraction;
    o.verification_seeds = args->seeds;
    o.seed = args->seed;
    o.threads = args->threads;
    o.simulator.duration_s = args->duration_s;
    Progress progress(Globals().quiet);
    o.progress = [&progress](const std::string& stage, double f) { progress.Update(stage, f); };
    const SurveyResult r = RunSurvey(o);
    progress.Update("report", 0.0);
    const std::string out = args->out.empty() ? DefaultOut(args->map) : args->out;
    WriteSurveyOutputs(out, r);
    progress.Finish();
    const ErrorStats ate = ComputeAte(r.slam.truth, r.slam.slam);
    std::string verdict = r.verification.verdict;
    std::printf(
        "survey %s: %zu cylinders, SLAM-able %.1f%% -> %.1f%% (predicted), exploration ATE %.3f m; "
        "%s; report: %s/report.png\n",
        r.plan.name.c_str(), r.optimized.positions.size(), 100 * r.slam_able_before,
        100 * r.slam_able_after_predicted, ate.rmse, verdict.c_str(), out.c_str());
  });
}

}  // namespace salient::cli
