#include "ompl_ip/geometry/ContinuousMotionValidator.h"
#include "ompl_ip/robot/RigidBodyState.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/SpaceInformation.h>

#include <algorithm>

ompl_ip::ContinuousMotionValidator::ContinuousMotionValidator(ompl::base::SpaceInformation *si)
    : ompl::base::MotionValidator(si),
      checker_(dynamic_cast<const FclStateValidityChecker *>(si->getStateValidityChecker().get()))
{
    OMPL_IP_REQUIRE(checker_ != nullptr, "ContinuousMotionValidator needs an FclStateValidityChecker");
}

double ompl_ip::ContinuousMotionValidator::firstContact(const ompl::base::State *s1, const ompl::base::State *s2) const
{
    const unsigned int d = checker_->scene()->dimension();
    return checker_->firstContact(rigid_body::stateToPose(s1, d), rigid_body::stateToPose(s2, d));
}

bool ompl_ip::ContinuousMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
{
    if (!si_->isValid(s2))
    {
        invalid_++;
        return false;
    }
    if (firstContact(s1, s2) >= 0.0)
    {
        invalid_++;
        return false;
    }
    valid_++;
    return true;
}

bool ompl_ip::ContinuousMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                                     std::pair<ompl::base::State *, double> &lastValid) const
{
    const double contact = firstContact(s1, s2);
    if (contact < 0.0 && si_->isValid(s2))
    {
        valid_++;
        return true;
    }
    // The last state that keeps the checker's safety margin, before the contact or the invalid end state.
    const unsigned int d = checker_->scene()->dimension();
    const double reach = checker_->firstContact(rigid_body::stateToPose(s1, d), rigid_body::stateToPose(s2, d),
                                                checker_->safetyMargin() * (1.0 + 1e-6) + 1e-9);
    double t = reach >= 0.0 ? reach : (contact >= 0.0 ? contact : 1.0);
    // The end state itself is invalid without a contact (out of bounds, or at the margin's tolerance): back off
    // until the state is valid, down to s1.
    ompl::base::State *state = si_->allocState();
    for (int step = 0; t > 0.0; ++step)
    {
        si_->getStateSpace()->interpolate(s1, s2, t, state);
        if (si_->isValid(state))
            break;
        t = step < 100 ? std::max(0.0, t - 0.01) : 0.0;
    }
    si_->freeState(state);
    if (lastValid.first != nullptr)
        si_->getStateSpace()->interpolate(s1, s2, t, lastValid.first);
    lastValid.second = t;
    invalid_++;
    return false;
}
