// Writes the project's own mesh problems (OMPL.app's format: a cfg, a robot mesh and a world mesh, as Collada and
// as STL) into a folder, by default this one:
//
//   ./build/bin/make_mesh_problems [FOLDER]
//
// wall_hole_L      3D: an L-shaped robot (arms 1.0 and 0.45) through a 0.6 x 0.6 hole in a wall, turned.
// rod_trap         3D: a 1.2 rod inside a closed 1.15 cage with one 0.45 x 0.45 hole in a side.
// maze_planar      2D: a bar through a 4 x 4 maze of 1.0 cells (walls extruded over z in [-0.5, 0.5]).
// bugtrap_planar   2D: a bar out of a bug trap (a box with an inward funnel); no volume.* bounds, so the
//                  bounds are OMPL.app's: the world's box widened to the start and the goal.
//
// Meshes are unions of closed boxes (overlapping at corners); robot meshes are centred on their vertex mean, so
// the cfg's poses place exactly what OMPL.app places.

#include "ompl_ip/io/MeshFile.h"
#include "ompl_ip/io/PathFile.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

using ompl_ip::TriangleMesh;

namespace
{
    void addBox(TriangleMesh &mesh, double cx, double cy, double cz, double sx, double sy, double sz)
    {
        mesh.append(TriangleMesh::box(Eigen::Vector3d(sx, sy, sz)),
                    Eigen::Isometry3d(Eigen::Translation3d(cx, cy, cz)));
    }

    /** A planar wall from (x0, y0) to (x1, y1) (axis-aligned), thickness t, extruded over z in [-0.5, 0.5]. */
    void addPlanarWall(TriangleMesh &mesh, double x0, double y0, double x1, double y1, double t)
    {
        const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
        addBox(mesh, cx, cy, 0.0, std::abs(x1 - x0) + t, std::abs(y1 - y0) + t, 1.0);
    }

    void writeMeshes(const std::string &folder, const std::string &name, TriangleMesh robot, const TriangleMesh &world,
                     unsigned int dimension)
    {
        robot.translate(-ompl_ip::mesh_file::robotCentre(robot, dimension));
        for (const char *extension : {".dae", ".stl"})
        {
            ompl_ip::mesh_file::save(robot, folder + "/" + name + "_robot" + extension);
            ompl_ip::mesh_file::save(world, folder + "/" + name + "_env" + extension);
        }
    }

    void writeText(const std::string &file, const std::string &text)
    {
        ompl_ip::writeFileAtomically(file, text);
        std::printf("wrote %s\n", file.c_str());
    }
}  // namespace

