#include "backends/BackendFactory.H"

#include "backends/cpu/CpuBackend.H"

#include <stdexcept>

namespace scour::sph
{

std::vector<std::string> availableBackends()
{
#if defined(SCOUR_HAVE_CUDA)
    return {"cpu", "cuda"};
#else
    return {"cpu"};
#endif
}

template <class Real> std::unique_ptr<Backend<Real>> makeBackend(const std::string& name)
{
    if (name == "cpu")
    {
        return std::make_unique<CpuBackend<Real>>();
    }
#if defined(SCOUR_HAVE_CUDA)
    if (name == "cuda")
    {
        return makeCudaBackend<Real>();
    }
#endif
    std::string list;
    for (const std::string& n : availableBackends())
    {
        list += " " + n;
    }
    throw std::invalid_argument("sph: unknown backend \"" + name + "\"; available:" + list);
}

template std::unique_ptr<Backend<float>> makeBackend(const std::string&);
template std::unique_ptr<Backend<double>> makeBackend(const std::string&);

} // namespace scour::sph
