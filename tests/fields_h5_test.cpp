// FieldsWriter: frames read back with the HDF5 C++ API match what was written, in the
// contract's layout and types; an empty frame is valid; the XDMF indexes every frame; and where
// h5py is installed the shared output checker accepts the directory.
#include "flotsam/io/fields_h5.hpp"

#include <H5Cpp.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "flotsam/io/summary_json.hpp"

namespace flotsam {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards, so tests can run in parallel (CTest -j).
class FieldsH5Test : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("flotsam_fields_" + std::string(info->name()) + "_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// Particle arrays for a frame, owned here; frame() views them as the writer takes them.
struct Particles {
  std::vector<double> x, y, z, vx, vy, vz, density, pressure;
  std::vector<std::int8_t> kind;
  std::vector<std::int32_t> body;

  explicit Particles(std::size_t n, double offset = 0.0) {
    for (std::size_t i = 0; i < n; ++i) {
      const double d = static_cast<double>(i) + offset;
      x.push_back(d);
      y.push_back(d + 0.25);
      z.push_back(-d);
      vx.push_back(0.1 * d);
      vy.push_back(0.2 * d);
      vz.push_back(0.3 * d);
      density.push_back(1000.0 + d);
      pressure.push_back(9806.0 * d);
      kind.push_back(static_cast<std::int8_t>(i % 3));
      body.push_back(i % 3 == 1 ? static_cast<std::int32_t>(i) : -1);
    }
  }
  ParticleFrame frame(double t) const {
    return {t, x, y, z, vx, vy, vz, density, pressure, kind, body};
  }
};

std::vector<hsize_t> shape(const H5::DataSet& set) {
  const H5::DataSpace space = set.getSpace();
  std::vector<hsize_t> dims(static_cast<std::size_t>(space.getSimpleExtentNdims()));
  space.getSimpleExtentDims(dims.data());
  return dims;
}

template <class T>
std::vector<T> read(const H5::Group& g, const char* name, const H5::PredType& type,
                    std::size_t count) {
  std::vector<T> out(count);
  if (count) g.openDataSet(name).read(out.data(), type);
  return out;
}

double read_time(const H5::Group& g) {
  double t = 0;
  g.openAttribute("time").read(H5::PredType::NATIVE_DOUBLE, &t);
  return t;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The first interpreter that imports h5py: the one on PATH may be a pyenv or venv build that
// lacks Debian's python3-h5py, which the system interpreter has.
std::string python_with_h5py() {
  for (const std::string py : {"python3", "/usr/bin/python3"}) {
    const std::string cmd = py + " -c 'import h5py' >/dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return py;
  }
  return "";
}

void expect_frame(const H5::H5File& file, const std::string& name, double t, const Particles& p) {
  SCOPED_TRACE(name);
  const std::size_t n = p.x.size();
  const H5::Group g = file.openGroup("/frames/" + name);
  EXPECT_EQ(read_time(g), t);
  EXPECT_EQ(shape(g.openDataSet("position")), (std::vector<hsize_t>{n, 3}));
  EXPECT_EQ(shape(g.openDataSet("velocity")), (std::vector<hsize_t>{n, 3}));
  for (const char* s : {"density", "pressure", "kind", "body"})
    EXPECT_EQ(shape(g.openDataSet(s)), (std::vector<hsize_t>{n})) << s;

  const auto pos = read<double>(g, "position", H5::PredType::NATIVE_DOUBLE, 3 * n);
  const auto vel = read<double>(g, "velocity", H5::PredType::NATIVE_DOUBLE, 3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(pos[3 * i], p.x[i]);
    EXPECT_EQ(pos[3 * i + 1], p.y[i]);
    EXPECT_EQ(pos[3 * i + 2], p.z[i]);
    EXPECT_EQ(vel[3 * i], p.vx[i]);
    EXPECT_EQ(vel[3 * i + 1], p.vy[i]);
    EXPECT_EQ(vel[3 * i + 2], p.vz[i]);
  }
  EXPECT_EQ(read<double>(g, "density", H5::PredType::NATIVE_DOUBLE, n), p.density);
  EXPECT_EQ(read<double>(g, "pressure", H5::PredType::NATIVE_DOUBLE, n), p.pressure);
  EXPECT_EQ(read<std::int8_t>(g, "kind", H5::PredType::NATIVE_INT8, n), p.kind);
  EXPECT_EQ(read<std::int32_t>(g, "body", H5::PredType::NATIVE_INT32, n), p.body);
}

TEST_F(FieldsH5Test, TwoFramesReadBack) {
  const Particles a(5), b(7, 0.5);
  {
    FieldsWriter w(dir_);
    EXPECT_EQ(w.frames_written(), 0);
    w.write(a.frame(0.0));
    w.write(b.frame(0.05));
    EXPECT_EQ(w.frames_written(), 2);
  }
  const H5::H5File file((dir_ / "fields.h5").string(), H5F_ACC_RDONLY);
  EXPECT_EQ(file.openGroup("/frames").getNumObjs(), 2u);
  expect_frame(file, "000000", 0.0, a);
  expect_frame(file, "000001", 0.05, b);
}

TEST_F(FieldsH5Test, StoredTypesFollowTheContract) {
  const Particles a(4);
  FieldsWriter(dir_).write(a.frame(1.0));
  const H5::H5File file((dir_ / "fields.h5").string(), H5F_ACC_RDONLY);
  const H5::Group g = file.openGroup("/frames/000000");
  const H5::IntType kind = g.openDataSet("kind").getIntType();
  EXPECT_EQ(kind.getSize(), 1u);
  EXPECT_EQ(kind.getSign(), H5T_SGN_2);
  const H5::IntType body = g.openDataSet("body").getIntType();
  EXPECT_EQ(body.getSize(), 4u);
  EXPECT_EQ(body.getSign(), H5T_SGN_2);
  for (const char* s : {"position", "velocity", "density", "pressure"}) {
    EXPECT_EQ(g.openDataSet(s).getTypeClass(), H5T_FLOAT) << s;
    EXPECT_EQ(g.openDataSet(s).getFloatType().getSize(), 8u) << s;
  }
  const H5::Attribute time = g.openAttribute("time");
  EXPECT_EQ(time.getTypeClass(), H5T_FLOAT);
  EXPECT_EQ(time.getSpace().getSimpleExtentType(), H5S_SCALAR);
}

TEST_F(FieldsH5Test, EmptyFrameIsValid) {
  const Particles none(0), some(3);
  {
    FieldsWriter w(dir_);
    w.write(none.frame(0.0));
    w.write(some.frame(0.1));  // a frame after an empty one still works
  }
  const H5::H5File file((dir_ / "fields.h5").string(), H5F_ACC_RDONLY);
  expect_frame(file, "000000", 0.0, none);
  expect_frame(file, "000001", 0.1, some);
  EXPECT_NE(slurp(dir_ / "fields.xdmf").find("NumberOfElements=\"0\""), std::string::npos);
}

TEST_F(FieldsH5Test, FileIsReadableBetweenFrames) {
  // The writer closes the file after every frame, so a reader (or a killed run) sees every
  // frame written so far while the writer is still alive.
  const Particles a(3);
  FieldsWriter w(dir_);
  w.write(a.frame(0.0));
  {
    const H5::H5File file((dir_ / "fields.h5").string(), H5F_ACC_RDONLY);
    expect_frame(file, "000000", 0.0, a);
  }
  w.write(a.frame(0.1));
  const H5::H5File file((dir_ / "fields.h5").string(), H5F_ACC_RDONLY);
  expect_frame(file, "000001", 0.1, a);
}

TEST_F(FieldsH5Test, XdmfIndexesEveryFrame) {
  const Particles a(2);
  FieldsWriter w(dir_);
  const std::string empty = slurp(dir_ / "fields.xdmf");
  EXPECT_NE(empty.find("CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_EQ(empty.find("/frames/000000"), std::string::npos);

  w.write(a.frame(0.0));
  w.write(a.frame(0.125));
  const std::string x = slurp(dir_ / "fields.xdmf");
  EXPECT_NE(x.find("fields.h5:/frames/000000/position"), std::string::npos);
  EXPECT_NE(x.find("fields.h5:/frames/000001/position"), std::string::npos);
  EXPECT_NE(x.find("<Time Value=\"0.125\"/>"), std::string::npos);
  EXPECT_NE(x.find("NumberOfElements=\"2\""), std::string::npos);
  for (const char* name : {"velocity", "density", "pressure", "kind", "body"})
    EXPECT_NE(x.find("fields.h5:/frames/000001/" + std::string(name)), std::string::npos) << name;
  EXPECT_NE(x.find("</Xdmf>"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "fields.xdmf.tmp"));
}

TEST_F(FieldsH5Test, ConstructorTruncatesOldFile) {
  const Particles a(2);
  FieldsWriter(dir_).write(a.frame(0.0));
  FieldsWriter again(dir_);
  const H5::H5File file((dir_ / "fields.h5").string(), H5F_ACC_RDONLY);
  EXPECT_EQ(file.openGroup("/frames").getNumObjs(), 0u);
  EXPECT_EQ(slurp(dir_ / "fields.xdmf").find("/frames/000000"), std::string::npos);
}

TEST_F(FieldsH5Test, MismatchedSpansAreRejected) {
  Particles a(3);
  a.pressure.pop_back();
  FieldsWriter w(dir_);
  EXPECT_THROW(w.write(a.frame(0.0)), std::invalid_argument);
  EXPECT_EQ(w.frames_written(), 0);
}

TEST_F(FieldsH5Test, MissingDirectoryNamesTheFile) {
  try {
    FieldsWriter w(dir_ / "no" / "such");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("fields.h5"), std::string::npos) << e.what();
  }
}

TEST_F(FieldsH5Test, SharedOutputCheckerAccepts) {
#ifndef FLOTSAM_SOURCE_DIR
  GTEST_SKIP() << "FLOTSAM_SOURCE_DIR not defined: cannot locate ../shared/checks/outputs.py";
#else
  const fs::path checker = fs::path(FLOTSAM_SOURCE_DIR) / ".." / "shared" / "checks" / "outputs.py";
  if (!fs::exists(checker)) GTEST_SKIP() << "no " << checker;
  const std::string python = python_with_h5py();
  if (python.empty()) GTEST_SKIP() << "no python3 with h5py (Debian python3-h5py)";
  const Particles a(4), b(6);
  {
    FieldsWriter w(dir_);
    w.write(a.frame(0.0));
    w.write(b.frame(0.05));
  }
  RunSummary s;
  s.version = "test";
  s.scene = "scene.yaml";
  s.stages = {"neighbours", "fluid"};
  write_summary(dir_ / "summary.json", s);
  const std::string cmd = python + " '" + checker.string() + "' '" + dir_.string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
#endif
}

}  // namespace
}  // namespace flotsam
