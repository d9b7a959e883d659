#include "CliRunner.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#ifndef OMPL_IP_CLI
#error "OMPL_IP_CLI must name the ompl_ip program"
#endif

ompl_ip::test::CliResult ompl_ip::test::runCli(const std::string &arguments)
{
    const std::string dir = temporaryDirectory();
    const std::string out = dir + "/stdout", err = dir + "/stderr";
    const std::string command = std::string("'") + OMPL_IP_CLI + "' " + arguments + " >'" + out + "' 2>'" + err + "'";
    const int status = std::system(command.c_str());
    CliResult result;
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = readText(out);
    result.err = readText(err);
    return result;
}

std::string ompl_ip::test::temporaryDirectory()
{
    char pattern[] = "/tmp/ompl_ip_test_XXXXXX";
    if (!mkdtemp(pattern))
        throw std::runtime_error("mkdtemp failed");
    return pattern;
}

void ompl_ip::test::writeText(const std::string &path, const std::string &text)
{
    std::ofstream(path) << text;
}

bool ompl_ip::test::fileExists(const std::string &path)
{
    struct stat s;
    return ::stat(path.c_str(), &s) == 0;
}

std::string ompl_ip::test::readText(const std::string &path)
{
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string ompl_ip::test::jsonField(const std::string &json, const std::string &key)
{
    const std::string marker = "\"" + key + "\": ";
    const std::size_t at = json.find(marker);
    if (at == std::string::npos)
        return "";
    const std::size_t begin = at + marker.size();
    if (json[begin] == '"')
        return json.substr(begin, json.find('"', begin + 1) - begin + 1);
    return json.substr(begin, json.find_first_of(",}", begin) - begin);
}
