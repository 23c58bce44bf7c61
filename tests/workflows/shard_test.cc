#include "workflows/shard.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "tests/workflows/test_studies.h"

namespace throwcam {
namespace {

namespace fs = std::filesystem;

std::string ShardError(const std::string& text) {
  try {
    ParseShard(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Shard, ParsesIOfNAndRefusesAnythingElse) {
  EXPECT_FALSE(ParseShard("").split());
  const ShardSpec s = ParseShard("2/5");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 5);
  EXPECT_EQ(s.FolderName("observe"), "observe-shard-2-of-5");
  for (const char* bad : {"5/5", "-1/5", "1/0", "1", "/5", "1/", "1/2/3", "a/b", " 1/2", "1/2000000",
                          "99999999999999/1"}) {
    EXPECT_EQ(ShardError(bad),
              std::string("--shard: give i/N with 0 <= i < N <= 1000000, found '") + bad + "'")
        << bad;
  }
}

// The N blocks tile the items in order, each item once, and differ in size by one at most.
TEST(Shard, BlocksTileTheItems) {
  for (std::int64_t items : {1, 7, 50, 4000, 1000003}) {
    for (int count : {1, 2, 3, 7}) {
      if (count > items) continue;
      std::int64_t next = 0, smallest = items, largest = 0;
      for (int i = 0; i < count; ++i) {
        const auto [first, last] = ShardSpec{i, count}.Block(items);
        EXPECT_EQ(first, next);
        smallest = std::min(smallest, last - first);
        largest = std::max(largest, last - first);
        next = last;
      }
      EXPECT_EQ(next, items);
      EXPECT_LE(largest - smallest, 1);
    }
  }
  EXPECT_THROW(CheckShardItems({0, 4}, 3, "poses"), InputError);
  EXPECT_NO_THROW(CheckShardItems({0, 3}, 3, "poses"));
}

class ShardSetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("throwcam_shard_" + std::to_string(getpid()));
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path Make(const std::string& name, const ShardInfo& info, const std::string& study) {
    const fs::path dir = root_ / name;
    fs::create_directories(dir);
    std::ofstream(dir / "shard.yaml") << ShardInfoYaml(info);
    std::ofstream(dir / "study.resolved.yaml") << study;
    std::ofstream(dir / "rows.csv") << "a,b\n" << info.shard_index << ",x\n";
    return dir;
  }
  std::string Error(const std::vector<fs::path>& folders) {
    try {
      ReadShardSet(folders);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path root_;
};

TEST_F(ShardSetTest, JoinsAWholeSplitAndNamesTheFolderThatBreaksIt) {
  const std::string study = ResolvedStudyYaml(PaperScene(3));
  const ShardInfo info0{"observe", 0, 2, 3, "sensor=image; cameras=C1", 2};
  ShardInfo info1 = info0;
  info1.shard_index = 1;
  info1.threads = 1;  // not compared
  const fs::path s0 = Make("s0", info0, study), s1 = Make("s1", info1, study);
  const ShardSet set = ReadShardSet({s1, s0});
  ASSERT_EQ(set.folders.size(), 2u);
  EXPECT_EQ(set.folders[0], s0);
  EXPECT_EQ(set.info.threads, 2);  // shard 0's
  EXPECT_EQ(set.Option("cameras"), "C1");
  EXPECT_EQ(set.Option("sensor"), "image");
  EXPECT_THROW(set.Option("spacing_mm"), InputError);
  EXPECT_THROW(set.IntegerOption("sensor"), InputError);
  EXPECT_NO_THROW(set.RequireOptions("sensor=image; cameras=C1"));
  EXPECT_THROW(set.RequireOptions("sensor=image; cameras=C1,C2"), InputError);
  std::ostringstream joined;
  EXPECT_EQ(JoinShardCsv(set, "rows.csv", joined), "a,b");
  EXPECT_EQ(joined.str(), "a,b\n0,x\n1,x\n");

  EXPECT_NE(Error({s0, s0}).find("shard 0 given twice"), std::string::npos);
  EXPECT_NE(Error({s1}).find("shard 0 of 2 is missing"), std::string::npos);
  ShardInfo other = info1;
  other.options = "sensor=analytic; cameras=C1";
  EXPECT_NE(Error({s0, Make("o", other, study)}).find("o: this shard is of another split"),
            std::string::npos);
  other = info1;
  other.command = "dataset";
  EXPECT_NE(Error({s0, Make("d", other, study)}).find("of throwcam dataset, the first of observe"),
            std::string::npos);
  EXPECT_NE(Error({s0, Make("a", info1, study + "# another\n")}).find("ran another study"),
            std::string::npos);
  EXPECT_NE(Error({root_}).find("no shard.yaml here"), std::string::npos);
  std::ofstream(s1 / "shard.yaml") << "command: observe\nshard_index: 3\nshard_count: 2\nitems: 3\n";
  EXPECT_NE(Error({s0, s1}).find("shard.yaml:2:14: shard_index must be less than shard_count"),
            std::string::npos)
      << Error({s0, s1});
  std::ofstream(s1 / "shard.yaml") << "command: observe\nshard_index: 1\nshard_count: 2\n";
  EXPECT_NE(Error({s0, s1}).find("items"), std::string::npos) << Error({s0, s1});
}

}  // namespace
}  // namespace throwcam