int main(int argc, char **argv)
{
    const std::string folder = argc > 1 ? argv[1] : std::string(OMPL_IP_SOURCE_DIR) + "/benchmarks/problems/meshes";
    std::filesystem::create_directories(folder);

    {  // wall_hole_L
        TriangleMesh robot, world;
        addBox(robot, 0.0, 0.0, 0.0, 1.0, 0.15, 0.15);
        addBox(robot, 0.425, 0.15, 0.0, 0.15, 0.45, 0.15);
        const double h = 0.3, outer = 3.0, t = 0.2;
        addBox(world, 0, (h + outer) / 2, 0, t, outer - h, 2 * outer);
        addBox(world, 0, -(h + outer) / 2, 0, t, outer - h, 2 * outer);
        addBox(world, 0, 0, (h + outer) / 2, t, 2 * h, outer - h);
        addBox(world, 0, 0, -(h + outer) / 2, t, 2 * h, outer - h);
        writeMeshes(folder, "wall_hole_L", robot, world, 3);
        writeText(
            folder + "/wall_hole_L.cfg",
            "# ompl_ip's own mesh problem (benchmarks/problems/meshes/make_mesh_problems.cpp): an L-shaped robot\n"
            "# (arms 1.0 and 0.45, 0.15 thick) through a 0.6 x 0.6 hole in a wall 0.2 thick; it starts and ends\n"
            "# turned by 90 degrees about z, its long arm across the hole.\n"
            "[problem]\nname = wall_hole_L\nrobot = wall_hole_L_robot.dae\nworld = wall_hole_L_env.dae\n"
            "start.x = -1.5\nstart.y = 0.0\nstart.z = 0.0\nstart.axis.x = 0\nstart.axis.y = 0\nstart.axis.z = 1\n"
            "start.theta = 1.5707963\n"
            "goal.x = 1.5\ngoal.y = 0.0\ngoal.z = 0.0\ngoal.axis.x = 0\ngoal.axis.y = 0\ngoal.axis.z = 1\n"
            "goal.theta = 1.5707963\n"
            "volume.min.x = -2.5\nvolume.min.y = -1.5\nvolume.min.z = -1.5\n"
            "volume.max.x = 2.5\nvolume.max.y = 1.5\nvolume.max.z = 1.5\n"
            "[meshes]\nsphere_count = 24\n"
            "[benchmark]\ntime_limit = 10\nmem_limit = 4096\nrun_count = 10\n"
            "[planner]\nrrtconnect =\ninteriorpoint =\nseededinteriorpoint =\n");
    }
    {  // rod_trap
        TriangleMesh robot, world;
        addBox(robot, 0, 0, 0, 1.2, 0.1, 0.1);
        const double inner = 1.15, t = 0.1, half = inner / 2 + t / 2, side = inner + 2 * t, hole = 0.45;
        addBox(world, -half, 0, 0, t, side, side);  // -x face
        addBox(world, 0, half, 0, side, t, side);   // +y, -y, +z, -z faces
        addBox(world, 0, -half, 0, side, t, side);
        addBox(world, 0, 0, half, side, side, t);
        addBox(world, 0, 0, -half, side, side, t);
        // +x face with a centred square hole.
        const double rim = (side - hole) / 2;
        addBox(world, half, (hole + rim) / 2, 0, t, rim, side);
        addBox(world, half, -(hole + rim) / 2, 0, t, rim, side);
        addBox(world, half, 0, (hole + rim) / 2, t, hole, rim);
        addBox(world, half, 0, -(hole + rim) / 2, t, hole, rim);
        writeMeshes(folder, "rod_trap", robot, world, 3);
        writeText(
            folder + "/rod_trap.cfg",
            "# ompl_ip's own mesh problem (benchmarks/problems/meshes/make_mesh_problems.cpp): a rod 1.2 long and\n"
            "# 0.1 thick inside a closed cage of inner side 1.15 (it lies diagonally) with one 0.45 x 0.45 hole\n"
            "# in its +x face 0.1 thick; the goal is outside, the rod along x.\n"
            "[problem]\nname = rod_trap\nrobot = rod_trap_robot.dae\nworld = rod_trap_env.dae\n"
            "start.x = 0.0\nstart.y = 0.0\nstart.z = 0.0\nstart.axis.x = 0\nstart.axis.y = 0\nstart.axis.z = 1\n"
            "start.theta = 0.7853982\n"
            "goal.x = 1.6\ngoal.y = 0.0\ngoal.z = 0.0\ngoal.axis.x = 0\ngoal.axis.y = 0\ngoal.axis.z = 1\n"
            "goal.theta = 0.0\n"
            "volume.min.x = -1.0\nvolume.min.y = -1.0\nvolume.min.z = -1.0\n"
            "volume.max.x = 2.2\nvolume.max.y = 1.0\nvolume.max.z = 1.0\n"
            "[meshes]\nsphere_count = 12\n"
            "[benchmark]\ntime_limit = 10\nmem_limit = 4096\nrun_count = 10\n"
            "[planner]\nrrtconnect =\ninteriorpoint =\nseededinteriorpoint =\n");
    }
    {  // maze_planar: a 4 x 4 maze of unit cells over [0, 4]^2, entrance cell (0, 0), exit cell (3, 3).
        TriangleMesh robot, world;
        addBox(robot, 0, 0, 0, 0.5, 0.12, 0.5);
        const double t = 0.1;
        addPlanarWall(world, 0, 0, 4, 0, t);
        addPlanarWall(world, 0, 4, 4, 4, t);
        addPlanarWall(world, 0, 0, 0, 4, t);
        addPlanarWall(world, 4, 0, 4, 4, t);
        // Inner walls: a serpentine with one opening per row.
        addPlanarWall(world, 0, 1, 3, 1, t);
        addPlanarWall(world, 1, 2, 4, 2, t);
        addPlanarWall(world, 0, 3, 3, 3, t);
        addPlanarWall(world, 2, 0, 2, 0.6, t);  // a stub in the first corridor
        addPlanarWall(world, 2, 2.4, 2, 3, t);  // and one in the third
        writeMeshes(folder, "maze_planar", robot, world, 2);
        writeText(
            folder + "/maze_planar.cfg",
            "# ompl_ip's own mesh problem (benchmarks/problems/meshes/make_mesh_problems.cpp): a bar 0.5 x 0.12\n"
            "# through a serpentine maze of corridors 0.9 wide (walls 0.1 thick, extruded over z in [-0.5, 0.5]).\n"
            "[problem]\nname = maze_planar\nrobot = maze_planar_robot.dae\nworld = maze_planar_env.dae\n"
            "start.x = 0.5\nstart.y = 0.5\nstart.theta = 0.0\n"
            "goal.x = 3.5\ngoal.y = 3.5\ngoal.theta = 0.0\n"
            "volume.min.x = 0.0\nvolume.min.y = 0.0\nvolume.max.x = 4.0\nvolume.max.y = 4.0\n"
            "[benchmark]\ntime_limit = 10\nmem_limit = 4096\nrun_count = 10\n"
            "[planner]\nrrtconnect =\ninteriorpoint =\nseededinteriorpoint =\n");
    }
    {  // bugtrap_planar
        TriangleMesh robot, world;
        addBox(robot, 0, 0, 0, 0.6, 0.1, 0.5);
        const double t = 0.1;
        addPlanarWall(world, -1, -1, 1, -1, t);   // bottom
        addPlanarWall(world, -1, 1, 1, 1, t);     // top
        addPlanarWall(world, -1, -1, -1, 1, t);   // left
        addPlanarWall(world, 1, -1, 1, -0.2, t);  // right, with a mouth at y in (-0.2, 0.2)
        addPlanarWall(world, 1, 0.2, 1, 1, t);
        addPlanarWall(world, 0.5, -0.2, 1, -0.2, t);  // the funnel's lips, pointing in
        addPlanarWall(world, 0.5, 0.2, 1, 0.2, t);
        writeMeshes(folder, "bugtrap_planar", robot, world, 2);
        writeText(folder + "/bugtrap_planar.cfg",
                  "# ompl_ip's own mesh problem (benchmarks/problems/meshes/make_mesh_problems.cpp): a bar 0.6 x 0.1\n"
                  "# out of a bug trap (a 2 x 2 box whose only mouth is a channel 0.3 wide and 0.5 long pointing\n"
                  "# in). No volume.* keys: the bounds are the world's box widened to include the start and goal.\n"
                  "[problem]\nname = bugtrap_planar\nrobot = bugtrap_planar_robot.dae\nworld = bugtrap_planar_env.dae\n"
                  "start.x = -0.4\nstart.y = 0.0\nstart.theta = 1.5707963\n"
                  "goal.x = 2.0\ngoal.y = 0.0\ngoal.theta = 0.0\n"
                  "[benchmark]\ntime_limit = 10\nmem_limit = 4096\nrun_count = 10\n"
                  "[planner]\nrrtconnect =\ninteriorpoint =\nseededinteriorpoint =\n");
    }
    return 0;
}
