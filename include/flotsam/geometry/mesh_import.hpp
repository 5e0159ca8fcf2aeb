// Mesh files through assimp (OBJ, STL, PLY, glTF, ...): all meshes of a file merged, node
// transforms applied, identical vertices joined, degenerate triangles dropped.
#pragma once
#include <filesystem>

#include "flotsam/core/errors.hpp"
#include "flotsam/geometry/triangle_mesh.hpp"

namespace flotsam {

// Throws InputError (naming `where` and the file) when the file is missing, unreadable, not a
// mesh, or has no triangles.
TriangleMesh import_mesh(const std::filesystem::path& file, const SourceLocation& where);

// import_mesh + check: a closed mesh that is only inside out is flipped; a mesh with open or
// non-manifold edges, or inconsistent orientation, is an InputError saying how many edges are
// at fault (unless allow_open, for frontiers such as an open-top channel: then only
// non-manifold edges and inconsistent orientation are errors).
TriangleMesh import_checked_mesh(const std::filesystem::path& file, const SourceLocation& where,
                                 bool allow_open);

}  // namespace flotsam
