#include "baseplan/robot/collision_mesh.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <unistd.h>

#include "baseplan/common/error.h"
#include "baseplan/common/input_file.h"
#include "baseplan/common/xml_nesting.h"

namespace baseplan::robot {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxMeshBytes = std::size_t{512} << 20;  // one collision mesh file
constexpr std::size_t kMaxTriangles = 5'000'000;

bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

std::vector<std::string> splitPath(const char* variable) {
  std::vector<std::string> out;
  const char* v = std::getenv(variable);
  if (!v) return out;
  std::string s(v);
  std::size_t at = 0;
  while (at <= s.size()) {
    const std::size_t end = std::min(s.find(':', at), s.size());
    if (end > at) out.push_back(s.substr(at, end - at));
    at = end + 1;
  }
  return out;
}

}  // namespace

std::string resolveMeshPath(const std::string& filename, const std::string& urdf_dir,
                            std::vector<std::string>* searched) {
  auto tried = [&](const fs::path& p) {
    if (searched) searched->push_back(p.string());
    return isFile(p);
  };
  const std::string package = "package://";
  if (filename.rfind(package, 0) == 0) {
    const std::string rest = filename.substr(package.size());
    const std::size_t slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    std::error_code ec;
    for (fs::path d = fs::absolute(urdf_dir, ec).lexically_normal(); !d.empty();
         d = d.parent_path()) {
      if (d.filename() == name && tried(d / inside)) return (d / inside).string();
      if (d == d.root_path()) break;
    }
    for (const char* variable : {"BASEPLAN_PACKAGE_PATH", "ROS_PACKAGE_PATH"})
      for (const std::string& p : splitPath(variable)) {
        if (tried(fs::path(p) / name / inside)) return (fs::path(p) / name / inside).string();
        if (fs::path(p).filename() == name && tried(fs::path(p) / inside))
          return (fs::path(p) / inside).string();
      }
    return {};
  }
  const std::string file = "file://";
  fs::path p = filename.rfind(file, 0) == 0 ? fs::path(filename.substr(file.size()))
                                             : fs::path(filename);
  if (p.is_relative()) p = fs::path(urdf_dir) / p;
  p = p.lexically_normal();
  return tried(p) ? p.string() : std::string();
}

std::shared_ptr<const CollisionMesh> loadCollisionMesh(const std::string& filename,
                                                       const Eigen::Vector3d& scale,
                                                       const std::string& urdf_dir,
                                                       const std::string& source,
                                                       const std::string& field) {
  const std::string shown = "'" + filename + "'";
  if (!scale.allFinite() || !(scale.array() != 0).all())
    throw InputError::field(source, field + " scale", "three finite non-zero factors",
                            "a zero or non-finite scale for " + shown);
  std::vector<std::string> searched;
  const std::string path = resolveMeshPath(filename, urdf_dir, &searched);
  if (path.empty()) {
    std::string where;
    for (const std::string& s : searched) where += (where.empty() ? "" : ", ") + s;
    throw InputError::field(source, field,
                            "a readable mesh file (package:// is searched for in the URDF's "
                            "folders, $BASEPLAN_PACKAGE_PATH and $ROS_PACKAGE_PATH)",
                            shown + ", which is not there (searched: " +
                                (where.empty() ? std::string("nowhere: no such package folder")
                                               : where) +
                                ")");
  }
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  // A regular file of a sane size (no FIFO, device, folder). A COLLADA file is read whole here, for
  // the nesting check below; any other only opened.
  std::string collada;
  if (ext == ".dae")
    collada = readRegularFile(path, "mesh file", kMaxMeshBytes);
  else
    ::close(openRegularFile(path, "mesh file", kMaxMeshBytes));
  // Only the formats URDF meshes come in reach assimp: each of its other importers is more of a
  // file format to trust. assimp picks the importer by the extension.
  if (ext != ".stl" && ext != ".dae" && ext != ".obj")
    throw InputError::field(source, field,
                            "a mesh file in STL (.stl), COLLADA (.dae) or Wavefront OBJ (.obj)",
                            shown + " (" + path + ")");
  // COLLADA is XML: assimp's COLLADA reader, and the node walk below, recurse once per level of
  // nested <node>s (a file 100,000 levels deep killed generate_allowed_collisions with SIGSEGV).
  if (ext == ".dae") {
    try {
      checkXmlNesting(collada, path, kMaxMeshXmlNesting);
    } catch (const InputError& e) {
      throw InputError::field(source, field, "a COLLADA mesh file", e.what());
    }
  }

  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode)
    throw InputError::field(source, field, "a mesh file assimp can read (STL, DAE, OBJ...)",
                            shown + " (" + path + "): " + importer.GetErrorString());

  auto mesh = std::make_shared<CollisionMesh>();
  mesh->file = path;
  // Walk the node tree: each mesh's vertices through its node's accumulated transform.
  std::function<void(const aiNode*, const aiMatrix4x4&)> visit = [&](const aiNode* node,
                                                                      const aiMatrix4x4& parent) {
    const aiMatrix4x4 T = parent * node->mTransformation;
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      const aiMesh* m = scene->mMeshes[node->mMeshes[i]];
      const int first = static_cast<int>(mesh->vertices.size());
      for (unsigned v = 0; v < m->mNumVertices; ++v) {
        const aiVector3D p = T * m->mVertices[v];
        mesh->vertices.emplace_back(scale.x() * p.x, scale.y() * p.y, scale.z() * p.z);
      }
      for (unsigned f = 0; f < m->mNumFaces; ++f) {
        const aiFace& face = m->mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines carry no volume
        mesh->triangles.emplace_back(first + static_cast<int>(face.mIndices[0]),
                                     first + static_cast<int>(face.mIndices[1]),
                                     first + static_cast<int>(face.mIndices[2]));
      }
      if (mesh->triangles.size() > kMaxTriangles)
        throw InputError::field(source, field, "at most 5000000 triangles", shown);
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) visit(node->mChildren[c], T);
  };
  visit(scene->mRootNode, aiMatrix4x4());
  if (mesh->triangles.empty())
    throw InputError::field(source, field, "a mesh with triangles", shown + " (" + path +
                                                                         ") holds none");
  for (const Eigen::Vector3d& v : mesh->vertices)
    if (!v.allFinite())
      throw InputError::field(source, field, "finite vertices", shown + " has NaN or infinity");
  return mesh;
}

}  // namespace baseplan::robot
