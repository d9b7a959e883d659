#ifndef OMPL_IP_CLI_COMMAND_LINE_
#define OMPL_IP_CLI_COMMAND_LINE_

#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/ProblemFile.h"

#include <boost/program_options.hpp>

#include <optional>
#include <string>
#include <vector>

namespace ompl_ip
{
    namespace cli
    {
        /** \brief Parse \e arguments with \e options, the first positional argument being `problem`. */
        boost::program_options::variables_map parseArguments(
            const std::vector<std::string> &arguments, const boost::program_options::options_description &options);

        /** \brief parseArguments() for command \e command: `--help` prints \e options and \e help and gives no
            result (the command is done); a missing problem file is an InputError naming \e synopsis. */
        std::optional<boost::program_options::variables_map> parseCommand(
            const std::vector<std::string> &arguments, const boost::program_options::options_description &options,
            const std::string &command, const std::string &synopsis, const std::string &help = "");

        /** \brief The `--motion-checking` option's help line. */
        constexpr const char *kMotionCheckingHelp =
            "ompl (OMPL.app's: OMPL's default resolution, no margin), certified (exact: a resolution from the "
            "robot and a safety margin), continuous (exact: conservative advancement on FCL distances), or auto "
            "(certified for sphere robots, ompl for mesh robots)";

        /** \brief The scene's SpaceInformation with the motion checking `--motion-checking` names (InputError for
            another name) and the problem's `[meshes] containment`. */
        ompl::base::SpaceInformationPtr spaceInformation(const Problem &problem,
                                                         const boost::program_options::variables_map &vm);

        /** \brief The motion checking `--motion-checking` names (InputError for another name). */
        MotionChecking checking(const boost::program_options::variables_map &vm);

        /** \brief The problem's goal pose, or goal K of its [goal_set] when `--goal-index K` was given (InputError
            when there is no such goal). */
        Eigen::Isometry3d selectedGoal(const Problem &problem, const boost::program_options::variables_map &vm);
    }  // namespace cli
}  // namespace ompl_ip

#endif
