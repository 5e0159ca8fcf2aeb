// ProbesWriter: the contract's header, one row per value, rows on disk as soon as written.
#include "flotsam/io/probes_csv.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <sstream>

namespace flotsam {
namespace {

namespace fs = std::filesystem;

class ProbesCsvTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("flotsam_probes_" + std::string(info->name()) + "_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path file() const { return dir_ / "probes.csv"; }
  fs::path dir_;
};

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST_F(ProbesCsvTest, HeaderOnlyAtStart) {
  ProbesWriter w(file());
  EXPECT_EQ(lines(file()), (std::vector<std::string>{"t,probe,quantity,value"}));
}

TEST_F(ProbesCsvTest, RowsAreOnDiskWhileTheWriterIsOpen) {
  ProbesWriter w(file());
  w.write(0.0, "H1", "free-surface", 0.35);
  w.write(0.05, "H1", "free-surface", 0.3499);
  w.write(0.15000000000000002, "P1", "pressure", 3432.1);
  // Read before the writer is destroyed: what a killed run leaves behind.
  const auto l = lines(file());
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(l[0], "t,probe,quantity,value");
  EXPECT_EQ(l[1], "0,H1,free-surface,0.35");
  EXPECT_EQ(l[2], "0.05,H1,free-surface,0.3499");
  EXPECT_EQ(l[3], "0.15,P1,pressure,3432.1");
}

TEST_F(ProbesCsvTest, ValuesKeepTheirPrecision) {
  ProbesWriter w(file());
  w.write(1.0 / 3.0, "U", "velocity-x", 2.0 / 3.0);
  w.write(2.0, "U", "velocity", -1.25e-7);
  const auto l = lines(file());
  ASSERT_EQ(l.size(), 3u);
  std::istringstream row(l[1]);
  std::string t, probe, quantity, value;
  std::getline(row, t, ',');
  std::getline(row, probe, ',');
  std::getline(row, quantity, ',');
  std::getline(row, value);
  EXPECT_NEAR(std::stod(t), 1.0 / 3.0, 1e-12);
  EXPECT_EQ(probe, "U");
  EXPECT_EQ(quantity, "velocity-x");
  EXPECT_NEAR(std::stod(value), 2.0 / 3.0, 1e-9);
  EXPECT_EQ(l[2], "2,U,velocity,-1.25e-07");
}

TEST_F(ProbesCsvTest, NamesWithCommasAreQuoted) {
  ProbesWriter w(file());
  w.write(0.0, "gauge, \"left\"", "pressure", 1.0);
  EXPECT_EQ(lines(file()).at(1), "0,\"gauge, \"\"left\"\"\",pressure,1");
}

TEST_F(ProbesCsvTest, ReopeningTruncates) {
  { ProbesWriter(file()).write(0.0, "H1", "free-surface", 0.1); }
  ProbesWriter w(file());
  EXPECT_EQ(lines(file()).size(), 1u);
}

TEST_F(ProbesCsvTest, UnwritablePathNamesTheFile) {
  try {
    ProbesWriter w(dir_ / "missing" / "probes.csv");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("probes.csv"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace flotsam
