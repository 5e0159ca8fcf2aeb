// The PLY header check that runs before assimp: valid headers pass, and each kind of damage is
// an InputError naming the file and the header line.
#include "flotsam/geometry/ply_header.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace flotsam {
namespace {

namespace fs = std::filesystem;

class PlyHeader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("flotsam_ply_header_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  // The message of check_ply_header's InputError; fails the test when there is none.
  std::string fault(const std::string& header) const {
    const fs::path file = write("mesh.ply", header);
    try {
      check_ply_header(file, SourceLocation{"scene.yaml", 4, 0, "bodies.0"});
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("scene.yaml:4 (bodies.0)"), std::string::npos) << what;
      EXPECT_NE(what.find(file.string()), std::string::npos) << what;
      return what;
    }
    ADD_FAILURE() << "no InputError for:\n" << header;
    return "";
  }
  fs::path dir_;
};

const fs::path kData = fs::path(FLOTSAM_SOURCE_DIR) / "tests" / "data";
const std::string kStart = "ply\nformat ascii 1.0\n";

TEST_F(PlyHeader, ValidHeadersPass) {
  EXPECT_NO_THROW(check_ply_header(kData / "cube.ply", {}));
  const fs::path binary =
      write("binary.ply",
            "ply\r\nformat binary_little_endian 1.0\r\ncomment made by hand\r\nobj_info none\r\n"
            "element vertex 0\r\nproperty float32 x\r\nelement face 0\r\n"
            "property list uint8 int32 vertex_indices\r\nend_header\r\n\x01\x02\xff");
  EXPECT_NO_THROW(check_ply_header(binary, {}));
}

TEST_F(PlyHeader, EachDamageNamesItsLine) {
  EXPECT_NE(fault("plx\n").find("line 1 of its header: the first line must be 'ply'"),
            std::string::npos);
  EXPECT_NE(fault("ply\nformat text 1.0\n").find("line 2"), std::string::npos);
  EXPECT_NE(fault(kStart + "property float x\n").find("line 3 of its header: a property before"),
            std::string::npos);
  EXPECT_NE(fault(kStart + "element vertex eight\n").find("line 3 of its header: an element"),
            std::string::npos);
  EXPECT_NE(fault(kStart + "element vertex 8\nproperty float32\n").find("line 4"),
            std::string::npos);
  EXPECT_NE(fault(kStart + "element vertex 8\nproperty list uchar\n").find("line 4"),
            std::string::npos);
  EXPECT_NE(fault(kStart + std::string("elemen\0\0t", 9) + "\n").find("not printable"),
            std::string::npos);
  EXPECT_NE(fault(kStart + "element vertex 8\n3 0 2 3\n").find("not a header keyword"),
            std::string::npos);
  EXPECT_NE(fault(kStart + "element vertex 8\n").find("line 4 of its header: the file ends"),
            std::string::npos);
}

// The two headers fuzz/mesh_fuzz found: assimp 5.2 reads the first forever and crashes on the
// second.
TEST_F(PlyHeader, HeadersThatBrokeAssimpAreRefused) {
  for (const char* name : {"ply-read-forever-by-assimp.ply", "ply-that-crashes-assimp.ply"})
    EXPECT_THROW(check_ply_header(kData / name, {}), InputError) << name;
}

TEST_F(PlyHeader, PlyIsKnownByItsExtensionOrItsFirstWord) {
  EXPECT_TRUE(looks_like_ply(write("upper.PLY", "anything")));
  EXPECT_TRUE(looks_like_ply(write("named.obj", "ply\nformat ascii 1.0\n")));
  EXPECT_FALSE(looks_like_ply(kData / "cube.obj"));
  EXPECT_FALSE(looks_like_ply(write("short.stl", "pl")));
}

}  // namespace
}  // namespace flotsam
