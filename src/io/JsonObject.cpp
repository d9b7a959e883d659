#include "ompl_ip/io/JsonObject.h"

#include <cmath>
#include <cstdio>
#include <sstream>

ompl_ip::JsonObject &ompl_ip::JsonObject::add(const std::string &key, const std::string &value)
{
    members_.emplace_back(key, quote(value));
    return *this;
}

ompl_ip::JsonObject &ompl_ip::JsonObject::add(const std::string &key, const char *value)
{
    return add(key, std::string(value));
}

ompl_ip::JsonObject &ompl_ip::JsonObject::add(const std::string &key, bool value)
{
    members_.emplace_back(key, value ? "true" : "false");
    return *this;
}

ompl_ip::JsonObject &ompl_ip::JsonObject::add(const std::string &key, double value)
{
    if (!std::isfinite(value))
    {
        members_.emplace_back(key, "null");
        return *this;
    }
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.10g", value);
    members_.emplace_back(key, buffer);
    return *this;
}

ompl_ip::JsonObject &ompl_ip::JsonObject::add(const std::string &key, long long value)
{
    members_.emplace_back(key, std::to_string(value));
    return *this;
}

ompl_ip::JsonObject &ompl_ip::JsonObject::add(const std::string &key, const std::optional<long long> &value)
{
    members_.emplace_back(key, value ? std::to_string(*value) : "null");
    return *this;
}

ompl_ip::JsonObject &ompl_ip::JsonObject::add(const std::string &key, const JsonObject &value)
{
    members_.emplace_back(key, value.str());
    return *this;
}

std::string ompl_ip::JsonObject::str() const
{
    std::string out = "{";
    for (std::size_t i = 0; i < members_.size(); ++i)
        out += (i ? ", " : "") + quote(members_[i].first) + ": " + members_[i].second;
    return out + "}";
}

std::string ompl_ip::JsonObject::quote(const std::string &text)
{
    std::string out = "\"";
    for (unsigned char c : text)
    {
        switch (c)
        {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\t':
                out += "\\t";
                break;
            case '\r':
                out += "\\r";
                break;
            default:
                if (c < 0x20)
                {
                    char buffer[8];
                    std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
                    out += buffer;
                }
                else
                    out += static_cast<char>(c);
        }
    }
    return out + "\"";
}
