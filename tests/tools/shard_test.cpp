// Shards split a job into contiguous, balanced parts that cover it exactly once; a manifest
// survives a round trip and tells a whole file from a cut or changed one; per-frame figures of
// character shards add up to the whole crowd's.
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "retarget/scene/input_error.h"
#include "tests/support/scratch_folder.h"
#include "tools/file_checksum.h"
#include "tools/render_stats.h"
#include "tools/shard.h"
#include "tools/shard_manifest.h"

namespace crowd::tools {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
namespace fs = std::filesystem;

TEST(Shard, ParsesIndexCountAndHowItSplits) {
  const Shard shard = parse_shard("3/4", "characters");
  EXPECT_EQ(shard.index, 3);
  EXPECT_EQ(shard.count, 4);
  EXPECT_EQ(shard.by, ShardBy::Characters);
  EXPECT_EQ(parse_shard("0/1", "frames").by, ShardBy::Frames);
  EXPECT_EQ(parse_shard("9999/10000", "frames").index, 9999);
}

TEST(Shard, RefusesWhatIsNotAShardByName) {
  for (const char* bad : {"4/4", "-1/4", "1/0", "1", "a/b", "1/4x", "/4", "1/", "0/10001"})
    EXPECT_THAT([&] { (void)parse_shard(bad, "frames"); }, ThrowsMessage<retarget::InputError>(HasSubstr(std::string("--shard ") + bad)))
        << bad;
  EXPECT_THAT([] { (void)parse_shard("0/2", "rows"); },
              ThrowsMessage<retarget::InputError>(HasSubstr("--shard-by rows: expected frames or characters")));
}

TEST(Shard, PartsAreContiguousBalancedAndCoverTheJobOnce) {
  for (int total = 1; total <= 40; ++total)
    for (int count = 1; count <= total; ++count) {
      int next = 7;
      for (int index = 0; index < count; ++index) {
        const IndexRange part = shard_part({index, count, ShardBy::Frames}, 7, total);
        ASSERT_EQ(part.first, next) << total << " in " << count;
        ASSERT_GE(part.count, total / count);
        ASSERT_LE(part.count, total / count + 1);
        next += part.count;
      }
      ASSERT_EQ(next, 7 + total);
    }
  // A million characters over ten thousand shards: no overflow, a hundred each.
  const IndexRange last = shard_part({9999, 10000, ShardBy::Characters}, 0, 1000000);
  EXPECT_EQ(last.first, 999900);
  EXPECT_EQ(last.count, 100);
}

TEST(Shard, AsManyShardsAsItemsIsOneEachAndMoreIsRefused) {
  for (int i = 0; i < 5; ++i) EXPECT_EQ(shard_part({i, 5, ShardBy::Frames}, 0, 5).count, 1);
  EXPECT_THAT([] { (void)shard_part({0, 6, ShardBy::Frames}, 0, 5); },
              ThrowsMessage<retarget::InputError>(HasSubstr("the job has 5 frames, fewer than its shards; use at most 5")));
}

TEST(Shard, FolderNamesSortInShardOrder) {
  EXPECT_EQ(shard_folder_name(0, 1), "shard-0-of-1");
  EXPECT_EQ(shard_folder_name(3, 10), "shard-3-of-10");
  EXPECT_EQ(shard_folder_name(2, 11), "shard-02-of-11");
  EXPECT_EQ(shard_folder_name(99, 1000), "shard-099-of-1000");
}

TEST(FileChecksum, IsZlibsCrc32) {
  EXPECT_EQ(checksum_text(crc32_update(0, "123456789")), "cbf43926");  // the CRC-32 check value
  EXPECT_EQ(checksum_text(crc32_update(crc32_update(0, "12345"), "6789")), "cbf43926");
}

ShardManifest sample_manifest() {
  ShardManifest manifest;
  manifest.job = {{"scene", "default"}, {"frames", {0, 9}}, {"characters", 300}};
  manifest.shard = {1, 3, ShardBy::Frames};
  manifest.first_frame = 3;
  manifest.last_frame = 5;
  manifest.first_character = 0;
  manifest.characters = 300;
  return manifest;
}

TEST(ShardManifest, RoundTripsAndTellsWholeFilesFromCutOrChangedOnes) {
  const fs::path folder = crowd::test::scratch_folder();
  EXPECT_FALSE(read_shard_manifest(folder).has_value());
  std::ofstream(folder / "frame_00003.png", std::ios::binary) << "pixels";
  std::ofstream(folder / "stats.json", std::ios::binary) << "{}";
  write_shard_manifest(folder, sample_manifest(), {"frame_00003.png", "stats.json"});
  const auto read = read_shard_manifest(folder);
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->job, sample_manifest().job);
  EXPECT_EQ(read->shard.index, 1);
  EXPECT_EQ(read->shard.count, 3);
  EXPECT_EQ(read->first_frame, 3);
  EXPECT_EQ(read->last_frame, 5);
  ASSERT_EQ(read->files.size(), 2u);
  EXPECT_EQ(read->files[0].bytes, 6u);
  EXPECT_EQ(read->files[0].crc32, crc32_update(0, "pixels"));
  EXPECT_EQ(check_shard_files(folder, *read), "");

