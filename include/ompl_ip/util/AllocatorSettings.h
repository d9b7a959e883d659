#ifndef OMPL_IP_UTIL_ALLOCATOR_SETTINGS_
#define OMPL_IP_UTIL_ALLOCATOR_SETTINGS_

#include <cstddef>

namespace ompl_ip
{
    /** \brief How glibc's allocator is set for the solver's allocation pattern (keepAllocatorWorkspace()). */
    struct AllocatorSettings
    {
        /** \brief Blocks up to this size come from the heap and are reused; larger ones are mapped for themselves
            and returned to the OS when freed. */
        static constexpr std::size_t kMmapThreshold = 32u << 20;

        /** \brief How much the heap grows beyond a request at a time. */
        static constexpr std::size_t kTopPad = 16u << 20;

        /** \brief How much free memory at the heap's top is kept before it is returned to the OS. */
        static constexpr std::size_t kTrimThreshold = 1u << 30;
    };

    /** \brief Keep the allocator's workspace across factorizations: set glibc's mmap threshold, top pad and trim
        threshold (AllocatorSettings), once per process; later calls do nothing. Opt-in: the library never calls it
        (the settings are the host program's to choose); `ompl_ip`'s command line, its demos and benchmark programs
        call it first thing in main(), and a program of one's own may do the same.

        Every MUMPS factorization (and every sparse factorization of the heat method) allocates and frees blocks of
        0.5–8 MiB. By default glibc maps each such block for itself and unmaps it when freed, so every
        factorization pays mmap, page faults on fresh zeroed pages and munmap; glibc's own remedy, raising the
        threshold after a mapped block is freed, stops as soon as any other allocator parameter is set, so the
        threshold a process ends up with depended on what it had freed before (on this project's machine a
        planar_narrow solve took 55 ms or 80 ms by that history alone). Set explicitly, blocks up to 32 MiB come
        from the heap and are reused; the heap grows 16 MiB at a time and gives back only what exceeds 1 GiB.
        The settings are process-wide (they affect the whole program's allocations, in the same way). Returns
        whether glibc accepted all three (silently: the program decides what a refusal means; AddressSanitizer's
       allocator refuses them all, and the program then runs on with its allocator as it was). */
    bool keepAllocatorWorkspace();
}  // namespace ompl_ip

#endif
