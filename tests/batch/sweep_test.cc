#include "salient/batch/sweep.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>

#include "salient/io/atomic_file.h"
#include "salient/io/error.h"

namespace salient {
namespace {

namespace fs = std::filesystem;

const std::string kData = std::string(SALIENT_SOURCE_DIR) + "/tests/data/batch";

// A sweep text whose relative map paths resolve in tests/data/batch.
Sweep Parse(const std::string& text) { return ParseSweep(text, kData + "/inline.yaml"); }

TEST(Fnv1a64Test, MatchesReferenceVectors) {
  // Reference values of the FNV-1a 64-bit hash (Fowler–Noll–Vo test suite).
  EXPECT_EQ(Fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(Fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(Fnv1a64("foobar"), 0x85944171f73967e8ULL);
  EXPECT_EQ(HashHex(0xaf63dc4c8601ec8cULL), "af63dc4c8601ec8c");
  EXPECT_EQ(HashHex(1), "0000000000000001");
}

TEST(SweepTest, ExpandsTheCartesianGridInOrder) {
  const Sweep s = Parse(R"(
salient_sweep: 1
name: grid
maps: [../plans/two_rooms.yaml, {path: l_room.yaml, name: ell}]
strategies:
  - none
  - optimized: [1, 2]
  - random: 3
  - manual: {name: posts, cylinders: [[1, 2, 0.1], [3, 0.5, 0.08]]}
sensors:
  active_sonars: [default, [0, 1, 2, 3]]
  beam_width_deg: [30, 20]
  noise_scale: 2
seeds: {first: 5, count: 3}
simulation: {duration_s: 45}
)");
  EXPECT_EQ(s.name, "grid");
  ASSERT_EQ(s.maps.size(), 2u);
  EXPECT_EQ(s.maps[0].name, "two_rooms");
  EXPECT_EQ(s.maps[1].name, "ell");
  EXPECT_NE(s.maps[0].content_hash, "unreadable");
  ASSERT_EQ(s.strategies.size(), 5u);
  EXPECT_EQ(s.strategies[1].Label(), "optimized-k1");
  EXPECT_EQ(s.strategies[2].Label(), "optimized-k2");
  EXPECT_EQ(s.strategies[3].Label(), "random-k3");
  EXPECT_EQ(s.strategies[4].Label(), "manual-posts");
  ASSERT_EQ(s.strategies[4].cylinders.size(), 2u);
  EXPECT_DOUBLE_EQ(s.strategies[4].cylinders[1].radius_m, 0.08);
  ASSERT_EQ(s.sensors.size(), 4u);
  EXPECT_FALSE(s.sensors[0].active_sonars.has_value());
  EXPECT_EQ(s.sensors[0].Label(), "sonars=default beam=30 noise=2 odom=1");
  EXPECT_EQ(s.sensors[3].Label(), "sonars=0,1,2,3 beam=20 noise=2 odom=1");
  EXPECT_THAT(s.seeds, ::testing::ElementsAre(5u, 6u, 7u));
  EXPECT_DOUBLE_EQ(s.settings.duration_s, 45.0);

  // 2 maps × 5 strategies × 4 sensor settings × 3 seeds, seeds innermost.
  ASSERT_EQ(s.runs.size(), 120u);
  for (size_t i = 0; i < s.runs.size(); ++i) EXPECT_EQ(s.runs[i].index, static_cast<int>(i));
  EXPECT_EQ(s.runs[0].seed, 5u);
  EXPECT_EQ(s.runs[1].seed, 6u);
  EXPECT_EQ(s.runs[3].sensor.Label(), s.sensors[1].Label());
  EXPECT_EQ(s.runs[12].strategy.Label(), "optimized-k1");
  EXPECT_EQ(s.runs[60].map.name, "ell");
  // Ids and hashes are unique; ids carry map, strategy and seed.
  std::set<std::string> ids, hashes;
  for (const RunSpec& r : s.runs) {
    ids.insert(r.id);
    hashes.insert(r.config_hash);
    EXPECT_EQ(r.config_hash.size(), 16u);
  }
  EXPECT_EQ(ids.size(), s.runs.size());
  EXPECT_EQ(hashes.size(), s.runs.size());
  EXPECT_THAT(s.runs[12].id, ::testing::StartsWith("two_rooms-optimized-k1-s5-"));
  EXPECT_EQ(s.runs[12].id.substr(s.runs[12].id.size() - 8), s.runs[12].config_hash.substr(0, 8));
}

TEST(SweepTest, HashIsTheFnvOfTheCanonicalConfig) {
  const Sweep s = Parse("salient_sweep: 1\nmaps: [l_room.yaml]\nseeds: [3]\n");
  ASSERT_EQ(s.runs.size(), 1u);
  const RunSpec& r = s.runs[0];
  EXPECT_EQ(r.config_hash, HashHex(Fnv1a64(r.config.dump())));
  EXPECT_EQ(r.config["seed"], 3);
  EXPECT_EQ(r.config["strategy"]["kind"], "none");
  EXPECT_TRUE(r.config["sensor"]["beam_width_deg"].is_null());
  // The map enters by its content, not by where the checkout lives.
  EXPECT_EQ(r.config["map"]["content_fnv1a64"], HashHex(Fnv1a64(ReadFile(kData + "/l_room.yaml"))));
  EXPECT_FALSE(r.config["map"].contains("file"));
}

TEST(SweepTest, IdsAndHashesDoNotDependOnManifestPosition) {
  const Sweep a = Parse("salient_sweep: 1\nmaps: [l_room.yaml]\nseeds: [1, 2]\n");
  const Sweep b = Parse(
      "salient_sweep: 1\nmaps: [../plans/two_rooms.yaml, l_room.yaml]\n"
      "strategies: [none, {random: 2}]\nseeds: [0, 1, 2]\n");
  for (const RunSpec& ra : a.runs) {
    const auto it = std::find_if(b.runs.begin(), b.runs.end(),
                                 [&](const RunSpec& rb) { return rb.id == ra.id; });
    ASSERT_NE(it, b.runs.end()) << ra.id;
    EXPECT_EQ(it->config_hash, ra.config_hash);
    EXPECT_NE(it->index, ra.index);
  }
}

TEST(SweepTest, EverySettingChangesTheHash) {
  const std::string base = "salient_sweep: 1\nmaps: [l_room.yaml]\nseeds: [1]\n";
  const std::string h = Parse(base).runs[0].config_hash;
  for (const std::string extra :
       {"simulation: {duration_s: 10}\n", "placement: {cylinder_radius_m: 0.12}\n",
        "placement: {surveyed_sigma_m: 0}\n", "metrics: {divergence_ate_m: 2}\n",
        "sensors: {beam_width_deg: 25}\n", "sensors: {noise_scale: 1.5}\n",
        "sensors: {odom_error_scale: 0}\n", "sensors: {active_sonars: [1, 2, 3]}\n",
        "strategies: [{optimized: 1}]\n"}) {
    EXPECT_NE(Parse(base + extra).runs[0].config_hash, h) << extra;
  }
  // Defaults spelt out give the same run.
  EXPECT_EQ(
      Parse(base + "sensors: {noise_scale: 1, beam_width_deg: default}\n").runs[0].config_hash, h);
}

TEST(SweepTest, MapContentEntersTheHash) {
  const fs::path dir = fs::temp_directory_path() / "salient_batch_sweep_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string plan = ReadFile(kData + "/l_room.yaml");
  WriteFileAtomic((dir / "m.yaml").string(), plan);
  const std::string sweep = "salient_sweep: 1\nmaps: [m.yaml]\n";
  const std::string h1 = ParseSweep(sweep, (dir / "s.yaml").string()).runs[0].config_hash;
  WriteFileAtomic((dir / "m.yaml").string(), plan + "# edited\n");
  const std::string h2 = ParseSweep(sweep, (dir / "s.yaml").string()).runs[0].config_hash;
  EXPECT_NE(h1, h2);
  // A missing map is not a parse error: its runs fail when executed.
  const Sweep missing =
      ParseSweep("salient_sweep: 1\nmaps: [nope.yaml]\n", (dir / "s.yaml").string());
  EXPECT_EQ(missing.runs[0].map.content_hash, "unreadable");
  fs::remove_all(dir);
}

TEST(SweepTest, ExplicitRunsFollowTheGridWithoutDuplicates) {
  const Sweep s = Parse(R"(
salient_sweep: 1
maps: [l_room.yaml]
seeds: [1, 2]
runs:
  - {map: l_room, seed: 2}
  - {map: l_room.yaml, seed: 9, strategy: {random: 2}, beam_width_deg: 25}
  - {map: bad_plan.yaml, seed: 1}
)");
  ASSERT_EQ(s.runs.size(), 4u);  // the first explicit run repeats grid run 1
  EXPECT_EQ(s.runs[2].seed, 9u);
  EXPECT_EQ(s.runs[2].strategy.Label(), "random-k2");
  ASSERT_TRUE(s.runs[2].sensor.beam_width_deg.has_value());
  EXPECT_DOUBLE_EQ(*s.runs[2].sensor.beam_width_deg, 25.0);
  EXPECT_EQ(s.runs[3].map.name, "bad_plan");
  EXPECT_EQ(s.runs[3].index, 3);
}

TEST(SweepTest, FixturesParse) {
  EXPECT_EQ(LoadSweep(kData + "/tiny.yaml").runs.size(), 13u);
  EXPECT_EQ(LoadSweep(kData + "/slurm_sweep.yaml").runs.size(), 8u);
  EXPECT_EQ(LoadSweep(kData + "/bench_sweep.yaml").runs.size(), 90u);
}

// Returns the message of the InputError `text` raises.
std::string ErrorOf(const std::string& text) {
  try {
    Parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SweepTest, RejectsBadInputWithFileLineAndKey) {
  EXPECT_THAT(ErrorOf("maps: [a.yaml]\n"), ::testing::HasSubstr("salient_sweep"));
  EXPECT_THAT(ErrorOf("salient_sweep: 1\nmaps: [l_room.yaml]\ncolour: red\n"),
              ::testing::HasSubstr("inline.yaml:3: colour: unknown key"));
  EXPECT_THAT(ErrorOf("salient_sweep: 1\nmaps: [l_room.yaml]\nstrategies: [best]\n"),
              ::testing::HasSubstr("strategies[0]"));
  EXPECT_THAT(ErrorOf("salient_sweep: 1\nmaps: [l_room.yaml]\nstrategies: [{optimized: 0}]\n"),
              ::testing::HasSubstr("strategies[0].optimized"));
  EXPECT_THAT(ErrorOf("salient_sweep: 1\nmaps: [l_room.yaml]\nseeds: [1, 1]\n"),
              ::testing::HasSubstr("duplicate seed"));
  EXPECT_THAT(ErrorOf("salient_sweep: 1\nmaps: [l_room.yaml, l_room.yaml]\n"),
              ::testing::HasSubstr("duplicate map name"));
  EXPECT_THAT(ErrorOf("salient_sweep: 1\nmaps: [l_room.yaml]\nsensors: {beam_width_deg: -3}\n"),
              ::testing::HasSubstr("sensors.beam_width_deg"));
  EXPECT_THAT(
      ErrorOf("salient_sweep: 1\nmaps: [l_room.yaml]\nplacement: {surveyed_sigma_m: -0.1}\n"),
      ::testing::HasSubstr("placement.surveyed_sigma_m"));
  EXPECT_THAT(ErrorOf("salient_sweep: 1\nmaps: []\n"), ::testing::HasSubstr("at least one map"));
  EXPECT_THAT(ErrorOf("salient_sweep: 1\nmaps: [l_room.yaml]\n"
                      "strategies: [{manual: {name: m, cylinders: [[1, 2]]}}]\n"),
              ::testing::HasSubstr("[x, y, radius]"));
  // 2 strategies × 2 beams × 30000 seeds = 120000 > kMaxRuns, refused before expansion.
  EXPECT_THAT(ErrorOf("salient_sweep: 1\nmaps: [l_room.yaml]\nstrategies: [none, {random: 1}]\n"
                      "sensors: {beam_width_deg: [20, 30]}\nseeds: {count: 30000}\n"),
              ::testing::HasSubstr("expands to 120000 runs"));
}

TEST(SelectRunsTest, ShardsPartitionTheManifest) {
  for (int n : {1, 2, 3, 7}) {
    std::vector<int> all;
    for (int i = 1; i <= n; ++i) {
      const std::vector<int> part = SelectRuns(20, i, n, std::nullopt);
      for (int k : part) EXPECT_EQ(k % n, i - 1);
      all.insert(all.end(), part.begin(), part.end());
    }
    std::sort(all.begin(), all.end());
    ASSERT_EQ(all.size(), 20u) << n;
    for (int k = 0; k < 20; ++k) EXPECT_EQ(all[k], k);
  }
  EXPECT_THAT(SelectRuns(20, 1, 1, 7), ::testing::ElementsAre(7));
  EXPECT_THROW(SelectRuns(20, 1, 1, 20), InputError);
  EXPECT_THROW(SelectRuns(20, 3, 2, std::nullopt), InputError);
}

TEST(SelectRunsTest, ParsesShardText) {
  int i = 0, n = 0;
  ParseShard("2/5", &i, &n);
  EXPECT_EQ(i, 2);
  EXPECT_EQ(n, 5);
  for (const char* bad : {"0/2", "3/2", "1", "a/b", "1/2x", "-1/2"}) {
    EXPECT_THROW(ParseShard(bad, &i, &n), InputError) << bad;
  }
}

}  // namespace
}  // namespace salient
