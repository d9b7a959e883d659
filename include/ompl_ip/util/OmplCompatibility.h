#ifndef OMPL_IP_UTIL_OMPL_COMPATIBILITY_
#define OMPL_IP_UTIL_OMPL_COMPATIBILITY_

/** \file
    The few places where the OMPL releases ompl_ip builds against (1.5.2, Debian bookworm's, to 2.0) differ, keyed
    on OMPL_VERSION_VALUE (major * 1000000 + minor * 1000 + patch; Debian's 1.5.2 leaves OMPL_VERSION empty). */

#include <ompl/config.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>

namespace ompl_ip
{
    namespace ompl_compatibility
    {
        /** \brief OMPL's randomized shortcutting of \e path (PathSimplifier::shortcutPath() up to OMPL 1.6, renamed
            partialShortcutPath() in 1.7, where shortcutPath() became a deterministic variant); true when the path
            changed. */
        inline bool partialShortcutPath(ompl::geometric::PathSimplifier &simplifier,
                                        ompl::geometric::PathGeometric &path)
        {
#if OMPL_VERSION_VALUE >= 1007000
            return simplifier.partialShortcutPath(path);
#else
            return simplifier.shortcutPath(path);
#endif
        }
    }  // namespace ompl_compatibility
}  // namespace ompl_ip

#endif
