#ifndef OMPL_IP_IO_PATH_FILE_
#define OMPL_IP_IO_PATH_FILE_

#include "ompl_ip/io/AtomicFile.h"

#include <ompl/geometric/PathGeometric.h>

#include <string>

namespace ompl_ip
{
    /** \brief OMPL.app's path files: one state a line, `x y theta` for SE(2), `x y z qx qy qz qw` for SE(3). */
    namespace path_file
    {
        /** \brief The text of \e path in OMPL.app's format (full precision). */
        std::string format(const ompl::geometric::PathGeometric &path, unsigned int dimension);

        /** \brief Write \e path to \e file atomically (a temporary file renamed into place): a failure leaves
            no partial file. Throws InputError naming the file when it cannot be written. */
        void write(const std::string &file, const ompl::geometric::PathGeometric &path, unsigned int dimension);

        /** \brief Read a path of \e si's space from \e file. Throws InputError naming the file and line of a
            line with the wrong count of numbers, a non-number, NaN, or a zero quaternion. */
        ompl::geometric::PathGeometric read(const std::string &file, const ompl::base::SpaceInformationPtr &si,
                                            unsigned int dimension);
    }  // namespace path_file

}  // namespace ompl_ip

#endif
