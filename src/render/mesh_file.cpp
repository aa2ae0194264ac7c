// SPDX-License-Identifier: MIT
#include "render/mesh_file.hpp"

#include <assimp/DefaultIOSystem.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <sys/stat.h>

#include <assimp/Importer.hpp>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "math/input_error.hpp"

namespace robomech {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) {
    throw InputError("mesh file '" + path + "': " + why);
}

// Why `path` may not be read as (part of) a mesh: not a regular file (a FIFO would make the
// read wait for ever), or larger than kMaxMeshFileBytes; empty when it may.
std::string why_not_readable(const char* path) {
    struct stat info {};
    if (::stat(path, &info) != 0) return std::strerror(errno);
    if (!S_ISREG(info.st_mode)) return "not a regular file";
    if (static_cast<std::uintmax_t>(info.st_size) > kMaxMeshFileBytes)
        return "the file is " + std::to_string(info.st_size) + " bytes; a mesh file and each " +
               "file it refers to may hold at most " + std::to_string(kMaxMeshFileBytes);
    return "";
}

// assimp opens the files a mesh refers to (an .obj's mtllib, a .gltf's buffers and images) by
// itself: each goes through here and is checked first; what was refused is kept for the
// message, because assimp goes on without a missing material.
class CheckedIOSystem : public Assimp::DefaultIOSystem {
public:
    bool Exists(const char* path) const override {
        struct stat info {};
        if (::stat(path, &info) != 0) return false;  // missing: assimp says so itself
        return accept(path);
    }
    Assimp::IOStream* Open(const char* path, const char* mode) override {
        return accept(path) ? Assimp::DefaultIOSystem::Open(path, mode) : nullptr;
    }
    mutable std::string refused;  // the first file refused, and why

private:
    bool accept(const char* path) const {
        const std::string why = why_not_readable(path);
        if (!why.empty() && refused.empty()) refused = std::string("'") + path + "': " + why;
        return why.empty();
    }
};

// Appends the triangles of every mesh below `node`, placed by the node transforms down to it.
void append_node(const aiScene& scene, const aiNode& node, const aiMatrix4x4& X_file_parent,
                 TriangleMesh& out) {
    const aiMatrix4x4 X_file_node = X_file_parent * node.mTransformation;
    for (unsigned k = 0; k < node.mNumMeshes; ++k) {
        const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
        const int first = static_cast<int>(out.vertices.size());
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D p = X_file_node * mesh.mVertices[v];
            out.vertices.emplace_back(p.x, p.y, p.z);
        }
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3) continue;  // points and lines: nothing to shade
            out.triangles.push_back({first + static_cast<int>(face.mIndices[0]),
                                     first + static_cast<int>(face.mIndices[1]),
                                     first + static_cast<int>(face.mIndices[2])});
        }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c)
        append_node(scene, *node.mChildren[c], X_file_node, out);
}

}  // namespace

TriangleMesh load_mesh_file(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) fail(path, "no such file");
    if (!std::filesystem::is_regular_file(path, ec)) fail(path, "not a regular file");
    if (std::filesystem::file_size(path, ec) == 0 || ec) fail(path, "the file is empty");
    if (const std::string why = why_not_readable(path.c_str()); !why.empty()) fail(path, why);

    Assimp::Importer importer;
    auto* files = new CheckedIOSystem;  // owned by the importer from here on
    importer.SetIOHandler(files);
    // Join corners equal in position and normal; keep normals so that sharp edges stay split.
    const aiScene* scene = importer.ReadFile(
        path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
    if (!files->refused.empty())
        fail(path, "refers to a file that may not be read: " + files->refused);
    if (scene == nullptr)
        fail(path,
             std::string("cannot be read as a mesh (assimp: ") + importer.GetErrorString() + ")");
    if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || scene->mRootNode == nullptr)
        fail(path, "cannot be read as a mesh (assimp: incomplete scene)");

    TriangleMesh mesh;
    append_node(*scene, *scene->mRootNode, aiMatrix4x4(), mesh);
    if (mesh.triangles.empty()) fail(path, "holds no triangles");
    return mesh;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> compute_bounding_box(const TriangleMesh& mesh) {
    if (mesh.vertices.empty()) return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    Eigen::Vector3d lo = mesh.vertices.front(), hi = mesh.vertices.front();
    for (const Eigen::Vector3d& p : mesh.vertices) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return {lo, hi};
}

TriangleMesh load_visual_mesh(const VisualMesh& visual) {
    try {
        return load_mesh_file(visual.file);
    } catch (const InputError& e) {
        if (visual.declared_at.empty()) throw;
        throw InputError(visual.declared_at + ": " + e.what());
    }
}

}  // namespace robomech
