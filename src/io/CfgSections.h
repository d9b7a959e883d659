#ifndef OMPL_IP_SRC_IO_CFG_SECTIONS_
#define OMPL_IP_SRC_IO_CFG_SECTIONS_

// Private to the library: the entries of an OMPL.app `.cfg` file, read as OMPL.app reads them, with the line of
// every entry, and typed accessors whose errors name the file, the line, the key and the value.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace ompl_ip
{
    namespace cfg
    {
        /** \brief One `key = value` line of a section. */
        struct Entry
        {
            std::string key;    //!< as written, trimmed
            std::string value;  //!< trimmed, without a trailing `# comment`
            int line{0};        //!< 1-based line number
        };

        /** \brief One section of the file (possibly absent: no entries), with typed accessors. Keys are looked up
            by their first occurrence; readers of sections where a key may repeat ([planner]) walk entries(). */
        class Section
        {
        public:
            /** \brief The section \e name of \e file with \e entries in file order. */
            Section(std::string file, std::string name, std::vector<Entry> entries, bool present);

            /** \brief Whether the file has this section. */
            bool present() const { return present_; }

            /** \brief Whether \e key is given. */
            bool has(const std::string &key) const { return find(key) != nullptr; }

            /** \brief The first entry of \e key, or null. */
            const Entry *find(const std::string &key) const;

            /** \brief The value of \e key (marks it used); InputError when missing. */
            std::string text(const std::string &key) const;

            /** \brief The value of \e key as whitespace-separated finite numbers, as many as one of \e counts. */
            std::vector<double> numbers(const std::string &key, std::initializer_list<std::size_t> counts) const;

            /** \brief The value of \e key as one finite number. */
            double number(const std::string &key) const { return numbers(key, {1})[0]; }

            /** \brief number() when \e key is given. */
            std::optional<double> optionalNumber(const std::string &key) const;

            /** \brief number(), which must be > 0. */
            double positive(const std::string &key) const;

            /** \brief \e value (read from \e key) as a whole number >= 1. */
            unsigned int count(const std::string &key, double value) const;

            /** \brief The value of \e key as 0/1, true/false, yes/no or on/off. */
            bool boolean(const std::string &key) const;

            /** \brief Keys starting with \e prefix, in file order. */
            std::vector<std::string> keysWithPrefix(const std::string &prefix) const;

            /** \brief Every entry in file order. */
            const std::vector<Entry> &entries() const { return entries_; }

            /** \brief Mark \e key as read. */
            void use(const std::string &key) const { used_.insert(key); }

            /** \brief Mark \e key as known to OMPL.app but not used by ompl_ip: one informational line, no warning. */
            void ignore(const std::string &key, const std::string &why) const;

            /** \brief InputError for a key given more than once (naming both lines). */
            void rejectRepeatedKeys() const;

            /** \brief One warning per key nobody read, as OMPL.app ignores unknown keys. */
            void warnUnused() const;

            /** \brief The section's name. */
            const std::string &name() const { return name_; }

            /** \brief `file:line: [section] key` for messages. */
            std::string where(const std::string &key) const;

            /** \brief `file:line: [section] key` of one entry. */
            std::string where(const Entry &entry) const;

        private:
            double parseNumber(const std::string &key, const std::string &value, const std::string &token) const;

            std::string file_;
            std::string name_;
            std::vector<Entry> entries_;
            bool present_;
            mutable std::set<std::string> used_;
        };

        /** \brief The sections of a `.cfg` file, read by Boost.Program_options' config-file parser as OMPL.app reads
            it (unknown and repeated keys allowed, `#` starts a comment; lines starting with `;` are comments too),
            each entry with its line number. */
        class CfgSections
        {
        public:
            /** \brief Parse \e text of \e file. Throws InputError naming the file and line of a line that is neither
                `[section]` nor `key = value`, or of a key outside any section. */
            CfgSections(const std::string &text, std::string file);

            /** \brief The section \e name (empty when absent). */
            Section section(const std::string &name) const;

            /** \brief The names of the sections, in file order. */
            const std::vector<std::string> &names() const { return names_; }

        private:
            std::string file_;
            std::vector<std::string> names_;
            std::map<std::string, std::vector<Entry>> entries_;
        };
    }  // namespace cfg
}  // namespace ompl_ip

#endif
