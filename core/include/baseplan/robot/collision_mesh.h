#pragma once
// Triangle meshes of URDF <collision><geometry><mesh filename=... scale=.../></geometry>, read with
// assimp: STL (.stl), COLLADA (.dae) and Wavefront OBJ (.obj), the formats URDF meshes come in
// (by extension, in any case; other formats are refused before assimp sees them). A COLLADA file's
// elements may nest at most kMaxMeshXmlNesting levels deep (common/xml_nesting.h): assimp reads
// its <node> tree recursively.
//
// Where a mesh file is looked for (resolveMeshPath):
//   - "package://NAME/REST": the first existing of  D/REST  for each ancestor folder D of the URDF
//     named NAME (the usual NAME/urdf/robot.urdf layout), then  P/NAME/REST  and (P named NAME)
//     P/REST  for each folder P of $BASEPLAN_PACKAGE_PATH, then of $ROS_PACKAGE_PATH (both
//     colon-separated lists, searched in that order);
//   - "file:///abs/path" and absolute paths as they are;
//   - any other relative path against the URDF's folder.
// Units: the vertices are in the mesh file's units times `scale` (URDF: metres), in the frame of
// the collision element's <origin>; assimp reads coordinates in single precision (about 1e-7
// relative, 0.1 um on a 1 m link). assimp's post-processing is limited to triangulation and
// joining identical vertices: no unit conversion, no recentring (a COLLADA file's <up_axis> and
// node transforms are applied, as in ROS's loaders).

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace baseplan::robot {

inline constexpr int kMaxMeshXmlNesting = 256;

struct CollisionMesh {
  std::string file;                       ///< the resolved path it was read from
  std::vector<Eigen::Vector3d> vertices;  ///< [m], scaled, in the shape frame
  std::vector<Eigen::Vector3i> triangles; ///< indices into vertices
};

/// The file a URDF mesh filename names, or "" when none of the places above holds it; `searched`
/// (optional) receives the places tried, for the error message.
std::string resolveMeshPath(const std::string& filename, const std::string& urdf_dir,
                            std::vector<std::string>* searched = nullptr);

/// Reads the mesh `filename` (as written in the URDF) of `field` in `source` (the URDF), scaled
/// per axis. Throws InputError naming the source, the field and the file when it cannot be found
/// (with the places searched), cannot be read or parsed, or holds no triangle.
std::shared_ptr<const CollisionMesh> loadCollisionMesh(const std::string& filename,
                                                       const Eigen::Vector3d& scale,
                                                       const std::string& urdf_dir,
                                                       const std::string& source,
                                                       const std::string& field);

}  // namespace baseplan::robot
