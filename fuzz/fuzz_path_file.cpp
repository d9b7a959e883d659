// libFuzzer target: every input is read as a path file (see FuzzEntries.h); a crash, an escaped exception, a hang or
// a NaN in what was read is a finding. Built with -DOMPL_IP_FUZZ=ON and clang (fuzz/README.md).

#include "FuzzEntries.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    ompl_ip::fuzz::pathFile(data, size);
    return 0;
}
