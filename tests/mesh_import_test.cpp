// Mesh import through assimp: the same unit cube in three formats must come out identical
// (8 welded vertices, 12 triangles, closed, outward), and bad files must be InputErrors.
#include "flotsam/geometry/mesh_import.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <string>

namespace flotsam {
namespace {

std::filesystem::path data(const std::string& name) {
  return std::filesystem::path(FLOTSAM_SOURCE_DIR) / "tests" / "data" / name;
}

SourceLocation here() {
  SourceLocation where;
  where.file = "scene.yaml";
  where.line = 7;
  where.key = "frontiers.0.mesh";
  return where;
}

// A file in a fresh temporary folder, removed with the fixture.
class MeshImportFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("flotsam_mesh_import_" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

// The message of the InputError that f throws (fails the test when it throws nothing).
template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

void expect_unit_cube(const TriangleMesh& m) {
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(m.triangles.size(), 12u);
  const MeshCheck c = check_mesh(m);
  EXPECT_EQ(c.open_edges, 0);
  EXPECT_EQ(c.non_manifold_edges, 0);
  EXPECT_EQ(c.inconsistent_edges, 0);
  EXPECT_NEAR(m.signed_volume(), 1.0, 1e-12);
  EXPECT_TRUE(m.centroid().isApprox(Vec3(0.5, 0.5, 0.5), 1e-12));
  const Box b = m.bounds();
  EXPECT_TRUE(b.min.isZero());
  EXPECT_TRUE(b.max.isApprox(Vec3::Ones()));
}

TEST(MeshImport, ObjCube) {
  expect_unit_cube(import_checked_mesh(data("cube.obj"), here(), false));
}

TEST(MeshImport, PlyCube) {
  expect_unit_cube(import_checked_mesh(data("cube.ply"), here(), false));
}

TEST(MeshImport, StlCubeWeldsItsThirtySixVertices) {
  // STL repeats every corner per facet; unwelded, each edge would be open.
  expect_unit_cube(import_mesh(data("cube.stl"), here()));
  expect_unit_cube(import_checked_mesh(data("cube.stl"), here(), false));
}

TEST(MeshImport, InsideOutCubeIsFlippedQuietly) {
  EXPECT_LT(import_mesh(data("cube-inside-out.obj"), here()).signed_volume(), 0.0);
  expect_unit_cube(import_checked_mesh(data("cube-inside-out.obj"), here(), false));
}

TEST(MeshImport, OpenMeshNeedsAllowOpen) {
  const std::string message =
      input_error([] { import_checked_mesh(data("open-box.obj"), here(), false); });
  EXPECT_NE(message.find("not closed: 4 open edges"), std::string::npos) << message;
  EXPECT_NE(message.find("open-box.obj"), std::string::npos) << message;
  EXPECT_NE(message.find("scene.yaml:7"), std::string::npos) << message;
  EXPECT_NE(message.find("Fill holes"), std::string::npos) << message;

  const TriangleMesh open = import_checked_mesh(data("open-box.obj"), here(), true);
  EXPECT_EQ(open.triangles.size(), 10u);
  EXPECT_EQ(check_mesh(open).open_edges, 4);
  // The file's winding is kept: the bottom still faces down (outward).
  int down = 0;
  for (int t = 0; t < 10; ++t) down += open.normal(t).isApprox(-Vec3::UnitZ());
  EXPECT_EQ(down, 2);
}

TEST(MeshImport, InconsistentOrientationIsAnError) {
  const std::string message =
      input_error([] { import_checked_mesh(data("cube-one-face-flipped.obj"), here(), true); });
  EXPECT_NE(message.find("not consistently oriented: 4 edges"), std::string::npos) << message;
}

TEST(MeshImport, NonManifoldEdgeIsAnError) {
  const std::string message =
      input_error([] { import_checked_mesh(data("cube-with-fin.obj"), here(), true); });
  EXPECT_NE(message.find("1 edge shared by more than two triangles"), std::string::npos) << message;
  // Without allow_open its two open edges are reported first.
  const std::string closed_message =
      input_error([] { import_checked_mesh(data("cube-with-fin.obj"), here(), false); });
  EXPECT_NE(closed_message.find("2 open edges"), std::string::npos) << closed_message;
}

TEST(MeshImport, MissingFileIsAnInputError) {
  const std::string message = input_error([] { import_mesh(data("no-such-mesh.obj"), here()); });
  EXPECT_NE(message.find("no-such-mesh.obj"), std::string::npos) << message;
  EXPECT_NE(message.find("not found"), std::string::npos) << message;
  EXPECT_NE(message.find("frontiers.0.mesh"), std::string::npos) << message;
}

TEST(MeshImport, FolderIsAnInputError) {
  const std::string message = input_error([] { import_mesh(data(""), here()); });
  EXPECT_NE(message.find("not a regular file"), std::string::npos) << message;
}

TEST_F(MeshImportFiles, RandomBytesAreAnInputError) {
  std::mt19937 random(12345);
  for (const char* name : {"noise.bin", "noise.obj", "noise.stl", "noise.ply"}) {
    const std::filesystem::path file = dir_ / name;
    {
      std::ofstream out(file, std::ios::binary);
      for (int i = 0; i < 4096; ++i) out.put(static_cast<char>(random() & 0xff));
    }
    const std::string message = input_error([&] { import_mesh(file, here()); });
    EXPECT_NE(message.find(name), std::string::npos) << message;
  }
}

TEST_F(MeshImportFiles, EmptyObjHasNoTriangles) {
  const std::filesystem::path file = dir_ / "points.obj";
  std::ofstream(file) << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const std::string message = input_error([&] { import_mesh(file, here()); });
  EXPECT_NE(message.find("points.obj"), std::string::npos) << message;
}

TEST_F(MeshImportFiles, MeshesOfOneFileAreMergedAndWelded) {
  // Two objects, each one half of the cube's faces: closed only once merged and welded.
  const std::filesystem::path file = dir_ / "two-halves.obj";
  std::ifstream cube(data("cube.obj"));
  std::string text, line;
  int face = 0;
  while (std::getline(cube, line)) {
    if (line.rfind("f ", 0) == 0 && face++ % 3 == 0) text += "o part" + std::to_string(face) + "\n";
    text += line + "\n";
  }
  std::ofstream(file) << text;
  expect_unit_cube(import_checked_mesh(file, here(), false));
}

}  // namespace
}  // namespace flotsam
