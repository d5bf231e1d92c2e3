#include "shapes/Shape.H"

namespace scour::geometry
{

std::vector<char> Shape::classify(const Lattice& lattice) const
{
    const long long n = static_cast<long long>(lattice.size());
    std::vector<char> inside(lattice.size(), 0);
#pragma omp parallel for schedule(static)
    for (long long i = 0; i < n; ++i)
    {
        inside[std::size_t(i)] = contains(lattice.point(std::size_t(i))) ? 1 : 0;
    }
    return inside;
}

} // namespace scour::geometry
