// The dataset workflow and dataset.csv: written and read back; made in checkpointed chunks,
// resumed, the same rows as one build.
#include "workflows/dataset.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "studies/dataset_file.h"
#include "tests/workflows/test_studies.h"

namespace throwcam {
namespace {

namespace fs = std::filesystem;

Study PredictionStudy() {
  // The paper's scene with a small prediction section (60 + 20 throws).
  return PaperScene(10,
                    "prediction:\n  throws: 60\n  test_sets: [20]\n  sensor: analytic\n"
                    "  cameras: [C1, C3, C4]\n");
}

TEST(Dataset, CsvReadsBackToTheSameThrows) {
  const Study study = PredictionStudy();
  const DatasetBuild build = BuildDataset(study, SensorKind::kAnalytic, 0, -1, 2);
  ASSERT_EQ(build.data.samples.size(), 80u);
  EXPECT_EQ(build.counts.train + build.counts.validation, 60);
  EXPECT_EQ(build.counts.validation, 6);  // validation_fraction 0.1
  const fs::path file = fs::temp_directory_path() / ("dataset_" + std::to_string(getpid()) + ".csv");
  std::ofstream(file) << DatasetCsv(build.data);
  const PredictionDataset back = ReadDataset(file, study);
  fs::remove(file);
  ASSERT_EQ(back.samples.size(), build.data.samples.size());
  for (size_t i = 0; i < back.samples.size(); ++i) {
    const PredictionSample& a = build.data.samples[i];
    const PredictionSample& b = back.samples[i];
    EXPECT_EQ(a.throw_index, b.throw_index);
    EXPECT_EQ(a.split, b.split);
    for (size_t k = 0; k < a.observed.position_m.size(); ++k) {
      EXPECT_LT((a.observed.position_m[k] - b.observed.position_m[k]).norm(), 1e-9);
      EXPECT_NEAR(a.observed.sigma_m[k], b.observed.sigma_m[k], 1e-9);  // 6 decimals in mm
      EXPECT_NEAR(a.observed.t_s[k], b.observed.t_s[k], 1e-9);
    }
    for (size_t k = 0; k < a.future_m.size(); ++k) {
      EXPECT_LT((a.future_m[k] - b.future_m[k]).norm(), 1e-9);
    }
  }
}

TEST(Dataset, CheckpointedChunksGiveTheRowsOfOneBuild) {
  const Study study = PredictionStudy();
  const std::string whole =
      DatasetCsv(BuildDataset(study, SensorKind::kAnalytic, 0, -1, 1).data, false);
  const fs::path checkpoint =
      fs::temp_directory_path() / ("dataset_checkpoint_" + std::to_string(getpid()));
  DatasetOptions options;
  options.checkpoint_every = 25;
  options.checkpoint = checkpoint;
  std::string rows;
  const DatasetSummary first =
      MakeDataset(study, options, [&](const std::string& r) { rows += r; });
  EXPECT_EQ(rows, whole);
  EXPECT_EQ(first.reused_chunks, 0);
  EXPECT_FALSE(fs::exists(checkpoint)) << "a finished run leaves no checkpoint";
  EXPECT_EQ(first.cameras, (std::vector<std::string>{"C1", "C3", "C4"}));
}

}  // namespace
}  // namespace throwcam
