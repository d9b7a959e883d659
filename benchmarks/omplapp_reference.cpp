// OMPL.app's way (benchmarks/common/OmplAppWay.h) of planning an OMPL.app problem with one of OMPL's planners:
// the reference for `ompl_ip plan` on the same files. One JSON line per run on stdout: whether the planner found
// an exact solution, its time, the path length before and after OMPL's simplifier (SimpleSetup's, given
// --simplify-time), and how many validity checks the run made at what cost.
//
//   omplapp_reference FILE.cfg [--planner RRTConnect] [--time 20] [--seeds 1,2,3] [--simplify-time 1]

#include "common/Arguments.h"
#include "common/OmplAppWay.h"

#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <boost/algorithm/string.hpp>
#include <boost/program_options.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace po = boost::program_options;

int main(int argc, char **argv)
{
    po::options_description options("omplapp_reference FILE.cfg [options]");
    // clang-format off
    options.add_options()
        ("help,h", "this help")
        ("problem", po::value<std::string>(), "the OMPL.app problem file")
        ("planner", po::value<std::string>()->default_value("RRTConnect"), "RRTConnect, RRT or PRM")
        ("time", po::value<double>()->default_value(20.0), "time limit per run, seconds")
        ("seeds", po::value<std::string>()->default_value("1"), "random seeds, comma separated, one run each")
        ("simplify-time", po::value<double>()->default_value(1.0), "time for OMPL's simplifier, 0 to skip it");
    // clang-format on
    const std::optional<po::variables_map> parsed =
        benchmark_arguments::parse(argc, argv, options, "omplapp_reference", "problem", 1);
    if (!parsed)
        return 2;
    const po::variables_map &vm = *parsed;
    if (vm.count("help") || !vm.count("problem"))
    {
        std::cout << options;
        return vm.count("help") ? 0 : 2;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const std::string file = vm["problem"].as<std::string>();
    const std::string plannerName = vm["planner"].as<std::string>();
    std::vector<std::string> seeds;
    boost::algorithm::split(seeds, vm["seeds"].as<std::string>(), boost::algorithm::is_any_of(","));

    for (const std::string &seed : seeds)
    {
        ompl::RNG::setSeed(std::stoul(seed));
        const ompl::time::point setupBegin = ompl::time::now();
        omplapp_way::Setup s = omplapp_way::setUp(file);
        const ompl::base::SpaceInformationPtr &si = s.simple->getSpaceInformation();
        if (plannerName == "RRTConnect")
            s.simple->setPlanner(std::make_shared<ompl::geometric::RRTConnect>(si));
        else if (plannerName == "RRT")
            s.simple->setPlanner(std::make_shared<ompl::geometric::RRT>(si));
        else if (plannerName == "PRM")
            s.simple->setPlanner(std::make_shared<ompl::geometric::PRM>(si));
        else
        {
            std::cerr << "omplapp_reference: unknown planner " << plannerName << "\n";
            return 2;
        }
        s.simple->setup();
        const double setupTime = ompl::time::seconds(ompl::time::now() - setupBegin);
        const bool startValid = si->isValid(s.simple->getProblemDefinition()->getStartState(0));
        // The same termination condition as `ompl_ip plan` (the clock read at every check).
        const ompl::base::PlannerStatus status =
            s.simple->solve(ompl::base::timedPlannerTerminationCondition(vm["time"].as<double>()));
        const double solveTime = s.simple->getLastPlanComputationTime();
        const std::size_t checks = s.checker->calls();
        const double checkSeconds = s.checker->seconds();
        const bool exact = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
        double rawLength = NAN, length = NAN, simplifyTime = 0.0;
        if (exact)
        {
            rawLength = s.simple->getSolutionPath().length();
            if (vm["simplify-time"].as<double>() > 0.0)
            {
                s.simple->simplifySolution(vm["simplify-time"].as<double>());
                simplifyTime = s.simple->getLastSimplificationTime();
            }
            length = s.simple->getSolutionPath().length();
        }
        auto number = [](double x) { return std::isfinite(x) ? std::to_string(x) : std::string("null"); };
        std::printf(
            "{\"problem\": \"%s\", \"planner\": \"%s\", \"seed\": %s, \"start_valid\": %s, \"exact\": %s, "
            "\"status\": \"%s\", \"time\": %.6f, \"setup_time\": %.6f, \"simplify_time\": %.6f, \"raw_length\": %s, "
            "\"length\": %s, \"checks\": %zu, \"check_us\": %.4f}\n",
            s.problem.name.c_str(), plannerName.c_str(), seed.c_str(), startValid ? "true" : "false",
            exact ? "true" : "false", status.asString().c_str(), solveTime, setupTime, simplifyTime,
            number(rawLength).c_str(), number(length).c_str(), checks, checks ? 1e6 * checkSeconds / checks : 0.0);
        std::fflush(stdout);
    }
    return 0;
}
