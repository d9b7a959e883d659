#include "ompl_ip/io/AtomicFile.h"
#include "ompl_ip/util/Exception.h"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <random>
#include <sstream>

namespace
{
    /** \brief 16 random hexadecimal digits: temporaries of concurrent writers never share a name. */
    std::string randomSuffix()
    {
        std::random_device device;
        const std::uint64_t value = (static_cast<std::uint64_t>(device()) << 32) ^ device();
        std::ostringstream os;
        os << std::hex << std::setw(16) << std::setfill('0') << value;
        return os.str();
    }
}  // namespace

void ompl_ip::writeFileAtomically(const std::string &file, const std::string &text)
{
    namespace fs = std::filesystem;
    const fs::path target(file);
    if (target.filename().empty())
        throw InputError("Cannot write '" + file + "': not a file name");
    fs::path temporary = target;
    temporary.replace_filename("." + target.filename().string() + ".tmp-" + randomSuffix());

    errno = 0;
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out)
    {
        const int error = errno;
        throw InputError("Cannot write '" + file +
                         "': " + (error != 0 ? std::strerror(error) : "cannot create a file there"));
    }
    out << text;
    out.close();
    std::error_code ignored;
    if (!out)
    {
        fs::remove(temporary, ignored);
        throw InputError("Cannot write '" + file + "': writing failed");
    }
    std::error_code error;
    fs::rename(temporary, target, error);
    if (error)
    {
        fs::remove(temporary, ignored);
        throw InputError("Cannot write '" + file + "': " + error.message());
    }
}
