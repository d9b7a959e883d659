#ifndef OMPL_IP_UTIL_CHILD_PROCESS_
#define OMPL_IP_UTIL_CHILD_PROCESS_

#include <functional>
#include <limits>
#include <string>

namespace ompl_ip
{
    /** \brief How work run by runInChildProcess() ended. */
    struct ChildProcessResult
    {
        /** \brief Whether the child returned from the work and exited normally: then \e output is all it gave. */
        bool completed{false};

        /** \brief Whether the time limit passed first (the child was killed). */
        bool late{false};

        /** \brief What the work returned (may be partial when not \e completed). */
        std::string output;

        /** \brief How the child ended, in words: "exited normally", "killed by signal 11 (Segmentation fault)",
            "exited with status 4", "did not finish in 2 s". */
        std::string ending;
    };

    /** \brief Run \e work in a child process (a fork of this one, so it sees everything as it is at the call) and
        return what it returned, through a pipe. A crash, an abort or an escaped exception of the work, or a time
        limit that passes (then the child is killed), cost only the child: the result says so. For code that may
        not return or may take the process down — third-party readers fed malformed files, planners under
        benchmark — never for work whose side effects matter (they stay in the child). POSIX only; call it where
        no other thread holds a lock the work needs (the child has only the calling thread). Throws
        ompl_ip::Exception when the pipe or the fork fails. */
    ChildProcessResult runInChildProcess(const std::function<std::string()> &work,
                                         double timeLimit = std::numeric_limits<double>::infinity());
}  // namespace ompl_ip

#endif
