// Running the flotsam binary on the shipped cases, as a user would, for the case tests.
#pragma once
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "flotsam/io/scene.hpp"
#include "flotsam/run/validation.hpp"

namespace flotsam::testing_cases {

namespace fs = std::filesystem;

inline const fs::path kSource = FLOTSAM_SOURCE_DIR;

// Per process: two test runs on one machine (ctest -j, a sanitizer build beside a normal one) must
// not share output directories. Every case test writes under this one folder.
inline fs::path scratch_root() {
  return fs::temp_directory_path() / ("flotsam-cases-" + std::to_string(getpid()));
}

inline fs::path scratch_dir(const std::string& name) { return scratch_root() / name; }

// The case runs' outputs (up to hundreds of MB per suite run) are removed when every test of the
// process passed, and kept, with a line saying where, for a failure to be looked into.
class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    if (!fs::exists(scratch_root(), ec)) return;
    if (::testing::UnitTest::GetInstance()->Passed())
      fs::remove_all(scratch_root(), ec);
    else
      std::fprintf(stderr, "the failed run's outputs are kept in %s\n",
                   scratch_root().string().c_str());
  }
};

inline const bool kScratchCleanupRegistered =
    (::testing::AddGlobalTestEnvironment(new ScratchCleanup), true);

inline fs::path fresh_dir(const std::string& name) {
  const fs::path d = scratch_dir(name);
  fs::remove_all(d);
  fs::create_directories(d.parent_path());
  return d;
}

// Runs the flotsam binary; returns its exit code, with stderr captured in *err.
inline int run_flotsam(const std::string& args, std::string* err = nullptr) {
  fs::create_directories(scratch_root());
  const fs::path log = scratch_dir("stderr.txt");
  const std::string cmd = std::string(FLOTSAM_BINARY) + " " + args + " 2> " + log.string();
  const int status = std::system(cmd.c_str());
  if (err) {
    std::ifstream in(log);
    std::stringstream s;
    s << in.rdbuf();
    *err = s.str();
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a case with overrides into dir and scores it with the case's own metric (when it has
// one).
inline std::vector<MetricValue> run_case(const std::string& name,
                                         const std::vector<std::string>& sets,
                                         const fs::path& dir) {
  const fs::path scene = kSource / "cases" / name / "scene.yaml";
  std::string args = "run " + scene.string() + " -o " + dir.string() + " --quiet";
  std::vector<Override> overrides;
  for (const std::string& s : sets) {
    args += " --set " + s;
    overrides.push_back(parse_override(s));
  }
  std::string err;
  EXPECT_EQ(run_flotsam(args, &err), 0) << err;
  const Scene loaded = load_scene(scene, overrides);
  if (!loaded.validation) return {};
  return evaluate_metric(loaded, dir);
}

inline double metric(const std::vector<MetricValue>& values, const std::string& name) {
  for (const MetricValue& v : values)
    if (v.metric == name) return v.error;
  ADD_FAILURE() << "no metric " << name;
  return 1e9;
}

}  // namespace flotsam::testing_cases
