#include "MumpsCallLock.h"

#include <ompl/util/Console.h>

#include <dlfcn.h>

#include <atomic>
#include <cstdlib>
#include <mutex>

namespace
{
    /** MUMPS's C entry point, taking its DMUMPS_STRUC_C (only passed through here). */
    using MumpsEntry = void (*)(void *);

    std::mutex &mumpsMutex()
    {
        static std::mutex mutex;
        return mutex;
    }

    std::atomic<unsigned long> lockedCalls{0};

    /** The real dmumps_c: the next definition after this library's in the dynamic linker's lookup order. */
    MumpsEntry realEntry()
    {
        static const MumpsEntry entry = reinterpret_cast<MumpsEntry>(dlsym(RTLD_NEXT, "dmumps_c"));
        return entry;
    }
}  // namespace

unsigned long ompl_ip::mumpsCallsThroughLock()
{
    return lockedCalls.load();
}

/** Interposes MUMPS's C entry point (dmumps_c.h: void dmumps_c(DMUMPS_STRUC_C *)): each call holds one process-wide
    mutex, as Ipopt 3.14 holds its mumps_call_mutex around every call into MUMPS (MumpsCallLock.h). This definition is
    only reached by a caller whose lookup found it before MUMPS's own, so the real one comes after it. */
extern "C" __attribute__((visibility("default"))) void dmumps_c(void *instance)
{
    const MumpsEntry entry = realEntry();
    if (!entry)
    {
        // Unreachable with MUMPS linked (Ipopt's dependency); no MUMPS to call is a broken installation.
        OMPL_ERROR("ompl_ip: dmumps_c was called, but MUMPS's own dmumps_c is not loaded: %s", dlerror());
        std::abort();
    }
    const std::lock_guard<std::mutex> lock(mumpsMutex());
    lockedCalls.fetch_add(1);
    entry(instance);
}