  std::ofstream(folder / "frame_00003.png", std::ios::binary) << "pixel";
  EXPECT_THAT(check_shard_files(folder, *read), HasSubstr("frame_00003.png: 5 bytes, the manifest says 6"));
  std::ofstream(folder / "frame_00003.png", std::ios::binary) << "pixelz";
  EXPECT_THAT(check_shard_files(folder, *read), HasSubstr("frame_00003.png: checksum"));
  fs::remove(folder / "frame_00003.png");
  EXPECT_THAT(check_shard_files(folder, *read), HasSubstr("frame_00003.png: missing"));
}

TEST(ShardManifest, RefusesWhatIsNotOneNamingTheField) {
  const fs::path folder = crowd::test::scratch_folder();
  const auto refuses = [&](const std::string& text, const std::string& message) {
    std::ofstream(folder / kManifestName, std::ios::binary) << text;
    EXPECT_THAT([&] { (void)read_shard_manifest(folder); }, ThrowsMessage<retarget::InputError>(HasSubstr(message))) << text;
  };
  refuses("{", "not a shard manifest (malformed JSON)");
  refuses(R"({"format": "something else"})", "format is not");
  const std::string head = R"({"format": "vectorcrowd-shard-manifest", "version": 1, "job": {}, )";
  refuses(R"({"format": "vectorcrowd-shard-manifest", "version": 2})", "manifest version 2, expected 1");
  refuses(head + R"("files": []})", "missing field \"shard\"");
  const std::string shard = R"("shard": {"index": 0, "count": 2, "by": "frames", "frames": [0, 3], "characters": [0, 5]}, )";
  refuses(head + R"("shard": {"index": 2, "count": 2, "by": "frames", "frames": [0, 3], "characters": [0, 5]}, "files": []})",
          "index 2 of 2 shards");
  refuses(head + shard + R"("files": [{"name": "../escape.png", "bytes": 1, "crc32": "00000000"}]})",
          "../escape.png is not a file name inside the shard's folder");
  refuses(head + shard + R"("files": [{"name": "a.png", "bytes": 1, "crc32": "xyz"}]})", "crc32 xyz is not eight hex digits");
  refuses(head + shard + R"("files": [{"name": "a.png", "bytes": "one", "crc32": "00000000"}]})",
          "field \"bytes\" has the wrong type");
}

TEST(RenderStats, FramesRoundTripThroughJsonAndCharacterPartsAddUp) {
  FrameStats a;
  a.frame = 4;
  a.wall_ms = 1.25;
  a.characters_drawn = 10;
  a.chains_solved = 20;
  a.mean_error = 0.1;
  a.max_error = 0.5;
  a.clamped_fraction = 0.25;
  a.missed = 1;
  FrameStats b = a;
  b.chains_solved = 60;
  b.mean_error = 0.3;
  b.max_error = 0.2;
  b.clamped_fraction = 0.5;
  b.missed = 2;
  const FrameStats back = frame_stats_from_json(to_json(b), "here");
  EXPECT_EQ(back.mean_error, b.mean_error);
  EXPECT_EQ(back.chains_solved, b.chains_solved);
  const FrameStats parts[] = {a, b};
  const FrameStats sum = combine_frame_parts(parts);
  EXPECT_EQ(sum.frame, 4);
  EXPECT_EQ(sum.characters_drawn, 20u);
  EXPECT_EQ(sum.chains_solved, 80u);
  EXPECT_EQ(sum.missed, 3u);
  EXPECT_DOUBLE_EQ(sum.mean_error, (0.1 * 20 + 0.3 * 60) / 80);
  EXPECT_DOUBLE_EQ(sum.clamped_fraction, (0.25 * 20 + 0.5 * 60) / 80);
  EXPECT_EQ(sum.max_error, 0.5);
  EXPECT_DOUBLE_EQ(sum.wall_ms, 2.5);
  nlohmann::json missing = to_json(a);
  missing.erase("chains_solved");
  EXPECT_THAT([&] { (void)frame_stats_from_json(missing, "s/stats.json: frames"); },
              ThrowsMessage<retarget::InputError>(HasSubstr("s/stats.json: frames: missing field \"chains_solved\"")));
}

}  // namespace
}  // namespace crowd::tools
