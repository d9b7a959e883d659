#ifndef OMPL_IP_IO_ATOMIC_FILE_
#define OMPL_IP_IO_ATOMIC_FILE_

#include <string>

namespace ompl_ip
{
    /** \brief Write \e text to \e file atomically: the text goes to a temporary file of a unique name in the same
        directory, which is then renamed over \e file, so that a reader sees either the old file or the whole new
        one, and a failure leaves neither a partial \e file nor the temporary behind (an existing \e file is kept
        unchanged). Every output file of the project (paths, pictures, generated problems) is written this way.
        Throws InputError naming the file and the reason when it cannot be written (no file name, a missing
        directory, no permission, a directory in the way). */
    void writeFileAtomically(const std::string &file, const std::string &text);
}  // namespace ompl_ip

#endif
