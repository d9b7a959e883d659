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
                           const char *name;
                       } settings[] = {{M_MMAP_THRESHOLD, AllocatorSettings::kMmapThreshold, "M_MMAP_THRESHOLD"},
                                       {M_TOP_PAD, AllocatorSettings::kTopPad, "M_TOP_PAD"},
                                       {M_TRIM_THRESHOLD, AllocatorSettings::kTrimThreshold, "M_TRIM_THRESHOLD"}};
                       for (const auto &setting : settings)
                           if (mallopt(setting.parameter, static_cast<int>(setting.value)) != 1)
                           {
                               OMPL_DEBUG("glibc refused mallopt(%s, %zu)", setting.name, setting.value);
                               accepted = false;
                           }
                   });
    return accepted;
}
