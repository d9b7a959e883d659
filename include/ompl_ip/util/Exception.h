#ifndef OMPL_IP_UTIL_EXCEPTION_
#define OMPL_IP_UTIL_EXCEPTION_

#include <ompl/util/Exception.h>

#include <string>

namespace ompl_ip
{
    /** \brief Misuse of the library (a wrong dimension, a call before setup). It is an ompl::Exception, so
        OMPL's tools (Benchmark, SimpleSetup) treat it like their own errors. Throw it with OMPL_IP_THROW, which
        records where in our code the misuse was detected. */
    class Exception : public ompl::Exception
    {
    public:
        /** \brief An exception with the message \e what. */
        explicit Exception(const std::string &what) : ompl::Exception(what) {}
    };

    /** \brief Bad input from a user: a problem file, a key, a value, a planner name, a path file. The message
        names what is wrong (file, line, key and value) so that one line on stderr is enough to fix it. The
        command-line program exits with code 2 when it catches one. */
    class InputError : public Exception
    {
    public:
        /** \brief An input error with a complete message. */
        explicit InputError(const std::string &what) : Exception(what) {}
    };

    /** \brief A long computation stopped because its caller asked it to (a planner's termination condition). */
    class Interrupted : public Exception
    {
    public:
        /** \brief An interruption with the message \e what. */
        explicit Interrupted(const std::string &what) : Exception(what) {}
    };
}  // namespace ompl_ip

/** \brief Throw ompl_ip::Exception with \e message, followed by the source file and line of the throw. */
#define OMPL_IP_THROW(message) \
    throw ::ompl_ip::Exception(std::string(message) + " (" + __FILE__ + ":" + std::to_string(__LINE__) + ")")

/** \brief Throw ompl_ip::Exception with \e message unless \e condition holds. */
#define OMPL_IP_REQUIRE(condition, message) \
    do                                      \
    {                                       \
        if (!(condition))                   \
            OMPL_IP_THROW(message);         \
    } while (false)

#endif
