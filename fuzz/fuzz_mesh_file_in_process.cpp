// libFuzzer target: every input is read as a mesh file by assimp in this process (FuzzEntries.h,
// meshFileInThisProcess): the fast way through the mesh reader's parsing, about ten times as many inputs a second as
// fuzz_mesh_file, which forks a reader per input as mesh_file::load() does. assimp's endless loops show as
// libFuzzer timeouts (run it with -fork and -ignore_timeouts to go on past them; load() stops them after its limit).

#include "FuzzEntries.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    ompl_ip::fuzz::meshFileInThisProcess(data, size);
    return 0;
}
