#ifndef OMPL_IP_BENCHMARKS_COMMON_ARGUMENTS_
#define OMPL_IP_BENCHMARKS_COMMON_ARGUMENTS_

// The command line of a benchmark program, read as every one of them reads it.

#include <boost/program_options.hpp>

#include <iostream>
#include <optional>

namespace benchmark_arguments
{
    /** \brief \e argv read against \e options, the positional arguments going to \e positionalName (at most
        \e positionalCount of them; -1: all). On an error: the error and the options on stderr, prefixed by
        \e program, and nothing returned (the program then exits 2). */
    inline std::optional<boost::program_options::variables_map> parse(
        int argc, char **argv, const boost::program_options::options_description &options, const char *program,
        const char *positionalName, int positionalCount)
    {
        namespace po = boost::program_options;
        po::positional_options_description positional;
        positional.add(positionalName, positionalCount);
        po::variables_map vm;
        try
        {
            po::store(po::command_line_parser(argc, argv).options(options).positional(positional).run(), vm);
            po::notify(vm);
        }
        catch (const po::error &e)
        {
            std::cerr << program << ": " << e.what() << "\n" << options << "\n";
            return std::nullopt;
        }
        return vm;
    }
}  // namespace benchmark_arguments

#endif
