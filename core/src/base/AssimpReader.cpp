// FBX, glTF, Collada and 3DS characters through assimp, as one template: every mesh of the scene
// in node order, placed by its node's accumulated transform (so eyes and teeth sit where the
// authoring tool put them), one group per node, its material, and UV channel 0 per face corner.
//
// Vertices: these formats split a vertex wherever a corner attribute changes (a UV seam, a hard
// normal), and FBX and Collada come out of assimp with one vertex per face corner. A template
// needs one vertex per point of the surface, or a seam tears open when it animates; so vertices
// with the same position are merged within one mesh (never across meshes: an eyelid touching an
// eyeball stays two parts), first-seen order kept, and the UVs stay per corner. No other
// post-processing: assimp's own (JoinIdenticalVertices, PreTransformVertices) also weld on normals
// or regroup meshes by material.
#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <cmath>
#include <map>
#include <tuple>

#include "base/MeshFormats.h"
#include "parley/base/Error.h"

namespace parley::meshio {
namespace {

// One mesh as placed by one node (a mesh used by two nodes is two parts).
struct Part {
    const aiMesh* mesh;
    aiMatrix4x4 transform;
    std::string group;
};

// Names end up on `g`/`usemtl` lines: one line, no surrounding blanks, never empty.
std::string cleanName(const aiString& raw, const std::string& fallback) {
    std::string name(raw.C_Str());
    for (char& c : name)
        if (static_cast<unsigned char>(c) < 0x20) c = '_';
    const auto first = name.find_first_not_of(' ');
    if (first == std::string::npos) return fallback;
    return name.substr(first, name.find_last_not_of(' ') - first + 1);
}

bool hasPolygons(const aiMesh* mesh) {
    return mesh->mNumFaces > 0 && (mesh->mPrimitiveTypes & (aiPrimitiveType_TRIANGLE | aiPrimitiveType_POLYGON));
}

void collectParts(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, std::vector<Part>& parts) {
    const aiMatrix4x4 transform = parent * node->mTransformation;
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
        const unsigned index = node->mMeshes[i];
        if (index >= scene->mNumMeshes || !hasPolygons(scene->mMeshes[index])) continue;  // points, lines
        const aiMesh* mesh = scene->mMeshes[index];
        parts.push_back(
            {mesh, transform, cleanName(node->mName, cleanName(mesh->mName, "mesh_" + std::to_string(index)))});
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) collectParts(scene, node->mChildren[c], transform, parts);
}

std::uint32_t intern(std::map<std::string, std::uint32_t>& index, std::vector<std::string>& names,
                     const std::string& name) {
    const auto [it, inserted] = index.emplace(name, std::uint32_t(names.size()));
    if (inserted) names.push_back(name);
    return it->second;
}

class SceneMerger {
public:
    SceneMerger(const std::string& path, const aiScene* scene) : path_(path), scene_(scene) {}

    Mesh merge(const std::vector<Part>& parts) {
        bool anyUvs = false, anyMaterial = false;
        for (const Part& p : parts) {
            anyUvs = anyUvs || p.mesh->HasTextureCoords(0);
            anyMaterial = anyMaterial || materialName(p.mesh) != AI_DEFAULT_MATERIAL_NAME;
        }
        for (const Part& p : parts) add(p, anyUvs, anyMaterial);
        return std::move(mesh_);
    }

private:
    std::string materialName(const aiMesh* m) const {
        if (m->mMaterialIndex >= scene_->mNumMaterials) return AI_DEFAULT_MATERIAL_NAME;
        return cleanName(scene_->mMaterials[m->mMaterialIndex]->GetName(),
                         "material_" + std::to_string(m->mMaterialIndex));
    }

