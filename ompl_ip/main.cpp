// The ompl_ip command-line program: plan, and later benchmark, refine and field (DESIGN.md §7).

#include "Commands.h"

#include "ompl_ip/util/Exception.h"
#include "ompl_ip/util/AllocatorSettings.h"

#include <ompl/util/Console.h>

#include <boost/program_options/errors.hpp>

#include <cstdio>
#include <iostream>

namespace
{
    /** OMPL's default handler prints to stdout, which must stay clean for --json: everything goes to stderr. */
    class StderrOutputHandler : public ompl::msg::OutputHandler
    {
    public:
        void log(const std::string &text, ompl::msg::LogLevel level, const char * /*filename*/, int /*line*/) override
        {
            static const char *prefix[] = {"Debug:   ", "Info:    ", "Warning: ", "Error:   "};
            std::fprintf(stderr, "%s%s\n", prefix[std::min<int>(level, 3)], text.c_str());
            std::fflush(stderr);
        }
    };

    const char *usage =
        "usage: ompl_ip COMMAND [OPTIONS]\n"
        "commands:\n"
        "  plan FILE.cfg [--planner NAME[key=value,...] (default SeededInteriorPoint)] [--time S] [--seed N] "
        "[--path-out F] [--svg F [--svg-field]] [--json]\n"
        "  field FILE.cfg --svg F [--diffusion] [--goal-index K] [--resolution N]\n"
        "  benchmark FILE.cfg [--planners A,B[k=v]] [--runs N] [--time S] [--memory MB] [--log F]\n"
        "  refine FILE.cfg --path-in F [--time S] [--path-out F] [--json]\n"
        "run `ompl_ip COMMAND --help` for the options of a command\n";
}  // namespace

int main(int argc, char **argv)
{
    ompl_ip::keepAllocatorWorkspace();  // opt-in, before any factorization (ompl_ip/util/AllocatorSettings.h)
    StderrOutputHandler handler;
    ompl::msg::useOutputHandler(&handler);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    if (argc < 2)
    {
        std::cerr << usage;
        return ompl_ip::cli::BAD_INPUT;
    }
    const std::string command = argv[1];
    const std::vector<std::string> arguments(argv + 2, argv + argc);
    try
    {
        if (command == "plan")
            return ompl_ip::cli::plan(arguments);
        if (command == "field")
            return ompl_ip::cli::field(arguments);
        if (command == "benchmark")
            return ompl_ip::cli::benchmark(arguments);
        if (command == "refine")
            return ompl_ip::cli::refine(arguments);
        if (command == "--help" || command == "-h" || command == "help")
        {
            std::cout << usage;
            return ompl_ip::cli::SUCCESS;
        }
        std::cerr << "ompl_ip: unknown command \"" << command << "\"\n" << usage;
        return ompl_ip::cli::BAD_INPUT;
    }
    catch (const ompl_ip::InputError &e)
    {
        std::cerr << "ompl_ip: " << e.what() << "\n";
        return ompl_ip::cli::BAD_INPUT;
    }
    catch (const boost::program_options::error &e)
    {
        std::cerr << "ompl_ip " << command << ": " << e.what() << "\n";
        return ompl_ip::cli::BAD_INPUT;
    }
    catch (const std::exception &e)
    {
        std::cerr << "ompl_ip: internal error: " << e.what() << "\n";
        return ompl_ip::cli::NO_SOLUTION;
    }
}
