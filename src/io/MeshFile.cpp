#include "ompl_ip/io/MeshFile.h"
#include "ompl_ip/util/Exception.h"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <boost/algorithm/string.hpp>

#include <filesystem>
#include <map>

namespace
{
    /** Append the vertices and triangles of \e node's meshes and its children's, through \e transform (the
        product of the ancestors' transforms, as OMPL.app's assimpUtil accumulates it). */
    void collect(const aiScene *scene, const aiNode *node, aiMatrix4x4 transform, ompl_ip::TriangleMesh &mesh)
    {
        transform *= node->mTransformation;
        for (unsigned int m = 0; m < node->mNumMeshes; ++m)
        {
            const aiMesh *part = scene->mMeshes[node->mMeshes[m]];
            const int base = static_cast<int>(mesh.vertices.size());
            for (unsigned int v = 0; v < part->mNumVertices; ++v)
            {
                const aiVector3D p = transform * part->mVertices[v];
                mesh.vertices.emplace_back(p.x, p.y, p.z);
            }
            for (unsigned int f = 0; f < part->mNumFaces; ++f)
            {
                const aiFace &face = part->mFaces[f];
                if (face.mNumIndices == 3)
                    mesh.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]),
                                                base + static_cast<int>(face.mIndices[1]),
                                                base + static_cast<int>(face.mIndices[2]));
            }
        }
        for (unsigned int c = 0; c < node->mNumChildren; ++c)
            collect(scene, node->mChildren[c], transform, mesh);
    }
}  // namespace

ompl_ip::TriangleMesh ompl_ip::mesh_file::load(const std::string &file)
{
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error))
        throw InputError(file + ": no such mesh file");
    Assimp::Importer importer;
    const aiScene *scene = importer.ReadFile(file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                       aiProcess_SortByPType | aiProcess_OptimizeGraph);
    if (scene == nullptr || scene->mRootNode == nullptr)
        throw InputError(file + ": assimp cannot read this mesh: " + std::string(importer.GetErrorString()));
    TriangleMesh mesh;
    mesh.source = file;
    collect(scene, scene->mRootNode, aiMatrix4x4(), mesh);
    if (mesh.triangles.empty())
        throw InputError(file + ": the mesh has no triangles");
    for (const Eigen::Vector3d &v : mesh.vertices)
        if (!v.allFinite())
            throw InputError(file + ": the mesh has a vertex that is not a finite number");
    return mesh;
}

Eigen::Vector3d ompl_ip::mesh_file::robotCentre(const TriangleMesh &mesh, unsigned int dimension)
{
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d &v : mesh.vertices)
        sum += v;
    Eigen::Vector3d centre = mesh.vertices.empty() ? sum : Eigen::Vector3d(sum / double(mesh.vertices.size()));
    if (dimension == 2)
        centre.z() = 0.0;
    return centre;
}

void ompl_ip::mesh_file::save(const TriangleMesh &mesh, const std::string &file)
{
    static const std::map<std::string, std::string> formats{
        {".dae", "collada"}, {".stl", "stl"}, {".obj", "obj"}, {".ply", "ply"}};
    const std::string extension = boost::algorithm::to_lower_copy(std::filesystem::path(file).extension().string());
    const auto format = formats.find(extension);
    if (format == formats.end())
        throw InputError(file + ": unknown mesh extension \"" + extension + "\" (.dae, .stl, .obj or .ply)");
    OMPL_IP_REQUIRE(!mesh.empty(), "Cannot save a mesh without triangles");

    // One mesh under the root node, with one default material (the exporters need one).
    aiScene scene;
    scene.mRootNode = new aiNode();
    scene.mMaterials = new aiMaterial *[1] { new aiMaterial() };
    scene.mNumMaterials = 1;
    auto *part = new aiMesh();
    scene.mMeshes = new aiMesh *[1] { part };
    scene.mNumMeshes = 1;
    scene.mRootNode->mMeshes = new unsigned int[1]{0};
    scene.mRootNode->mNumMeshes = 1;
    part->mMaterialIndex = 0;
    part->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    part->mNumVertices = static_cast<unsigned int>(mesh.vertices.size());
    part->mVertices = new aiVector3D[part->mNumVertices];
    for (unsigned int v = 0; v < part->mNumVertices; ++v)
        part->mVertices[v] =
            aiVector3D(static_cast<ai_real>(mesh.vertices[v].x()), static_cast<ai_real>(mesh.vertices[v].y()),
                       static_cast<ai_real>(mesh.vertices[v].z()));
    part->mNumFaces = static_cast<unsigned int>(mesh.triangles.size());
    part->mFaces = new aiFace[part->mNumFaces];
    for (unsigned int f = 0; f < part->mNumFaces; ++f)
    {
        part->mFaces[f].mNumIndices = 3;
        part->mFaces[f].mIndices = new unsigned int[3];
        for (int c = 0; c < 3; ++c)
            part->mFaces[f].mIndices[c] = static_cast<unsigned int>(mesh.triangles[f][c]);
    }
    Assimp::Exporter exporter;
    if (exporter.Export(&scene, format->second, file) != AI_SUCCESS)
        throw InputError(file + ": assimp cannot write the mesh: " + std::string(exporter.GetErrorString()));
}
