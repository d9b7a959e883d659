#include "ompl_ip/util/ChildProcess.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/util/Time.h>

#include <poll.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>

namespace
{
    /** \brief All of \e data to \e fd; false when the pipe breaks. */
    bool writeAll(int fd, const std::string &data)
    {
        for (std::size_t written = 0; written < data.size();)
        {
            const ssize_t n = ::write(fd, data.data() + written, data.size() - written);
            if (n < 0 && errno == EINTR)
                continue;
            if (n <= 0)
                return false;
            written += static_cast<std::size_t>(n);
        }
        return true;
    }

    /** \brief Everything written to \e fd until it is closed, or until \e seconds have passed (then \e late). */
    std::string readUntil(int fd, double seconds, bool &late)
    {
        const bool bounded = std::isfinite(seconds);
        const ompl::time::point deadline = ompl::time::now() + ompl::time::seconds(bounded ? seconds : 0.0);
        std::string data;
        char buffer[65536];
        late = false;
        for (;;)
        {
            int wait = -1;
            if (bounded)
            {
                const double left = ompl::time::seconds(deadline - ompl::time::now());
                if (left <= 0.0)
                {
                    late = true;
                    return data;
                }
                wait = static_cast<int>(std::ceil(1e3 * left));
            }
            pollfd ready{fd, POLLIN, 0};
            const int polled = ::poll(&ready, 1, wait);
            if (polled <= 0)
                continue;  // interrupted, or the time is up (checked above)
            const ssize_t n = ::read(fd, buffer, sizeof(buffer));
            if (n < 0 && errno == EINTR)
                continue;
            if (n <= 0)
                return data;
            data.append(buffer, static_cast<std::size_t>(n));
        }
    }
}  // namespace

ompl_ip::ChildProcessResult ompl_ip::runInChildProcess(const std::function<std::string()> &work, double timeLimit)
{
    OMPL_IP_REQUIRE(timeLimit > 0.0, "runInChildProcess: the time limit must be positive");
    int fds[2];
    if (::pipe(fds) != 0)
        throw Exception(std::string("runInChildProcess: pipe() failed: ") + std::strerror(errno));
    std::fflush(nullptr);  // nothing buffered is written twice
    const pid_t pid = ::fork();
    if (pid < 0)
    {
        ::close(fds[0]);
        ::close(fds[1]);
        throw Exception(std::string("runInChildProcess: fork() failed: ") + std::strerror(errno));
    }
    if (pid == 0)
    {
        ::close(fds[0]);
        int code = 0;
        try
        {
            code = writeAll(fds[1], work()) ? 0 : 3;
        }
        catch (const std::exception &e)
        {
            std::fprintf(stderr, "runInChildProcess: the work threw: %s\n", e.what());
            code = 4;
        }
        ::close(fds[1]);
        std::fflush(nullptr);
        ::_exit(code);  // no destructors, no atexit handlers of the parent's objects
    }
    ::close(fds[1]);
    ChildProcessResult result;
    result.output = readUntil(fds[0], timeLimit, result.late);
    ::close(fds[0]);
    if (result.late)
        ::kill(pid, SIGKILL);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR)
        ;
    result.completed = !result.late && WIFEXITED(status) && WEXITSTATUS(status) == 0;
    char ending[160];
    if (result.late)
        std::snprintf(ending, sizeof(ending), "did not finish in %g s", timeLimit);
    else if (WIFSIGNALED(status))
    {
        const char *name = strsignal(WTERMSIG(status));
        std::snprintf(ending, sizeof(ending), "killed by signal %d (%s)", WTERMSIG(status), name ? name : "?");
    }
    else if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
        std::snprintf(ending, sizeof(ending), "exited with status %d", WEXITSTATUS(status));
    else
        std::snprintf(ending, sizeof(ending), "exited normally");
    result.ending = ending;
    return result;
}
