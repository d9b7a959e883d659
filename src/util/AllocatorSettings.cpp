#include "ompl_ip/util/AllocatorSettings.h"

#include <ompl/util/Console.h>

#include <malloc.h>

#include <mutex>

bool ompl_ip::keepAllocatorWorkspace()
{
    static std::once_flag once;
    static bool accepted = false;
    std::call_once(once,
                   []
                   {
                       accepted = true;
                       const struct
                       {
                           int parameter;
                           std::size_t value;
                       } settings[] = {{M_MMAP_THRESHOLD, AllocatorSettings::kMmapThreshold},
                                       {M_TOP_PAD, AllocatorSettings::kTopPad},
                                       {M_TRIM_THRESHOLD, AllocatorSettings::kTrimThreshold}};
                       for (const auto &setting : settings)
                           accepted = mallopt(setting.parameter, static_cast<int>(setting.value)) == 1 && accepted;
                   });
    return accepted;
}
