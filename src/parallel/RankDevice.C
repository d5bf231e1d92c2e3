#include "RankDevice.H"

#include "errors/FatalError.H"

#if defined(SCOUR_HAVE_CUDA)
#include <cuda_runtime.h>
#endif

#include <omp.h>

#include <sstream>
#include <stdexcept>

namespace scour::parallel
{

namespace
{

#if defined(SCOUR_HAVE_CUDA)
void checkCuda(cudaError_t rc, const char* call)
{
    if (rc != cudaSuccess)
    {
        throw std::runtime_error(std::string(call) + ": " + cudaGetErrorString(rc));
    }
}

// cudaSetDevice(localRank % count) and the device's description.
std::string selectGpu(int localRank)
{
    int count = 0;
    checkCuda(cudaGetDeviceCount(&count), "cudaGetDeviceCount");
    if (count < 1)
    {
        throw std::runtime_error("cudaGetDeviceCount: no CUDA device");
    }
    const int device = localRank % count;
    checkCuda(cudaSetDevice(device), "cudaSetDevice");
    cudaDeviceProp prop{};
    checkCuda(cudaGetDeviceProperties(&prop, device), "cudaGetDeviceProperties");
    std::ostringstream os;
    os << "cuda backend on GPU " << device << " of " << count << " (" << prop.name << ", PCI "
       << prop.pciDomainID << ":" << prop.pciBusID << ":" << prop.pciDeviceID << ")";
    return os.str();
}
#endif

} // namespace

bool placeRanks(Communicator& comm, bool cuda, std::vector<std::string>& lines)
{
    char host[MPI_MAX_PROCESSOR_NAME] = {};
    int length = 0;
    MPI_Get_processor_name(host, &length);
    std::ostringstream os;
    os << "rank " << comm.rank() << ": host " << std::string(host, std::size_t(length))
       << ", local rank " << comm.localRank() << " of " << comm.localSize() << ", ";
    std::uint64_t failed = 0;
    if (cuda)
    {
#if defined(SCOUR_HAVE_CUDA)
        try
        {
            os << selectGpu(comm.localRank());
        }
        catch (const std::exception& e)
        {
            failed = 1;
            os << "no GPU: " << e.what();
        }
#else
        failed = 1;
        os << "no GPU: this build has no CUDA backend";
#endif
    }
    else
    {
        os << "cpu backend, " << omp_get_max_threads() << " OpenMP thread"
           << (omp_get_max_threads() == 1 ? "" : "s");
    }
    const std::string mine = os.str();
    const std::vector<std::vector<char>> all =
        comm.gather(std::vector<char>(mine.begin(), mine.end()));
    lines.clear();
    for (const std::vector<char>& b : all)
    {
        lines.emplace_back(b.begin(), b.end());
    }
    if (comm.sumAll(failed) == 0)
    {
        return true;
    }
    if (!comm.master())
    {
        return false;
    }
    std::string message = "-device cuda with -parallel: every rank needs a GPU;";
    for (const std::string& line : lines)
    {
        if (line.find("no GPU") != std::string::npos)
        {
            message += "\n    " + line;
        }
    }
    throw FatalError(message);
}

} // namespace scour::parallel
