// The checkpoint folder: stamped with the study, kept for the same study's resume, removed
// when the run ends, done or failed.
#include "workflows/checkpoint.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "studies/study_error.h"

namespace throwcam {
namespace {

namespace fs = std::filesystem;

TEST(Checkpoint, ResumesTheSameStudyAndIsGoneWhenTheRunEndsEvenByAnError) {
  const fs::path dir = fs::temp_directory_path() / ("checkpoint_" + std::to_string(getpid()));
  fs::remove_all(dir);
  {
    CheckpointDir first(dir, "study A", false);
    EXPECT_FALSE(first.resumed());
    std::ofstream(dir / "part") << "done";
    // A kill would leave it; simulate one by copying it aside before the run ends.
    fs::copy(dir, dir.string() + ".kept", fs::copy_options::recursive);
  }
  EXPECT_FALSE(fs::exists(dir));
  fs::rename(dir.string() + ".kept", dir);
  EXPECT_THROW(CheckpointDir(dir, "study B", true), InputError);
  EXPECT_TRUE(fs::exists(dir / "part")) << "another study's checkpoint is left alone";
  try {
    CheckpointDir resumed(dir, "study A", true);
    EXPECT_TRUE(resumed.resumed());
    EXPECT_TRUE(fs::exists(dir / "part"));
    throw std::runtime_error("the run fails");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(dir)) << "a failed run leaves no checkpoint";
  CheckpointDir none(fs::path(), "study A", false);
  EXPECT_FALSE(none.enabled());
}

}  // namespace
}  // namespace throwcam
