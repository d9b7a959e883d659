#ifndef OMPL_IP_IO_JSON_OBJECT_
#define OMPL_IP_IO_JSON_OBJECT_

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ompl_ip
{
    /** \brief A flat JSON object, built key by key in order, for the command line's `--json` summaries.
        Strings are escaped; non-finite numbers and empty optionals are written as null. */
    class JsonObject
    {
    public:
        /** \brief Add a string. */
        JsonObject &add(const std::string &key, const std::string &value);
        /** \brief Add a string. */
        JsonObject &add(const std::string &key, const char *value);
        /** \brief Add a boolean. */
        JsonObject &add(const std::string &key, bool value);
        /** \brief Add a number (null if not finite). */
        JsonObject &add(const std::string &key, double value);
        /** \brief Add an integer. */
        JsonObject &add(const std::string &key, long long value);
        /** \brief Add an integer or null. */
        JsonObject &add(const std::string &key, const std::optional<long long> &value);
        /** \brief Add a nested object. */
        JsonObject &add(const std::string &key, const JsonObject &value);

        /** \brief The object as one line of JSON. */
        std::string str() const;

        /** \brief \e text as a JSON string literal, quotes included. */
        static std::string quote(const std::string &text);

    private:
        /** \brief Keys and their already-serialised values. */
        std::vector<std::pair<std::string, std::string>> members_;
    };
}  // namespace ompl_ip

#endif
