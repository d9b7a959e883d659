#include "CfgSections.h"

#include "ompl_ip/util/Exception.h"

#include <ompl/util/Console.h>

#include <boost/algorithm/string.hpp>
#include <boost/program_options/options_description.hpp>
#include <boost/program_options/parsers.hpp>

#include <cmath>
#include <sstream>

namespace po = boost::program_options;

ompl_ip::cfg::CfgSections::CfgSections(const std::string &text, std::string file) : file_(std::move(file))
{
    // Where every entry is: the lines as Program_options' parser sees them (text after '#' dropped, trimmed).
    // Lines starting with ';' (INI comments, which Program_options does not know) are blanked first.
    std::istringstream in(text);
    std::ostringstream cleaned;
    std::vector<std::pair<std::string, Entry>> located;  // (section, entry)
    std::string line, section;
    for (int number = 1; std::getline(in, line); ++number)
    {
        std::string content = line.substr(0, line.find('#'));
        boost::algorithm::trim(content);
        if (!content.empty() && content[0] == ';')
        {
            cleaned << "\n";
            continue;
        }
        cleaned << line << "\n";
        if (content.empty())
            continue;
        if (content.front() == '[')
        {
            if (content.back() != ']' || content.size() < 3)
                throw InputError(file_ + ":" + std::to_string(number) + ": \"" + content +
                                 "\" is not a [section] header");
            section = boost::algorithm::trim_copy(content.substr(1, content.size() - 2));
            continue;
        }
        const std::size_t eq = content.find('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError(file_ + ":" + std::to_string(number) + ": \"" + content +
                             "\" is neither a [section] header nor key = value");
        Entry entry{boost::algorithm::trim_copy(content.substr(0, eq)),
                    boost::algorithm::trim_copy(content.substr(eq + 1)), number};
        if (section.empty())
            throw InputError(file_ + ":" + std::to_string(number) + ": \"" + content +
                             "\" stands outside any [section]");
        located.emplace_back(section, std::move(entry));
    }

    // The parse itself, as OMPL.app's: Program_options' config file parser, unknown (and repeated) keys allowed.
    po::options_description none;
    std::istringstream stream(cleaned.str());
    po::parsed_options parsed(&none);
    try
    {
        parsed = po::parse_config_file(stream, none, true);
    }
    catch (const po::error &e)
    {
        throw InputError(file_ + ": " + e.what());
    }
    if (parsed.options.size() != located.size())
        throw InputError(file_ + ": the file reads as " + std::to_string(parsed.options.size()) + " entries, but has " +
                         std::to_string(located.size()) + " key = value lines");
    for (std::size_t i = 0; i < located.size(); ++i)
    {
        const auto &[sectionName, entry] = located[i];
        const po::option &option = parsed.options[i];
        if (option.string_key != sectionName + "." + entry.key)
            throw InputError(file_ + ":" + std::to_string(entry.line) + ": the key \"" + entry.key + "\" reads as \"" +
                             option.string_key + "\"");
        Entry read = entry;
        read.value = option.value.empty() ? std::string() : boost::algorithm::trim_copy(option.value.front());
        if (entries_.count(sectionName) == 0)
            names_.push_back(sectionName);
        entries_[sectionName].push_back(std::move(read));
    }
    // Sections with no entries still exist.
    std::istringstream again(text);
    for (int number = 1; std::getline(again, line); ++number)
    {
        std::string content = boost::algorithm::trim_copy(line.substr(0, line.find('#')));
        if (content.size() > 2 && content.front() == '[' && content.back() == ']')
        {
            const std::string name = boost::algorithm::trim_copy(content.substr(1, content.size() - 2));
            if (entries_.emplace(name, std::vector<Entry>{}).second)
                names_.push_back(name);
        }
    }
}

ompl_ip::cfg::Section ompl_ip::cfg::CfgSections::section(const std::string &name) const
{
    auto it = entries_.find(name);
    return Section(file_, name, it == entries_.end() ? std::vector<Entry>{} : it->second, it != entries_.end());
}

ompl_ip::cfg::Section::Section(std::string file, std::string name, std::vector<Entry> entries, bool present)
    : file_(std::move(file)), name_(std::move(name)), entries_(std::move(entries)), present_(present)
{
}

const ompl_ip::cfg::Entry *ompl_ip::cfg::Section::find(const std::string &key) const
{
    for (const Entry &entry : entries_)
        if (entry.key == key)
            return &entry;
    return nullptr;
}

