#include "ompl_ip/planners/PlannerRegistry.h"
#include "ompl_ip/planners/InteriorPoint.h"
#include "ompl_ip/planners/SeededInteriorPoint.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/geometric/planners/AnytimePathShortening.h>
#include <ompl/geometric/planners/cforest/CForest.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyLBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include <boost/algorithm/string.hpp>

namespace og = ompl::geometric;

namespace
{
    template <typename P>
    ompl_ip::PlannerRegistry::Allocator allocator()
    {
        return [](const ompl::base::SpaceInformationPtr &si) { return std::make_shared<P>(si); };
    }

    std::string lower(const std::string &s)
    {
        return boost::algorithm::to_lower_copy(s);
    }
}  // namespace

ompl_ip::PlannerSpec ompl_ip::PlannerSpec::parse(const std::string &text)
{
    PlannerSpec spec;
    const std::string trimmed = boost::algorithm::trim_copy(text);
    const std::size_t open = trimmed.find('[');
    spec.name = boost::algorithm::trim_copy(trimmed.substr(0, open));
    if (spec.name.empty())
        throw InputError("planner \"" + text + "\": no planner name");
    if (open == std::string::npos)
    {
        if (trimmed.find(']') != std::string::npos)
            throw InputError("planner \"" + text + "\": ']' without '['");
        return spec;
    }
    if (trimmed.back() != ']')
        throw InputError("planner \"" + text + "\": expected NAME[key=value,...] ending with ']'");
    const std::string inside = trimmed.substr(open + 1, trimmed.size() - open - 2);
    std::vector<std::string> items;
    boost::algorithm::split(items, inside, boost::algorithm::is_any_of(","));
    for (const std::string &item : items)
    {
        if (boost::algorithm::trim_copy(item).empty())
            continue;
        const std::size_t eq = item.find('=');
        const std::string key = boost::algorithm::trim_copy(item.substr(0, eq));
        if (eq == std::string::npos || key.empty())
            throw InputError("planner \"" + text + "\": \"" + item + "\" is not key=value");
        spec.parameters[key] = boost::algorithm::trim_copy(item.substr(eq + 1));
    }
    return spec;
}

std::string ompl_ip::PlannerSpec::str() const
{
    std::string out = name;
    if (!parameters.empty())
    {
        out += "[";
        bool first = true;
        for (const auto &[key, value] : parameters)
        {
            out += (first ? "" : ",") + key + "=" + value;
            first = false;
        }
        out += "]";
    }
    return out;
}

ompl_ip::PlannerRegistry &ompl_ip::PlannerRegistry::instance()
{
    static PlannerRegistry registry;
    return registry;
}

ompl_ip::PlannerRegistry::PlannerRegistry()
{
    add("InteriorPoint", allocator<ompl_ip::InteriorPoint>());
    add("SeededInteriorPoint", allocator<ompl_ip::SeededInteriorPoint>());
    add("RRTConnect", allocator<og::RRTConnect>());
    add("RRT", allocator<og::RRT>());
    add("RRTstar", allocator<og::RRTstar>());
    add("InformedRRTstar", allocator<og::InformedRRTstar>());
    add("SORRTstar", allocator<og::SORRTstar>());
    add("RRTsharp", allocator<og::RRTsharp>());
    add("LazyRRT", allocator<og::LazyRRT>());
    add("LBTRRT", allocator<og::LBTRRT>());
    add("LazyLBTRRT", allocator<og::LazyLBTRRT>());
    add("RRTXstatic", allocator<og::RRTXstatic>());
    add("TRRT", allocator<og::TRRT>());
    add("BiTRRT", allocator<og::BiTRRT>());
    add("PRM", allocator<og::PRM>());
    add("PRMstar", allocator<og::PRMstar>());
    add("LazyPRM", allocator<og::LazyPRM>());
    add("LazyPRMstar", allocator<og::LazyPRMstar>());
    add("SPARS", allocator<og::SPARS>());
    add("SPARStwo", allocator<og::SPARStwo>());
    add("BITstar", allocator<og::BITstar>());
    add("ABITstar", allocator<og::ABITstar>());
    add("AITstar", allocator<og::AITstar>());
    add("FMT", allocator<og::FMT>());
    add("BFMT", allocator<og::BFMT>());
    add("KPIECE1", allocator<og::KPIECE1>());
    add("BKPIECE1", allocator<og::BKPIECE1>());
    add("LBKPIECE1", allocator<og::LBKPIECE1>());
    add("EST", allocator<og::EST>());
    add("BiEST", allocator<og::BiEST>());
    add("ProjEST", allocator<og::ProjEST>());
    add("SBL", allocator<og::SBL>());
    add("STRIDE", allocator<og::STRIDE>());
    add("PDST", allocator<og::PDST>());
    add("SST", allocator<og::SST>());
    add("CForest", allocator<og::CForest>());
    add("AnytimePathShortening", allocator<og::AnytimePathShortening>());
    // BIT* calls itself kBITstar in OMPL 1.5.2; OMPL.app's [planner] keys drop the version digit and say spars2
    // (the others are the planners' names in lower case).
    alias("kBITstar", "BITstar");
    alias("kpiece", "KPIECE1");
    alias("bkpiece", "BKPIECE1");
    alias("lbkpiece", "LBKPIECE1");
    alias("spars2", "SPARStwo");
}

