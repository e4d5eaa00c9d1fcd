#include "core/geometry/mesh_io.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <functional>
#include <stdexcept>

#include "core/geometry/mesh_file_check.h"
#include "core/util/input_file.h"

namespace placegrasp {

TriangleMesh LoadMesh(const std::string& path) {
  RequireRegularFile(path, "mesh file");
  RequireCompleteMeshFile(path);
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // ValidateDataStructure first: malformed files (an OFF with fewer faces than its header
  // declares) otherwise reach assertions that abort inside assimp's later steps (found by the
  // mesh fuzzer; tests/fuzz/regressions/mesh/).
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                  aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw std::invalid_argument("mesh file '" + path +
                                "' could not be read: " + importer.GetErrorString());
  }
  double unit_scale = 1.0;  // FBX and a few formats declare a unit; assimp reports it here
  if (scene->mMetaData) scene->mMetaData->Get("UnitScaleFactor", unit_scale);
  if (!(unit_scale > 0)) unit_scale = 1.0;

  TriangleMesh mesh;
  std::function<void(const aiNode*, const aiMatrix4x4&)> visit = [&](const aiNode* node,
                                                                     const aiMatrix4x4& parent) {
    const aiMatrix4x4 transform = parent * node->mTransformation;
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      const aiMesh* part = scene->mMeshes[node->mMeshes[m]];
      const int offset = static_cast<int>(mesh.vertices.size());
      for (unsigned v = 0; v < part->mNumVertices; ++v) {
        const aiVector3D p = transform * part->mVertices[v];
        mesh.vertices.emplace_back(unit_scale * p.x, unit_scale * p.y, unit_scale * p.z);
      }
      for (unsigned f = 0; f < part->mNumFaces; ++f) {
        const aiFace& face = part->mFaces[f];
        if (face.mNumIndices != 3) continue;
        mesh.faces.emplace_back(offset + face.mIndices[0], offset + face.mIndices[1],
                                offset + face.mIndices[2]);
      }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) visit(node->mChildren[c], transform);
  };
  visit(scene->mRootNode, aiMatrix4x4());
  if (mesh.faces.empty()) {
    throw std::invalid_argument("mesh file '" + path + "' holds no triangles");
  }
  return mesh;
}

void WritePly(const TriangleMesh& mesh, const std::string& path) {
  aiScene scene;
  scene.mRootNode = new aiNode();
  scene.mMaterials = new aiMaterial* [1] { new aiMaterial() };
  scene.mNumMaterials = 1;
  scene.mMeshes = new aiMesh* [1] { new aiMesh() };
  scene.mNumMeshes = 1;
  scene.mRootNode->mMeshes = new unsigned[1]{0};
  scene.mRootNode->mNumMeshes = 1;
  aiMesh* out = scene.mMeshes[0];
  out->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  out->mNumVertices = static_cast<unsigned>(mesh.vertices.size());
  out->mVertices = new aiVector3D[out->mNumVertices];
  for (unsigned i = 0; i < out->mNumVertices; ++i) {
    const auto& v = mesh.vertices[i];
    out->mVertices[i] = aiVector3D(v.x(), v.y(), v.z());
  }
  if (mesh.colors.size() == mesh.vertices.size() && !mesh.colors.empty()) {
    out->mColors[0] = new aiColor4D[out->mNumVertices];
    for (unsigned i = 0; i < out->mNumVertices; ++i) {
      const auto& c = mesh.colors[i];
      out->mColors[0][i] = aiColor4D(c.x(), c.y(), c.z(), 1.0f);
    }
  }
  out->mNumFaces = static_cast<unsigned>(mesh.faces.size());
  out->mFaces = new aiFace[out->mNumFaces];
  for (unsigned f = 0; f < out->mNumFaces; ++f) {
    out->mFaces[f].mNumIndices = 3;
    out->mFaces[f].mIndices = new unsigned[3]{static_cast<unsigned>(mesh.faces[f][0]),
                                              static_cast<unsigned>(mesh.faces[f][1]),
                                              static_cast<unsigned>(mesh.faces[f][2])};
  }
  Assimp::Exporter exporter;
  if (exporter.Export(&scene, "ply", path) != AI_SUCCESS) {
    throw std::runtime_error("could not write PLY file '" + path +
                             "': " + exporter.GetErrorString());
  }
}

}  // namespace placegrasp
