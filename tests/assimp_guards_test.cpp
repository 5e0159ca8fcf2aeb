// The guards that keep assimp's failures on malformed files inside a failed import: a stream
// that stops a reader going round in circles, and assimp's internal checks throwing instead of
// aborting.
#include "flotsam/geometry/assimp_guards.hpp"

#include <gtest/gtest.h>

#include <assimp/IOStream.hpp>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "flotsam/geometry/mesh_import.hpp"

namespace Assimp {
void aiAssertViolation(const char* failed_expression, const char* file, int line);
}  // namespace Assimp

namespace flotsam {
namespace {

const std::filesystem::path kData = std::filesystem::path(FLOTSAM_SOURCE_DIR) / "tests" / "data";

struct Closer {
  Assimp::IOSystem* system;
  void operator()(Assimp::IOStream* s) const { system->Close(s); }
};
using Stream = std::unique_ptr<Assimp::IOStream, Closer>;

TEST(ReadLimitedIOSystem, ReadsAFileAsTheDefaultDoes) {
  ReadLimitedIOSystem io;
  ASSERT_TRUE(io.Exists((kData / "cube.ply").c_str()));
  Stream s(io.Open((kData / "cube.ply").c_str()), Closer{&io});
  ASSERT_NE(s, nullptr);
  std::string text(s->FileSize(), '\0');
  EXPECT_EQ(s->Read(text.data(), 1, text.size()), text.size());
  EXPECT_EQ(text.rfind("ply\n", 0), 0u);
  EXPECT_EQ(io.Open((kData / "no-such-file.ply").c_str()), nullptr);
}

// What the PLY reader did on a damaged header: back to the start, read it all, again and again.
TEST(ReadLimitedIOSystem, StopsAReaderThatRereadsTheFileWithoutEnd) {
  ReadLimitedIOSystem io;
  Stream s(io.Open((kData / "cube.ply").c_str()), Closer{&io});
  std::string text(s->FileSize(), '\0');
  long passes = 0;
  try {
    for (; passes < 1'000'000; ++passes) {
      s->Seek(0, aiOrigin_SET);
      s->Read(text.data(), 1, text.size());
    }
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("over and over"), std::string::npos) << e.what();
  }
  EXPECT_GE(passes, 64);         // a few passes are normal (format detection, then loading)
  EXPECT_LT(passes, 1'000'000);  // but not without end
}

TEST(ReadLimitedIOSystem, StopsAReaderStuckAtTheEnd) {
  ReadLimitedIOSystem io;
  Stream s(io.Open((kData / "cube.ply").c_str()), Closer{&io});
  s->Seek(0, aiOrigin_END);
  char byte = 0;
  for (int i = 0; i < 4096; ++i) ASSERT_EQ(s->Read(&byte, 1, 1), 0u);
  EXPECT_THROW(s->Read(&byte, 1, 1), std::runtime_error);
}

TEST(AssimpChecks, AFailedCheckThrowsInsteadOfAborting) {
  try {
    Assimp::aiAssertViolation("numOut != pMesh->mNumFaces", "TriangulateProcess.cpp", 238);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'numOut != pMesh->mNumFaces' failed"), std::string::npos);
  }
}

// The file fuzz/mesh_fuzz found: assimp's PLY reader mislabels its faces and its triangulation
// check fails; the import is then an InputError, not an abort.
TEST(AssimpChecks, AMeshThatFailsAnAssimpCheckIsAnInputError) {
  try {
    import_mesh(kData / "ply-that-aborts-assimp.ply",
                SourceLocation{"scene.yaml", 3, 0, "bodies.0"});
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("assimp's internal check"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace flotsam
