#ifndef OMPL_IP_IO_PROBLEM_FILE_
#define OMPL_IP_IO_PROBLEM_FILE_

#include "ompl_ip/geometry/Scene.h"
#include "ompl_ip/io/MeshScene.h"

#include <ompl/base/OptimizationObjective.h>

#include <Eigen/Geometry>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ompl_ip
{
    /** \brief The `[benchmark]` section of a problem file; unset values take the benchmark tool's defaults. */
    struct BenchmarkSettings
    {
        std::optional<double> timeLimit;       //!< `time_limit`, seconds per run
        std::optional<double> memoryLimit;     //!< `mem_limit`, MB per run
        std::optional<unsigned int> runCount;  //!< `run_count`
        std::optional<std::string> output;     //!< `output`, where the log goes (relative to the cfg's folder)
        std::optional<bool> simplify;          //!< `simplify`, whether OMPL's simplifier post-processes paths
    };

    /** \brief A planner configuration of the `[planner]` section, as OMPL.app reads it: each bare `rrtconnect=`
        line is one more configuration, `rrtconnect.range=0.5` sets a parameter of the latest one, and
        `rrtconnect.name=...` names it in benchmark logs. */
    struct PlannerConfiguration
    {
        std::string planner;                            //!< the key, in lower case (`rrtconnect`)
        std::string label;                              //!< `.name`, empty when not given
        std::map<std::string, std::string> parameters;  //!< parameter name to value, as written
        int line{0};                                    //!< the line that started it, for messages
    };

    /** \brief A motion planning problem read from an OMPL.app `.cfg` file (DESIGN.md §6), with our extension
        sections for box worlds and sphere robots (`[obstacles]`, `[robot]`), goal sets (`[goal_set]`) and mesh
        settings (`[meshes] sphere_count`, `sdf_resolution`). Poses are 3D isometries; planar ones lie in z = 0
        and turn about z.

        Meshes (`[problem] robot`, `world`, relative to the cfg's folder) are read as OMPL.app reads them
        (mesh_file::load) and made a scene by meshScene() with OMPL.app's centring: the robot mesh is moved by
        minus its vertex mean (z kept for planar problems) and covered by `sphere_count` spheres for the
        optimizer; the world mesh gets a distance grid of `sdf_resolution` nodes along its longest side. Without
       `volume.*` keys the bounds are the world mesh's box widened to include the start and goal, as in OMPL.app. */
    struct Problem
    {
        std::string file;                        //!< the file it was read from
        std::string name;                        //!< `[problem] name` (default: the file's stem)
        ScenePtr scene;                          //!< bounds, obstacles, robot
        std::vector<std::string> obstacleKeys;   //!< the `[obstacles]` key of each obstacle, for messages
        Eigen::Isometry3d start;                 //!< `start.*`
        Eigen::Isometry3d goal;                  //!< `goal.*`
        std::vector<Eigen::Isometry3d> goalSet;  //!< the `[goal_set]` grid (empty when absent)
        std::optional<double> threshold;         //!< `threshold`: goal tolerance in the state space's metric
        bool containment{false};                 //!< `[meshes] containment`: see ValiditySettings::containment
        std::string objective;  //!< `objective`: "length", "max min clearance", "mechanical work" or ""
        std::optional<double> objectiveThreshold;    //!< `objective.threshold`: the cost that satisfies it
        BenchmarkSettings benchmark;                 //!< `[benchmark]`
        std::vector<PlannerConfiguration> planners;  //!< `[planner]`, in file order
    };

    /** \brief Read a problem file. Throws ompl_ip::InputError whose message names the file, the line, the key
        and the value at fault: malformed INI syntax, a missing required key, a value that is not a finite
        number, a box with a non-positive extent, a sphere with a non-positive radius, inconsistent 2D/3D keys.
        Unknown keys and sections are ignored with one warning each, as OMPL.app does. */
    Problem loadProblem(const std::string &file);

    /** \brief Parse problem text; \e file is used in messages and to resolve relative paths. */
    Problem parseProblem(const std::string &text, const std::string &file);

    /** \brief The problem's optimization objective for \e si, as OMPL.app makes it (PathLengthOptimizationObjective,
        MaximizeMinClearanceObjective or MechanicalWorkOptimizationObjective, with its cost threshold), or null
        without an `objective` key. */
    ompl::base::OptimizationObjectivePtr problemObjective(const Problem &problem,
                                                          const ompl::base::SpaceInformationPtr &si);

    /** \brief Check what needs the scene: the start, the goal and every goal of the goal set must be in bounds
        and collision-free. Throws ompl_ip::InputError naming the key (`start`, `goal`, `goal_set` entry) and
        the pose. */
    void validateProblem(const Problem &problem);
}  // namespace ompl_ip

#endif