std::string ompl_ip::cfg::Section::where(const Entry &entry) const
{
    return file_ + ":" + std::to_string(entry.line) + ": [" + name_ + "] " + entry.key;
}

std::string ompl_ip::cfg::Section::where(const std::string &key) const
{
    const Entry *entry = find(key);
    return entry ? where(*entry) : file_ + ": [" + name_ + "] " + key;
}

std::string ompl_ip::cfg::Section::text(const std::string &key) const
{
    use(key);
    const Entry *entry = find(key);
    if (!entry)
        throw InputError(file_ + ": [" + name_ + "] " + key + " is missing");
    return entry->value;
}

std::vector<double> ompl_ip::cfg::Section::numbers(const std::string &key,
                                                   std::initializer_list<std::size_t> counts) const
{
    const std::string value = text(key);
    std::vector<std::string> tokens;
    boost::algorithm::split(tokens, value, boost::algorithm::is_space(), boost::algorithm::token_compress_on);
    if (value.empty())
        tokens.clear();
    std::vector<double> result;
    for (const std::string &token : tokens)
        result.push_back(parseNumber(key, value, token));
    if (std::find(counts.begin(), counts.end(), result.size()) == counts.end())
    {
        std::string expected;
        for (std::size_t c : counts)
            expected += (expected.empty() ? "" : " or ") + std::to_string(c);
        throw InputError(where(key) + " = \"" + value + "\": expected " + expected + " numbers, found " +
                         std::to_string(result.size()));
    }
    return result;
}

std::optional<double> ompl_ip::cfg::Section::optionalNumber(const std::string &key) const
{
    if (!has(key))
        return std::nullopt;
    return number(key);
}

double ompl_ip::cfg::Section::positive(const std::string &key) const
{
    const double value = number(key);
    if (!(value > 0.0))
        throw InputError(where(key) + " = " + text(key) + ": must be positive");
    return value;
}

unsigned int ompl_ip::cfg::Section::count(const std::string &key, double value) const
{
    if (value < 1.0 || value != std::floor(value) || value > 1e6)
        throw InputError(where(key) + " = \"" + text(key) + "\": must be a whole number >= 1");
    return static_cast<unsigned int>(value);
}

bool ompl_ip::cfg::Section::boolean(const std::string &key) const
{
    const std::string value = boost::algorithm::to_lower_copy(text(key));
    if (value == "1" || value == "true" || value == "yes" || value == "on")
        return true;
    if (value == "0" || value == "false" || value == "no" || value == "off")
        return false;
    throw InputError(where(key) + " = \"" + value + "\": expected 0 or 1");
}

std::vector<std::string> ompl_ip::cfg::Section::keysWithPrefix(const std::string &prefix) const
{
    std::vector<std::string> keys;
    for (const Entry &entry : entries_)
        if (boost::algorithm::starts_with(entry.key, prefix))
            keys.push_back(entry.key);
    return keys;
}

void ompl_ip::cfg::Section::ignore(const std::string &key, const std::string &why) const
{
    if (!has(key))
        return;
    use(key);
    OMPL_INFORM("%s = %s: %s", where(key).c_str(), find(key)->value.c_str(), why.c_str());
}

void ompl_ip::cfg::Section::rejectRepeatedKeys() const
{
    std::map<std::string, const Entry *> first;
    for (const Entry &entry : entries_)
    {
        auto [it, inserted] = first.emplace(entry.key, &entry);
        if (!inserted)
            throw InputError(where(entry) + ": given twice (first on line " + std::to_string(it->second->line) + ")");
    }
}

void ompl_ip::cfg::Section::warnUnused() const
{
    for (const Entry &entry : entries_)
        if (used_.count(entry.key) == 0)
            OMPL_WARN("%s: unknown key, ignored", where(entry).c_str());
}

double ompl_ip::cfg::Section::parseNumber(const std::string &key, const std::string &value,
                                          const std::string &token) const
{
    const char *begin = token.c_str();
    char *end = nullptr;
    const double x = std::strtod(begin, &end);
    if (end == begin || *end != '\0')
        throw InputError(where(key) + " = \"" + value + "\": \"" + token + "\" is not a number");
    if (!std::isfinite(x))
        throw InputError(where(key) + " = \"" + value + "\": \"" + token + "\" is not a finite number");
    return x;
}
