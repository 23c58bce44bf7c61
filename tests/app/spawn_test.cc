// Other programs run without a shell (app/spawn.h): the report's gnuplot and git, with paths
// that a shell would misread, and the report itself into such a folder.
#include "app/spawn.h"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/app/cli_support.h"

namespace {

using namespace throwcam_cli;  // NOLINT(google-build-using-namespace): test helpers

// A folder name a shell command line would break on: a space, a quote and a `$`.
constexpr const char* kAwkwardName = "it's a $test";

// `text` as one word for the test's own shell (RunThrowcam runs through one).
std::string ShellWord(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

TEST_F(Cli, AProgramRunsWithItsArgumentsInItsFolderWithoutAShell) {
  const fs::path folder = work_ / kAwkwardName;
  fs::create_directories(folder);
  throwcam::ProgramRun run = throwcam::RunProgram({"pwd"}, folder, false);
  EXPECT_TRUE(run.started);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.out, fs::canonical(folder).string() + "\n");
  // Arguments reach it as they are: no globbing, no variables, no splitting.
  run = throwcam::RunProgram({"printf", "%s|", "$HOME", "*", "a b"}, {}, false);
  EXPECT_EQ(run.out, "$HOME|*|a b|");
  run = throwcam::RunProgram({"false"}, {}, false);
  EXPECT_TRUE(run.started);
  EXPECT_EQ(run.exit_code, 1);
  run = throwcam::RunProgram({"no-such-program-throwcam"}, {}, true);
  EXPECT_FALSE(run.started);
  // gnuplot writes its picture into that folder, as the report runs it.
  std::ofstream(folder / "p.gp") << "set terminal pngcairo size 64,48\nset output 'p.png'\nplot x\n";
  run = throwcam::RunProgram({"gnuplot", "p.gp"}, folder, false);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_GT(fs::file_size(folder / "p.png"), 0u);
}

TEST_F(Cli, TheReportWritesIntoAFolderWithAQuoteASpaceAndADollar) {
  const fs::path out = work_ / "runs" / kAwkwardName;
  const RunResult r =
      RunThrowcam("report --only drag --quiet --studies " +
                  ShellWord(std::string(THROWCAM_SOURCE_DIR) + "/studies/paper") + " --out " +
                  ShellWord(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "README.md"));
  EXPECT_TRUE(fs::exists(out / "drag" / "drag.md"));
  EXPECT_NE(ReadFile(out / "README.md").find("Source commit: `"), std::string::npos);
}

}  // namespace
