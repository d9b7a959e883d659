#ifndef OMPL_IP_FUZZ_FUZZ_ENTRIES_
#define OMPL_IP_FUZZ_FUZZ_ENTRIES_

// What the fuzz targets (libFuzzer, fuzz/fuzz_*.cpp) and the replay test (tests/test_fuzz_replay.cpp) feed the
// project's readers: one input, read as a user's file would be. A reader may accept the input (then everything it
// gives back is finite) or refuse it with an InputError that names the file; anything else — another exception, a
// crash, a hang, a NaN in what it read — escapes as a failure.

#include <cstddef>
#include <cstdint>
#include <string>

namespace ompl_ip
{
    namespace fuzz
    {
        /** \brief How reading one input ended. */
        enum class Outcome
        {
            READ,     //!< accepted; every number of the result is finite
            REFUSED,  //!< an InputError naming the file
        };

        /** \brief \e data as a problem file (`.cfg` text, parseProblem(), then validateProblem() for what it read),
            named \e file (its folder resolves mesh paths: a folder without meshes keeps the mesh reader out).
            \e message receives the InputError's text. Throws std::logic_error when the result holds a number that
            is not finite or the error does not name \e file; other exceptions escape. */
        Outcome problemFile(const std::uint8_t *data, std::size_t size, const std::string &file,
                            std::string *message = nullptr);

        /** \brief \e data as a path file: the first byte picks SE(2) (even) or SE(3) (odd), the rest is written to
            a temporary file and read by path_file::read(). As problemFile(). */
        Outcome pathFile(const std::uint8_t *data, std::size_t size, std::string *message = nullptr);

        /** \brief \e data as a mesh file: the first byte picks the extension (`.stl`, `.obj`, `.dae`, `.ply`), the
            rest is written to a temporary file and read by mesh_file::load(). As problemFile(). */
        Outcome meshFile(const std::uint8_t *data, std::size_t size, std::string *message = nullptr);

        /** \brief meshFile() through mesh_file::loadInThisProcess(): assimp and our checks without the child
            process (a fork per input) — the fuzzer's fast way through the reader's parsing, its loops showing as
            libFuzzer timeouts. */
        Outcome meshFileInThisProcess(const std::uint8_t *data, std::size_t size, std::string *message = nullptr);
    }  // namespace fuzz
}  // namespace ompl_ip

#endif
