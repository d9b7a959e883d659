#ifndef OMPL_IP_GEODESIC_GEODESIC_FIELD_CACHE_
#define OMPL_IP_GEODESIC_GEODESIC_FIELD_CACHE_

#include "ompl_ip/geodesic/GeodesicField.h"
#include "ompl_ip/geodesic/HeatMethodDistance.h"
#include "ompl_ip/geometry/Scene.h"

#include <functional>
#include <memory>

namespace ompl_ip
{
    /** \brief The heat methods and geodesic fields of the process, shared by the planners that plan on one scene
        (an InteriorPoint and a SeededInteriorPoint in one Benchmark, say): one heat method per scene and settings,
        one field per heat method and goal.

        Entries are held weakly: one goes when the last planner holding it lets go, and a scene is known by its
        object, so a scene loaded again is a new key. Thread-safe: two threads asking for one entry get one
        object, built once (the second waits for the first); different entries are built at the same time. A
        build that throws (an interrupted field, ompl_ip::Interrupted) leaves nothing behind, and the next request
        builds again. */
    class GeodesicFieldCache
    {
    public:
        /** \brief The heat method of \e scene with \e settings, built if no one holds it. */
        static std::shared_ptr<const HeatMethodDistance> heatMethod(const ScenePtr &scene,
                                                                    const HeatMethodSettings &settings);

        /** \brief The field of \e heat to \e goal, built if no one holds it (GeodesicField's constructor, with
            \e interrupted). */
        static GeodesicFieldPtr field(const std::shared_ptr<const HeatMethodDistance> &heat,
                                      const Eigen::Vector3d &goal, const std::function<bool()> &interrupted = {});

        /** \brief How many heat methods and fields are held by someone now (for tests). */
        static std::pair<std::size_t, std::size_t> liveEntries();
    };
}  // namespace ompl_ip

#endif
