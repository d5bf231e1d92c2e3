#pragma once
// Run-time selection of the backend by name: "cpu" (always) and "cuda" (when the library was
// built with SCOUR_HAVE_CUDA).

#include "backends/Backend.H"

#include <memory>
#include <string>
#include <vector>

namespace scour::sph
{

// Throws std::invalid_argument naming the available backends when name is unknown.
template <class Real> std::unique_ptr<Backend<Real>> makeBackend(const std::string& name);

// The names makeBackend accepts in this build.
std::vector<std::string> availableBackends();

#if defined(SCOUR_HAVE_CUDA)
// Defined by the CUDA backend (src/sph/backends/cuda/*.cu), instantiated for float and double.
template <class Real> std::unique_ptr<Backend<Real>> makeCudaBackend();
#endif

} // namespace scour::sph
