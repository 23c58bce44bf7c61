// The layers of docs/architecture.md, enforced: what each library folder's files include, and
// what each library target links.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// Each library folder and the project folders its files may include.
const std::map<std::string, std::set<std::string>> kAllowed = {
    {"core", {"core"}},
    {"dynamics", {"core", "dynamics"}},
    {"world", {"core", "world"}},
    {"imaging", {"core", "world", "imaging"}},
    {"prediction", {"core", "dynamics", "world", "imaging", "prediction"}},
    // The catch objective flies the throw with the online estimator's flight model.
    {"planner", {"core", "dynamics", "world", "imaging", "prediction", "planner"}},
    {"studies", {"core", "dynamics", "world", "imaging", "planner", "prediction", "studies"}},
    {"workflows",
     {"core", "dynamics", "world", "imaging", "planner", "prediction", "studies", "workflows"}},
};
const std::set<std::string> kProjectFolders = {
    "core",    "dynamics", "world", "imaging", "planner", "prediction", "studies",
    "workflows", "app",    "python", "tests",  "bench",   "fuzz"};

struct Include {
  std::string file;
  int line = 0;
  std::string target;  // what is included, as written
};

// What `#include <x>` or `#include "x"` names on this line; empty for other lines.
std::string IncludedBy(const std::string& line) {
  size_t at = line.find_first_not_of(" \t");
  if (at == std::string::npos || line[at] != '#') return "";
  at = line.find_first_not_of(" \t", at + 1);
  if (at == std::string::npos || line.compare(at, 7, "include") != 0) return "";
  const size_t open = line.find_first_of("<\"", at + 7);
  if (open == std::string::npos) return "";
  const size_t close = line.find_first_of(">\"", open + 1);
  return close == std::string::npos ? "" : line.substr(open + 1, close - open - 1);
}

std::vector<Include> IncludesOf(const fs::path& folder) {
  std::vector<Include> out;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".h" && ext != ".cc") continue;
    std::ifstream in(entry.path());
    int number = 0;
    for (std::string line; std::getline(in, line);) {
      ++number;
      const std::string target = IncludedBy(line);
      if (!target.empty()) out.push_back({entry.path().string(), number, target});
    }
  }
  return out;
}

TEST(Architecture, LibrariesIncludeOnlyTheLayersBelowThemAndNoCliOrJson) {
  int checked = 0;
  for (const auto& [folder, allowed] : kAllowed) {
    for (const Include& inc : IncludesOf(fs::path(THROWCAM_SOURCE_DIR) / folder)) {
      ++checked;
      const std::string where = inc.file + ":" + std::to_string(inc.line) + ": " + inc.target;
      EXPECT_EQ(inc.target.rfind("CLI/", 0), std::string::npos) << where;
      EXPECT_EQ(inc.target.rfind("nlohmann/", 0), std::string::npos) << where;
      EXPECT_EQ(inc.target.rfind("pybind11/", 0), std::string::npos) << where;
      const std::string top = inc.target.substr(0, inc.target.find('/'));
      if (kProjectFolders.count(top)) {
        EXPECT_TRUE(allowed.count(top)) << where;
      }
      // LibTorch stays inside the Bi-LSTM's one file.
      if (inc.target.rfind("torch/", 0) == 0) {
        EXPECT_EQ(fs::path(inc.file).filename(), "bilstm.cc") << where;
      }
    }
  }
  EXPECT_GT(checked, 200);
}

// No shell anywhere: another program runs with an argument vector (app/spawn.h), so that no
// path (`--out "runs/it's a $test"`) can be read as shell syntax.
TEST(Architecture, NothingRunsAShell) {
  int files = 0;
  for (const std::string folder : {"core", "dynamics", "world", "imaging", "planner",
                                   "prediction", "studies", "workflows", "app", "python"}) {
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(THROWCAM_SOURCE_DIR) / folder)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".h" && ext != ".cc" && ext != ".py") continue;
      ++files;
      std::ifstream in(entry.path());
      int number = 0;
      for (std::string line; std::getline(in, line);) {
        ++number;
        const std::string where = entry.path().string() + ":" + std::to_string(number);
        for (const char* call : {"system(", "popen(", "os.system", "shell=True"}) {
          EXPECT_EQ(line.find(call), std::string::npos) << where << ": " << line;
        }
      }
    }
  }
  EXPECT_GT(files, 200);
}

std::map<std::string, std::string> LinkLists() {
  std::ifstream in(THROWCAM_LINKS_FILE);
  std::map<std::string, std::string> out;
  for (std::string line; std::getline(in, line);) {
    const size_t colon = line.find(':');
    if (colon != std::string::npos) out[line.substr(0, colon)] = line.substr(colon + 1);
  }
  return out;
}

TEST(Architecture, LibraryTargetsLinkNoCliJsonOrApp) {
  const std::map<std::string, std::string> links = LinkLists();
  ASSERT_EQ(links.size(), 12u) << "library_links.txt lists every library target and the app's";
  for (const auto& [target, list] : links) {
    if (target == "app" || target == "throwcam") continue;  // the command line is theirs
    EXPECT_EQ(list.find("CLI11"), std::string::npos) << target << ":" << list;
    EXPECT_EQ(list.find("nlohmann"), std::string::npos) << target << ":" << list;
    EXPECT_EQ(list.find("pybind11"), std::string::npos) << target << ":" << list;
  }
  // Each links only layers below it (and LibTorch only where the Bi-LSTM is).
  const std::map<std::string, std::vector<std::string>> forbidden = {
      {"dynamics", {"world", "imaging", "planner", "prediction", "studies", "workflows"}},
      {"world", {"dynamics", "imaging", "planner", "prediction", "studies", "workflows", "opencv"}},
      {"imaging", {"dynamics", "planner", "prediction", "studies", "workflows"}},
      {"planner", {"prediction_bilstm", "studies", "workflows", "torch"}},
      {"prediction", {"planner", "studies", "workflows", "torch"}},
      {"studies", {"workflows", "prediction_bilstm", "torch"}},
      {"workflows", {"prediction_bilstm", "workflows_prediction", "torch"}},
      // Every command but the prediction commands starts without LibTorch.
      {"app", {"prediction_bilstm", "workflows_prediction", "torch"}},
      {"throwcam", {"prediction_bilstm", "workflows_prediction", "torch"}},
  };
  for (const auto& [target, names] : forbidden) {
    for (const std::string& name : names) {
      EXPECT_EQ(links.at(target).find("throwcam::" + name), std::string::npos)
          << target << " links " << name << ":" << links.at(target);
    }
  }
  EXPECT_EQ(links.at("prediction").find("torch"), std::string::npos);
  EXPECT_EQ(links.at("app").find("torch"), std::string::npos);
  EXPECT_EQ(links.at("throwcam").find("torch"), std::string::npos);
  // OpenCV's image codecs, and their 120 libraries, only in their module
  // (studies/image_codecs.h).
  for (const auto& [target, list] : links) {
    EXPECT_EQ(list.find("imgcodecs"), std::string::npos) << target << ":" << list;
  }
}

}  // namespace
