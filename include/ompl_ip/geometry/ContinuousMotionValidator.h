#ifndef OMPL_IP_GEOMETRY_CONTINUOUS_MOTION_VALIDATOR_
#define OMPL_IP_GEOMETRY_CONTINUOUS_MOTION_VALIDATOR_

#include "ompl_ip/geometry/FclStateValidityChecker.h"

#include <ompl/base/MotionValidator.h>

namespace ompl_ip
{
    /** \brief A motion validator that asks FCL's continuous collision (conservative advancement, linear
        interpolation of the body's pose: FclStateValidityChecker::firstContact()) instead of checking states at a
        resolution. A motion is valid when its end state is valid (bounds, safety margin) and the swept robot
        touches no obstacle; the last valid state of an invalid motion is just before the first contact. Selected
        by createSpaceInformation() with MotionChecking::Continuous. */
    class ContinuousMotionValidator : public ompl::base::MotionValidator
    {
    public:
        /** \brief The validator of \e si, whose state validity checker must be an FclStateValidityChecker. */
        explicit ContinuousMotionValidator(ompl::base::SpaceInformation *si);

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

    private:
        /** \brief The time of first contact of the motion s1 -> s2, -1 when free. */
        double firstContact(const ompl::base::State *s1, const ompl::base::State *s2) const;

        /** \brief The checker whose FCL geometry is swept. */
        const FclStateValidityChecker *checker_;
    };
}  // namespace ompl_ip

#endif
