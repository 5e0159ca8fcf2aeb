// Mesh files through assimp (METHOD_NOTES.md 6.1).
//
// assimp's JoinIdenticalVertices works per mesh and compares every vertex attribute, so an STL
// file (one normal per facet, no shared vertices) or a file of several meshes stays a soup of
// disconnected triangles. We therefore weld by position after merging, with a tolerance far
// below any feature (1e-9 of the bounding-box diagonal) that still absorbs text round-off.
#include "flotsam/geometry/mesh_import.hpp"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cctype>
#include <fstream>

#include "flotsam/geometry/assimp_guards.hpp"
#include "flotsam/geometry/ply_header.hpp"

namespace flotsam {

namespace {

constexpr double kWeldTolerance = 1e-9;  // of the bounding-box diagonal

// assimp picks its reader by extension and contents; its own message names neither.
constexpr const char* kFormatHint =
    "; check that it is a mesh in a format assimp reads (OBJ, STL, PLY, glTF, ...) whose "
    "extension matches its contents";

std::string quoted(const std::filesystem::path& file) { return "'" + file.string() + "'"; }

// assimp's message as one clause of ours: no trailing full stop, space or newline.
std::string clause(std::string message) {
  while (!message.empty() &&
         (message.back() == '.' || std::isspace(static_cast<unsigned char>(message.back()))))
    message.pop_back();
  return message;
}

void require_readable_file(const std::filesystem::path& file, const SourceLocation& where) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    throw InputError(where, "mesh file " + quoted(file) + " not found");
  }
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw InputError(where, "mesh file " + quoted(file) + " is not a regular file");
  }
  if (!std::ifstream(file, std::ios::binary)) {
    throw InputError(where, "mesh file " + quoted(file) + " cannot be read (permissions?)");
  }
}

// All triangles of all meshes, vertices not yet shared between meshes.
TriangleMesh merge_meshes(const aiScene& scene) {
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& part = *scene.mMeshes[m];
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < part.mNumVertices; ++v) {
      const aiVector3D& p = part.mVertices[v];
      mesh.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < part.mNumFaces; ++f) {
      const aiFace& face = part.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines bound no volume
      mesh.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]),
                                  base + static_cast<int>(face.mIndices[1]),
                                  base + static_cast<int>(face.mIndices[2]));
    }
  }
  return mesh;
}

// Welds, then drops triangles that welding collapsed (two corners now the same vertex).
void weld(TriangleMesh& mesh) {
  const Box b = mesh.bounds();
  const double tolerance = kWeldTolerance * (b.max - b.min).norm();
  if (tolerance == 0.0) {  // every vertex at one point: nothing but degenerate triangles
    mesh.triangles.clear();
    return;
  }
  const std::vector<int> index_of = weld_points(mesh.vertices, tolerance);
  std::vector<Eigen::Vector3i> kept;
  kept.reserve(mesh.triangles.size());
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3i w(index_of[t[0]], index_of[t[1]], index_of[t[2]]);
    if (w[0] != w[1] && w[1] != w[2] && w[2] != w[0]) kept.push_back(w);
  }
  mesh.triangles = std::move(kept);
}

std::string count(int n, const std::string& what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

}  // namespace

TriangleMesh import_mesh(const std::filesystem::path& file, const SourceLocation& where) {
  require_readable_file(file, where);
  if (looks_like_ply(file)) check_ply_header(file, where);  // before assimp can crash on it
  Assimp::Importer importer;
  importer.SetIOHandler(new ReadLimitedIOSystem);  // the importer owns and deletes it
  importer.SetPropertyBool(AI_CONFIG_PP_FD_REMOVE, true);
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_PreTransformVertices | aiProcess_FindDegenerates |
                         aiProcess_FindInvalidData | aiProcess_ValidateDataStructure;
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(file.string(), flags);
  } catch (const std::exception& e) {  // assimp reports through null, but be safe on odd input
    throw InputError(where, "mesh file " + quoted(file) +
                                " could not be read: " + clause(e.what()) + kFormatHint);
  }
  if (scene == nullptr) {
    throw InputError(where, "mesh file " + quoted(file) + " could not be read: " +
                                clause(importer.GetErrorString()) + kFormatHint);
  }
  TriangleMesh mesh = merge_meshes(*scene);
  weld(mesh);
  if (mesh.triangles.empty()) {
    throw InputError(where, "mesh file " + quoted(file) +
                                " has no (non-degenerate) triangles; a frontier, a body or a "
                                "fluid block needs a surface of triangles (or polygons)");
  }
  return mesh;
}

TriangleMesh import_checked_mesh(const std::filesystem::path& file, const SourceLocation& where,
                                 bool allow_open) {
  TriangleMesh mesh = import_mesh(file, where);
  const MeshCheck check = check_mesh(mesh);
  if (check.open_edges > 0 && !allow_open) {
    throw InputError(where, "mesh " + quoted(file) +
                                " is not closed: " + count(check.open_edges, "open edge") +
                                "; close it (e.g. MeshLab 'Fill holes') or use it as an open "
                                "frontier");
  }
  if (check.non_manifold_edges > 0) {
    throw InputError(where, "mesh " + quoted(file) +
                                " is not a manifold: " + count(check.non_manifold_edges, "edge") +
                                " shared by more than two triangles; repair it (e.g. MeshLab "
                                "'Repair non Manifold Edges') or split it into separate meshes");
  }
  if (check.inconsistent_edges > 0) {
    throw InputError(where, "mesh " + quoted(file) + " is not consistently oriented: " +
                                count(check.inconsistent_edges, "edge") +
                                " run the same way by both their triangles; re-orient its faces "
                                "coherently (e.g. MeshLab 'Re-Orient all faces coherently')");
  }
  orient_outward(mesh);  // closed and only inside out: flip quietly
  return mesh;
}

}  // namespace flotsam
