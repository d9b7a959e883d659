#ifndef OMPL_IP_PLANNERS_PLANNER_REGISTRY_
#define OMPL_IP_PLANNERS_PLANNER_REGISTRY_

#include <ompl/base/Planner.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace ompl_ip
{
    /** \brief A planner request as a user writes it: `RRTConnect`, or `RRTConnect[range=0.5,intermediate_states=1]`
        to set parameters through OMPL's ParamSet. */
    struct PlannerSpec
    {
        std::string name;                               //!< the planner's name, any case
        std::map<std::string, std::string> parameters;  //!< parameter name to value
        std::string label;                              //!< a name for logs (empty: the planner's own)

        /** \brief Parse `NAME` or `NAME[key=value,...]`; throws InputError on malformed text. */
        static PlannerSpec parse(const std::string &text);

        /** \brief The spec written back as `NAME[key=value,...]`, parameters sorted: a name that tells
            configurations apart in benchmark logs. */
        std::string str() const;
    };

    /** \brief Planners by name: OMPL's geometric planners, and ours once their modules register them. Names
        are matched without regard to case, so OMPL.app's `[planner]` keys (`rrtconnect`, `kpiece`) work too. */
    class PlannerRegistry
    {
    public:
        /** \brief Makes a planner for a space. */
        using Allocator = std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &)>;

        /** \brief The registry every tool of the project uses, with OMPL's geometric planners. */
        static PlannerRegistry &instance();

        /** \brief Add (or replace) a planner under \e name. */
        void add(const std::string &name, Allocator allocator);

        /** \brief Add another name for an existing planner. */
        void alias(const std::string &alias, const std::string &name);

        /** \brief The registered names, in their canonical spelling, sorted. */
        std::vector<std::string> names() const;

        /** \brief Whether \e name (any case) is registered. */
        bool has(const std::string &name) const;

        /** \brief The canonical spelling of \e name (any case, or an alias such as OMPL.app's `kpiece`); \e name
            itself when it is not registered. */
        std::string canonicalName(const std::string &name) const;

        /** \brief A new planner for \e spec with its parameters set. Throws InputError for an unknown planner
            (listing the known ones), an unknown parameter (listing the planner's parameters) or a rejected
            value. */
        ompl::base::PlannerPtr create(const PlannerSpec &spec, const ompl::base::SpaceInformationPtr &si) const;

        /** \brief Set \e parameters on \e planner, with the errors of create(). */
        static void setParameters(ompl::base::Planner &planner, const std::map<std::string, std::string> &parameters);

    private:
        PlannerRegistry();

        /** \brief Lower-case name to (canonical name, allocator). */
        std::map<std::string, std::pair<std::string, Allocator>> planners_;

        /** \brief Lower-case alias to lower-case registered name. */
        std::map<std::string, std::string> aliases_;
    };
}  // namespace ompl_ip

#endif
