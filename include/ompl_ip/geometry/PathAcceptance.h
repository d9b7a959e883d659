#ifndef OMPL_IP_GEOMETRY_PATH_ACCEPTANCE_
#define OMPL_IP_GEOMETRY_PATH_ACCEPTANCE_

#include "ompl_ip/geometry/FclStateValidityChecker.h"
#include "ompl_ip/geometry/PathVerifier.h"
#include "ompl_ip/geometry/Scene.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <string>

namespace ompl_ip
{
    /** \brief What PathAcceptance::check() found: the first defect of a path, if any. */
    struct PathCheck
    {
        /** \brief Which check a path failed first. */
        enum class Defect
        {
            NONE,         //!< the path is accepted
            EMPTY,        //!< the path has no states
            STATE,        //!< the SpaceInformation's isValid() rejects a vertex
            MOTION,       //!< the SpaceInformation's checkMotion() rejects a segment
            INDEPENDENT,  //!< the independent check (PathVerifier) rejects a state between the checked ones
        };

        /** \brief The path is accepted. */
        bool accepted{false};

        /** \brief The first defect (NONE when accepted). */
        Defect defect{Defect::EMPTY};

        /** \brief The invalid vertex (STATE) or the first vertex of the rejected segment (MOTION, INDEPENDENT). */
        std::size_t index{0};

        /** \brief Where along that segment (0 at its first state, 1 at its last) the last state known valid is. */
        double lastValidFraction{0.0};

        /** \brief Where along that segment the first rejected state is (a bound for MOTION: the next state OMPL's
            discrete motion checking would check after the last valid one). */
        double invalidFraction{0.0};

        /** \brief Why the path is not accepted, empty when it is. */
        std::string reason;

        /** \brief The independent check of the path, when it ran (the SpaceInformation's checker is ompl_ip's own
            and the SpaceInformation's checks passed). */
        PathVerification verification;
    };

    /** \brief The one rule by which ompl_ip lets a path out, as a solution, a refinement or a repair: the
        SpaceInformation decides.

        A path is accepted when the SpaceInformation's own isValid() accepts every vertex (the first included) and
        its checkMotion() every segment, whatever StateValidityChecker and MotionValidator the user installed; when
        that checker is ompl_ip's own FclStateValidityChecker (the SpaceInformation comes from
        createSpaceInformation(), or the user installed one), the independent check (PathVerifier, on the scene's
        real geometry at a fine resolution) must pass too. With a user's checker the scene is only the optimizer's
        model of it, and the user's checker is the judge: modelAccepts() tells what the model says of a path the
        judge rejected. InteriorPoint, InteriorPointSimplifier, SeededInteriorPoint, PathRepair and the command
        line all decide through this class.

        Thread-safe as the SpaceInformation's checker is (check() calls isValid() and checkMotion() only). */
    class PathAcceptance
    {
    public:
        /** \brief The acceptance of paths of \e si, whose optimizer model is \e scene. */
        PathAcceptance(const ompl::base::SpaceInformationPtr &si, ScenePtr scene);

        /** \brief Check \e path from its segment \e firstSegment on (the vertices and segments before it are taken
            as accepted). */
        PathCheck check(const ompl::geometric::PathGeometric &path, std::size_t firstSegment = 0) const;

        /** \brief Whether the SpaceInformation's checker is ompl_ip's own, so that the independent check applies. */
        bool checkerIsOurs() const { return ours_ != nullptr; }

        /** \brief Whether the scene's own exact geometry (PathVerifier, no margin) finds \e path free: what the
            optimizer's model says of it. */
        bool modelAccepts(const ompl::geometric::PathGeometric &path) const;

        /** \brief The scene's FCL clearance of \e state (the model's; negative penetration when it collides). */
        double modelClearance(const ompl::base::State *state) const;

        /** \brief The state \e fraction of the way along segment \e index of \e path, written into \e out. */
        void stateAlong(const ompl::geometric::PathGeometric &path, std::size_t index, double fraction,
                        ompl::base::State *out) const;

        /** \brief The independent check. */
        const PathVerifier &verifier() const { return verifier_; }

        /** \brief The space the paths live in. */
        const ompl::base::SpaceInformationPtr &spaceInformation() const { return si_; }

    private:
        /** \brief The space and the judge. */
        ompl::base::SpaceInformationPtr si_;

        /** \brief The SpaceInformation's checker when it is ompl_ip's own, else null. */
        const FclStateValidityChecker *ours_;

        /** \brief The independent check on the scene's geometry. */
        PathVerifier verifier_;
    };

    /** \brief Throws ompl_ip::Exception unless \e si's state space is the SE(2) (scene dimension 2) or SE(3)
        (dimension 3) state space whose bounds are the scene's (within 1e-9 of its extent): the planners read
        states as poses of the scene's robot, and the optimizer keeps the robot within the scene's bounds. \e who
        names the caller in the message. */
    void requireSceneSpace(const ompl::base::SpaceInformation &si, const Scene &scene, const std::string &who);
}  // namespace ompl_ip

#endif
