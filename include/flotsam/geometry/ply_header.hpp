// A check of a PLY file's header, made before assimp reads the file. assimp 5.2 (Debian 12)
// reads past its buffers or loops forever on some malformed PLY headers (found by
// fuzz/mesh_fuzz: a crash and an endless read, both on a header cut up by stray bytes), and a
// crash cannot be caught; the header's grammar is small enough to check here first.
// Internal to mesh import (src/geometry/mesh_import.cpp).
#pragma once
#include <filesystem>

#include "flotsam/core/errors.hpp"

namespace flotsam {

// True when `file` is read as PLY: its extension is .ply (any case) or its text starts "ply".
bool looks_like_ply(const std::filesystem::path& file);

// Throws InputError at `where`, naming the file and the header line, unless the header is
// "ply", a "format" line, then only comment, obj_info, element and property lines (a property
// after an element), then "end_header", in printable ASCII.
void check_ply_header(const std::filesystem::path& file, const SourceLocation& where);

}  // namespace flotsam
