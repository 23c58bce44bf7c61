// Running the throwcam executable as a user would, for the command-line tests.
#pragma once

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/ideal_rig.h"

namespace throwcam_cli {

namespace fs = std::filesystem;

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string ReadFile(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A file of the source tree (test data, the paper's studies), by its path from the top.
inline std::string ReadSourceFile(const std::string& relative) {
  return ReadFile(std::string(THROWCAM_SOURCE_DIR) + "/" + relative);
}

// Runs throwcam with `environment` (NAME=value ..., for the shell) set for it alone.
inline RunResult RunThrowcamWith(const std::string& environment, const std::string& arguments) {
  const fs::path dir = fs::temp_directory_path() / ("throwcam_cli_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string command = environment + " " + std::string(THROWCAM_EXE) + " " + arguments +
                              " >" + (dir / "out").string() + " 2>" + (dir / "err").string();
  const int status = std::system(command.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadFile(dir / "out");
  r.err = ReadFile(dir / "err");
  return r;
}
inline RunResult RunThrowcam(const std::string& arguments) { return RunThrowcamWith("", arguments); }

// RunThrowcam in a child process of its own, so that the peak resident memory of what it ran
// (getrusage of its children, in KiB) is this run's alone.
inline RunResult RunThrowcamMeasured(const std::string& arguments, long* peak_rss_kb) {
  const fs::path dir = fs::temp_directory_path() / ("throwcam_rss_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const pid_t child = fork();
  if (child == 0) {
    const RunResult r = RunThrowcam(arguments);
    rusage usage{};
    getrusage(RUSAGE_CHILDREN, &usage);
    std::ofstream(dir / "rss") << usage.ru_maxrss;
    std::ofstream(dir / "out") << r.out;
    std::ofstream(dir / "err") << r.err;
    _exit(r.exit_code);
  }
  int status = 0;
  waitpid(child, &status, 0);
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadFile(dir / "out");
  r.err = ReadFile(dir / "err");
  *peak_rss_kb = std::stol("0" + ReadFile(dir / "rss"));
  return r;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    work_ = fs::temp_directory_path() /
            ("throwcam_cli_test_" + std::to_string(getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(work_);
    fs::create_directories(work_);
  }
  void TearDown() override { fs::remove_all(work_); }
  std::string PaperScene() const {
    return std::string(THROWCAM_SOURCE_DIR) + "/studies/paper/scene.yaml";
  }
  fs::path work_;
};

// The paper scene's text, its lab (plant_file) named by its absolute path so that the text
// loads from anywhere; with the ideal rig unless `real_rig` (the scene's own, the IDS cameras').
inline std::string PaperSceneText(bool real_rig = false) {
  std::string text = ReadSourceFile("studies/paper/scene.yaml");
  const std::string from = "plant_file: lab.yaml";
  text.replace(text.find(from), from.size(),
               "plant_file: " + std::string(THROWCAM_SOURCE_DIR) + "/studies/paper/lab.yaml");
  return real_rig ? text : throwcam::WithIdealRig(text);
}

// The paper scene with fewer throws, for quick end-to-end runs.
inline std::string SmallScene(const fs::path& dir, int throws, bool real_rig = false) {
  std::string text = PaperSceneText(real_rig);
  text.replace(text.find("throws: 50"), 10, "throws: " + std::to_string(throws));
  const fs::path path = dir / "small.yaml";
  std::ofstream(path) << text;
  return path.string();
}

inline std::vector<std::vector<std::string>> ReadCsv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(ReadFile(p));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> row;
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) row.push_back(f);
    rows.push_back(row);
  }
  return rows;
}


// Runs throwcam with `arguments` in the background and kill -9s it as soon as `ready()` holds
// (polled every 10 ms, for 60 s at most), then gives the kill 0.2 s to land. Returns whether
// `ready()` held; the run is killed either way.
inline bool RunThrowcamAndKillWhen(const std::string& arguments, const fs::path& dir,
                                   const std::function<bool()>& ready) {
  const std::string pid_file = (dir / "pid").string();
  if (std::system((std::string(THROWCAM_EXE) + " " + arguments + " >/dev/null 2>&1 & echo $! > " +
                   pid_file)
                      .c_str()) != 0) {
    return false;
  }
  const std::string text = ReadFile(pid_file);
  const std::string pid = text.substr(0, text.find('\n'));
  bool was_ready = false;
  for (int i = 0; i < 6000 && !(was_ready = ready()); ++i) usleep(10000);
  const int killed = std::system(("kill -9 " + pid).c_str());
  usleep(200000);
  return was_ready && killed == 0;
}

}  // namespace throwcam_cli
