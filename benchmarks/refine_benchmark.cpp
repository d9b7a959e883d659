// InteriorPointSimplifier against OMPL's PathSimplifier on the same input paths (OMPL.app's reference paths, or any
// path files): for each problem and seed, OMPL's PathSimplifier::simplifyMax (vertex reduction, shortcuts, collapsing
// and B-spline smoothing) and InteriorPointSimplifier::refine each get a copy of the input and the same time limit;
// every result is checked by PathAcceptance (the SpaceInformation's own checks and the independent check). One line
// of JSON per problem and seed; --table prints a Markdown table of the medians instead.
//
//   refine_benchmark [--time S] [--seeds N] [--params k=v,...] [--table] FILE.cfg FILE.path [FILE.cfg FILE.path ...]

#include "common/Arguments.h"

#include "ompl_ip/geometry/PathAcceptance.h"
#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/PathFile.h"
#include "ompl_ip/io/ProblemFile.h"
#include "ompl_ip/planners/InteriorPointSimplifier.h"
#include "ompl_ip/planners/PlannerRegistry.h"
#include "ompl_ip/util/AllocatorSettings.h"

#include <boost/program_options.hpp>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
    double median(std::vector<double> values)
    {
        if (values.empty())
            return std::numeric_limits<double>::quiet_NaN();
        std::sort(values.begin(), values.end());
        return values[values.size() / 2];
    }
}  // namespace

int main(int argc, char **argv)
{
    ompl_ip::keepAllocatorWorkspace();  // opt-in, before any factorization (ompl_ip/util/AllocatorSettings.h)
    namespace po = boost::program_options;
    namespace og = ompl::geometric;
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    double limit = 20.0;
    unsigned int seeds = 1;
    std::string params;
    std::vector<std::string> files;
    po::options_description options("refine_benchmark [options] FILE.cfg FILE.path ...");
    options.add_options()("time", po::value(&limit)->default_value(20.0), "time limit of each refinement (s)")(
        "seeds", po::value(&seeds)->default_value(1), "seeds per problem (1..N)")(
        "params", po::value(&params), "InteriorPoint parameters, key=value,...")(
        "table", "print a Markdown table of the medians")("files", po::value(&files), "problem and path files");
    const auto vm = benchmark_arguments::parse(argc, argv, options, "refine_benchmark", "files", -1);
    if (!vm)
        return 2;
    if (files.empty() || files.size() % 2 != 0 || seeds < 1)
    {
        std::fprintf(stderr,
                     "usage: refine_benchmark [--time S] [--seeds N] [--params k=v,...] [--table] FILE.cfg "
                     "FILE.path ...\n");
        return 2;
    }
    const bool table = vm->count("table") > 0;
    ompl::RNG::setSeed(1);  // once, before any sampling: seed k is the k-th run of the sequence
    if (table)
        std::printf(
            "| problem | input length | straight line | PathSimplifier: length (valid) | time (s) | "
            "InteriorPointSimplifier: optimizer's path | length (valid) | time (s) | vs PathSimplifier |\n"
            "|---|---|---|---|---|---|---|---|---|\n");
    for (std::size_t f = 0; f < files.size(); f += 2)
    {
        try
        {
            const ompl_ip::Problem problem = ompl_ip::loadProblem(files[f]);
            auto si = ompl_ip::createSpaceInformation(problem.scene);
            const og::PathGeometric input = ompl_ip::path_file::read(files[f + 1], si, problem.scene->dimension());
            ompl_ip::PathAcceptance acceptance(si, problem.scene);
            if (!input.check())  // OMPL.app's check: its motion validator at its resolution
            {
                std::printf("| %s | the input path is invalid |\n", problem.name.c_str());
                continue;
            }
            const double straight = si->distance(input.getState(0), input.getState(input.getStateCount() - 1));
            std::vector<double> simplifiedLengths, simplifiedTimes, refinedLengths, refinedTimes;
            unsigned int simplifiedValid = 0, refinedValid = 0, optimized = 0;
            for (unsigned int seed = 1; seed <= seeds; ++seed)
            {
                og::PathGeometric simplified = input;
                ompl::time::point begin = ompl::time::now();
                og::PathSimplifier(si).simplifyMax(simplified);
                const double simplifyTime = ompl::time::seconds(ompl::time::now() - begin);
                const bool simplifiedOk = acceptance.check(simplified).accepted;

                ompl_ip::InteriorPointSimplifier refiner(si);
                refiner.optimizer().setRandomSeed(seed);
                if (!params.empty())
                    ompl_ip::PlannerRegistry::setParameters(
                        refiner.optimizer(), ompl_ip::PlannerSpec::parse("InteriorPoint[" + params + "]").parameters);
                og::PathGeometric refined = input;
                refiner.refine(refined, limit);
                const ompl_ip::RefinementResult &result = refiner.lastResult();
                const bool refinedOk = acceptance.check(refined).accepted;
                simplifiedLengths.push_back(simplified.length());
                simplifiedTimes.push_back(simplifyTime);
                refinedLengths.push_back(refined.length());
                refinedTimes.push_back(result.time);
                simplifiedValid += simplifiedOk ? 1 : 0;
                refinedValid += refinedOk ? 1 : 0;
                optimized += result.optimized ? 1 : 0;
                if (!table)
                    std::printf(
                        "{\"problem\": \"%s\", \"seed\": %u, \"input_length\": %.4f, \"straight_line\": %.4f, "
                        "\"simplifier_length\": %.4f, \"simplifier_valid\": %s, \"simplifier_time\": %.3f, "
                        "\"refined_length\": %.4f, \"refined_valid\": %s, \"optimized\": %s, \"shortcut_after\": %s, "
                        "\"refine_time\": %.3f, \"iterations\": %u, \"steps\": %u, \"reason\": \"%s\"}\n",
                        problem.name.c_str(), seed, input.length(), straight, simplified.length(),
                        simplifiedOk ? "true" : "false", simplifyTime, refined.length(), refinedOk ? "true" : "false",
                        result.optimized ? "true" : "false", result.shortcutAfter ? "true" : "false", result.time,
                        result.iterations, result.steps, result.reason.c_str());
                std::fflush(stdout);
            }
            if (table)
            {
                const double s = median(simplifiedLengths), r = median(refinedLengths);
                std::printf("| %s | %.1f | %.1f | %.1f (%u/%u) | %.2f | %u/%u | %.1f (%u/%u) | %.2f | %.3f |\n",
                            problem.name.c_str(), input.length(), straight, s, simplifiedValid, seeds,
                            median(simplifiedTimes), optimized, seeds, r, refinedValid, seeds, median(refinedTimes),
                            r / s);
            }
        }
        catch (const std::exception &e)
        {
            std::printf("| %s | %s |\n", files[f].c_str(), e.what());
        }
        std::fflush(stdout);
    }
    return 0;
}
