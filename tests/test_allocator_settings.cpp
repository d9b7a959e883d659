#include "ompl_ip/util/AllocatorSettings.h"

#include <gtest/gtest.h>

#include <malloc.h>

#include <cstdlib>
#include <cstring>

using namespace ompl_ip;

#if defined(__SANITIZE_ADDRESS__)
#define OMPL_IP_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define OMPL_IP_ADDRESS_SANITIZER 1
#endif
#endif

#ifdef OMPL_IP_ADDRESS_SANITIZER
TEST(AllocatorSettings, AddressSanitizersAllocatorRefusesTheSettingsAndTheProgramRunsOn)
{
    // AddressSanitizer's allocator takes no mallopt: the call says so and changes nothing.
    EXPECT_FALSE(keepAllocatorWorkspace());
    EXPECT_FALSE(keepAllocatorWorkspace()) << "a second call reports what the first found";
    void *block = std::malloc(std::size_t(2) << 20);
    ASSERT_NE(block, nullptr);
    std::memset(block, 1, std::size_t(2) << 20);
    std::free(block);
}
#else
TEST(AllocatorSettings, FactorizationSizedBlocksComeFromTheHeap)
{
    ASSERT_TRUE(keepAllocatorWorkspace()) << "glibc refused a setting";
    EXPECT_TRUE(keepAllocatorWorkspace()) << "a second call must change nothing and still report success";
    // A block of the size MUMPS allocates per factorization (2 MiB) and one just under the threshold: neither is
    // mapped for itself (mallinfo2's hblks counts mapped blocks), and a block past the threshold still is.
    for (const std::size_t size : {std::size_t(2) << 20, AllocatorSettings::kMmapThreshold - 4096})
    {
        const std::size_t mappedBefore = mallinfo2().hblks;
        void *block = std::malloc(size);
        ASSERT_NE(block, nullptr);
        std::memset(block, 1, size);
        EXPECT_EQ(mallinfo2().hblks, mappedBefore) << size << " bytes were mapped for themselves";
        std::free(block);
    }
    const std::size_t mappedBefore = mallinfo2().hblks;
    void *large = std::malloc(2 * AllocatorSettings::kMmapThreshold);
    ASSERT_NE(large, nullptr);
    EXPECT_EQ(mallinfo2().hblks, mappedBefore + 1);
    std::free(large);
}
#endif
