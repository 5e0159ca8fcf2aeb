#include "flotsam/geometry/assimp_guards.hpp"

#include <assimp/IOStream.hpp>
#include <memory>
#include <stdexcept>
#include <string>

// assimp's own check-failure function (assimp/ai_assert.h), defined here so that the dynamic
// linker binds assimp's calls to this one instead of its abort(). This file is linked wherever
// mesh_import.cpp is, since that uses ReadLimitedIOSystem below. assimp 5.3 has a documented
// setAiAssertHandler() for this; Debian 12's 5.2 does not.
namespace Assimp {
void aiAssertViolation(const char* failed_expression, const char* file, int line) {
  throw std::runtime_error(std::string("assimp's internal check '") + failed_expression +
                           "' failed (" + file + ":" + std::to_string(line) + ")");
}
}  // namespace Assimp

namespace flotsam {
namespace {

// Format detection and loading read a file a few times; a reader that has taken it 64 times
// over, or asked 4096 times at its end, is going round in circles.
constexpr std::size_t kMostPasses = 64;
constexpr std::size_t kSlackBytes = 1 << 20;
constexpr std::size_t kMostReadsAtTheEnd = 4096;

class ReadLimitedStream : public Assimp::IOStream {
 public:
  explicit ReadLimitedStream(Assimp::IOStream* inner)
      : inner_(inner), most_bytes_(kMostPasses * inner->FileSize() + kSlackBytes) {}

  std::size_t Read(void* buffer, std::size_t size, std::size_t count) override {
    const std::size_t items = inner_->Read(buffer, size, count);
    bytes_ += items * size;
    if (items == 0 && size * count > 0) ++reads_at_the_end_;
    if (bytes_ > most_bytes_ || reads_at_the_end_ > kMostReadsAtTheEnd)
      throw std::runtime_error(
          "the mesh reader kept reading the file over and over (a malformed "
          "file that assimp does not detect)");
    return items;
  }
  std::size_t Write(const void* buffer, std::size_t size, std::size_t count) override {
    return inner_->Write(buffer, size, count);
  }
  aiReturn Seek(std::size_t offset, aiOrigin origin) override {
    return inner_->Seek(offset, origin);
  }
  std::size_t Tell() const override { return inner_->Tell(); }
  std::size_t FileSize() const override { return inner_->FileSize(); }
  void Flush() override { inner_->Flush(); }

 private:
  std::unique_ptr<Assimp::IOStream> inner_;  // DefaultIOSystem's Close() is a delete, too
  std::size_t most_bytes_;
  std::size_t bytes_ = 0;
  std::size_t reads_at_the_end_ = 0;
};

}  // namespace

Assimp::IOStream* ReadLimitedIOSystem::Open(const char* file, const char* mode) {
  Assimp::IOStream* inner = DefaultIOSystem::Open(file, mode);
  return inner ? new ReadLimitedStream(inner) : nullptr;
}

void ReadLimitedIOSystem::Close(Assimp::IOStream* stream) { delete stream; }

}  // namespace flotsam
