// write_summary: every contract key is present with its value, numbers round-trip, non-finite
// numbers become null, the write is atomic; json_escape handles quotes, backslashes and
// control characters.
#include "flotsam/io/summary_json.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace flotsam {
namespace {

namespace fs = std::filesystem;

class SummaryJsonTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("flotsam_summary_" + std::string(info->name()) + "_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The raw text after "key": up to the end of its line, less a trailing comma. Good enough for
// this writer's one-pair-per-line output; not a JSON parser.
std::string value_of(const std::string& json, const std::string& key) {
  const std::string tag = "\"" + key + "\": ";
  const auto at = json.find(tag);
  if (at == std::string::npos) return "<missing>";
  const auto begin = at + tag.size();
  std::string v = json.substr(begin, json.find('\n', begin) - begin);
  if (!v.empty() && v.back() == ',') v.pop_back();
  return v;
}

RunSummary example() {
  RunSummary s;
  s.version = "0.1.0";
  s.scene = "cases/dam-break-2d/scene.yaml";
  s.dimensions = 2;
  s.dx = 0.0125;
  s.n_fluid = 12345;
  s.n_body_particles = 67;
  s.n_wall_particles = 890;
  s.n_bodies = 1;
  s.steps = 4000;
  s.t_end = 0.1;
  s.wall_s = 12.5;
  s.particle_steps_per_s = 1.0 / 3.0;
  s.threads = 4;
  s.stages = {"neighbours", "fluid rates", "integrate"};
  s.stages_s = {{"fluid rates", 3.25}, {"neighbours", 1.5}};
  s.status = "ok";
  s.message = "done";
  s.extra = {{"dt_first", 1e-5}, {"memory_mb", 42.0}};
  return s;
}

TEST_F(SummaryJsonTest, AllKeysWithTheirValues) {
  write_summary(dir_ / "summary.json", example());
  const std::string j = slurp(dir_ / "summary.json");
  EXPECT_EQ(j.front(), '{');
  EXPECT_EQ(value_of(j, "version"), "\"0.1.0\"");
  EXPECT_EQ(value_of(j, "scene"), "\"cases/dam-break-2d/scene.yaml\"");
  EXPECT_EQ(value_of(j, "dimensions"), "2");
  EXPECT_EQ(value_of(j, "dx"), "0.0125");
  EXPECT_EQ(value_of(j, "n_fluid"), "12345");
  EXPECT_EQ(value_of(j, "n_body_particles"), "67");
  EXPECT_EQ(value_of(j, "n_wall_particles"), "890");
  EXPECT_EQ(value_of(j, "n_bodies"), "1");
  EXPECT_EQ(value_of(j, "steps"), "4000");
  EXPECT_EQ(value_of(j, "t_end"), "0.1");
  EXPECT_EQ(value_of(j, "wall_s"), "12.5");
  EXPECT_EQ(std::stod(value_of(j, "particle_steps_per_s")), 1.0 / 3.0);  // full precision
  EXPECT_EQ(value_of(j, "threads"), "4");
  EXPECT_EQ(value_of(j, "stages"), "[\"neighbours\", \"fluid rates\", \"integrate\"]");
  EXPECT_EQ(value_of(j, "stages_s"), "{\"fluid rates\": 3.25, \"neighbours\": 1.5}");
  EXPECT_EQ(value_of(j, "status"), "\"ok\"");
  EXPECT_EQ(value_of(j, "message"), "\"done\"");
  EXPECT_EQ(std::stod(value_of(j, "dt_first")), 1e-5);  // extra keys sit at the top level
  EXPECT_EQ(value_of(j, "memory_mb"), "42");
  EXPECT_FALSE(fs::exists(dir_ / "summary.json.tmp"));
}

TEST_F(SummaryJsonTest, EmptyListsAndObjects) {
  RunSummary s;
  write_summary(dir_ / "summary.json", s);
  const std::string j = slurp(dir_ / "summary.json");
  EXPECT_EQ(value_of(j, "stages"), "[]");
  EXPECT_EQ(value_of(j, "stages_s"), "{}");
  EXPECT_EQ(value_of(j, "message"), "\"\"");
}

TEST_F(SummaryJsonTest, NonFiniteNumbersAreNull) {
  RunSummary s = example();
  s.t_end = std::numeric_limits<double>::quiet_NaN();
  s.wall_s = std::numeric_limits<double>::infinity();
  s.extra["growth"] = -std::numeric_limits<double>::infinity();
  s.stages_s["fluid rates"] = std::numeric_limits<double>::quiet_NaN();
  write_summary(dir_ / "summary.json", s);
  const std::string j = slurp(dir_ / "summary.json");
  EXPECT_EQ(value_of(j, "t_end"), "null");
  EXPECT_EQ(value_of(j, "wall_s"), "null");
  EXPECT_EQ(value_of(j, "growth"), "null");
  EXPECT_NE(value_of(j, "stages_s").find("\"fluid rates\": null"), std::string::npos);
  EXPECT_EQ(j.find("nan"), std::string::npos);
  EXPECT_EQ(j.find("inf"), std::string::npos);
}

TEST_F(SummaryJsonTest, RewriteReplacesTheFile) {
  RunSummary s = example();
  s.status = "running";
  write_summary(dir_ / "summary.json", s);
  s.status = "unstable";
  s.message = "density out of range at particle 17";
  write_summary(dir_ / "summary.json", s);
  const std::string j = slurp(dir_ / "summary.json");
  EXPECT_EQ(value_of(j, "status"), "\"unstable\"");
  EXPECT_EQ(j.find("running"), std::string::npos);
}

TEST_F(SummaryJsonTest, ExtraKeyClashingWithAFixedKeyIsRejected) {
  RunSummary s = example();
  s.extra["steps"] = 3;
  EXPECT_THROW(write_summary(dir_ / "summary.json", s), std::invalid_argument);
}

TEST_F(SummaryJsonTest, UnwritableDirectoryNamesTheFile) {
  try {
    write_summary(dir_ / "missing" / "summary.json", example());
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("summary.json"), std::string::npos) << e.what();
  }
}

TEST_F(SummaryJsonTest, PythonParsesIt) {
  if (std::system("python3 -c pass >/dev/null 2>&1") != 0) GTEST_SKIP() << "no python3";
  RunSummary s = example();
  s.message = "quote \" backslash \\ newline \n tab \t bell \a";
  s.t_end = std::numeric_limits<double>::quiet_NaN();
  write_summary(dir_ / "summary.json", s);
  const std::string cmd =
      "python3 -c \"import json,sys; s=json.load(open(sys.argv[1])); "
      "sys.exit(0 if s['message'].endswith('bell \\a') and s['t_end'] is None "
      "and s['stages'][1]=='fluid rates' else 1)\" '" +
      (dir_ / "summary.json").string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << slurp(dir_ / "summary.json");
}

TEST(JsonEscape, QuotesBackslashesAndControlCharacters) {
  EXPECT_EQ(json_escape("plain"), "plain");
  EXPECT_EQ(json_escape(""), "");
  EXPECT_EQ(json_escape("say \"hi\""), "say \\\"hi\\\"");
  EXPECT_EQ(json_escape("C:\\dir"), "C:\\\\dir");
  EXPECT_EQ(json_escape("a\nb\rc\td\be\ff"), "a\\nb\\rc\\td\\be\\ff");
  EXPECT_EQ(json_escape(std::string("\x01\x1f", 2)), "\\u0001\\u001f");
  EXPECT_EQ(json_escape(std::string("nul\0x", 5)), "nul\\u0000x");
  EXPECT_EQ(json_escape("caf\xc3\xa9 /"), "caf\xc3\xa9 /");  // UTF-8 and '/' pass through
}

TEST(JsonNumber, ShortestRoundTripAndNull) {
  EXPECT_EQ(json_number(0.1), "0.1");
  EXPECT_EQ(json_number(3.0), "3");
  EXPECT_EQ(json_number(-2.5), "-2.5");
  EXPECT_EQ(std::stod(json_number(1.0 / 3.0)), 1.0 / 3.0);
  EXPECT_EQ(std::stod(json_number(6.02214076e23)), 6.02214076e23);
  EXPECT_EQ(json_number(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(json_number(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(json_number(-std::numeric_limits<double>::infinity()), "null");
}

}  // namespace
}  // namespace flotsam
