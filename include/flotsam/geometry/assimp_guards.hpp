// Keeping assimp's failures on malformed files inside a failed import. assimp 5.2 (Debian 12),
// fed bad bytes, can (found by fuzz/mesh_fuzz):
// - read a file forever: its PLY reader, given a 410-byte file with a broken header, seeks back
//   to the start and reads it again, without end. ReadLimitedIOSystem's streams count what a
//   reader takes and throw once it has read the file many times over.
// - abort: Debian builds it with its internal checks (ai_assert) on, and a failed check calls
//   abort(), e.g. when its PLY reader mislabels its faces and the triangulation step checks them.
//   assimp_guards.cpp replaces assimp's check-failure function with one that throws.
// assimp catches both exceptions and reports a failed import (a null scene and an error string),
// which import_mesh turns into an InputError. Internal to mesh import (mesh_import.cpp).
#pragma once
#include <assimp/DefaultIOSystem.h>

namespace flotsam {

class ReadLimitedIOSystem : public Assimp::DefaultIOSystem {
 public:
  Assimp::IOStream* Open(const char* file, const char* mode = "rb") override;
  void Close(Assimp::IOStream* stream) override;
};

}  // namespace flotsam
