#ifndef OMPL_IP_CLI_COMMANDS_
#define OMPL_IP_CLI_COMMANDS_

#include <string>
#include <vector>

namespace ompl_ip
{
    namespace cli
    {
        /** \brief Exit codes of the command-line program. */
        enum ExitCode
        {
            SUCCESS = 0,      //!< an exact, independently valid solution
            NO_SOLUTION = 1,  //!< no exact valid solution (or an internal failure)
            BAD_INPUT = 2     //!< bad input: one line on stderr says what
        };

        /** \brief `ompl_ip plan FILE.cfg [--planner NAME] [--time S] [--seed N] [--path-out F] [--svg F] [--json]`.
            Throws InputError on bad input. */
        int plan(const std::vector<std::string> &arguments);

        /** \brief `ompl_ip field FILE.cfg --svg F [--diffusion] [--goal-index K] [--resolution N]`: the geodesic
            distance field of the problem's goal as a picture. Throws InputError on bad input. */
        int field(const std::vector<std::string> &arguments);

        /** \brief `ompl_ip benchmark FILE.cfg [--planners A,B] [--runs N] [--time S] [--memory MB] [--log F]`:
            OMPL's Benchmark, one log that ompl_benchmark_statistics reads. Throws InputError on bad input. */
        int benchmark(const std::vector<std::string> &arguments);

        /** \brief `ompl_ip refine FILE.cfg --path-in F [--time S] [--path-out F] [--json]`: a path refined by
            InteriorPointSimplifier, with its metrics before and after. Throws InputError on bad input. */
        int refine(const std::vector<std::string> &arguments);
    }  // namespace cli
}  // namespace ompl_ip

#endif