void ompl_ip::PlannerRegistry::add(const std::string &name, Allocator allocator)
{
    planners_[lower(name)] = {name, std::move(allocator)};
}

void ompl_ip::PlannerRegistry::alias(const std::string &alias, const std::string &name)
{
    auto it = planners_.find(lower(name));
    OMPL_IP_REQUIRE(it != planners_.end(), "No planner " + name + " to alias");
    aliases_[lower(alias)] = it->first;
}

bool ompl_ip::PlannerRegistry::has(const std::string &name) const
{
    return planners_.count(lower(name)) > 0 || aliases_.count(lower(name)) > 0;
}

std::string ompl_ip::PlannerRegistry::canonicalName(const std::string &name) const
{
    std::string key = lower(name);
    if (auto a = aliases_.find(key); a != aliases_.end())
        key = a->second;
    auto it = planners_.find(key);
    return it == planners_.end() ? name : it->second.first;
}

std::vector<std::string> ompl_ip::PlannerRegistry::names() const
{
    std::vector<std::string> names;
    for (const auto &entry : planners_)
        names.push_back(entry.second.first);
    std::sort(names.begin(), names.end());
    return names;
}

ompl::base::PlannerPtr ompl_ip::PlannerRegistry::create(const PlannerSpec &spec,
                                                        const ompl::base::SpaceInformationPtr &si) const
{
    std::string key = lower(spec.name);
    if (auto a = aliases_.find(key); a != aliases_.end())
        key = a->second;
    auto it = planners_.find(key);
    if (it == planners_.end())
        throw InputError("unknown planner \"" + spec.name +
                         "\"; known planners: " + boost::algorithm::join(names(), ", "));
    ompl::base::PlannerPtr planner = it->second.second(si);
    setParameters(*planner, spec.parameters);
    return planner;
}

void ompl_ip::PlannerRegistry::setParameters(ompl::base::Planner &planner,
                                             const std::map<std::string, std::string> &parameters)
{
    for (const auto &[key, value] : parameters)
    {
        if (!planner.params().hasParam(key))
        {
            if (dynamic_cast<const InteriorPoint *>(&planner))
                if (auto retired = InteriorPoint::retiredParameters().find(key);
                    retired != InteriorPoint::retiredParameters().end())
                    throw InputError(
                        "planner " + planner.getName() + ": parameter \"" + key +
                        "\" is no longer a planner parameter; set it in C++ with InteriorPoint::" + retired->second);
            std::vector<std::string> known;
            planner.params().getParamNames(known);
            throw InputError("planner " + planner.getName() + " has no parameter \"" + key +
                             "\"; its parameters: " + boost::algorithm::join(known, ", "));
        }
        bool accepted = false;
        try
        {
            accepted = planner.params().setParam(key, value);
        }
        catch (const std::exception &)  // OMPL throws for values it cannot convert
        {
        }
        if (!accepted)
            throw InputError("planner " + planner.getName() + ": parameter " + key + " = \"" + value +
                             "\" was rejected");
    }
}