    void add(const Part& part, bool withUvs, bool withMaterials) {
        const aiMesh* m = part.mesh;
        // Position-merged vertex per assimp vertex, in first-seen order.
        std::map<std::tuple<float, float, float>, std::uint32_t> byPosition;
        std::vector<std::uint32_t> vertexOf(m->mNumVertices);
        for (unsigned v = 0; v < m->mNumVertices; ++v) {
            const aiVector3D& p = m->mVertices[v];
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                throw Error(path_, "mesh '" + part.group + "' has a vertex that is not a finite number");
            const auto [it, inserted] =
                byPosition.emplace(std::make_tuple(p.x, p.y, p.z), std::uint32_t(mesh_.vertexCount()));
            if (inserted) {
                if (mesh_.vertexCount() >= 0xfffffff0u) throw Error(path_, "too many vertices for one template");
                const aiVector3D placed = part.transform * p;
                mesh_.positions.insert(mesh_.positions.end(), {placed.x, placed.y, placed.z});
            }
            vertexOf[v] = it->second;
        }
        // UVs: channel 0, shared where equal within the mesh; a part without any (teeth, say, in
        // a textured head) maps to one (0, 0) so every corner has one, as OBJ export needs.
        std::vector<std::uint32_t> uvOf;
        if (withUvs) {
            uvOf.resize(m->mNumVertices);
            std::map<std::pair<float, float>, std::uint32_t> byUv;
            for (unsigned v = 0; v < m->mNumVertices; ++v) {
                const aiVector3D uv = m->HasTextureCoords(0) ? m->mTextureCoords[0][v] : aiVector3D(0.f, 0.f, 0.f);
                const auto [it, inserted] =
                    byUv.emplace(std::make_pair(uv.x, uv.y), std::uint32_t(mesh_.uvs.size() / 2));
                if (inserted) mesh_.uvs.insert(mesh_.uvs.end(), {uv.x, uv.y});
                uvOf[v] = it->second;
            }
        }
        // A mirrored part (an eye placed with scale -1) would come out inside-out: its corners
        // are listed the other way round.
        const bool mirrored = part.transform.Determinant() < 0;
        const std::uint32_t group = intern(groupIndex_, mesh_.groupNames, part.group);
        const std::uint32_t material = withMaterials ? intern(materialIndex_, mesh_.materialNames, materialName(m)) : 0;
        for (unsigned f = 0; f < m->mNumFaces; ++f) {
            const aiFace& face = m->mFaces[f];
            if (face.mNumIndices < 3) continue;  // a point or line among the polygons
            if (mesh_.faceStart.empty()) mesh_.faceStart.push_back(0);
            for (unsigned c = 0; c < face.mNumIndices; ++c) {
                const unsigned v = face.mIndices[mirrored ? face.mNumIndices - 1 - c : c];
                if (v >= m->mNumVertices) throw Error(path_, "mesh '" + part.group + "' has a face index out of range");
                mesh_.faceVertices.push_back(vertexOf[v]);
                if (withUvs) mesh_.faceUvs.push_back(uvOf[v]);
            }
            mesh_.faceStart.push_back(std::uint32_t(mesh_.faceVertices.size()));
            mesh_.faceGroup.push_back(group);
            if (withMaterials) mesh_.faceMaterial.push_back(material);
        }
    }

    const std::string& path_;
    const aiScene* scene_;
    Mesh mesh_;
    std::map<std::string, std::uint32_t> groupIndex_, materialIndex_;
};

}  // namespace

Mesh readWithAssimp(const std::string& path) {
    Assimp::Importer importer;
    // FBX pivots would otherwise arrive as extra "$AssimpFbx$" helper nodes between a part and
    // its parent; folded in, each part keeps its own node name.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
    const aiScene* scene = importer.ReadFile(path, 0);
    if (!scene) throw Error(path, std::string("cannot import (") + importer.GetErrorString() + ")");
    std::vector<Part> parts;
    if (scene->mRootNode) collectParts(scene, scene->mRootNode, aiMatrix4x4(), parts);
    if (parts.empty()) throw Error(path, "has no meshes (nothing with faces in the scene)");
    return SceneMerger(path, scene).merge(parts);
}

}  // namespace parley::meshio
