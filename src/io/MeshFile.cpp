#include "ompl_ip/io/MeshFile.h"
#include "ompl_ip/util/ChildProcess.h"
#include "ompl_ip/util/Exception.h"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <boost/algorithm/string.hpp>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

namespace
{
    /** Throws unless a file that starts as a PLY file ("ply") ends its header with an `end_header` line within its
        first 64 kB: assimp 5.2's PLY reader loops forever, allocating, on a header without one (found by
        fuzz/run_fuzzers.sh; a misspelt `end-header` is enough). */
    void requireCompletePlyHeader(const std::string &file)
    {
        std::ifstream in(file, std::ios::binary);
        std::string line;
        if (!std::getline(in, line) || boost::algorithm::trim_copy(line) != "ply")
            return;
        std::size_t read = line.size() + 1;
        while (std::getline(in, line) && read < 65536)
        {
            read += line.size() + 1;
            if (boost::algorithm::trim_copy(line) == "end_header")
                return;
        }
        throw ompl_ip::InputError(file + ": a PLY file whose header has no end_header line (within its first 64 kB)");
    }

    /** Append the vertices and triangles of \e node's meshes and its children's, through \e transform (the
        product of the ancestors' transforms, as OMPL.app's assimpUtil accumulates it). Throws InputError naming
        \e file on a face that refers to a vertex its mesh does not have. */
    void collect(const std::string &file, const aiScene *scene, const aiNode *node, aiMatrix4x4 transform,
                 ompl_ip::TriangleMesh &mesh)
    {
        transform *= node->mTransformation;
        for (unsigned int m = 0; m < node->mNumMeshes; ++m)
        {
            if (node->mMeshes[m] >= scene->mNumMeshes)
                throw ompl_ip::InputError(file + ": a node refers to mesh " + std::to_string(node->mMeshes[m]) +
                                          " of " + std::to_string(scene->mNumMeshes));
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
                for (unsigned int i = 0; i < face.mNumIndices; ++i)
                    if (face.mIndices[i] >= part->mNumVertices)
                        throw ompl_ip::InputError(file + ": a face of mesh " + std::to_string(node->mMeshes[m]) +
                                                  " refers to vertex " + std::to_string(face.mIndices[i]) + " of " +
                                                  std::to_string(part->mNumVertices));
                if (face.mNumIndices == 3)
                    mesh.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]),
                                                base + static_cast<int>(face.mIndices[1]),
                                                base + static_cast<int>(face.mIndices[2]));
            }
        }
        for (unsigned int c = 0; c < node->mNumChildren; ++c)
            collect(file, scene, node->mChildren[c], transform, mesh);
    }
    /** One importer for the process, made before the first fork: making one registers every reader and
        post-processing step of assimp (about 10 ms), which each reading child then inherits ready-made. */
    Assimp::Importer &sharedImporter()
    {
        static Assimp::Importer importer;
        return importer;
    }

    /** The triangles of \e file read by assimp in this process (see mesh_file::load()). */
    ompl_ip::TriangleMesh readWithAssimp(const std::string &file)
    {
        Assimp::Importer &importer = sharedImporter();
        const aiScene *scene = importer.ReadFile(file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                           aiProcess_SortByPType | aiProcess_OptimizeGraph);
        if (scene == nullptr || scene->mRootNode == nullptr)
            throw ompl_ip::InputError(file +
                                      ": assimp cannot read this mesh: " + std::string(importer.GetErrorString()));
        ompl_ip::TriangleMesh mesh;
        mesh.source = file;
        collect(file, scene, scene->mRootNode, aiMatrix4x4(), mesh);
        if (mesh.triangles.empty())
            throw ompl_ip::InputError(file + ": the mesh has no triangles");
        for (const Eigen::Vector3d &v : mesh.vertices)
            if (!v.allFinite())
                throw ompl_ip::InputError(file + ": the mesh has a vertex that is not a finite number");
        return mesh;
    }

    /** What the reading child sends its parent: a status byte (0: the mesh, 1: an InputError's message), then the
        mesh's vertices and triangles, or the message. */
    std::string encode(const ompl_ip::TriangleMesh &mesh)
    {
        std::string out(1, '\0');
        const std::uint64_t counts[2] = {mesh.vertices.size(), mesh.triangles.size()};
        out.append(reinterpret_cast<const char *>(counts), sizeof(counts));
        for (const Eigen::Vector3d &v : mesh.vertices)
            out.append(reinterpret_cast<const char *>(v.data()), 3 * sizeof(double));
        for (const Eigen::Vector3i &t : mesh.triangles)
            out.append(reinterpret_cast<const char *>(t.data()), 3 * sizeof(int));
        return out;
    }

    /** The mesh encode() made, or false when \e data is not one. */
    bool decode(const std::string &data, ompl_ip::TriangleMesh &mesh)
    {
        std::uint64_t counts[2];
        if (data.size() < 1 + sizeof(counts) || data[0] != '\0')
            return false;
        std::memcpy(counts, data.data() + 1, sizeof(counts));
        const std::size_t vertexBytes = 3 * sizeof(double), triangleBytes = 3 * sizeof(int);
        if (counts[0] > data.size() / vertexBytes || counts[1] > data.size() / triangleBytes ||
            data.size() != 1 + sizeof(counts) + counts[0] * vertexBytes + counts[1] * triangleBytes)
            return false;
        const char *at = data.data() + 1 + sizeof(counts);
        mesh.vertices.resize(counts[0]);
        for (Eigen::Vector3d &v : mesh.vertices)
        {
            std::memcpy(v.data(), at, vertexBytes);
            at += vertexBytes;
        }
        mesh.triangles.resize(counts[1]);
        for (Eigen::Vector3i &t : mesh.triangles)
        {
            std::memcpy(t.data(), at, triangleBytes);
            at += triangleBytes;
        }
        return true;
    }
}  // namespace

ompl_ip::TriangleMesh ompl_ip::mesh_file::load(const std::string &file, double timeLimit)
{
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error))
        throw InputError(file + ": no such mesh file");
    requireCompletePlyHeader(file);
    OMPL_IP_REQUIRE(timeLimit > 0.0, "mesh_file::load: the time limit must be positive");

    // assimp reads in a child process: a malformed file that makes one of its readers loop, exhaust memory or
    // crash (found by fuzz/run_fuzzers.sh in its PLY and Collada readers) ends in an InputError, not in a hang.
    sharedImporter();
    const ChildProcessResult child = runInChildProcess(
        [&]
        {
            try
            {
                return encode(readWithAssimp(file));
            }
            catch (const std::exception &e)
            {
                return std::string(1, '\1') + e.what();
            }
        },
        timeLimit);
    char limit[32];
    std::snprintf(limit, sizeof(limit), "%g", timeLimit);
    if (child.late)
        throw InputError(file + ": assimp did not finish reading this mesh in " + limit +
                         " s (a malformed file makes some of its readers loop)");
    if (!child.completed)
        throw InputError(file + ": assimp crashed reading this mesh (" + child.ending + ")");
    const std::string &reply = child.output;
    if (!reply.empty() && reply[0] == '\1')
        throw InputError(reply.substr(1));
    TriangleMesh mesh;
    if (!decode(reply, mesh))
        throw InputError(file + ": the mesh reader's reply was cut short");
    mesh.source = file;
    return mesh;
}

ompl_ip::TriangleMesh ompl_ip::mesh_file::loadInThisProcess(const std::string &file)
{
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error))
        throw InputError(file + ": no such mesh file");
    requireCompletePlyHeader(file);
    TriangleMesh mesh = readWithAssimp(file);
    mesh.source = file;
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
