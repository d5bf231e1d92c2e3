// Device buffers and CUDA errors: an impossible allocation ends in a std::runtime_error that names
// the buffer, the bytes asked for and free, and the way out (`-device cpu`); peak accounting sees
// every buffer; upload/download round trip exactly.

#include "backends/cuda/DeviceMemory.H"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace
{

using namespace scour::sph::gpu;

TEST(CudaDeviceMemory, OutOfMemoryNamesBufferBytesAndCpuFallback)
{
    const std::size_t onePiB = std::size_t(1) << 50; // far above any card
    try
    {
        DeviceBuffer<char> huge("the huge test buffer", onePiB);
        FAIL() << "a 1 PiB allocation succeeded";
    }
    catch (const std::runtime_error& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("sph: CUDA: cudaMalloc"), std::string::npos) << m;
        EXPECT_NE(m.find("the huge test buffer"), std::string::npos) << m;
        EXPECT_NE(m.find(std::to_string(onePiB) + " bytes"), std::string::npos) << m;
        EXPECT_NE(m.find("free of"), std::string::npos) << m;
        EXPECT_NE(m.find("-device cpu"), std::string::npos) << m;
    }
    // The failed allocation left no error behind: the next one works.
    DeviceBuffer<int> after("after the failure", 16);
    EXPECT_NE(after.data(), nullptr);
}

TEST(CudaDeviceMemory, SmallRoundTripAndPeakAccounting)
{
    resetDeviceMemoryPeak();
    const std::size_t before = deviceMemoryStats().inUse;
    std::vector<double> host(1000);
    for (std::size_t i = 0; i < host.size(); ++i)
    {
        host[i] = 0.5 + double(i) * 1.25;
    }
    {
        DeviceBuffer<double> a("round trip a");
        a.upload(host.data(), host.size());
        DeviceBuffer<double> b("round trip b", 3000);
        EXPECT_EQ(deviceMemoryStats().inUse, before + 4000 * sizeof(double));
        b.swap(a);
        std::vector<double> back(host.size(), -1.0);
        b.download(back.data(), back.size());
        EXPECT_EQ(back, host);
        a.resize(10); // shrinking keeps the allocation
        EXPECT_EQ(a.capacityBytes(), 3000 * sizeof(double));
    }
    EXPECT_EQ(deviceMemoryStats().inUse, before);
    EXPECT_EQ(deviceMemoryStats().peak, before + 4000 * sizeof(double));
}

} // namespace
