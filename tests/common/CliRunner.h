#ifndef OMPL_IP_TESTS_CLI_RUNNER_
#define OMPL_IP_TESTS_CLI_RUNNER_

#include <string>

namespace ompl_ip
{
    namespace test
    {
        /** \brief What a run of the command-line program gave. */
        struct CliResult
        {
            int exitCode{-1};
            std::string out;  //!< stdout
            std::string err;  //!< stderr
        };

        /** \brief Run the ompl_ip program (the build's) with \e arguments (a shell-quoted string). */
        CliResult runCli(const std::string &arguments);

        /** \brief A fresh temporary directory for one test. */
        std::string temporaryDirectory();

        /** \brief Write \e text to \e path. */
        void writeText(const std::string &path, const std::string &text);

        /** \brief Whether \e path exists. */
        bool fileExists(const std::string &path);

        /** \brief The content of \e path. */
        std::string readText(const std::string &path);

        /** \brief The value of \e key in the one-line JSON object \e json as written (`true`, `1.5`, `"text"`,
            `null`), empty when the key is absent. */
        std::string jsonField(const std::string &json, const std::string &key);
    }  // namespace test
}  // namespace ompl_ip

#endif
