#include "CommandLine.h"

#include "ompl_ip/util/Exception.h"

#include <iostream>

namespace po = boost::program_options;

po::variables_map ompl_ip::cli::parseArguments(const std::vector<std::string> &arguments,
                                               const po::options_description &options)
{
    po::positional_options_description positional;
    positional.add("problem", 1);
    po::variables_map vm;
    po::store(po::command_line_parser(arguments).options(options).positional(positional).run(), vm);
    po::notify(vm);
    return vm;
}

std::optional<po::variables_map> ompl_ip::cli::parseCommand(const std::vector<std::string> &arguments,
                                                            const po::options_description &options,
                                                            const std::string &command, const std::string &synopsis,
                                                            const std::string &help)
{
    po::variables_map vm = parseArguments(arguments, options);
    if (vm.count("help"))
    {
        std::cout << options << "\n" << help;
        return std::nullopt;
    }
    if (!vm.count("problem"))
        throw InputError(command + ": no problem file given (" + synopsis + ")");
    return vm;
}

Eigen::Isometry3d ompl_ip::cli::selectedGoal(const Problem &problem, const po::variables_map &vm)
{
    if (!vm.count("goal-index"))
        return problem.goal;
    const int index = vm["goal-index"].as<int>();
    if (index < 0 || index >= static_cast<int>(problem.goalSet.size()))
        throw InputError("--goal-index " + std::to_string(index) + ": " + problem.file + " has " +
                         std::to_string(problem.goalSet.size()) + " goals in its [goal_set]");
    return problem.goalSet[index];
}

ompl_ip::MotionChecking ompl_ip::cli::checking(const po::variables_map &vm)
{
    if (!vm.count("motion-checking"))
        return MotionChecking::Automatic;
    try
    {
        return parseMotionChecking(vm["motion-checking"].as<std::string>());
    }
    catch (const InputError &e)
    {
        throw InputError(std::string("--motion-checking: ") + e.what());
    }
}

ompl::base::SpaceInformationPtr ompl_ip::cli::spaceInformation(const Problem &problem, const po::variables_map &vm)
{
    ValiditySettings settings;
    settings.containment = problem.containment;
    settings.motionChecking = checking(vm);
    return createSpaceInformation(problem.scene, settings);
}
