#ifndef OMPL_IP_IO_MESH_FILE_
#define OMPL_IP_IO_MESH_FILE_

#include "ompl_ip/geometry/TriangleMesh.h"

#include <string>

namespace ompl_ip
{
    /** \brief Mesh files (Collada `.dae`, STL, OBJ, PLY, and whatever else assimp reads), read as OMPL.app reads
        them. */
    namespace mesh_file
    {
        /** \brief The seconds assimp may take to read one mesh file (OMPL.app's largest take well under one). */
        constexpr double kMeshReadTimeLimit = 30.0;

        /** \brief The triangles of \e file as OMPL.app sees them: assimp imports with triangulation, joining of
            identical vertices, sorting by primitive type and graph optimization; the scene graph is walked from
            the root, each mesh's vertices taken through the product of its node's and its ancestors' transforms,
            in assimp's coordinates (no unit or up-axis conversion). Vertices of point and line meshes are kept
            (they count in the robot's centre, as in OMPL.app), their primitives are not. Throws InputError naming
            the file when it does not exist, assimp cannot read it (with assimp's reason) or it holds no
            triangle, a face refers to a vertex that is not there, a PLY header has no `end_header`, or assimp does
            not finish within \e timeLimit seconds or crashes: assimp reads in a child process, so that a malformed
            file that makes one of its readers loop, exhaust memory or crash costs at most \e timeLimit. */
        TriangleMesh load(const std::string &file, double timeLimit = kMeshReadTimeLimit);

        /** \brief load() without the child process and its time limit: assimp reads in this process, so a file
            that makes it loop or crash takes this process with it. For callers that isolate themselves (the mesh
            fuzzer, which runs each input under libFuzzer's own time limit); everything else uses load(). */
        TriangleMesh loadInThisProcess(const std::string &file);

        /** \brief The mean of all loaded vertices, which OMPL.app moves the robot mesh by minus, with its z set
            to 0 for a planar (\e dimension 2) problem. */
        Eigen::Vector3d robotCentre(const TriangleMesh &mesh, unsigned int dimension);

        /** \brief Write \e mesh with assimp's exporter, the format from the extension: `.dae` (Collada), `.stl`
            (ASCII STL), `.obj`, `.ply`. Throws InputError naming the file on an unknown extension or when assimp
            fails. */
        void save(const TriangleMesh &mesh, const std::string &file);
    }  // namespace mesh_file
}  // namespace ompl_ip

#endif
