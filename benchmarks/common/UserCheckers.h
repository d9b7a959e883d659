// Validity checkers of an OMPL user's own, not ompl_ip's: the judge of every path in the tests and benchmarks of
// PathAcceptance, while the problem's scene is only the optimizer's model of them. Each is a lambda over FCL on
// geometry of the user's (a scene of its own, never the model's), so that nothing in ompl_ip recognises it.
#ifndef OMPL_IP_BENCHMARKS_USER_CHECKERS_
#define OMPL_IP_BENCHMARKS_USER_CHECKERS_

#include "ompl_ip/geometry/FclStateValidityChecker.h"
#include "ompl_ip/geometry/Scene.h"
#include "ompl_ip/robot/RigidBodyState.h"

#include <ompl/base/SpaceInformation.h>

#include <atomic>
#include <memory>
#include <string>

namespace ompl_ip
{
    namespace user_checker
    {
        /** \brief The user's robot or world, against the model's. */
        enum class Kind
        {
            STRETCHED,  //!< the robot reaches farther at both ends of its longest axis (stricter than the model)
            TRIMMED,    //!< the robot without its two outermost keypoints (looser than the model)
            SHIFTED,    //!< the world moved (stricter in some places, looser in others)
        };

        /** \brief "stretched", "trimmed" or "shifted". */
        inline const char *name(Kind kind)
        {
            return kind == Kind::STRETCHED ? "stretched" : kind == Kind::TRIMMED ? "trimmed" : "shifted";
        }

        /** \brief The body axis along which the robot is longest (its keypoint spheres' box, or its mesh's). */
        inline int longestAxis(const Scene &scene, double &low, double &high)
        {
            Eigen::AlignedBox3d box;
            if (scene.meshes().robot)
                box = scene.meshes().robot->bounds();
            else
                for (const Keypoint &k : scene.robot().keypoints())
                {
                    box.extend(k.position - Eigen::Vector3d::Constant(k.radius));
                    box.extend(k.position + Eigen::Vector3d::Constant(k.radius));
                }
            int axis = 0;
            (box.max() - box.min()).head(scene.dimension()).maxCoeff(&axis);
            low = box.min()[axis];
            high = box.max()[axis];
            return axis;
        }

        /** \brief \e scene with its robot stretched along its longest axis about the middle of that axis, so that
            each end reaches \e extension robot lengths (that axis's extent) farther, and the original robot kept
            in it: every state the model rejects, the user's robot rejects too. */
        inline ScenePtr stretchedScene(const Scene &scene, double extension)
        {
            double low = 0.0, high = 0.0;
            const int axis = longestAxis(scene, low, high);
            const double centre = 0.5 * (low + high), factor = 1.0 + 2.0 * extension;
            auto stretch = [&](Eigen::Vector3d p)
            {
                p[axis] = centre + factor * (p[axis] - centre);
                return p;
            };
            std::vector<Keypoint> keypoints = scene.robot().keypoints();
            SceneMeshes meshes = scene.meshes();
            if (meshes.robot)
            {
                auto mesh = std::make_shared<TriangleMesh>(*meshes.robot);
                TriangleMesh longer = *meshes.robot;
                for (Eigen::Vector3d &v : longer.vertices)
                    v = stretch(v);
                mesh->append(longer, Eigen::Isometry3d::Identity());
                meshes.robot = mesh;
            }
            else
                for (const Keypoint &k : scene.robot().keypoints())
                    keypoints.push_back({stretch(k.position), k.radius});
            return std::make_shared<Scene>(scene.dimension(), scene.lowerBound(), scene.upperBound(), scene.obstacles(),
                                           KeypointRobot(scene.dimension(), keypoints, scene.robot().endEffector()),
                                           meshes);
        }

        /** \brief \e scene with a robot of keypoints only, without the two farthest from the middle of the longest
            axis: every state it rejects, the model rejects too. */
        inline ScenePtr trimmedScene(const Scene &scene)
        {
            double low = 0.0, high = 0.0;
            const int axis = longestAxis(scene, low, high);
            std::vector<Keypoint> keypoints = scene.robot().keypoints();
            const double centre = 0.5 * (low + high);
            std::sort(keypoints.begin(), keypoints.end(),
                      [&](const Keypoint &a, const Keypoint &b)
                      { return std::abs(a.position[axis] - centre) < std::abs(b.position[axis] - centre); });
            if (keypoints.size() > 2)
                keypoints.resize(keypoints.size() - 2);
            SceneMeshes meshes = scene.meshes();
            meshes.robot = nullptr;
            return std::make_shared<Scene>(scene.dimension(), scene.lowerBound(), scene.upperBound(), scene.obstacles(),
                                           KeypointRobot(scene.dimension(), keypoints, 0), meshes);
        }

        /** \brief \e scene with its boxes and world mesh moved by \e offset. */
        inline ScenePtr shiftedScene(const Scene &scene, const Eigen::Vector3d &offset)
        {
            std::vector<OrientedBox> boxes = scene.obstacles();
            for (OrientedBox &box : boxes)
                box.center += offset;
            SceneMeshes meshes = scene.meshes();
            if (meshes.world)
            {
                auto world = std::make_shared<TriangleMesh>(*meshes.world);
                world->translate(offset);
                meshes.world = world;
                meshes.worldDistance = nullptr;
                meshes.worldDistanceFactory = [] { return SignedDistanceFieldPtr(); };  // FCL alone checks it
            }
            return std::make_shared<Scene>(scene.dimension(), scene.lowerBound(), scene.upperBound(), boxes,
                                           scene.robot(), meshes);
        }

        /** \brief The user's scene of \e kind for the model \e scene (\e extension: STRETCHED's, in robot
            lengths; SHIFTED moves the world by that many robot lengths along y). */
        inline ScenePtr userScene(const Scene &scene, Kind kind, double extension)
        {
            double low = 0.0, high = 0.0;
            longestAxis(scene, low, high);
            switch (kind)
            {
                case Kind::STRETCHED:
                    return stretchedScene(scene, extension);
                case Kind::TRIMMED:
                    return trimmedScene(scene);
                case Kind::SHIFTED:
                    return shiftedScene(scene, Eigen::Vector3d(0.0, extension * (high - low), 0.0));
            }
            return nullptr;
        }

        /** \brief A SpaceInformation as the user builds it: a fresh SE2StateSpace or SE3StateSpace with the
            model's bounds, OMPL's default motion checking (1 % of the space's extent), and as its validity
            checker a lambda over FCL on \e user's robot and world (bounds included); \e calls, when given,
            counts the checks. */
        inline ompl::base::SpaceInformationPtr userSpaceInformation(const Scene &model, const ScenePtr &user,
                                                                    std::atomic<long> *calls = nullptr)
        {
            auto si = std::make_shared<ompl::base::SpaceInformation>(
                rigid_body::createStateSpace(model.dimension(), model.lowerBound(), model.upperBound()));
            auto checker = std::make_shared<FclStateValidityChecker>(si, user);
            si->setStateValidityChecker(
                [checker, calls](const ompl::base::State *state)
                {
                    if (calls)
                        ++*calls;
                    return checker->isValid(state);
                });
            si->setup();
            return si;
        }
    }  // namespace user_checker
}  // namespace ompl_ip

#endif
