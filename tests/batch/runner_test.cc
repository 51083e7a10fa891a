#include "salient/batch/runner.h"

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "salient/batch/aggregate.h"
#include "salient/batch/sweep.h"
#include "salient/io/atomic_file.h"

extern char** environ;

namespace salient {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kData = std::string(SALIENT_SOURCE_DIR) + "/tests/data/batch";

// A fresh folder under the system temp dir, unique per test process.
fs::path FreshDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("salient_batch_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// id → summary.json bytes of every completed run under `dir`.
std::map<std::string, std::string> Summaries(const fs::path& dir) {
  std::map<std::string, std::string> out;
  if (!fs::exists(dir / "runs")) return out;
  for (const auto& e : fs::directory_iterator(dir / "runs")) {
    const fs::path s = e.path() / "summary.json";
    if (fs::exists(s)) out[e.path().filename().string()] = ReadFile(s.string());
  }
  return out;
}

BatchReport RunSweepInto(const Sweep& sweep, const fs::path& out, int threads, int shard = 1,
                         int shards = 1, bool retry_failed = false) {
  BatchOptions o;
  o.out_dir = out.string();
  o.threads = threads;
  o.shard_index = shard;
  o.shard_count = shards;
  o.retry_failed = retry_failed;
  return RunBatch(sweep, o);
}

// tiny.yaml: 2 maps × {none, optimized k=1, manual} × 2 seeds + one run on
// a broken plan = 13 runs.
TEST(BatchRunTest, ThreadCountAndShardsGiveIdenticalBytes) {
  const Sweep sweep = LoadSweep(kData + "/tiny.yaml");
  ASSERT_EQ(sweep.runs.size(), 13u);
  const fs::path root = FreshDir("determinism");
  const BatchReport j1 = RunSweepInto(sweep, root / "j1", 1);
  const BatchReport j2 = RunSweepInto(sweep, root / "j2", 2);
  const BatchReport s1 = RunSweepInto(sweep, root / "shards", 1, 1, 2);
  const BatchReport s2 = RunSweepInto(sweep, root / "shards", 1, 2, 2);

  EXPECT_EQ(j1.selected, 13);
  EXPECT_EQ(j1.ok + j1.diverged, 12);
  EXPECT_EQ(j1.failed, 1);  // the broken plan, recorded without stopping the sweep
  EXPECT_EQ(j2.ok + j2.diverged, 12);
  EXPECT_EQ(s1.selected, 7);
  EXPECT_EQ(s2.selected, 6);
  EXPECT_EQ(s1.skipped_complete + s2.skipped_complete, 0);

  const auto a = Summaries(root / "j1"), b = Summaries(root / "j2"), c = Summaries(root / "shards");
  ASSERT_EQ(a.size(), 12u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
  for (const auto& [id, text] : a) {
    // No timing or host data inside the deterministic summary.
    EXPECT_THAT(text, ::testing::Not(::testing::HasSubstr("seconds"))) << id;
    EXPECT_THAT(text, ::testing::Not(::testing::HasSubstr("host"))) << id;
    EXPECT_TRUE(fs::exists(root / "j1" / "runs" / id / "config.json"));
    EXPECT_TRUE(fs::exists(root / "j1" / "runs" / id / "run.json"));
  }

  const AggregateResult ga = AggregateBatch((root / "j1").string());
  const AggregateResult gb = AggregateBatch((root / "j2").string());
  const AggregateResult gc = AggregateBatch((root / "shards").string());
  EXPECT_EQ(ga.runs_csv, gb.runs_csv);
  EXPECT_EQ(ga.runs_csv, gc.runs_csv);
  EXPECT_EQ(ga.groups_csv, gb.groups_csv);
  EXPECT_EQ(ga.groups_csv, gc.groups_csv);
  EXPECT_EQ(ReadFile((root / "j1/aggregate/groups.csv").string()), ga.groups_csv);
  for (const char* png : {"ate_box.png", "det_box.png", "success.png"}) {
    EXPECT_TRUE(fs::exists(root / "j1/aggregate" / png)) << png;
    EXPECT_EQ(ReadFile((root / "j1/aggregate" / png).string()),
              ReadFile((root / "shards/aggregate" / png).string()))
        << png;
  }
  fs::remove_all(root);
}

TEST(BatchRunTest, FailuresAreRecordedAndPairedSeedsHold) {
  const Sweep sweep = LoadSweep(kData + "/tiny.yaml");
  const fs::path root = FreshDir("content");
  RunSweepInto(sweep, root, 2);

  // The broken plan: error.json with the stage, no summary.json.
  const RunSpec& bad = sweep.runs.back();
  ASSERT_EQ(bad.map.name, "bad_plan");
  const fs::path bad_dir = RunDir(root.string(), bad);
  EXPECT_FALSE(fs::exists(bad_dir / "summary.json"));
  const json err = json::parse(ReadFile((bad_dir / "error.json").string()));
  EXPECT_EQ(err["stage"], "load map");
  EXPECT_EQ(err["config_hash"], bad.config_hash);
  EXPECT_THAT(err["error"].get<std::string>(), ::testing::HasSubstr("bad_plan.yaml:7"));

  std::map<std::string, json> by_id;
  for (const RunSpec& r : sweep.runs) {
    if (r.map.name == "bad_plan") continue;
    by_id[r.id] = json::parse(ReadFile(RunDir(root.string(), r) + "/summary.json"));
  }
  for (const RunSpec& r : sweep.runs) {
    if (r.strategy.kind != StrategyKind::kOptimized) continue;
    const json& opt = by_id[r.id];
    EXPECT_EQ(opt["config_hash"], r.config_hash);
    EXPECT_EQ(opt["placement"]["num_cylinders"].get<int>(),
              static_cast<int>(opt["placement"]["cylinders"].size()));
    EXPECT_LE(opt["placement"]["num_cylinders"].get<int>(), 1);
    EXPECT_DOUBLE_EQ(opt["placement"]["surveyed_sigma_m"].get<double>(), 0.02);
    // Paired seeds: the optimized strategy's pre-run is exactly the "none"
    // run of the same map and seed.
    for (const RunSpec& n : sweep.runs) {
      if (n.strategy.kind != StrategyKind::kNone || n.map.name != r.map.name || n.seed != r.seed)
        continue;
      const json& none = by_id[n.id];
      EXPECT_EQ(opt["pre_run"]["ate"], none["ate"]) << r.id;
      EXPECT_EQ(opt["pre_run"]["det_pvv"], none["det_pvv"]) << r.id;
      EXPECT_EQ(opt["pre_run"]["simulation"], none["simulation"]) << r.id;
    }
  }
  for (const RunSpec& r : sweep.runs) {
    if (r.strategy.kind != StrategyKind::kManual) continue;
    const json& m = by_id[r.id];
    ASSERT_EQ(m["placement"]["cylinders"].size(), 1u);
    EXPECT_DOUBLE_EQ(m["placement"]["cylinders"][0][0].get<double>(), 3.0);
    EXPECT_EQ(m["status"], m["diverged"].get<bool>() ? "diverged" : "ok");
  }

  // Aggregate: one row per run, groups in order of first appearance, the
  // broken plan's group at 0 % success, paired columns against "none".
  const AggregateResult agg = AggregateBatch(root.string());
  ASSERT_EQ(agg.runs.size(), 13u);
  ASSERT_EQ(agg.groups.size(), 7u);
  EXPECT_EQ(agg.groups[0].strategy, "none");
  EXPECT_EQ(agg.groups[1].strategy, "optimized-k1");
  EXPECT_EQ(agg.groups[6].map, "bad_plan");
  EXPECT_EQ(agg.groups[6].failed, 1);
  EXPECT_DOUBLE_EQ(agg.groups[6].success_rate, 0.0);
  EXPECT_EQ(agg.runs.back().status, "failed");
  EXPECT_THAT(agg.runs.back().error, ::testing::HasSubstr("load map: "));
  std::istringstream lines(agg.groups_csv);
  std::string header, none_row, opt_row;
  std::getline(lines, header);
  std::getline(lines, none_row);
  std::getline(lines, opt_row);
  EXPECT_THAT(header, ::testing::StartsWith("map,strategy,sensor,n_runs,n_ok"));
  EXPECT_THAT(header, ::testing::HasSubstr("ate_rmse_m_rmse,ate_rmse_m_mean,ate_rmse_m_median"));
  EXPECT_THAT(header, ::testing::HasSubstr("vs_none_det_change"));
  EXPECT_THAT(opt_row, ::testing::StartsWith("two_rooms,optimized-k1,"));
  // 14 lines: header + 13 runs.
  EXPECT_EQ(std::count(agg.runs_csv.begin(), agg.runs_csv.end(), '\n'), 14);
  fs::remove_all(root);
}

TEST(BatchRunTest, RerunFinishesOnlyMissingRuns) {
  const Sweep sweep = LoadSweep(kData + "/tiny.yaml");
  const fs::path root = FreshDir("resume");
  RunSweepInto(sweep, root / "ref", 2);
  const auto reference = Summaries(root / "ref");
  fs::copy(root / "ref", root / "partial", fs::copy_options::recursive);

  // Take out three runs the way a kill would leave them: no summary, or a
  // torn one (a kill cannot tear an atomic write, but a foreign file can be
  // anything).
  const fs::path p = root / "partial";
  fs::remove(fs::path(RunDir(p.string(), sweep.runs[0])) / "summary.json");
  fs::remove_all(RunDir(p.string(), sweep.runs[5]));
  WriteFileAtomic(RunDir(p.string(), sweep.runs[9]) + "/summary.json", "{\"config_hash\": ");
  std::map<std::string, fs::file_time_type> stamps;
  for (const RunSpec& r : sweep.runs) {
    const fs::path s = fs::path(RunDir(p.string(), r)) / "summary.json";
    if (r.index != 0 && r.index != 5 && r.index != 9 && fs::exists(s)) {
      stamps[r.id] = fs::last_write_time(s);
    }
  }
  ASSERT_EQ(stamps.size(), 9u);

  const BatchReport again = RunSweepInto(sweep, p, 2);
  EXPECT_EQ(again.skipped_complete, 9);
  EXPECT_EQ(again.skipped_failed, 1);
  EXPECT_EQ(again.ok + again.diverged, 3);
  EXPECT_EQ(again.failed, 0);
  EXPECT_EQ(Summaries(p), reference);
  for (const auto& [id, t] : stamps) {
    EXPECT_EQ(fs::last_write_time(p / "runs" / id / "summary.json"), t) << id;
  }

  // Complete now: nothing runs; --retry-failed reruns only the failed run.
  const BatchReport idle = RunSweepInto(sweep, p, 2);
  EXPECT_EQ(idle.skipped_complete, 12);
  EXPECT_EQ(idle.ok + idle.diverged + idle.failed, 0);
  const BatchReport retry = RunSweepInto(sweep, p, 2, 1, 1, true);
  EXPECT_EQ(retry.skipped_complete, 12);
  EXPECT_EQ(retry.failed, 1);
  fs::remove_all(root);
}

// Runs the CLI with `args`, returns its pid (stdout/stderr to `log`).
pid_t Spawn(const std::vector<std::string>& args, const std::string& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

TEST(BatchCliTest, KilledSweepResumesWithTheMissingRunsOnly) {
  const std::string cli = SALIENT_CLI;
  ASSERT_TRUE(fs::exists(cli)) << "build the salient CLI first: " << cli;
  const fs::path root = FreshDir("kill");
  // Longer runs than tiny.yaml so that the kill lands mid-sweep.
  const std::string sweep_file = (root / "kill.yaml").string();
  WriteFileAtomic(sweep_file, "salient_sweep: 1\nname: kill\nmaps: [" +
                                  std::string(SALIENT_SOURCE_DIR) +
                                  "/maps/office.yaml]\nstrategies: [none, {random: 1}]\n"
                                  "seeds: {first: 1, count: 5}\nsimulation: {duration_s: 120}\n");
  const Sweep sweep = LoadSweep(sweep_file);
  ASSERT_EQ(sweep.runs.size(), 10u);
  const fs::path out = root / "out";

  const pid_t pid = Spawn({cli, "batch", "run", sweep_file, "-j", "1", "--out", out.string()},
                          (root / "first.log").string());
  ASSERT_GT(pid, 0);
  // Kill (SIGKILL: no cleanup) as soon as two runs are complete.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (Summaries(out).size() < 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before the kill";
  const auto before = Summaries(out);
  ASSERT_GE(before.size(), 2u);
  ASSERT_LT(before.size(), 10u);

  // Rerun: exactly the missing runs are done.
  const std::string cmd = cli + " -q batch run " + sweep_file + " -j 2 --out " + out.string();
  FILE* f = popen(cmd.c_str(), "r");
  ASSERT_NE(f, nullptr);
  char line[1024] = {0};
  std::string text;
  while (std::fgets(line, sizeof(line), f)) text += line;
  ASSERT_EQ(pclose(f), 0) << text;
  int selected = 0, total = 0, complete = 0, ran = 0;
  ASSERT_EQ(
      std::sscanf(text.c_str(), "batch kill: %d of %d runs selected; %d already complete, %d ran",
                  &selected, &total, &complete, &ran),
      4)
      << text;
  EXPECT_EQ(complete, static_cast<int>(before.size()));
  EXPECT_EQ(ran, 10 - complete);
  const auto after = Summaries(out);
  ASSERT_EQ(after.size(), 10u);
  for (const auto& [id, bytes] : before) EXPECT_EQ(after.at(id), bytes) << id;

  // Same bytes as an uninterrupted run of the same binary.
  const std::string ref = cli + " -q batch run " + sweep_file + " -j 2 --out " +
                          (root / "ref").string() + " > /dev/null";
  ASSERT_EQ(std::system(ref.c_str()), 0);
  EXPECT_EQ(Summaries(root / "ref"), after);
  fs::remove_all(root);
}

}  // namespace
}  // namespace salient
